// libFuzzer target for the run configs of `qshape run` (TOML overlaid on the built-in
// paper.toml). Contract (fuzz_contract.hpp): an accepted config passes validate() again and holds
// finite numbers only; a rejected one throws std::invalid_argument naming "FILE:LINE: " of the
// user's file, or of the built-in file for a default that the user's values make invalid.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "config/case_study_config.hpp"
#include "fuzz_contract.hpp"

namespace {

using qshape::fuzz::require_finite;
using qshape::fuzz::violation;

constexpr std::string_view kSource = "fuzz-run.toml";
constexpr std::string_view kBuiltin = "paper.toml (built-in)";

void check_accepted(const qshape::experiments::CaseStudyConfig& c) {
  c.validate();  // throws: the loader returned a config it would reject
  for (const double v : {c.sample_rate_hz,
                         c.q1.center_hz,
                         c.q1.bandwidth_hz,
                         c.q2.center_hz,
                         c.q2.bandwidth_hz,
                         c.dc_db,
                         c.nyquist_db,
                         c.other_center_db,
                         c.weight_scale,
                         c.weight_floor,
                         c.disturbance.runout_rms,
                         c.disturbance.runout_corner_hz,
                         c.disturbance.sensor_noise_rms,
                         c.welch_overlap,
                         c.frequency_min_hz,
                         c.ieej.vcm_search_low_hz,
                         c.ieej.vcm_search_high_hz,
                         c.ieej.pzt_search_low_hz,
                         c.ieej.pzt_search_high_hz,
                         c.ieej.vcm_fit_band_hz,
                         c.ieej.pzt_fit_band_hz,
                         c.ieej.track_pitch_nm})
    require_finite(v, "a number of the config");
  for (std::size_t i = 0; i < c.extra_bounds.size(); ++i) {
    // validate() passed, so each bound is valid for the sample rate, and its text reads back.
    const std::string field = "constraints.extra[" + std::to_string(i) + "]";
    qshape::filters::validate_bound(c.extra_bounds[i], c.sample_rate_hz, field);
    const std::string text = qshape::filters::to_string(c.extra_bounds[i]);
    if (qshape::filters::to_string(qshape::filters::parse_frequency_bound(text)) != text)
      violation("constraints.extra does not read back", text);
  }
  for (const auto& peak : c.disturbance.peaks)
    for (const double v : {peak.center_hz, peak.bandwidth_hz, peak.rms})
      require_finite(v, "disturbance.peak");
  for (const double v : c.fig6_vcm_centers_hz) require_finite(v, "figure6.vcm_centers_hz");
  for (const double v : c.fig6_ma_centers_hz) require_finite(v, "figure6.ma_centers_hz");
  if (!(c.sample_rate_hz > 0.0)) violation("accepted", "plant.sample_rate_hz <= 0");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto config = qshape::experiments::parse_case_study_config(text, kSource);
    try {
      check_accepted(config);
    } catch (const std::invalid_argument& e) {
      violation("accepted a config that validate() rejects", e.what());
    }
  } catch (const std::invalid_argument& e) {
    if (!qshape::fuzz::names_line(e.what(), kSource) &&
        !qshape::fuzz::names_line(e.what(), kBuiltin))
      violation("message names no FILE:LINE", e.what());
  } catch (const std::exception& e) {
    violation("not std::invalid_argument", e.what());
  } catch (...) {
    violation("not std::invalid_argument", "a non-standard exception");
  }
  return 0;
}
