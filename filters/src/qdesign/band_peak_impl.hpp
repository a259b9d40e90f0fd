#pragma once
// band_peak of band_gram_lmi.hpp (a template: the magnitude is any callable w -> double).
#include <algorithm>
#include <cmath>
#include <vector>

namespace qshape::filters::detail {

template <class Magnitude>
BandPeak band_peak(const Magnitude& magnitude, double w1, double w2, int points) {
  points = std::max(points, 2);
  std::vector<double> values(static_cast<std::size_t>(points));
  const double step = (w2 - w1) / (points - 1);
  auto grid_w = [&](int i) { return i + 1 == points ? w2 : w1 + step * i; };
  BandPeak best;
  best.value = -1.0;
  for (int i = 0; i < points; ++i) {
    values[static_cast<std::size_t>(i)] = magnitude(grid_w(i));
    if (values[static_cast<std::size_t>(i)] > best.value)
      best = {values[static_cast<std::size_t>(i)], grid_w(i)};
  }
  // Local maxima of the grid, largest first.
  std::vector<int> maxima;
  for (int i = 0; i < points; ++i) {
    const double v = values[static_cast<std::size_t>(i)];
    const bool left = i == 0 || v >= values[static_cast<std::size_t>(i - 1)];
    const bool right = i + 1 == points || v >= values[static_cast<std::size_t>(i + 1)];
    if (left && right) maxima.push_back(i);
  }
  std::sort(maxima.begin(), maxima.end(), [&](int a, int b) {
    return values[static_cast<std::size_t>(a)] > values[static_cast<std::size_t>(b)];
  });
  const double grid_max = best.value;
  constexpr double kGolden = 0.6180339887498949;
  for (std::size_t r = 0; r < maxima.size(); ++r) {
    const int i = maxima[r];
    if (r >= 4 && values[static_cast<std::size_t>(i)] < 0.98 * grid_max) break;
    double lo = grid_w(std::max(i - 1, 0));
    double hi = grid_w(std::min(i + 1, points - 1));
    double x1 = hi - kGolden * (hi - lo), x2 = lo + kGolden * (hi - lo);
    double f1 = magnitude(x1), f2 = magnitude(x2);
    for (int it = 0; it < 80 && hi - lo > 1e-15 * std::max(1.0, std::abs(hi)); ++it) {
      if (f1 >= f2) {
        hi = x2;
        x2 = x1;
        f2 = f1;
        x1 = hi - kGolden * (hi - lo);
        f1 = magnitude(x1);
      } else {
        lo = x1;
        x1 = x2;
        f1 = f2;
        x2 = lo + kGolden * (hi - lo);
        f2 = magnitude(x2);
      }
    }
    if (f1 > best.value) best = {f1, x1};
    if (f2 > best.value) best = {f2, x2};
  }
  return best;
}

}  // namespace qshape::filters::detail
