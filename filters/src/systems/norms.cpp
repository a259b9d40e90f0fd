#include "qshape/filters/systems/norms.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "systems/balance.hpp"
#include "systems/chebyshev_crossings.hpp"
#include "systems/generalized_eigen.hpp"
#include "systems/schur_resolvent.hpp"

namespace qshape::filters {
namespace {

using Eigen::MatrixXd;
constexpr double pi = std::numbers::pi;

void require_stable(const StateSpace& sys, double margin, const char* norm) {
  if (!sys.is_stable(margin)) {
    throw std::invalid_argument(std::string("sys: ") + norm +
                                " norm requires a stable model (spectral radius of A < 1)");
  }
}

// A state-space model with its state coordinates balanced (diagonal similarity of A, applied to
// B and C), so the entries of the level-set pencil have comparable magnitudes.
struct BalancedModel {
  MatrixXd a, b, c, d;
};

BalancedModel balanced(const StateSpace& sys) {
  BalancedModel m{sys.a(), sys.b(), sys.c(), sys.d()};
  const Eigen::VectorXd t = detail::balance_in_place(m.a);  // A <- T^-1 A T
  m.b = t.cwiseInverse().asDiagonal() * m.b;
  m.c = m.c * t.asDiagonal();
  return m;
}

// Angles in [0, pi] where sigma_max(G(e^{jw})) may equal gamma: the generalised eigenvalues z of
// M - z N near the unit circle, where (with G scaled to G/gamma, R = I - D^T D, S = I + D R^-1 D^T,
// F = A + B R^-1 D^T C)
//   M = [F, B R^-1 B^T; 0, I],   N = [I, 0; C^T S C, F^T].
// The pencil comes from eliminating u and y from the zero equations of gamma^2 I - G~(z) G(z)
// (G~(z) = G(1/z)^T); every unit-circle eigenvalue e^{jw} is a frequency with sigma(G) = gamma.
// A loose acceptance radius only adds spurious candidates, which the caller tolerates.
// Returns nullopt when the QZ iteration does not converge (the caller moves the level).
std::optional<std::vector<double>> crossing_angles(const BalancedModel& m, double gamma) {
  const Eigen::Index n = m.a.rows(), inputs = m.b.cols();
  const double root = std::sqrt(gamma);
  const MatrixXd b = m.b / root, c = m.c / root, d = m.d / gamma;
  const MatrixXd r = MatrixXd::Identity(inputs, inputs) - d.transpose() * d;
  const Eigen::PartialPivLU<MatrixXd> r_lu(r);
  const MatrixXd r_inv_bt = r_lu.solve(b.transpose());
  const MatrixXd r_inv_dtc = r_lu.solve(d.transpose() * c);
  const MatrixXd f = m.a + b * r_inv_dtc;
  const MatrixXd s = MatrixXd::Identity(d.rows(), d.rows()) + d * r_lu.solve(d.transpose());
  MatrixXd big_m = MatrixXd::Zero(2 * n, 2 * n), big_n = MatrixXd::Zero(2 * n, 2 * n);
  big_m.topLeftCorner(n, n) = f;
  big_m.topRightCorner(n, n) = b * r_inv_bt;
  big_m.bottomRightCorner(n, n).setIdentity();
  big_n.topLeftCorner(n, n).setIdentity();
  big_n.bottomLeftCorner(n, n) = c.transpose() * s * c;
  big_n.bottomRightCorner(n, n) = f.transpose();
  // LAPACK's QZ (dggev, generalized_eigen.hpp): Eigen's RealQZ did not converge on ~8 % of these
  // pencils for random stable IIR models, even with 40 sweeps per eigenvalue.
  const std::optional<detail::GeneralizedEigenvalues> eig =
      detail::generalized_eigenvalues(std::move(big_m), std::move(big_n));
  if (!eig) return std::nullopt;
  // Rounding moves the unit-circle eigenvalues of an ill-conditioned pencil off the circle (by
  // 2e-6 for a random 6th-order model, LAPACK's and Eigen's QZ alike); the former radius of 1e-7
  // then missed crossings and certified a level below the norm.
  constexpr double radius_tolerance = 1e-2;
  std::vector<double> angles;
  for (Eigen::Index k = 0; k < 2 * n; ++k) {
    const std::complex<double> alpha(eig->alpha_real[k], eig->alpha_imag[k]);
    const double beta = eig->beta[k];
    if (std::abs(beta) <= 1e-14 * std::abs(alpha) || beta == 0.0) continue;  // at infinity
    const std::complex<double> z = alpha / beta;
    if (std::abs(std::abs(z) - 1.0) <= radius_tolerance) angles.push_back(std::abs(std::arg(z)));
  }
  return angles;
}

// Running maximum of sigma_max over the evaluated frequencies; `sigma` maps w to
// sigma_max(G(e^jw)).
template <class Sigma>
struct PeakTracker {
  const Sigma& sigma;
  double value = -1.0;
  double frequency = 0.0;
  double evaluate(double w) {
    const double s = sigma(w);
    if (s > value) {
      value = s;
      frequency = w;
    }
    return s;
  }
};

// Golden-section search for a local maximum of sigma_max on [lo, hi] (keeps the best point).
template <class Sigma>
void refine_peak(PeakTracker<Sigma>& peak, double lo, double hi) {
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  double x1 = hi - ratio * (hi - lo), x2 = lo + ratio * (hi - lo);
  double f1 = peak.evaluate(x1), f2 = peak.evaluate(x2);
  for (int it = 0; it < 80 && hi - lo > 1e-15 * std::max(1.0, hi); ++it) {
    if (f1 < f2) {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + ratio * (hi - lo);
      f2 = peak.evaluate(x2);
    } else {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - ratio * (hi - lo);
      f1 = peak.evaluate(x1);
    }
  }
}

// What the level-set iteration needs to know about the model besides sigma and the crossings.
struct LevelSetModel {
  Eigen::Index order = 0;           // McMillan degree bound n (sizes the initial grid)
  std::vector<double> pole_angles;  // |arg p| of the poles, starting points of the peak search
  double feedthrough_norm = 0.0;    // sigma_max(G(infinity)) = sigma_max(D), a lower bound
  double sample_time = 1.0;
  int crossing_retries = 0;  // levels nudged upward after a failed crossing computation
};

// The level-set iteration of Boyd-Balakrishnan / Bruinsma-Steinbuch with pluggable parts:
// `sigma(w)` evaluates sigma_max(G(e^{jw})) and `crossings(gamma)` returns candidate angles in
// [0, pi] containing every w with sigma_max = gamma (spurious extras allowed), or nullopt when
// its eigenvalue computation failed. Returns nullopt when the crossings still fail after
// `crossing_retries` nudges of the level.
template <class Sigma, class Crossings>
std::optional<HinfResult> level_set_hinf(const Sigma& sigma, const Crossings& crossings,
                                         const LevelSetModel& model, const HinfOptions& options) {
  PeakTracker<Sigma> peak{sigma};
  HinfResult result;
  const auto finish = [&](double upper, NormStatus status, int iterations) {
    result.value = peak.value;
    result.peak_frequency = peak.frequency;
    result.peak_frequency_hz = peak.frequency / (2.0 * pi * model.sample_time);
    result.upper_bound = upper;
    result.status = status;
    result.iterations = iterations;
    return result;
  };

  // Starting points: DC, Nyquist, the pole angles (resonance peaks) and a uniform grid.
  const Eigen::Index n = model.order;
  peak.evaluate(0.0);
  peak.evaluate(pi);
  for (const double angle : model.pole_angles) peak.evaluate(angle);
  const Eigen::Index grid = std::max<Eigen::Index>(64, 4 * n);
  for (Eigen::Index k = 1; k < grid; ++k) peak.evaluate(pi * static_cast<double>(k) / grid);
  if (n == 0) return finish(peak.value, NormStatus::converged, 0);
  if (peak.value == 0.0) {
    // A nonzero rational G of McMillan degree n cannot vanish at this many points.
    return finish(0.0, NormStatus::converged, 0);
  }
  const double w0 = peak.frequency;
  refine_peak(peak, std::max(0.0, w0 - pi / grid), std::min(pi, w0 + pi / grid));

  for (int iteration = 1; iteration <= options.max_iterations; ++iteration) {
    // By the maximum modulus principle ||G||_inf >= sigma_max(D) for a stable model; the level
    // stays above it (for the state-space pencil, R = gamma^2 I - D^T D must be invertible).
    double level =
        std::max(peak.value, model.feedthrough_norm) * (1.0 + 2.0 * options.relative_tolerance);
    // A failed eigenvalue computation is a property of one pencil (or polynomial), not of the
    // model: a level a hair higher (still a valid upper bound once certified) gives another one.
    std::optional<std::vector<double>> found = crossings(level);
    for (int nudge = 1; !found && nudge <= model.crossing_retries; ++nudge) {
      level *= 1.0 + 1e-3 * options.relative_tolerance;
      found = crossings(level);
    }
    if (!found) return std::nullopt;
    std::vector<double> points = std::move(*found);
    points.push_back(0.0);
    points.push_back(pi);
    std::sort(points.begin(), points.end());
    // sigma_max - level changes sign only at true crossings, which are among `points`; so if it
    // is <= 0 at every midpoint between consecutive points it is <= 0 everywhere: certified.
    double best_mid = -1.0;
    std::size_t best_k = 0;
    for (std::size_t k = 0; k + 1 < points.size(); ++k) {
      const double s = peak.evaluate(0.5 * (points[k] + points[k + 1]));
      if (s > best_mid) {
        best_mid = s;
        best_k = k;
      }
    }
    if (best_mid <= level) return finish(level, NormStatus::converged, iteration);
    refine_peak(peak, points[best_k], points[best_k + 1]);
  }
  return finish(std::numeric_limits<double>::infinity(), NormStatus::iteration_limit,
                options.max_iterations);
}

}  // namespace

void HinfOptions::validate() const {
  if (!std::isfinite(relative_tolerance) || relative_tolerance <= 0.0 || relative_tolerance > 0.1) {
    throw std::invalid_argument("relative_tolerance: must lie in (0, 0.1]");
  }
  if (max_iterations < 1) throw std::invalid_argument("max_iterations: must be >= 1");
  if (!std::isfinite(stability_margin) || stability_margin < 0.0 || stability_margin >= 1.0) {
    throw std::invalid_argument("stability_margin: must lie in [0, 1)");
  }
}

HinfResult hinf_norm(const StateSpace& sys, const HinfOptions& options) {
  options.validate();
  require_stable(sys, options.stability_margin, "H-infinity");
  const detail::SchurResolvent g(sys);
  const auto sigma = [&g](double w) { return g.max_singular_value(w); };
  const BalancedModel balanced_model = balanced(sys);
  const auto crossings = [&balanced_model](double gamma) {
    return crossing_angles(balanced_model, gamma);
  };
  LevelSetModel model;
  model.order = sys.states();
  const Eigen::VectorXcd poles = sys.poles();
  for (Eigen::Index k = 0; k < poles.size(); ++k) {
    model.pole_angles.push_back(std::abs(std::arg(poles[k])));
  }
  model.feedthrough_norm = sys.d().size() == 0 ? 0.0 : sys.d().operatorNorm();
  model.sample_time = sys.sample_time();
  model.crossing_retries = 4;
  const std::optional<HinfResult> result = level_set_hinf(sigma, crossings, model, options);
  if (!result)
    throw std::runtime_error("hinf_norm: QZ iteration on the level-set pencil did not converge");
  return *result;
}

// The crossings of the SISO route are the roots of |N|^2 / gamma^2 - |D|^2, whose Chebyshev
// coefficients are of the size of (sum |d_i|)^2 while near a lightly damped peak the function is
// of the size of |D(e^{jw})|^2 there: the cancellation costs log10 of their ratio in digits, and
// beyond kChebyshevDigitsTrusted the roots can move past the acceptance tolerance and a peak be
// missed (an order-15 resonant model of a random stress run was certified 0.1 % below its norm).
// Such models go to the state-space route, whose balanced pencil does not expand D.
namespace {

constexpr double kChebyshevDigitsTrusted = 8.0;

double chebyshev_digits_lost(const TransferFunction& h, const HinfResult& result,
                             const std::vector<double>& pole_angles) {
  double coefficient_sum = 0.0;
  for (double d : h.denominator().coefficients()) coefficient_sum += std::abs(d);
  double smallest = std::abs(h.denominator().evaluate_unit_circle(result.peak_frequency));
  for (double w : pole_angles)
    smallest = std::min(smallest, std::abs(h.denominator().evaluate_unit_circle(w)));
  if (!(smallest > 0.0)) return std::numeric_limits<double>::infinity();
  return 2.0 * std::log10(coefficient_sum / smallest);
}

}  // namespace

// SISO route: sigma = |N(e^{-jw})| / |D(e^{-jw})| by Horner (O(n) per point) and the crossings
// as real roots of a Chebyshev series (an n x n eigenproblem, chebyshev_crossings.hpp) instead of
// the Schur resolvent and the 2n x 2n QZ of the state-space route, to which it falls back when
// the colleague matrix's QR iteration does not converge.
HinfResult hinf_norm(const TransferFunction& h, const HinfOptions& options) {
  options.validate();
  const std::vector<std::complex<double>> poles = h.poles();
  for (const std::complex<double>& p : poles) {
    if (!(std::abs(p) < 1.0 - options.stability_margin)) {
      throw std::invalid_argument(
          "sys: H-infinity norm requires a stable model (poles of h inside |z| < 1)");
    }
  }
  const auto sigma = [&h](double w) { return std::abs(h.evaluate(w)); };
  const detail::ChebyshevCrossings chebyshev(h);
  const auto crossings = [&chebyshev](double gamma) { return chebyshev.angles(gamma); };
  LevelSetModel model;
  model.order = std::max(h.numerator().degree(), h.denominator().degree());
  for (const std::complex<double>& p : poles) model.pole_angles.push_back(std::abs(std::arg(p)));
  model.feedthrough_norm = std::abs(h.numerator()[0] / h.denominator()[0]);
  model.sample_time = h.sample_time();
  const std::optional<HinfResult> result = level_set_hinf(sigma, crossings, model, options);
  if (!result || chebyshev_digits_lost(h, *result, model.pole_angles) > kChebyshevDigitsTrusted)
    return hinf_norm(to_state_space(h), options);
  return *result;
}

Eigen::MatrixXd discrete_lyapunov(const Eigen::MatrixXd& a, const Eigen::MatrixXd& q) {
  using Complex = std::complex<double>;
  if (a.rows() != a.cols()) throw std::invalid_argument("A: must be square");
  if (q.rows() != a.rows() || q.cols() != a.cols()) {
    throw std::invalid_argument("Q: must have the shape of A");
  }
  const Eigen::Index n = a.rows();
  if (n == 0) return MatrixXd(0, 0);
  Eigen::ComplexSchur<Eigen::MatrixXcd> schur(a.cast<Complex>());
  if (schur.info() != Eigen::Success) {
    throw std::runtime_error("discrete_lyapunov: Schur decomposition did not converge");
  }
  const Eigen::MatrixXcd& t = schur.matrixT();
  const Eigen::MatrixXcd& u = schur.matrixU();
  const Eigen::MatrixXcd qt = u.adjoint() * q.cast<Complex>() * u;
  // X = T X T^* + Qt, column j from the last: (I - conj(T_jj) T) X_j = Qt_j + T sum_{l>j} X_l
  // conj(T_jl).
  Eigen::MatrixXcd x = Eigen::MatrixXcd::Zero(n, n);
  for (Eigen::Index j = n - 1; j >= 0; --j) {
    Eigen::VectorXcd rhs = qt.col(j);
    if (j + 1 < n) {
      const Eigen::VectorXcd tail =
          x.rightCols(n - j - 1) * t.row(j).tail(n - j - 1).conjugate().transpose();
      rhs += t * tail;
    }
    Eigen::MatrixXcd lhs = -std::conj(t(j, j)) * t;
    lhs.diagonal().array() += 1.0;
    const Eigen::VectorXcd pivots = lhs.diagonal();
    if ((pivots.cwiseAbs().array() < 1e-14).any()) {
      throw std::invalid_argument(
          "A: eigenvalues with lambda_i conj(lambda_j) = 1; no unique solution");
    }
    x.col(j) = lhs.triangularView<Eigen::Upper>().solve(rhs);
  }
  const MatrixXd p = (u * x * u.adjoint()).real();
  return 0.5 * (p + p.transpose());
}

double h2_norm(const StateSpace& sys) {
  require_stable(sys, 0.0, "H2");
  const MatrixXd p = discrete_lyapunov(sys.a(), sys.b() * sys.b().transpose());
  const double energy = (sys.c() * p * sys.c().transpose()).trace() + sys.d().squaredNorm();
  return std::sqrt(std::max(0.0, energy));
}

double h2_norm(const TransferFunction& h) {
  return h2_norm(to_state_space(h));
}

}  // namespace qshape::filters
