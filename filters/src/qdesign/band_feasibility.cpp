// The unit-circle zeros of B_nf against the |Q| bands; see band_feasibility.hpp.
#include "qdesign/band_feasibility.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <variant>

#include "qshape/filters/qdesign/frequency_bound.hpp"

namespace qshape::filters::detail {
namespace {

std::string ten_digits(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

}  // namespace

std::optional<std::string> impossible_band(const QFilterSpec& spec) {
  // A root of B_nf within 1e-9 of the unit circle counts as on it (the paper's notch has its
  // zeros exactly there: 1 - 2 cos w0 z^-1 + z^-2).
  constexpr double kOnCircle = 1e-9;
  const bool any_q_band_below_0db =
      std::any_of(spec.bounds.begin(), spec.bounds.end(), [](const FrequencyBound& b) {
        const auto* band = std::get_if<QBandBound>(&b);
        return band != nullptr && band->limit_db < 0.0;
      });
  if (!any_q_band_below_0db) return std::nullopt;  // the common case: no roots to compute
  std::vector<double> zero_hz;
  for (const std::complex<double>& r : spec.notch_numerator.roots())
    if (std::abs(std::abs(r) - 1.0) <= kOnCircle)
      zero_hz.push_back(std::abs(std::arg(r)) * spec.sample_rate_hz / (2.0 * std::numbers::pi));
  for (std::size_t i = 0; i < spec.bounds.size(); ++i) {
    const auto* band = std::get_if<QBandBound>(&spec.bounds[i]);
    if (band == nullptr || band->limit_db >= 0.0) continue;
    for (double hz : zero_hz)
      if (hz >= band->low_hz && hz <= band->high_hz)
        return "bounds[" + std::to_string(i) + "] (" + band->describe() + ") contains " +
               ten_digits(hz) +
               " Hz, where F_nf = 0, so |Q| = |1 - F_nf K| = 1 (0 dB) for every K: no nk meets "
               "it; keep |Q| bands off the notch centre";
  }
  return std::nullopt;
}

}  // namespace qshape::filters::detail
