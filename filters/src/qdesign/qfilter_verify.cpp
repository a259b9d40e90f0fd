// Q from the taps, the independent verification of a design, and solution -> design.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "qdesign/band_certificate.hpp"
#include "qdesign/magnitude_touchup.hpp"
#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "qshape/filters/systems/norms.hpp"
#include "systems/grid_peak.hpp"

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

// The slack of the LMI check: max eigenvalue <= 1e-7 gamma (by the eigenvalues on the full route,
// by one Cholesky factorisation on the fast route).
constexpr double kLmiGammaMargin = 1e-7;

// [lower, upper] holding a norm.
struct NormBracket {
  double lower = kNan;
  double upper = kNan;
};

// ||h||_inf by the level-set routine, or NaN when it fails (its check then fails instead of the
// whole design throwing: a verification must report, not abort).
NormBracket level_set_bracket(const TransferFunction& h) {
  try {
    const HinfResult r = hinf_norm(h);
    return {r.value, r.upper_bound};
  } catch (const std::runtime_error&) {
    return {};
  }
}

// The refined FFT-grid peak as the lower end; the upper end is `upper` when a certificate gives
// it, else +infinity.
NormBracket grid_bracket(const TransferFunction& h, bool has_upper, double upper) {
  NormBracket b;
  try {
    b.lower = detail::grid_peak(h).value;
  } catch (const std::runtime_error&) {
    return {};
  }
  b.upper = has_upper ? upper : std::numeric_limits<double>::infinity();
  return b;
}

// The certificate LMI of a design as a function of the level gamma (P and the taps fixed).
struct CertificateLmi {
  LmiCertificate certificate = LmiCertificate::none;  // none: P has the wrong size
  const QFilterSpec* spec = nullptr;
  const QFilterDesign* design = nullptr;
  std::optional<BrlRealisation> realisation;  // bounded_real_18 only
  Eigen::MatrixXd at(double gamma) const {
    if (certificate == LmiCertificate::reduced_fir_kyp)
      return reduced_certificate_lmi(*spec, design->taps, gamma, design->p);
    return brl_lmi(*realisation, design->taps, gamma, design->p);
  }
};

// (18) for the P form and for the reduced form of k_hinf (the same P); for the reduced form of
// the sensitivity objectives P belongs to the FIR KYP certificate of g / a
// (qfilter_reduced_problem.hpp).
CertificateLmi certificate_lmi(const QFilterSpec& spec, const QFilterDesign& design) {
  CertificateLmi lmi;
  lmi.spec = &spec;
  lmi.design = &design;
  if (design.formulation == QFilterFormulation::reduced &&
      spec.objective != QFilterObjective::k_hinf) {
    const int l = reduced_fir_factors(spec).fir_length;
    if (design.p.rows() == l - 1 && design.p.cols() == l - 1)
      lmi.certificate = LmiCertificate::reduced_fir_kyp;
  } else {
    BrlRealisation real = objective_realisation(spec);
    if (design.p.rows() == real.states() && design.p.cols() == real.states()) {
      lmi.certificate = LmiCertificate::bounded_real_18;
      lmi.realisation = std::move(real);
    }
  }
  return lmi;
}

double max_eigenvalue(const Eigen::MatrixXd& m) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m, Eigen::EigenvaluesOnly)
      .eigenvalues()
      .maxCoeff();
}

// max eig(M) < bound, shown by the Cholesky factorisation of bound I - M (it breaks down at a
// non-positive pivot).
bool lmi_below(const Eigen::MatrixXd& m, double bound) {
  Eigen::MatrixXd shifted = -m;
  shifted.diagonal().array() += bound;
  const Eigen::LLT<Eigen::MatrixXd> llt(shifted);
  return llt.info() == Eigen::Success;
}

