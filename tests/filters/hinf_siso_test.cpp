// The SISO H-infinity route (Chebyshev level-set crossings, direct evaluation of N/D) against two
// independent routes: the state-space one (QZ on the symplectic pencil, Schur resolvent) and a
// dense grid of |H(e^{jw})| with local refinement computed here.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "qshape/filters/systems/elementary_filters.hpp"
#include "qshape/filters/systems/norms.hpp"

using namespace qshape::filters;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double ts = 1e-4;

double magnitude(const TransferFunction& h, double w) {
  return std::abs(h.evaluate(w));
}

// Golden-section search for a local maximum of |H| on [lo, hi]; returns the best value seen.
double golden_max(const TransferFunction& h, double lo, double hi) {
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  double x1 = hi - ratio * (hi - lo), x2 = lo + ratio * (hi - lo);
  double f1 = magnitude(h, x1), f2 = magnitude(h, x2);
  double best = std::max({f1, f2, magnitude(h, lo), magnitude(h, hi)});
  for (int it = 0; it < 100 && hi - lo > 1e-15; ++it) {
    if (f1 < f2) {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + ratio * (hi - lo);
      f2 = magnitude(h, x2);
    } else {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - ratio * (hi - lo);
      f1 = magnitude(h, x1);
    }
    best = std::max({best, f1, f2});
  }
  return best;
}

// Rounding error bound of |H(e^{jw})| by Horner, relative: (n + 1) eps (sum |b_k| / |N| + sum
// |a_k| / |D|). Near a sharp peak |H| is flat to within this noise, so neither the norm routine's
// nor the grid's maximiser can do better than it.
double evaluation_noise(const TransferFunction& h, double w) {
  const std::complex<double> z_inverse = std::polar(1.0, -w);
  double sum_n = 0.0, sum_d = 0.0;
  for (const double c : h.numerator().coefficients()) sum_n += std::abs(c);
  for (const double c : h.denominator().coefficients()) sum_d += std::abs(c);
  const double n = static_cast<double>(std::max(h.numerator().size(), h.denominator().size()));
  return n * std::numeric_limits<double>::epsilon() *
         (sum_n / std::abs(h.numerator().evaluate(z_inverse)) +
          sum_d / std::abs(h.denominator().evaluate(z_inverse)));
}

// Max of |H| on a uniform grid of `points` frequencies in [0, pi], then golden-section refinement
// around the largest few local maxima of the grid.
double dense_grid_max(const TransferFunction& h, int points = 100000) {
  std::vector<double> values(static_cast<std::size_t>(points) + 1);
  const double step = pi / points;
  for (int k = 0; k <= points; ++k) values[static_cast<std::size_t>(k)] = magnitude(h, k * step);
  std::vector<std::pair<double, int>> maxima;
  for (int k = 0; k <= points; ++k) {
    const double v = values[static_cast<std::size_t>(k)];
    const bool left = k == 0 || v >= values[static_cast<std::size_t>(k - 1)];
    const bool right = k == points || v >= values[static_cast<std::size_t>(k + 1)];
    if (left && right) maxima.emplace_back(v, k);
  }
  std::sort(maxima.begin(), maxima.end(), std::greater<>());
  double best = maxima.front().first;
  for (std::size_t i = 0; i < std::min<std::size_t>(4, maxima.size()); ++i) {
    const int k = maxima[i].second;
    best =
        std::max(best, golden_max(h, std::max(0.0, (k - 1) * step), std::min(pi, (k + 1) * step)));
  }
  return best;
}

std::string describe(const TransferFunction& h) {
  std::ostringstream s;
  s.precision(17);
  s << "num {";
  for (const double c : h.numerator().coefficients()) s << c << ", ";
  s << "} den {";
  for (const double c : h.denominator().coefficients()) s << c << ", ";
  s << "}";
  return s.str();
}

struct Worst {
  double vs_state_space = 0.0;
  double vs_grid = 0.0;
  int compared = 0;     // models where the state-space route ran
  int qz_failures = 0;  // where its QZ did not converge (it throws; the TF route does not)
};

