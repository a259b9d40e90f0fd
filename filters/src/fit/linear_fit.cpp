#include "qshape/filters/fit/linear_fit.hpp"

#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

#include "fit/fit_common.hpp"

namespace qshape::filters::fit {

namespace {

void check_inputs(const Eigen::VectorXd& w, const Eigen::VectorXcd& h,
                  const Eigen::VectorXd& weights, int nb, int na, int delay) {
  if (nb < 0) throw std::invalid_argument("sanathanan_koerner_fit: numerator_degree must be >= 0");
  if (na < 0)
    throw std::invalid_argument("sanathanan_koerner_fit: denominator_degree must be >= 0");
  if (delay < 0) throw std::invalid_argument("sanathanan_koerner_fit: delay must be >= 0");
  if (h.size() != w.size() || weights.size() != w.size())
    throw std::invalid_argument("sanathanan_koerner_fit: w, h and weights must have equal sizes");
  if (2 * w.size() < nb + 1 + na)
    throw std::invalid_argument("sanathanan_koerner_fit: " + std::to_string(w.size()) +
                                " points are too few for " + std::to_string(nb + 1 + na) +
                                " unknowns");
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    if (!std::isfinite(w[k]) || !std::isfinite(h[k].real()) || !std::isfinite(h[k].imag()) ||
        !std::isfinite(weights[k]) || weights[k] < 0.0)
      throw std::invalid_argument("sanathanan_koerner_fit: non-finite w, h or weights at index " +
                                  std::to_string(k));
  }
}

}  // namespace

LinearFitResult sanathanan_koerner_fit(const Eigen::VectorXd& w, const Eigen::VectorXcd& h,
                                       const Eigen::VectorXd& weights, int numerator_degree,
                                       int denominator_degree, int delay, int iterations,
                                       double tolerance) {
  check_inputs(w, h, weights, numerator_degree, denominator_degree, delay);
  if (iterations < 1)
    throw std::invalid_argument("sanathanan_koerner_fit: iterations must be >= 1");
  const Eigen::Index k_points = w.size();
  const int nb = numerator_degree;
  const int na = denominator_degree;
  const int unknowns = nb + 1 + na;

  // Powers q^i = e^{-j i w_k}, i = 0 .. max(m + nb, na).
  const int max_power = std::max(delay + nb, na);
  Eigen::MatrixXcd q_pow(k_points, max_power + 1);
  for (Eigen::Index k = 0; k < k_points; ++k)
    for (int i = 0; i <= max_power; ++i)
      q_pow(k, i) = std::polar(1.0, -static_cast<double>(i) * w[k]);

  Eigen::VectorXd den = Eigen::VectorXd::Zero(na + 1);
  den[0] = 1.0;
  Eigen::VectorXd num = Eigen::VectorXd::Zero(nb + 1);
  Eigen::VectorXd previous_weight = Eigen::VectorXd::Ones(k_points);  // 1 / |D_{t-1}|, Levy: 1
  LinearFitResult result;
  for (int it = 0; it < iterations; ++it) {
    // Rows: c_k/|D_{t-1}| (q^m sum b_i q^i - H sum_{i>=1} a_i q^i) = c_k/|D_{t-1}| H, split into
    // real and imaginary parts.
    Eigen::MatrixXd a(2 * k_points, unknowns);
    Eigen::VectorXd rhs(2 * k_points);
    for (Eigen::Index k = 0; k < k_points; ++k) {
      const double c = weights[k] * previous_weight[k];
      for (int i = 0; i <= nb; ++i) {
        const std::complex<double> v = c * q_pow(k, delay + i);
        a(k, i) = v.real();
        a(k_points + k, i) = v.imag();
      }
      for (int i = 1; i <= na; ++i) {
        const std::complex<double> v = -c * h[k] * q_pow(k, i);
        a(k, nb + i) = v.real();
        a(k_points + k, nb + i) = v.imag();
      }
      const std::complex<double> r = c * h[k];
      rhs[k] = r.real();
      rhs[k_points + k] = r.imag();
    }
    const Eigen::VectorXd x = detail::column_scaled_least_squares(a, rhs);
    Eigen::VectorXd new_den(na + 1);
    new_den[0] = 1.0;
    new_den.tail(na) = x.tail(na);
    num = x.head(nb + 1);
    const double change = (new_den - den).lpNorm<Eigen::Infinity>() /
                          std::max(1.0, new_den.lpNorm<Eigen::Infinity>());
    den = new_den;
    result.iterations = it + 1;
    if (!num.allFinite() || !den.allFinite())
      throw std::invalid_argument("sanathanan_koerner_fit: the least-squares system is singular");
    if (it > 0 && change < tolerance) {
      result.converged = true;
      break;
    }
    for (Eigen::Index k = 0; k < k_points; ++k) {
      std::complex<double> d = 0.0;
      for (int i = 0; i <= na; ++i) d += den[i] * q_pow(k, i);
      const double mag = std::abs(d);
      previous_weight[k] = mag > 0.0 ? 1.0 / mag : 1.0;
    }
  }
  result.numerator = Polynomial(num, "numerator");
  result.denominator = Polynomial(den, "denominator");
  return result;
}

}  // namespace qshape::filters::fit
