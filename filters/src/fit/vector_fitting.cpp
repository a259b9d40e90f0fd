#include "qshape/filters/fit/vector_fitting.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

#include "fit/fit_common.hpp"

namespace qshape::filters::fit {

namespace {

using cplx = std::complex<double>;

void check_inputs(const Eigen::VectorXd& w, const Eigen::VectorXcd& h,
                  const Eigen::VectorXd& weights, int nb, int na, int delay, int iterations,
                  double radius) {
  if (nb < 0) throw std::invalid_argument("vector_fitting: numerator_degree must be >= 0");
  if (na < 0) throw std::invalid_argument("vector_fitting: denominator_degree must be >= 0");
  if (delay < 0) throw std::invalid_argument("vector_fitting: delay must be >= 0");
  if (iterations < 1) throw std::invalid_argument("vector_fitting: iterations must be >= 1");
  if (!(radius > 0.0 && radius <= 1.0))
    throw std::invalid_argument("vector_fitting: max_pole_radius must be in (0, 1]");
  if (h.size() != w.size() || weights.size() != w.size())
    throw std::invalid_argument("vector_fitting: w, h and weights must have equal sizes");
  if (2 * w.size() < nb + 1 + na)
    throw std::invalid_argument("vector_fitting: " + std::to_string(w.size()) +
                                " points are too few for " + std::to_string(nb + 1 + na) +
                                " unknowns");
  for (Eigen::Index k = 0; k < w.size(); ++k)
    if (!std::isfinite(w[k]) || !std::isfinite(h[k].real()) || !std::isfinite(h[k].imag()) ||
        !std::isfinite(weights[k]) || weights[k] < 0.0)
      throw std::invalid_argument("vector_fitting: non-finite w, h or weights at index " +
                                  std::to_string(k));
}

// Poles as real blocks: a complex pair (p, conj p) with Im p > 0, or a real pole.
struct PoleSet {
  std::vector<cplx> pairs;
  std::vector<double> reals;
  int degree() const { return static_cast<int>(2 * pairs.size() + reals.size()); }
};

// Lightly damped pairs (damping 1 %) at angles log-spaced over the band's frequencies.
PoleSet starting_poles(const Eigen::VectorXd& w, int na) {
  PoleSet s;
  const double w_hi = std::min(w.maxCoeff(), std::numbers::pi * 0.999);
  double w_lo = std::numbers::pi;
  for (Eigen::Index k = 0; k < w.size(); ++k)
    if (w[k] > 0.0) w_lo = std::min(w_lo, w[k]);
  w_lo = std::clamp(w_lo, w_hi * 1e-3, w_hi);
  const int n_pairs = na / 2;
  for (int i = 0; i < n_pairs; ++i) {
    const double t = n_pairs > 1 ? static_cast<double>(i) / (n_pairs - 1) : 0.5;
    const double angle = w_lo * std::pow(w_hi / w_lo, t);
    s.pairs.push_back(std::polar(std::exp(-0.01 * angle), angle));
  }
  if (na % 2 == 1) s.reals.push_back(0.5);
  return s;
}

// Stable (reflected, clipped) and well separated, so that the partial fractions stay independent.
PoleSet tidy(const std::vector<cplx>& eig, double radius) {
  const double limit = radius * (1.0 - 1e-6);
  auto stable = [&](cplx z) {
    if (std::abs(z) >= radius) z = 1.0 / std::conj(z);
    if (std::abs(z) > limit) z *= limit / std::abs(z);
    return z;
  };
  PoleSet s;
  for (const cplx& z : eig) {
    if (z.imag() > 0.0)
      s.pairs.push_back(stable(z));
    else if (z.imag() == 0.0)
      s.reals.push_back(stable(z).real());
  }
  for (cplx& p : s.pairs)  // a nearly real pair: keep its two basis functions apart
    p.imag(std::max(p.imag(), 1e-6));
  std::sort(s.reals.begin(), s.reals.end());
  for (std::size_t i = 1; i < s.reals.size(); ++i)
    if (s.reals[i] - s.reals[i - 1] < 1e-6) s.reals[i] = s.reals[i - 1] + 1e-6;
  for (double& r : s.reals) r = std::clamp(r, -limit, limit);
  return s;
}

std::vector<cplx> all_poles(const PoleSet& s) {
  std::vector<cplx> p;
  for (const cplx& z : s.pairs) {
    p.push_back(z);
    p.push_back(std::conj(z));
  }
  for (double r : s.reals) p.emplace_back(r, 0.0);
  return p;
}

// One relocation pass: the new poles, the zeros of sigma.
std::vector<cplx> relocate(const PoleSet& poles, const Eigen::VectorXd& w,
                           const Eigen::VectorXcd& h, const Eigen::VectorXd& weights, int nb,
                           int delay) {
  const Eigen::Index k_points = w.size();
  const int na = poles.degree();
  const int unknowns = nb + 1 + na;
  const std::vector<cplx> p_all = all_poles(poles);
  Eigen::MatrixXd a(2 * k_points, unknowns);
  Eigen::VectorXd rhs(2 * k_points);
  for (Eigen::Index k = 0; k < k_points; ++k) {
    const cplx q = std::polar(1.0, -w[k]);
    const cplx z = 1.0 / q;
    cplx d_old = 1.0;
    for (const cplx& p : p_all) d_old *= 1.0 - p * q;
    const double c = weights[k];
    cplx v = c * std::pow(q, delay) / d_old;
    for (int i = 0; i <= nb; ++i) {
      a(k, i) = v.real();
      a(k_points + k, i) = v.imag();
      v *= q;
    }
    int col = nb + 1;
    auto put = [&](cplx basis) {
      const cplx e = -c * h[k] * basis;
      a(k, col) = e.real();
      a(k_points + k, col) = e.imag();
      ++col;
    };
    for (const cplx& p : poles.pairs) {
      const cplx g = 1.0 / (z - p);
      const cplx g_bar = 1.0 / (z - std::conj(p));
      put(g + g_bar);                     // residue real part
      put(cplx(0.0, 1.0) * (g - g_bar));  // residue imaginary part
    }
    for (double p : poles.reals) put(1.0 / (z - p));
    const cplx r = c * h[k];
    rhs[k] = r.real();
    rhs[k_points + k] = r.imag();
  }
  const Eigen::VectorXd x = detail::column_scaled_least_squares(a, rhs);
  if (!x.allFinite())
    throw std::invalid_argument("vector_fitting: the least-squares system is singular");

  // sigma - 1 = r^T (zI - A)^-1 b: a pair block [[Re p, Im p], [-Im p, Re p]], b = [2, 0],
  // r = [Re res, Im res]; a real pole p, b = 1, r = res. Zeros of sigma: eig(A - b r^T).
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(na, na);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(na);
  Eigen::VectorXd r = x.tail(na);
  int i = 0;
  for (const cplx& p : poles.pairs) {
    m(i, i) = p.real();
    m(i, i + 1) = p.imag();
    m(i + 1, i) = -p.imag();
    m(i + 1, i + 1) = p.real();
    b[i] = 2.0;
    i += 2;
  }
  for (double p : poles.reals) {
    m(i, i) = p;
    b[i] = 1.0;
    ++i;
  }
  m -= b * r.transpose();
  const Eigen::EigenSolver<Eigen::MatrixXd> eig(m, false);
  std::vector<cplx> zeros(eig.eigenvalues().data(), eig.eigenvalues().data() + na);
  for (const cplx& z : zeros)
    if (!std::isfinite(z.real()) || !std::isfinite(z.imag()))
      throw std::invalid_argument("vector_fitting: the relocated poles are not finite");
  return zeros;
}

}  // namespace

VectorFittingResult vector_fitting(const Eigen::VectorXd& w, const Eigen::VectorXcd& h,
                                   const Eigen::VectorXd& weights, int numerator_degree,
                                   int denominator_degree, int delay, int iterations,
                                   double tolerance, double max_pole_radius) {
  check_inputs(w, h, weights, numerator_degree, denominator_degree, delay, iterations,
               max_pole_radius);
  VectorFittingResult result;
  PoleSet poles = starting_poles(w, denominator_degree);
  Polynomial den = Polynomial::from_roots(all_poles(poles));
  for (int it = 0; it < iterations && denominator_degree > 0; ++it) {
    poles = tidy(relocate(poles, w, h, weights, numerator_degree, delay), max_pole_radius);
    const Polynomial new_den = Polynomial::from_roots(all_poles(poles));
    double change = 0.0;
    double size = 1.0;
    for (std::size_t k = 0; k < new_den.size(); ++k) {
      change = std::max(change, std::abs(new_den[k] - den[k]));
      size = std::max(size, std::abs(new_den[k]));
    }
    den = new_den;
    result.iterations = it + 1;
    if (change / size < tolerance) {
      result.converged = true;
      break;
    }
  }
  if (denominator_degree == 0) result.converged = true;
  result.poles = all_poles(poles);
  result.denominator = den;
  return result;
}

}  // namespace qshape::filters::fit
