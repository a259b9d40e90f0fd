// Q from the taps, the independent verification of a design, and solution -> design.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

#include "qdesign/magnitude_touchup.hpp"
#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "qshape/filters/systems/norms.hpp"

namespace qshape::filters {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

CheckOutcome outcome(bool ok) {
  return ok ? CheckOutcome::passed : CheckOutcome::failed;
}

Polynomial taps_polynomial(const Eigen::VectorXd& taps) {
  return Polynomial(std::vector<double>(taps.data(), taps.data() + taps.size()), "taps");
}

// 1 - z^-m Q = (A_Q - z^-m N_Q) / A_Q, formed from Q itself (not from F K).
TransferFunction sensitivity_factor(const TransferFunction& q, int delay) {
  const Polynomial num = q.denominator() - Polynomial::delay(delay) * q.numerator();
  return TransferFunction(num, q.denominator(), q.sample_time());
}

// ||h||_inf, or NaN when the level-set routine fails (its check then fails instead of the whole
// design throwing: a verification must report, not abort).
double hinf_norm_or_nan(const TransferFunction& h) {
  try {
    return hinf_norm(h).value;
  } catch (const std::runtime_error&) {
    return kNan;
  }
}

std::string format_number(double value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

std::string infeasibility_message(const QFilterSpec& spec) {
  std::ostringstream s;
  const int free_taps = spec.fir_order + 1 - spec.delay;
  s << "infeasible: ";
  if (spec.delay > 0)
    s << "causality (15) with m = " << spec.delay << " fixes k_1..k_" << spec.delay << ", leaving "
      << free_taps << " free tap(s) of nk + 1 = " << spec.fir_order + 1 << ", ";
  else
    s << "nk + 1 = " << spec.fir_order + 1 << " taps are ";
  s << "too few to meet ";
  for (std::size_t i = 0; i < spec.bounds.size(); ++i) {
    if (i > 0) s << (i + 1 == spec.bounds.size() ? " and " : ", ");
    s << describe(spec.bounds[i]) << " (bounds[" << i << "])";
  }
  s << "; increase nk (find_smallest_feasible_fir_order) or relax the bounds";
  return s.str();
}

}  // namespace

std::string_view to_string(QFilterStatus status) {
  switch (status) {
    case QFilterStatus::optimal:
      return "optimal";
    case QFilterStatus::almost_optimal:
      return "almost_optimal";
    case QFilterStatus::infeasible:
      return "infeasible";
    case QFilterStatus::almost_infeasible:
      return "almost_infeasible";
    case QFilterStatus::unbounded:
      return "unbounded";
    case QFilterStatus::iteration_limit:
      return "iteration_limit";
    case QFilterStatus::numerical_error:
      return "numerical_error";
    case QFilterStatus::interrupted:
      return "interrupted";
    case QFilterStatus::closed_form:
      return "closed_form";
  }
  return "unknown";
}

bool has_design(QFilterStatus status) {
  return status == QFilterStatus::optimal || status == QFilterStatus::almost_optimal ||
         status == QFilterStatus::closed_form;
}

QFilterStatus qfilter_status_from_solver(solver::SolverStatus status) {
  using solver::SolverStatus;
  switch (status) {
    case SolverStatus::optimal:
      return QFilterStatus::optimal;
    case SolverStatus::almost_optimal:
      return QFilterStatus::almost_optimal;
    case SolverStatus::primal_infeasible:
      return QFilterStatus::infeasible;
    case SolverStatus::almost_primal_infeasible:
      return QFilterStatus::almost_infeasible;
    case SolverStatus::dual_infeasible:
    case SolverStatus::almost_dual_infeasible:
      return QFilterStatus::unbounded;
    case SolverStatus::max_iterations:
      return QFilterStatus::iteration_limit;
    case SolverStatus::numerical_error:
      return QFilterStatus::numerical_error;
    case SolverStatus::interrupted:
      return QFilterStatus::interrupted;
  }
  return QFilterStatus::numerical_error;
}

std::string_view to_string(QFilterMethod method) {
  switch (method) {
    case QFilterMethod::optimal:
      return "optimal";
    case QFilterMethod::causal_unique:
      return "causal_unique";
    case QFilterMethod::chen_tomizuka_bandpass:
      return "chen_tomizuka_bandpass";
    case QFilterMethod::binomial_lowpass:
      return "binomial_lowpass";
  }
  return "unknown";
}

std::string_view to_string(QFilterFormulation formulation) {
  switch (formulation) {
    case QFilterFormulation::reduced:
      return "reduced";
    case QFilterFormulation::p_form:
      return "p_form";
  }
  return "unknown";
}

std::string_view to_string(LmiCertificate certificate) {
  switch (certificate) {
    case LmiCertificate::none:
      return "none";
    case LmiCertificate::bounded_real_18:
      return "bounded_real_18";
    case LmiCertificate::reduced_fir_kyp:
      return "reduced_fir_kyp";
  }
  return "unknown";
}

std::string_view to_string(CheckOutcome outcome_value) {
  switch (outcome_value) {
    case CheckOutcome::passed:
      return "passed";
    case CheckOutcome::failed:
      return "failed";
    case CheckOutcome::not_applicable:
      return "not_applicable";
  }
  return "unknown";
}

CheckOutcome QFilterVerification::overall() const {
  for (CheckOutcome c :
       {hinf_k_check, objective_check, constraints_check, causality_check, lmi_check})
    if (c == CheckOutcome::failed) return CheckOutcome::failed;
  return CheckOutcome::passed;
}

TransferFunction q_from_taps(const Polynomial& notch_numerator, const Polynomial& notch_denominator,
                             int delay, const Eigen::VectorXd& taps, double sample_time) {
  if (delay < 0) throw std::invalid_argument("delay: must be >= 0");
  if (taps.size() == 0) throw std::invalid_argument("taps: empty");
  // X = A_nf - B_nf K; Q = z^m X / A_nf keeps X's coefficients of z^-m, z^-(m+1), ...
  const Polynomial x = notch_denominator - notch_numerator * taps_polynomial(taps);
  std::vector<double> kept;
  for (std::size_t i = static_cast<std::size_t>(delay); i < x.size(); ++i) kept.push_back(x[i]);
  if (kept.empty()) kept.push_back(0.0);
  return TransferFunction(Polynomial(kept, "q numerator"), notch_denominator, sample_time);
}

void verify_qfilter(const QFilterSpec& spec, QFilterDesign& design) {
  QFilterVerification v;
  const bool has_taps = design.taps.size() > 0;
  const bool optimal_method = design.method == QFilterMethod::optimal;
  // ||K||_inf by the certified level-set routine.
  if (has_taps) {
    const TransferFunction k(taps_polynomial(design.taps), Polynomial{1.0}, spec.sample_time());
    v.hinf_k = hinf_norm_or_nan(k);
    v.hinf_k_relative_error = std::abs(v.hinf_k - design.gamma) / std::abs(design.gamma);
    if (optimal_method && spec.objective == QFilterObjective::k_hinf)
      v.hinf_k_check = outcome(v.hinf_k_relative_error <= 1e-6);
  } else {
    v.hinf_k = kNan;
    v.hinf_k_relative_error = kNan;
  }
  // ||W (1 - z^-m Q)||_inf from Q.
  TransferFunction s = sensitivity_factor(design.q, spec.delay);
  const bool weighted = spec.objective == QFilterObjective::weighted_sensitivity_hinf;
  if (weighted && spec.weight) s = series(s, *spec.weight);
  v.hinf_sensitivity_factor = hinf_norm_or_nan(s);
  if (optimal_method && spec.objective != QFilterObjective::k_hinf)
    v.objective_check =
        outcome(std::abs(v.hinf_sensitivity_factor - design.gamma) <= 1e-6 * design.gamma);
  // The frequency bounds, each checked by its kind from Q.
  bool all_ok = true;
  for (const FrequencyBound& bound : spec.bounds) {
    ConstraintCheck c = check_bound(bound, spec, design.q);
    all_ok = all_ok && c.outcome == CheckOutcome::passed;
    v.constraints.push_back(std::move(c));
  }
  v.constraints_check = spec.bounds.empty() ? CheckOutcome::not_applicable : outcome(all_ok);
  // Causality (15): the coefficients of z^0 .. z^-(m-1) of A_nf - B_nf K.
  if (has_taps) {
    const Polynomial x =
        spec.notch_denominator - spec.notch_numerator * taps_polynomial(design.taps);
    double residual = 0.0;
    for (int i = 0; i < spec.delay; ++i)
      residual = std::max(residual, std::abs(x[static_cast<std::size_t>(i)]));
    v.causality_residual = residual;
    double scale = 1.0;
    for (double a : spec.notch_denominator.coefficients()) scale = std::max(scale, std::abs(a));
    v.causality_check = outcome(residual <= 1e-12 * scale);
  } else {
    v.causality_residual = kNan;
  }
  // The certificate LMI at the returned P: (18), except for the reduced form of the sensitivity
  // objectives, whose P belongs to the FIR KYP certificate of g / a (qfilter_reduced_problem.hpp).
  v.lmi_max_eigenvalue = kNan;
  if (optimal_method && has_taps && design.p.size() > 0) {
    Eigen::MatrixXd m;
    if (design.formulation == QFilterFormulation::reduced &&
        spec.objective != QFilterObjective::k_hinf) {
      const int l = reduced_fir_factors(spec).fir_length;
      if (design.p.rows() == l - 1 && design.p.cols() == l - 1) {
        m = reduced_certificate_lmi(spec, design.taps, design.gamma, design.p);
        v.lmi_certificate = LmiCertificate::reduced_fir_kyp;
      }
    } else {
      const BrlRealisation real = objective_realisation(spec);
      if (design.p.rows() == real.states() && design.p.cols() == real.states()) {
        m = brl_lmi(real, design.taps, design.gamma, design.p);
        v.lmi_certificate = LmiCertificate::bounded_real_18;
      }
    }
    if (m.size() > 0) {
      v.lmi_max_eigenvalue =
          Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m, Eigen::EigenvaluesOnly)
              .eigenvalues()
              .maxCoeff();
      v.lmi_check = outcome(v.lmi_max_eigenvalue <= 1e-7 * design.gamma);
    } else {
      v.lmi_check = CheckOutcome::failed;  // a P of the wrong size is not a certificate
    }
  }
  design.verification = v;
}

