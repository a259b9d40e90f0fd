#include "fit/ceres_refinement.hpp"

#include <cmath>

#include <Eigen/Dense>

#include "fit/least_squares_module.hpp"
#include "fit/section_product.hpp"

namespace qshape::filters::fit::detail {

namespace {

// Residuals r_k = c_k (q_k^m N(q_k) / (I(q_k) D_free(q_k)) - h_k), I = (1 - q)^integrators,
// as [Re r_0, Im r_0, Re r_1, ...]. Parameter blocks: the numerator coefficients b_0..b_nb, and
// (when D_free has a degree) the section parameters of D_free. Analytic Jacobian:
//   dr/db_i = c q^(m+i) / (I D),   dr/dtheta = -c M (dD/dtheta) / D,  M = model value.
// evaluate() has the contract of Ceres' CostFunction::Evaluate (least_squares_module.hpp).
class RationalResidual {
 public:
  RationalResidual(const BandData& band, int numerator_degree, int delay, int integrators,
                   const SectionProduct& den)
      : band_(band), nb_(numerator_degree), den_(den) {
    q_delay_.reserve(static_cast<std::size_t>(band.size()));
    for (const auto& q : band.q)
      q_delay_.push_back(std::pow(q, delay) / std::pow(1.0 - q, integrators));
  }

  bool evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
    const double* b = parameters[0];
    const double* theta = den_.parameters() > 0 ? parameters[1] : nullptr;
    std::vector<std::complex<double>> grad(static_cast<std::size_t>(den_.parameters()));
    for (int k = 0; k < band_.size(); ++k) {
      const std::complex<double> q = band_.q[k];
      std::complex<double> n = 0.0;
      for (int i = nb_; i >= 0; --i) n = n * q + b[i];
      const std::complex<double> d =
          theta != nullptr ? den_.evaluate(theta, q, grad.data()) : std::complex<double>(1.0);
      const std::complex<double> base = band_.weight[k] * q_delay_[k] / d;  // c q^m / (I D)
      const std::complex<double> model_weighted = base * n;
      const std::complex<double> r = model_weighted - band_.weight[k] * band_.h[k];
      if (!std::isfinite(r.real()) || !std::isfinite(r.imag())) return false;
      residuals[2 * k] = r.real();
      residuals[2 * k + 1] = r.imag();
      if (jacobians == nullptr) continue;
      if (jacobians[0] != nullptr) {
        std::complex<double> qi = base;
        for (int i = 0; i <= nb_; ++i) {
          jacobians[0][(2 * k) * (nb_ + 1) + i] = qi.real();
          jacobians[0][(2 * k + 1) * (nb_ + 1) + i] = qi.imag();
          qi *= q;
        }
      }
      if (theta != nullptr && jacobians[1] != nullptr) {
        const int p = den_.parameters();
        for (int i = 0; i < p; ++i) {
          const std::complex<double> g = -model_weighted * grad[static_cast<std::size_t>(i)] / d;
          jacobians[1][(2 * k) * p + i] = g.real();
          jacobians[1][(2 * k + 1) * p + i] = g.imag();
        }
      }
    }
    return true;
  }

 private:
  const BandData& band_;
  int nb_;
  const SectionProduct& den_;
  std::vector<std::complex<double>> q_delay_;
};

}  // namespace

Eigen::VectorXd numerator_for_denominator(const BandData& band, int nb, int delay,
                                          const Polynomial& den) {
  const int k_points = band.size();
  Eigen::MatrixXd a(2 * k_points, nb + 1);
  Eigen::VectorXd rhs(2 * k_points);
  for (int k = 0; k < k_points; ++k) {
    const std::complex<double> q = band.q[k];
    std::complex<double> base = band.weight[k] * std::pow(q, delay) / den.evaluate(q);
    for (int i = 0; i <= nb; ++i) {
      a(2 * k, i) = base.real();
      a(2 * k + 1, i) = base.imag();
      base *= q;
    }
    const std::complex<double> r = band.weight[k] * band.h[k];
    rhs[2 * k] = r.real();
    rhs[2 * k + 1] = r.imag();
  }
  return a.colPivHouseholderQr().solve(rhs);
}

Refinement refine_from_poles(const BandData& band, const FitOptions& options, int delay,
                             const std::vector<std::complex<double>>& free_poles,
                             const Eigen::VectorXd& numerator) {
  const int nb = options.numerator_degree;
  const int na_free = options.denominator_degree - options.integrators;
  const Polynomial integ = power(Polynomial{1.0, -1.0}, options.integrators);
  const SectionProduct den_param(na_free, options.max_pole_radius);
  std::vector<double> theta;
  if (na_free > 0) theta = den_param.parameters_from_roots(free_poles);
  auto denominator = [&] {
    return (na_free > 0 ? den_param.polynomial(theta.data()) : Polynomial::constant(1.0)) * integ;
  };
  Eigen::VectorXd b = numerator;
  if (b.size() != nb + 1) b = numerator_for_denominator(band, nb, delay, denominator());
  if (!b.allFinite()) b = Eigen::VectorXd::Zero(nb + 1);

  Refinement out;
  out.initial_cost = weighted_cost(band, Polynomial(b, "numerator"), denominator(), delay);
  const RationalResidual residual(band, nb, delay, options.integrators, den_param);
  LeastSquaresProblem problem;
  problem.num_residuals = 2 * band.size();
  problem.parameter_blocks = {b.data()};
  problem.block_sizes = {nb + 1};
  if (na_free > 0) {
    problem.parameter_blocks.push_back(theta.data());
    problem.block_sizes.push_back(den_param.parameters());
  }
  problem.evaluate = [&residual](double const* const* parameters, double* residuals,
                                 double** jacobians) {
    return residual.evaluate(parameters, residuals, jacobians);
  };
  LeastSquaresOutcome outcome = solve_least_squares(problem, ceres_settings(options));
  out.status = outcome.status;
  out.brief_report = std::move(outcome.brief_report);
  out.full_report = std::move(outcome.full_report);
  out.numerator = Polynomial(b, "numerator");
  out.denominator = denominator();
  if (na_free > 0) out.free_poles = den_param.polynomial(theta.data()).roots();
  out.final_cost = weighted_cost(band, out.numerator, out.denominator, delay);
  return out;
}

}  // namespace qshape::filters::fit::detail
