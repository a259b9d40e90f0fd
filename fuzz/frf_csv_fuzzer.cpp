// libFuzzer target for the FRF CSV of `qshape fit`. The first byte picks the sample time (so the
// Nyquist check sees several limits), the rest is the file. Contract (fuzz_contract.hpp): the
// data read passes FrequencyResponseData::validate() (finite, increasing, within Nyquist, a line
// per point); a rejected file throws std::invalid_argument naming "FILE:LINE: " (or the file,
// for one without a header).
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "fuzz_contract.hpp"
#include "qshape/filters/fit/frequency_data.hpp"

namespace {

using qshape::fuzz::violation;

constexpr std::string_view kSource = "fuzz-frf.csv";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  constexpr double kSampleTimes[] = {1e-3, 1.0 / 26400.0, 1.0 / 50400.0, 1.0};
  const double sample_time = kSampleTimes[data[0] % 4];
  std::istringstream in(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  try {
    const auto frf = qshape::filters::fit::parse_frf_csv(in, sample_time, std::string(kSource));
    try {
      frf.validate();
    } catch (const std::invalid_argument& e) {
      violation("accepted data that validate() rejects", e.what());
    }
    if (frf.source_lines.size() != static_cast<std::size_t>(frf.size()))
      violation("accepted", "points without their lines");
  } catch (const std::invalid_argument& e) {
    const std::string_view m = e.what();
    if (!qshape::fuzz::names_line(m, kSource) &&
        m != std::string(kSource) + ": empty file (no header line)")
      violation("message names no FILE:LINE", m);
  } catch (const std::exception& e) {
    violation("not std::invalid_argument", e.what());
  } catch (...) {
    violation("not std::invalid_argument", "a non-standard exception");
  }
  return 0;
}