// The TransferFunction route against the state-space route and the dense grid.
void check_routes(const TransferFunction& h, Worst& worst) {
  INFO(describe(h));
  const HinfResult r = hinf_norm(h);
  const double grid = dense_grid_max(h);
  const double vs_grid = std::abs(r.value - grid) / grid;
  worst.vs_grid = std::max(worst.vs_grid, vs_grid);
  // The reported value is a maximiser's value of the same |H| evaluation the grid uses; they can
  // differ by the rounding noise of the evaluation at the peak (up to ~1e-10 relative at the
  // sharpest random resonances here), not more.
  const double noise = 1e-12 + 2.0 * evaluation_noise(h, r.peak_frequency);
  INFO("tf route " << r.value << " (upper " << r.upper_bound << ", w " << r.peak_frequency
                   << ", iterations " << r.iterations << "), grid " << grid << ", evaluation noise "
                   << noise);
  CHECK(r.status == NormStatus::converged);
  CHECK(r.upper_bound >= r.value);
  CHECK(r.upper_bound <= r.value * (1.0 + 3e-10));
  CHECK(r.value >= grid * (1.0 - noise));
  CHECK(r.upper_bound >= grid * (1.0 - noise));
  CHECK(vs_grid <= 1e-6);
  CHECK(r.peak_frequency >= 0.0);
  CHECK(r.peak_frequency <= pi);
  CHECK(r.peak_frequency_hz == Approx(r.peak_frequency / (2.0 * pi * ts)));
  HinfResult s;
  try {
    s = hinf_norm(to_state_space(h));
  } catch (const std::runtime_error& e) {
    // Eigen's QZ occasionally stalls on the level-set pencil (a known weakness of the
    // state-space route); the grid is then the only second route.
    ++worst.qz_failures;
    UNSCOPED_INFO("state-space route failed: " << e.what());
    return;
  }
  ++worst.compared;
  const double vs_ss = std::abs(r.value - s.value) / s.value;
  worst.vs_state_space = std::max(worst.vs_state_space, vs_ss);
  INFO("state space " << s.value << " (upper " << s.upper_bound << ", w " << s.peak_frequency
                      << ")");
  CHECK(s.status == NormStatus::converged);
  CHECK(vs_ss <= 1e-9);
  CHECK(s.upper_bound >= s.value);
  CHECK(s.upper_bound <= s.value * (1.0 + 3e-10));
}

void report(const char* what, const Worst& worst) {
  WARN(what << ": worst relative difference vs state space " << worst.vs_state_space << " ("
            << worst.compared << " models, " << worst.qz_failures << " QZ failures), vs grid "
            << worst.vs_grid);
}

double log_uniform(std::mt19937& rng, double lo, double hi) {
  return std::exp(std::uniform_real_distribution<double>(std::log(lo), std::log(hi))(rng));
}

// Roots of random radius (up to max_radius) and angle, in conjugate pairs plus a real root when
// `count` is odd; `light` pairs are placed at radius 1 - [5e-4, 1e-2] (lightly damped).
std::vector<std::complex<double>> random_roots(std::mt19937& rng, int count, double max_radius,
                                               int light) {
  std::uniform_real_distribution<double> radius(0.0, max_radius), angle(0.0, pi), unit(-1.0, 1.0);
  std::vector<std::complex<double>> roots;
  for (int pair = 0; 2 * pair + 1 < count; ++pair) {
    const double r = pair < light ? 1.0 - log_uniform(rng, 5e-4, 1e-2) : radius(rng);
    const std::complex<double> p = std::polar(r, angle(rng));
    roots.push_back(p);
    roots.push_back(std::conj(p));
  }
  if (count % 2 == 1) roots.emplace_back(max_radius * unit(rng), 0.0);
  return roots;
}

}  // namespace

TEST_CASE("SISO H-infinity: transfer-function route = state-space route = dense grid (random IIR)",
          "[filters][norms][hinf_siso]") {
  std::mt19937 rng(20240611);
  std::uniform_int_distribution<int> order(1, 20), extra(-3, 3), coin(0, 3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Worst worst;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = order(rng);
    const int light = coin(rng) == 0 ? 0 : std::min(n / 2, 1 + coin(rng) % 2);
    const Polynomial den =
        Polynomial::from_roots(random_roots(rng, n, 0.9995, light), log_uniform(rng, 0.1, 10.0));
    // Numerator degree below, equal to or above the denominator's; zeros anywhere up to radius
    // 1.2, some exactly on the unit circle (notches).
    const int m = std::max(0, n + extra(rng));
    std::vector<std::complex<double>> zeros = random_roots(rng, m, 1.2, 0);
    if (coin(rng) == 0 && m >= 2) {
      const std::complex<double> z = std::polar(1.0, pi * (0.5 + 0.5 * unit(rng)));
      zeros[0] = z;
      zeros[1] = std::conj(z);
    }
    const Polynomial num = Polynomial::from_roots(zeros, log_uniform(rng, 1e-6, 1e6));
    check_routes(TransferFunction(num, den, ts), worst);
  }
  report("random IIR", worst);
  CHECK(worst.compared >= 160);
}

TEST_CASE("SISO H-infinity: transfer-function route = state-space route = dense grid (random FIR)",
          "[filters][norms][hinf_siso]") {
  std::mt19937 rng(314159);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Worst worst;
  // Mostly short and medium FIRs (the state-space route's QZ is 2n x 2n), and a few long ones.
  std::vector<int> lengths;
  for (int taps = 1; taps <= 40; ++taps) lengths.push_back(taps);
  for (int i = 0; i < 16; ++i)
    lengths.push_back(41 + static_cast<int>(log_uniform(rng, 1.0, 80.0)));
  lengths.push_back(129);
  lengths.push_back(256);
  for (const int taps : lengths) {
    std::vector<double> b(static_cast<std::size_t>(taps));
    const double gain = log_uniform(rng, 1e-6, 1e6);
    // Decaying tails like those of Q-filter designs, with random signs.
    const double decay = log_uniform(rng, 1e-3, 1.0);
    for (int i = 0; i < taps; ++i) {
      b[static_cast<std::size_t>(i)] = gain * unit(rng) * std::pow(decay, std::abs(i - taps / 2));
    }
    check_routes(TransferFunction(b, {1.0}, ts), worst);
  }
  report("random FIR", worst);
  CHECK(worst.compared == static_cast<int>(lengths.size()));
}

