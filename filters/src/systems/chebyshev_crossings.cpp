#include "systems/chebyshev_crossings.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "systems/balance.hpp"

namespace qshape::filters::detail {
namespace {

// Chebyshev coefficients c_0 = r(0), c_k = 2 r(k) of |p(e^{jw})|^2 in x = cos w, padded with
// zeros to `size`.
std::vector<double> squared_modulus_series(const Polynomial& p, std::size_t size) {
  const std::vector<double>& b = p.coefficients();
  std::vector<double> c(std::max(size, b.size()), 0.0);
  for (std::size_t k = 0; k < b.size(); ++k) {
    double r = 0.0;
    for (std::size_t i = 0; i + k < b.size(); ++i) r += b[i] * b[i + k];
    c[k] = k == 0 ? r : 2.0 * r;
  }
  return c;
}

// Candidates are accepted generously. A missed crossing would break the certificate of the
// level-set iteration, while a spurious one only costs two direct evaluations of |H|. Rounding
// (of the coefficients, amplified at near-double roots: a perturbation delta moves a double root
// by ~sqrt(delta)) can push a pair of close real roots, the two crossings bracketing a small bump
// of |H| above gamma, into a complex pair x_r +- j y, or a root near +-1 (a crossing near DC or
// Nyquist) just outside [-1, 1]. So a root within `tolerance` of [-1, 1] in the complex plane is
// kept as the two points center +- spread, center = Re x clamped to [-1, 1] and spread = |Im x| +
// |Re x - center|: the midpoint the iteration then evaluates lies at the would-be bump. 1e-6 was
// too tight: at a sharp resonance of gain 1.5e11 the cancellation in f moved such a pair 1e-6
// off the real axis, and the certified level fell 0.16 % below the norm (hinf_siso_test).
constexpr double tolerance = 1e-2;

void add_candidate(std::vector<double>& angles, double re, double im) {
  if (std::abs(im) > tolerance || std::abs(re) > 1.0 + tolerance) return;
  const double center = std::clamp(re, -1.0, 1.0);
  const double spread = std::abs(im) + std::abs(re - center);
  if (spread == 0.0) {
    angles.push_back(std::acos(center));
    return;
  }
  angles.push_back(std::acos(std::clamp(center - spread, -1.0, 1.0)));
  angles.push_back(std::acos(std::clamp(center + spread, -1.0, 1.0)));
}

}  // namespace

ChebyshevCrossings::ChebyshevCrossings(const TransferFunction& h) {
  const std::size_t size =
      std::max(h.numerator().coefficients().size(), h.denominator().coefficients().size());
  numerator_ = squared_modulus_series(h.numerator(), size);
  denominator_ = squared_modulus_series(h.denominator(), size);
}

std::optional<std::vector<double>> ChebyshevCrossings::angles(double gamma) const {
  // f = |N|^2 / gamma^2 - |D|^2 (divided rather than multiplied by gamma^2, so that both terms
  // are of the size of |D|^2 near the level).
  std::vector<double> c(numerator_.size());
  double largest = 0.0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    c[k] = numerator_[k] / gamma / gamma - denominator_[k];
    largest = std::max(largest, std::abs(c[k]));
  }
  std::vector<double> angles;
  if (largest == 0.0) return angles;  // |H| = gamma everywhere: no sign change anywhere
  // Dropping a leading c_k changes f by at most |c_k| on [-1, 1] (|T_k| <= 1); coefficients at
  // the rounding level of the subtraction above are noise that would only put huge entries
  // -c_k / (2 c_n) into the colleague matrix.
  const double negligible = 8.0 * std::numeric_limits<double>::epsilon() * largest;
  std::size_t n = c.size() - 1;
  while (n > 0 && std::abs(c[n]) <= negligible) --n;
  if (n == 0) return angles;  // constant f != 0: no crossing
  if (n == 1) {
    add_candidate(angles, -c[0] / c[1], 0.0);
    return angles;
  }

  // Transposed colleague matrix, upper Hessenberg: sub- and superdiagonal 1/2 except H(1, 0) = 1
  // (from x T_0 = T_1), last column minus c_k / (2 c_n).
  const auto m = static_cast<Eigen::Index>(n);
  Eigen::MatrixXd hessenberg = Eigen::MatrixXd::Zero(m, m);
  for (Eigen::Index k = 0; k + 1 < m; ++k) {
    hessenberg(k + 1, k) = k == 0 ? 1.0 : 0.5;
    hessenberg(k, k + 1) = 0.5;
  }
  const double lead = 2.0 * c[n];
  for (Eigen::Index k = 0; k < m; ++k)
    hessenberg(k, m - 1) -= c[static_cast<std::size_t>(k)] / lead;
  // A diagonal similarity keeps the Hessenberg pattern.
  balance_in_place(hessenberg);
  Eigen::RealSchur<Eigen::MatrixXd> schur(m);
  schur.setMaxIterations(80 * m);
  schur.computeFromHessenberg(hessenberg, Eigen::MatrixXd(), false);
  if (schur.info() != Eigen::Success) return std::nullopt;

  // Eigenvalues of the quasi-triangular T: 1 x 1 blocks are real, 2 x 2 blocks [a b; c d] have
  // eigenvalues d + p +- sqrt(p^2 + b c), p = (a - d) / 2.
  const Eigen::MatrixXd& t = schur.matrixT();
  for (Eigen::Index i = 0; i < m;) {
    if (i + 1 == m || t(i + 1, i) == 0.0) {
      add_candidate(angles, t(i, i), 0.0);
      ++i;
      continue;
    }
    const double p = 0.5 * (t(i, i) - t(i + 1, i + 1));
    const double scale = std::max({std::abs(p), std::abs(t(i + 1, i)), std::abs(t(i, i + 1))});
    const double ps = p / scale;
    const double discriminant = ps * ps + (t(i, i + 1) / scale) * (t(i + 1, i) / scale);
    const double root = scale * std::sqrt(std::abs(discriminant));
    const double center = t(i + 1, i + 1) + p;
    if (discriminant >= 0.0) {
      add_candidate(angles, center + root, 0.0);
      add_candidate(angles, center - root, 0.0);
    } else {
      add_candidate(angles, center, root);  // one of the conjugate pair suffices
    }
    i += 2;
  }
  return angles;
}

}  // namespace qshape::filters::detail
