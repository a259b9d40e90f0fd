#include "fit/mode_relocation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace qshape::filters::fit::detail {

std::vector<std::complex<double>> relocate_pair_to_residual_peak(
    const std::vector<std::complex<double>>& poles, const BandData& band, const Polynomial& num,
    const Polynomial& den, int delay, int which, double radius) {
  if (poles.size() < 2 || band.size() == 0) return poles;
  std::vector<double> e(static_cast<std::size_t>(band.size()));
  for (int k = 0; k < band.size(); ++k)
    e[static_cast<std::size_t>(k)] =
        std::norm(band.weight[k] * (evaluate_model(num, den, delay, band.q[k]) - band.h[k]));
  int peak = 0;
  double peak_value = -1.0;
  for (int k = 0; k < band.size(); ++k) {
    double s = 0.0;
    for (int j = std::max(0, k - 3); j <= std::min(band.size() - 1, k + 3); ++j)
      s += e[static_cast<std::size_t>(j)];
    if (s > peak_value) {
      peak_value = s;
      peak = k;
    }
  }
  const double angle =
      std::clamp(-std::arg(band.q[static_cast<std::size_t>(peak)]), 1e-3, std::numbers::pi - 1e-3);
  const std::complex<double> moved =
      std::polar(std::min(std::exp(-0.02 * angle), radius * (1.0 - 1e-6)), angle);

  std::vector<std::complex<double>> pairs, reals;
  for (const auto& p : poles) {
    const bool real = std::abs(p.imag()) <= 1e-9 * std::max(1.0, std::abs(p));
    if (real)
      reals.emplace_back(p.real(), 0.0);
    else if (p.imag() > 0.0)
      pairs.push_back(p);
  }
  if (2 * pairs.size() + reals.size() != poles.size()) return poles;
  if (pairs.empty()) {  // two real poles become the pair
    reals.erase(reals.begin(), reals.begin() + 2);
    pairs.push_back(moved);
  } else {
    pairs[static_cast<std::size_t>(which) % pairs.size()] = moved;
  }
  std::vector<std::complex<double>> out;
  for (const auto& p : pairs) {
    out.push_back(p);
    out.push_back(std::conj(p));
  }
  out.insert(out.end(), reals.begin(), reals.end());
  return out;
}

}  // namespace qshape::filters::fit::detail