TEST_CASE("SISO H-infinity: hard cases agree with the state-space route and the grid",
          "[filters][norms][hinf_siso]") {
  Worst worst;
  SECTION("lightly damped resonances (pole radius 0.9999) and notch zeros on the unit circle") {
    const std::complex<double> p1 = std::polar(0.9999, 0.3), p2 = std::polar(0.9999, 1.1);
    const Polynomial den = Polynomial::from_roots({p1, std::conj(p1), p2, std::conj(p2)});
    const std::complex<double> z = std::polar(1.0, 0.7);
    check_routes(TransferFunction(Polynomial::from_roots({z, std::conj(z)}), den, ts), worst);
    // The notch of the Q design times a resonance.
    const TransferFunction f = notch(1000.0, 0.999, ts);
    check_routes(f, worst);
    check_routes(f * TransferFunction(Polynomial({1.0}), den, ts), worst);
  }
  SECTION("F_nf K with K an FIR of 33 taps (the n_k = 32 sweeps)") {
    std::vector<double> k(33);
    for (std::size_t i = 0; i < k.size(); ++i) {
      const double t = static_cast<double>(i) - 16.0;
      k[i] = (t == 0.0 ? 0.2 : std::sin(0.2 * pi * t) / (pi * t)) *
             (0.54 - 0.46 * std::cos(2.0 * pi * static_cast<double>(i) / 32.0));
    }
    for (double& c : k) c = -c;
    k[16] += 1.0;
    const TransferFunction fir(k, {1.0}, ts);
    check_routes(fir, worst);
    check_routes(notch(1200.0, 0.95, ts) * fir, worst);
  }
  SECTION("high order: n = 40 IIR with resonances, 256-tap FIR") {
    std::vector<std::complex<double>> poles;
    for (int i = 0; i < 20; ++i) {
      const std::complex<double> p = std::polar(i % 4 == 0 ? 0.999 : 0.9, 0.15 * (i + 1));
      poles.push_back(p);
      poles.push_back(std::conj(p));
    }
    check_routes(TransferFunction(Polynomial({1.0, 0.5, 0.25}), Polynomial::from_roots(poles), ts),
                 worst);
    std::vector<double> b(256);
    for (std::size_t i = 0; i < b.size(); ++i)
      b[i] = std::cos(0.05 * static_cast<double>(i)) / (1.0 + i);
    check_routes(TransferFunction(b, {1.0}, ts), worst);
  }
  SECTION("numerator degree above and below the denominator's, leading D coefficient != 1") {
    check_routes(TransferFunction({0.3, -0.2, 0.5, 0.1, -0.4}, {2.5, -1.0}, ts), worst);
    check_routes(TransferFunction({0.0, 0.0, 3.0}, {4.0, -6.0, 3.2, -0.7}, ts), worst);
  }
  SECTION("constant |H|: gain, pure delay, all-pass") {
    for (const TransferFunction& h :
         {TransferFunction::gain(-2.5, ts), TransferFunction::delay(1, ts),
          TransferFunction::delay(7, ts), TransferFunction({-0.6, 1.0}, {1.0, -0.6}, ts)}) {
      const HinfResult r = hinf_norm(h);
      const double expected = std::abs(h.evaluate(0.3));
      CHECK(r.status == NormStatus::converged);
      CHECK(r.value == Approx(expected).epsilon(1e-14));
      CHECK(r.upper_bound >= expected);
      CHECK(r.upper_bound <= r.value * (1.0 + 3e-10));
    }
    CHECK(hinf_norm(TransferFunction::delay(3, ts)).value == Approx(1.0).epsilon(1e-15));
  }
  SECTION("first-order models: Chebyshev series of degree 1") {
    check_routes(TransferFunction({1.0}, {1.0, -0.9995}, ts), worst);
    check_routes(TransferFunction({2.0, 1.0}, {1.0, 0.3}, ts), worst);
    check_routes(TransferFunction({1.0, -1.0}, {1.0}, ts), worst);
  }
}

TEST_CASE("SISO H-infinity: stability is checked with the margin", "[filters][norms][hinf_siso]") {
  const TransferFunction h({1.0}, {1.0, -0.95}, ts);
  HinfOptions options;
  options.stability_margin = 0.1;
  CHECK_THROWS_WITH(hinf_norm(h, options), Catch::Contains("sys") && Catch::Contains("stable"));
  options.stability_margin = 0.01;
  CHECK(hinf_norm(h, options).value == Approx(20.0).epsilon(1e-12));
}
