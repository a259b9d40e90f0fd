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

using std::numbers::pi;
constexpr double hinf_ts = 1e-4;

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
  int compared = 0;  // models compared with the state-space route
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
  CHECK(r.peak_frequency_hz == Approx(r.peak_frequency / (2.0 * pi * hinf_ts)));
  // The state-space route (LAPACK's QZ) must succeed on every model; a throw fails the check and
  // the remaining models still run.
  HinfResult s;
  try {
    s = hinf_norm(to_state_space(h));
  } catch (const std::exception& e) {
    FAIL_CHECK("state-space route threw: " << e.what());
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
  // Its certificate against the grid (a lower bound of the norm), to the comparison tolerance.
  CHECK(s.upper_bound >= grid * (1.0 - 1e-9));
}

void report(const char* what, const Worst& worst) {
  WARN(what << ": worst relative difference vs state space " << worst.vs_state_space << " ("
            << worst.compared << " models), vs grid " << worst.vs_grid);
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
    check_routes(TransferFunction(num, den, hinf_ts), worst);
  }
  report("random IIR", worst);
  CHECK(worst.compared == 200);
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
    check_routes(TransferFunction(b, {1.0}, hinf_ts), worst);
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
    check_routes(TransferFunction(Polynomial::from_roots({z, std::conj(z)}), den, hinf_ts), worst);
    // The notch of the Q design times a resonance.
    const TransferFunction f = notch(1000.0, 0.999, hinf_ts);
    check_routes(f, worst);
    check_routes(f * TransferFunction(Polynomial({1.0}), den, hinf_ts), worst);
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
    const TransferFunction fir(k, {1.0}, hinf_ts);
    check_routes(fir, worst);
    check_routes(notch(1200.0, 0.95, hinf_ts) * fir, worst);
  }
  SECTION("high order: n = 40 IIR with resonances, 256-tap FIR") {
    std::vector<std::complex<double>> poles;
    for (int i = 0; i < 20; ++i) {
      const std::complex<double> p = std::polar(i % 4 == 0 ? 0.999 : 0.9, 0.15 * (i + 1));
      poles.push_back(p);
      poles.push_back(std::conj(p));
    }
    check_routes(
        TransferFunction(Polynomial({1.0, 0.5, 0.25}), Polynomial::from_roots(poles), hinf_ts),
        worst);
    std::vector<double> b(256);
    for (std::size_t i = 0; i < b.size(); ++i)
      b[i] = std::cos(0.05 * static_cast<double>(i)) / (1.0 + i);
    check_routes(TransferFunction(b, {1.0}, hinf_ts), worst);
  }
  SECTION("numerator degree above and below the denominator's, leading D coefficient != 1") {
    check_routes(TransferFunction({0.3, -0.2, 0.5, 0.1, -0.4}, {2.5, -1.0}, hinf_ts), worst);
    check_routes(TransferFunction({0.0, 0.0, 3.0}, {4.0, -6.0, 3.2, -0.7}, hinf_ts), worst);
  }
  SECTION("constant |H|: gain, pure delay, all-pass") {
    for (const TransferFunction& h :
         {TransferFunction::gain(-2.5, hinf_ts), TransferFunction::delay(1, hinf_ts),
          TransferFunction::delay(7, hinf_ts),
          TransferFunction({-0.6, 1.0}, {1.0, -0.6}, hinf_ts)}) {
      const HinfResult r = hinf_norm(h);
      const double expected = std::abs(h.evaluate(0.3));
      CHECK(r.status == NormStatus::converged);
      CHECK(r.value == Approx(expected).epsilon(1e-14));
      CHECK(r.upper_bound >= expected);
      CHECK(r.upper_bound <= r.value * (1.0 + 3e-10));
    }
    CHECK(hinf_norm(TransferFunction::delay(3, hinf_ts)).value == Approx(1.0).epsilon(1e-15));
  }
  SECTION("ill-conditioned level-set pencils: QZ puts crossings 2e-6 and 3e-7 off the circle") {
    // Drawn by the random IIR generator above with seeds 4 (trial 225) and 3 (trial 7): with an
    // acceptance radius of 1e-7 the state-space route missed crossings and certified a level
    // 0.6 % and 0.4 % below the norm.
    check_routes(TransferFunction(
                     {1.600523747301167e-06, -8.2599212155226709e-07, -4.2142838706821782e-07,
                      1.7776310866734822e-07, 1.2418927732518167e-07},
                     {3.6682354653163052, 16.369011029393917, 31.491156696194885,
                      33.784518980768084, 21.88599891367398, 8.4171917647428423, 1.559525609903236},
                     hinf_ts),
                 worst);
    check_routes(
        TransferFunction(
            {1.0208131190488881e-06,  -1.336819972698427e-06,  2.4444331280902757e-06,
             -1.3591505525910467e-06, 1.1441982590077704e-06,  1.1967738293779003e-06,
             -2.1096719692810859e-06, 3.0531831360137301e-06,  -3.1199518771915324e-06,
             2.4066054250575581e-06,  -1.4004164064553299e-06, 7.6616712823504216e-07,
             -2.8181777436783644e-07, 1.1734715177929506e-07,  -1.8678067184459392e-08,
             3.3685300242596847e-09,  1.4801146942057446e-09,  -6.023843675026762e-11,
             6.9287168778515077e-11,  1.1560397901537138e-11},
            {8.5228864834643883, -1.8232299167771449, 1.0310835464247032, -2.3105577692179327,
             3.2685372743870382, -4.1351890844693768, -3.6292797195889164, 0.3286360637658956,
             1.5938811801320245, 0.73725415866459187, 0.27659650859360579, 0.064704013556452514,
             0.0080353523271863066, 0.0006485717908034464, 4.4965585705532984e-05,
             1.9446972678733822e-06, 5.1818080527862443e-08},
            hinf_ts),
        worst);
  }
  SECTION("a sharp resonance at gain 1.5e11: Chebyshev crossings pushed off the real axis") {
    // Drawn by the random IIR generator above (seed 1, trial 75). The cancellation in
    // |N|^2 / gamma^2 - |D|^2 moved the two roots bracketing the peak more than 1e-6 into the
    // complex plane; with that acceptance tolerance the transfer-function route certified
    // 1.5343e11, 0.16 % below the norm that the state-space route finds (1.5368e11).
    check_routes(TransferFunction({412000.71096517635, 453342.29626916023, 392322.35139637318,
                                   289483.25898905599, 91709.268726435621, 24445.101961144694},
                                  {0.38648613268250004, -1.4293922885613919, 2.0908772654818555,
                                   -1.4225783334949222, 0.38280225012446822},
                                  hinf_ts),
                 worst);
  }
  SECTION("an order-15 resonant model: the Chebyshev series loses too many digits") {
    // Drawn by a wider random generator (order up to 20, poles up to radius 0.9995). The
    // coefficients of |D|^2 are ~1e4 times larger than |D(e^{jw})|^2 at the resonance, and the
    // transfer-function route certified 128.04, 0.1 % below the norm (128.17); such models now go
    // to the state-space route (hinf_norm(TransferFunction) in norms.cpp).
    const TransferFunction h(
        {0.00044952828162722256, -0.00039994739355205878, -3.102476609780834e-05,
         -0.00032770786142539553, 0.0003724469252453735, -0.0002068874904927917,
         5.5257741796878144e-05, -3.89687061138704e-06, -1.847093867642132e-06,
         3.6287092989567154e-07, 4.6111419346835897e-08, -1.625899838944938e-08,
         5.9697098744718344e-10, -5.8691166405483876e-12},
        {1.6497209304552733, -10.62552585897264, 31.665807729825705, -58.804025976685409,
         78.835100164411131, -85.109468900540577, 79.465946700989321, -65.078878289532383,
         45.896149312613645, -27.816495116396343, 14.882926390280049, -7.1299068024627008,
         2.9031442943591061, -0.89308022245346297, 0.17542924301543725, -0.016030938042966864},
        hinf_ts);
    check_routes(h, worst);
    // The grid of check_routes is coarse for this peak: an independent fine sweep around it.
    double fine = 0.0;
    for (int k = 0; k <= 200000; ++k)
      fine = std::max(fine, std::abs(h.evaluate(0.40 + 0.05 * k / 200000.0)));
    const HinfResult r = hinf_norm(h);
    CHECK(fine > 128.1);
    CHECK(r.upper_bound >= fine * (1.0 - 1e-9));
  }
  SECTION("first-order models: Chebyshev series of degree 1") {
    check_routes(TransferFunction({1.0}, {1.0, -0.9995}, hinf_ts), worst);
    check_routes(TransferFunction({2.0, 1.0}, {1.0, 0.3}, hinf_ts), worst);
    check_routes(TransferFunction({1.0, -1.0}, {1.0}, hinf_ts), worst);
  }
}

TEST_CASE("SISO H-infinity: stability is checked with the margin", "[filters][norms][hinf_siso]") {
  const TransferFunction h({1.0}, {1.0, -0.95}, hinf_ts);
  HinfOptions options;
  options.stability_margin = 0.1;
  CHECK_THROWS_WITH(hinf_norm(h, options), Catch::Contains("sys") && Catch::Contains("stable"));
  options.stability_margin = 0.01;
  CHECK(hinf_norm(h, options).value == Approx(20.0).epsilon(1e-12));
}
