#include "systems/grid_peak.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <memory>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

#include <fftw3.h>

#include "signal/fftw_planner.hpp"

namespace qshape::filters::detail {
namespace {

constexpr double pi = std::numbers::pi;
constexpr int kMaxGrid = 1 << 22;

struct FftwFree {
  void operator()(void* p) const { fftw_free(p); }
};

// |P(e^{-jw_k})|^2 at w_k = 2 pi k / L, k = 0 .. L/2, for the coefficients of P (z^-1 powers):
// one real-to-complex DFT of the zero-padded coefficients.
std::vector<double> grid_power(const std::vector<double>& coefficients, int length) {
  const auto n = static_cast<std::size_t>(length);
  std::unique_ptr<double, FftwFree> in(fftw_alloc_real(n));
  std::unique_ptr<fftw_complex, FftwFree> out(fftw_alloc_complex(n / 2 + 1));
  if (!in || !out) throw std::bad_alloc();
  fftw_plan plan = nullptr;
  {
    std::lock_guard<std::mutex> lock(fftw_planner_mutex());
    plan = fftw_plan_dft_r2c_1d(length, in.get(), out.get(), FFTW_ESTIMATE);
  }
  if (plan == nullptr) throw std::runtime_error("grid_peak: FFTW could not create a plan");
  std::fill(in.get(), in.get() + n, 0.0);
  std::copy(coefficients.begin(), coefficients.end(), in.get());
  fftw_execute(plan);
  {
    std::lock_guard<std::mutex> lock(fftw_planner_mutex());
    fftw_destroy_plan(plan);
  }
  std::vector<double> power(n / 2 + 1);
  for (std::size_t k = 0; k < power.size(); ++k)
    power[k] = out.get()[k][0] * out.get()[k][0] + out.get()[k][1] * out.get()[k][1];
  return power;
}

// P(x), P'(x) and P''(x) in w (d/dw) at x = e^{-jw}, by Horner's rule on c_i, -j i c_i and
// -i^2 c_i.
struct Derivatives {
  std::complex<double> value, first, second;
};
Derivatives evaluate_polynomial(const std::vector<double>& c, double w) {
  const std::complex<double> x = std::polar(1.0, -w);
  const std::complex<double> minus_j(0.0, -1.0);
  Derivatives d{0.0, 0.0, 0.0};
  for (std::size_t i = c.size(); i-- > 0;) {
    const double k = static_cast<double>(i);
    d.value = d.value * x + c[i];
    d.first = d.first * x + minus_j * (k * c[i]);
    d.second = d.second * x - k * k * c[i];
  }
  return d;
}

// f = |H|^2 with f' and f'' in w, for H = N / D: with h = N / D and l = N'/N - D'/D,
// h' = h l and h'' = h (l^2 + N''/N - (N'/N)^2 - D''/D + (D'/D)^2).
struct Gain {
  double f = 0.0, first = 0.0, second = 0.0;
};
Gain evaluate_gain(const std::vector<double>& num, const std::vector<double>& den, double w) {
  const Derivatives n = evaluate_polynomial(num, w), d = evaluate_polynomial(den, w);
  const std::complex<double> h = n.value / d.value;
  Gain g;
  g.f = std::norm(h);
  if (n.value == 0.0) return g;  // a zero of H, not a peak: no Newton step from here
  const std::complex<double> ln = n.first / n.value, ld = d.first / d.value;
  const std::complex<double> l = ln - ld;
  const std::complex<double> h1 = h * l;
  const std::complex<double> h2 =
      h * (l * l + n.second / n.value - ln * ln - d.second / d.value + ld * ld);
  g.first = 2.0 * std::real(std::conj(h) * h1);
  g.second = 2.0 * (std::norm(h1) + std::real(std::conj(h) * h2));
  return g;
}

// Points on the circle: 16 per coefficient, and spacing at most half the distance of the nearest
// pole to the unit circle (a resonance of width ~(1 - |p|) then has a grid point on its crest).
int grid_length(const TransferFunction& h) {
  const auto longest = std::max(h.numerator().size(), h.denominator().size());
  double length = std::max(64.0, 16.0 * static_cast<double>(longest));
  if (h.denominator().size() > 1) {
    double radius = 0.0;
    for (const std::complex<double>& r : h.denominator().roots())
      radius = std::max(radius, std::abs(r));
    const double gap = 1.0 - radius;
    if (gap > 0.0) length = std::max(length, 4.0 * pi / gap);
  }
  const int l = static_cast<int>(std::min(length, static_cast<double>(kMaxGrid)));
  return l + (l % 2);  // even, so k = L/2 is w = pi
}

}  // namespace

GridPeak grid_peak(const TransferFunction& h, int refined_peaks) {
  const std::vector<double>& num = h.numerator().coefficients();
  const std::vector<double>& den = h.denominator().coefficients();
  GridPeak peak;
  peak.grid_points = grid_length(h);
  const std::vector<double> num_power = grid_power(num, peak.grid_points);
  const std::vector<double> den_power = den.size() == 1
                                            ? std::vector<double>(num_power.size(), den[0] * den[0])
                                            : grid_power(den, peak.grid_points);
  const auto last = static_cast<int>(num_power.size()) - 1;  // index of w = pi
  const double step = 2.0 * pi / peak.grid_points;
  std::vector<double> gain(num_power.size());
  for (std::size_t k = 0; k < gain.size(); ++k) gain[k] = num_power[k] / den_power[k];
  // Local maxima of |H|^2 on [0, pi] (|H| is even in w, so an end point is compared with its one
  // neighbour), the largest first.
  std::vector<std::pair<double, int>> maxima;
  for (int k = 0; k <= last; ++k) {
    const double left = gain[static_cast<std::size_t>(k > 0 ? k - 1 : 1)];
    const double right = gain[static_cast<std::size_t>(k < last ? k + 1 : last - 1)];
    const double g = gain[static_cast<std::size_t>(k)];
    if (g >= left && g >= right) maxima.emplace_back(g, k);
  }
  // Bernstein's inequality bounds |f''| <= (n - 1)^2 max f for the trigonometric polynomial
  // f = |N|^2 of degree n - 1, so with a spacing of 2 pi / (16 n) the grid point nearest the
  // crest is within pi^2 / 512 < 2 % of it: only maxima within 2 % of the best can hold the norm.
  // Optimal designs are nearly equiripple (many crests equal to ~1e-9), so all of those are
  // refined, by Newton's method on f' (quadratic: a few steps from the grid).
  std::sort(maxima.begin(), maxima.end(), std::greater<>());
  const double best_grid = maxima.empty() ? 0.0 : maxima.front().first;
  std::size_t kept = 0;
  while (kept < maxima.size() &&
         (kept < static_cast<std::size_t>(refined_peaks) || maxima[kept].first >= 0.98 * best_grid))
    ++kept;
  maxima.resize(kept);
  double best = 0.0;
  auto consider = [&](double w, double f) {
    if (f > best) {
      best = f;
      peak.frequency = w;
    }
  };
  for (const auto& [g, k] : maxima) {
    consider(k * step, g);
    const double lo = std::max(0.0, (k - 1) * step), hi = std::min(pi, (k + 1) * step);
    double w = k * step;
    for (int it = 0; it < 12; ++it) {
      const Gain gw = evaluate_gain(num, den, w);
      consider(w, gw.f);
      if (!(gw.second < 0.0)) break;  // not concave here: keep the grid value
      const double next = std::clamp(w - gw.first / gw.second, lo, hi);
      if (std::abs(next - w) <= 1e-15 * std::max(1.0, w)) break;
      w = next;
    }
  }
  // The grid values come from the FFT; the reported peak is |H| evaluated at its frequency.
  const Gain at_peak = evaluate_gain(num, den, peak.frequency);
  peak.value = std::sqrt(at_peak.f);
  return peak;
}

}  // namespace qshape::filters::detail