// The bound on ||K||_inf that (18) gives for K's own realisation (A the shift, B = e_N: the state
// holds u delayed by 1 .. N) when its largest eigenvalue is at most e = kLmiGammaMargin gamma.
// With v = [x_k; u_k; y_k / gamma], v' M v = V(x_k+1) - V(x_k) - gamma u_k^2 + y_k^2 / gamma
// (V(x) = x'Px) is <= e |v|^2; summed over a finite-support input (the shift empties x) the V
// terms cancel and sum |x_k|^2 <= N sum u_k^2, so ||K||^2 (1 - e / gamma) / gamma <= gamma +
// e (1 + N), which with e = 1e-7 gamma is the expression below.
double fir_certificate_bound(double gamma, int states) {
  const double e = kLmiGammaMargin;
  return gamma * std::sqrt((1.0 + e * (1.0 + states)) / (1.0 - e));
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

std::string_view to_string(VerificationLevel level) {
  switch (level) {
    case VerificationLevel::automatic:
      return "automatic";
    case VerificationLevel::full:
      return "full";
    case VerificationLevel::fast:
      return "fast";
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

VerificationLevel resolved_verification_level(VerificationLevel level, const QFilterSpec& spec) {
  if (level != VerificationLevel::automatic) return level;
  return spec.fir_order >= kFastVerificationFirOrder ? VerificationLevel::fast
                                                     : VerificationLevel::full;
}

void verify_qfilter(const QFilterSpec& spec, QFilterDesign& design, VerificationLevel level) {
  QFilterVerification v;
  v.level = resolved_verification_level(level, spec);
  const bool fast = v.level == VerificationLevel::fast;
  const bool has_taps = design.taps.size() > 0;
  const bool optimal_method = design.method == QFilterMethod::optimal;
  // The certificate LMI first: on the fast route it is the upper end of the objective's bracket.
  v.lmi_max_eigenvalue = kNan;
  if (optimal_method && has_taps && design.p.size() > 0) {
    const CertificateLmi lmi = certificate_lmi(spec, design);
    v.lmi_certificate = lmi.certificate;
    if (lmi.certificate == LmiCertificate::none) {
      v.lmi_check = CheckOutcome::failed;  // a P of the wrong size is not a certificate
    } else if (fast) {
      v.lmi_check = outcome(lmi_below(lmi.at(design.gamma), kLmiGammaMargin * design.gamma));
    } else {
      v.lmi_max_eigenvalue = max_eigenvalue(lmi.at(design.gamma));
      v.lmi_check = outcome(v.lmi_max_eigenvalue <= kLmiGammaMargin * design.gamma);
    }
  }
  // On the fast route the certificate stands in for the level-set upper bound: for k_hinf it
  // bounds ||K||_inf (fir_certificate_bound); for the sensitivity objectives it is checked to the
  // same tolerance but no bound is derived from it here.
  const bool certified = fast && v.lmi_check == CheckOutcome::passed;
  const bool k_objective = spec.objective == QFilterObjective::k_hinf;
  const double certified_upper =
      k_objective && v.lmi_certificate == LmiCertificate::bounded_real_18
          ? fir_certificate_bound(design.gamma, static_cast<int>(design.p.rows()))
          : std::numeric_limits<double>::infinity();
  // ||K||_inf.
  if (has_taps) {
    const TransferFunction k(taps_polynomial(design.taps), Polynomial{1.0}, spec.sample_time());
    const NormBracket b =
        fast ? grid_bracket(k, certified && k_objective, certified_upper) : level_set_bracket(k);
    v.hinf_k = b.lower;
    v.hinf_k_upper = b.upper;
    v.hinf_k_relative_error = std::abs(v.hinf_k - design.gamma) / std::abs(design.gamma);
    if (optimal_method && k_objective)
      v.hinf_k_check = outcome(v.hinf_k_relative_error <= 1e-6 && (!fast || certified));
  } else {
    v.hinf_k = kNan;
    v.hinf_k_upper = kNan;
    v.hinf_k_relative_error = kNan;
  }
  // ||W (1 - z^-m Q)||_inf from Q.
  TransferFunction s = sensitivity_factor(design.q, spec.delay);
  const bool weighted = spec.objective == QFilterObjective::weighted_sensitivity_hinf;
  if (weighted && spec.weight) s = series(s, *spec.weight);
  const NormBracket sb =
      fast ? grid_bracket(s, certified && !k_objective, certified_upper) : level_set_bracket(s);
  v.hinf_sensitivity_factor = sb.lower;
  v.hinf_sensitivity_factor_upper = sb.upper;
  if (optimal_method && !k_objective)
    v.objective_check =
        outcome(std::abs(v.hinf_sensitivity_factor - design.gamma) <= 1e-6 * design.gamma &&
                (!fast || certified));
  // The frequency bounds, each checked by its kind from Q.
  bool all_ok = true;
  for (const FrequencyBound& bound : spec.bounds) {
    ConstraintCheck c = check_bound(bound, spec, design.q);
    all_ok = all_ok && c.outcome == CheckOutcome::passed;
    v.constraints.push_back(std::move(c));
  }
  // What the solver's Gram matrices prove on each band, with these taps.
  detail::check_band_certificates(spec, design, v.constraints);
  for (const ConstraintCheck& c : v.constraints)
    all_ok = all_ok && c.certificate != CheckOutcome::failed;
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

void finish_design(const QFilterSpec& spec, QFilterDesign& design, VerificationLevel level) {
  const detail::MagnitudeTouchup touchup = detail::touch_up_magnitude_bounds(spec, design.taps);
  design.taps = touchup.taps;
  design.bound_restoration_l1 = touchup.taps_change_l1;
  design.q = q_from_taps(spec.notch_numerator, spec.notch_denominator, spec.delay, design.taps,
                         spec.sample_time());
  verify_qfilter(spec, design, level);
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
                                   double solve_time_s, VerificationLevel verification) {
  QFilterDesign design = start_design(built.spec, status, solver_iterations, solve_time_s);
  design.formulation = QFilterFormulation::p_form;
  if (!has_design(status)) return design;
  require_size(x, built.problem.num_variables());
  design.taps = built.taps(x);
  design.gamma = built.gamma(x);
  design.p = built.p(x);
  design.band_certificates =
      detail::band_gram_certificates(built.spec, built.problem, built.builder_layout, x);
  finish_design(built.spec, design, verification);
  return design;
}

QFilterDesign design_from_solution(const QFilterReducedProblem& built, QFilterStatus status,
                                   const Eigen::VectorXd& x, int solver_iterations,
                                   double solve_time_s, VerificationLevel verification) {
  QFilterDesign design = start_design(built.spec, status, solver_iterations, solve_time_s);
  design.formulation = QFilterFormulation::reduced;
  if (!has_design(status)) return design;
  require_size(x, built.problem.num_variables());
  design.taps = built.taps(x);
  design.gamma = built.gamma(x);
  design.p = built.p(x);
  design.band_certificates =
      detail::band_gram_certificates(built.spec, built.problem, built.builder_layout, x);
  finish_design(built.spec, design, verification);
  return design;
}

}  // namespace qshape::filters