namespace {

// The fields every optimal design shares; with no design, the message says why.
QFilterDesign start_design(const QFilterSpec& spec, QFilterStatus status, int solver_iterations,
                           double solve_time_s) {
  QFilterDesign design;
  design.method = QFilterMethod::optimal;
  design.status = status;
  design.sample_time = spec.sample_time();
  design.delay = spec.delay;
  design.iterations = solver_iterations;
  design.solve_time_s = solve_time_s;
  design.q = TransferFunction::gain(0.0, spec.sample_time());
  if (!has_design(status)) {
    if (status == QFilterStatus::infeasible || status == QFilterStatus::almost_infeasible) {
      design.message = infeasibility_message(spec);
    } else {
      design.message = "no design: solver status " + std::string(to_string(status));
    }
    design.gamma = kNan;
  }
  return design;
}

void finish_design(const QFilterSpec& spec, QFilterDesign& design) {
  const detail::MagnitudeTouchup touchup = detail::touch_up_magnitude_bounds(spec, design.taps);
  design.taps = touchup.taps;
  design.bound_restoration_l1 = touchup.taps_change_l1;
  design.q = q_from_taps(spec.notch_numerator, spec.notch_denominator, spec.delay, design.taps,
                         spec.sample_time());
  verify_qfilter(spec, design);
  design.message =
      design.status == QFilterStatus::optimal ? "optimal" : "solver met reduced tolerances";
  if (touchup.corrected_constraints > 0)
    design.message += "; " + std::to_string(touchup.corrected_constraints) +
                      " magnitude bound(s) restored exactly (taps moved by " +
                      format_number(touchup.taps_change_l1) + " in l1)";
  if (design.verification.overall() == CheckOutcome::failed)
    design.message += "; WARNING: a verification check failed (see verification)";
}

void require_size(const Eigen::VectorXd& x, solver::Index expected) {
  if (x.size() != expected)
    throw std::invalid_argument("x: expected " + std::to_string(expected) + " entries, got " +
                                std::to_string(x.size()));
}

}  // namespace

QFilterDesign design_from_solution(const QFilterConicProblem& built, QFilterStatus status,
                                   const Eigen::VectorXd& x, int solver_iterations,
                                   double solve_time_s) {
  QFilterDesign design = start_design(built.spec, status, solver_iterations, solve_time_s);
  design.formulation = QFilterFormulation::p_form;
  if (!has_design(status)) return design;
  require_size(x, built.problem.num_variables());
  design.taps = built.taps(x);
  design.gamma = built.gamma(x);
  design.p = built.p(x);
  finish_design(built.spec, design);
  return design;
}

QFilterDesign design_from_solution(const QFilterReducedProblem& built, QFilterStatus status,
                                   const Eigen::VectorXd& x, int solver_iterations,
                                   double solve_time_s) {
  QFilterDesign design = start_design(built.spec, status, solver_iterations, solve_time_s);
  design.formulation = QFilterFormulation::reduced;
  if (!has_design(status)) return design;
  require_size(x, built.problem.num_variables());
  design.taps = built.taps(x);
  design.gamma = built.gamma(x);
  design.p = built.p(x);
  finish_design(built.spec, design);
  return design;
}

}  // namespace qshape::filters
