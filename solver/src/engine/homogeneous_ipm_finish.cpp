// The end of a solve of the homogeneous interior-point method: the feasibility polish, the final
// status, the SolveResult in the original coordinates, and the iteration log.
#include <algorithm>
#include <chrono>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "engine/homogeneous_ipm_state.hpp"
#include "engine/phase_timer.hpp"
#include "qshape/solver/dimacs.hpp"

namespace qshape::solver::detail {

void HomogeneousIpm::log_header() const {
  log() << fmt::format(
      "qshape conic IPM: n = {}, p = {}, m = {} ({} cones, degree {}), backend {}\n",
      problem_.num_variables(), problem_.num_equalities(), problem_.num_cone_rows(),
      problem_.cones.size(), cones_.degree(), backend_->name());
  log() << fmt::format(
      "{:>4} {:>14} {:>14} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>6} {:>8} {:>3} {:>8}\n", "iter",
      "pobj", "dobj", "gap", "pres", "dres", "k/t", "mu", "step", "sigma", "reg", "ref", "kkt_res");
}

bool HomogeneousIpm::logging() {
  if (log_started_) return true;
  if (options_.verbosity == 0 || seconds_since(start_) < options_.log_delay_s) return false;
  log_started_ = true;
  log_header();
  return true;
}

void HomogeneousIpm::log_iteration(const IterationRecord& r) const {
  log() << fmt::format(
      "{:>4} {:>14.7e} {:>14.7e} {:>9.2e} {:>9.2e} {:>9.2e} {:>9.2e} {:>9.2e} {:>9.2e} {:>6.3f} "
      "{:>8.1e} {:>3} {:>8.1e}\n",
      r.iteration, r.primal_objective, r.dual_objective, r.gap, r.primal_residual, r.dual_residual,
      r.kappa_over_tau, r.mu, r.step, r.sigma, r.regularization, r.refinement_steps,
      r.kkt_residual);
}

PolishContext HomogeneousIpm::polish_context() const {
  return PolishContext{problem_, equilibration_, scaled_, cones_, options_};
}

// The point that meets the full tolerances is accepted when the cone violation of its x is
// within the feasibility tolerance too, or when the polish turns it into one that is (kept for
// finish()). Otherwise the iterations go on: "optimal" needs h - G x in K, not only small
// residuals.
bool HomogeneousIpm::confirm_optimal(const Metrics& metrics) {
  const PhaseTimer timer(timings_.finish_s);
  if (check_x_in_cone(polish_context(), it_).violation <= options_.tolerances.feasibility)
    return true;
  polished_ = polish_feasibility(scaled_, cones_, *kkt_, scaling_, lambda_, it_);
  return choose_polished_point(polish_context(), it_, metrics, *polished_).level ==
         SolvedLevel::full;
}

// Final feasibility polish (feasibility_polish.hpp) of a point that is not a certificate; maps
// the level of the chosen point to the status.
SolverStatus HomogeneousIpm::polish(SolverStatus status, Metrics& metrics, std::string& message) {
  if (!polished_) polished_ = polish_feasibility(scaled_, cones_, *kkt_, scaling_, lambda_, it_);
  PolishChoice choice = choose_polished_point(polish_context(), it_, metrics, *polished_);
  it_ = std::move(choice.point);
  metrics = choice.metrics;
  if (!choice.what.empty()) message += "; feasibility polish: " + choice.what;
  if (polished_->primal == PolishOutcome::left_cone && choice.x_margin < 0.0)
    message += "; x could not be projected strictly into K";
  if (choice.level == SolvedLevel::full && status != SolverStatus::optimal) {
    message += ", tolerances met";
    return SolverStatus::optimal;
  }
  if (choice.level != SolvedLevel::full && status == SolverStatus::optimal) {
    message += "; x is outside K beyond the feasibility tolerance";
    return choice.level == SolvedLevel::reduced ? SolverStatus::almost_optimal
                                                : SolverStatus::numerical_error;
  }
  return status;
}

// Builds the result: the best iterate replaces a last one that is worse, the feasibility polish
// runs on points that are not certificates, reduced tolerances turn limit/stagnation/failure
// into almost_*, then the point or the normalised certificate is returned in the original
// coordinates.
SolveResult HomogeneousIpm::finish(SolverStatus status, const std::string& message, int iterations,
                                   Metrics metrics) {
  const auto finish_start = std::chrono::steady_clock::now();
  SolveResult result;
  result.message = message;
  if (!backend_switch_.empty()) result.message += "; " + backend_switch_;
  const bool unfinished =
      status == SolverStatus::max_iterations || status == SolverStatus::numerical_error;
  if (unfinished) {
    const double merit =
        std::max({metrics.primal_residual, metrics.dual_residual, metrics.gap_rel});
    if (best_merit_ < merit) {
      it_ = best_;
      metrics = best_metrics_;
      polished_.reset();
      result.message += "; returning the best iterate";
    }
  }
  if (!history_.empty() && (unfinished || status == SolverStatus::optimal))
    status = polish(status, metrics, result.message);
  if (!history_.empty() &&
      (status == SolverStatus::max_iterations || status == SolverStatus::numerical_error))
    if (const auto reduced = classify_reduced(metrics, options_.reduced_tolerances)) {
      result.message += "; reduced tolerances met";
      status = *reduced;
    }
  result.status = status;
  result.iterations = iterations;
  result.backend = std::string(backend_->name());
  result.psd_direction = direction_;
  result.history = std::move(history_);
  const UnscaledPoint u = unscale(equilibration_, it_);
  const Index n = problem_.num_variables(), p = problem_.num_equalities();
  const Index m = problem_.num_cone_rows();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const bool primal_certificate =
      status == SolverStatus::primal_infeasible || status == SolverStatus::almost_primal_infeasible;
  const bool dual_certificate =
      status == SolverStatus::dual_infeasible || status == SolverStatus::almost_dual_infeasible;
  if (primal_certificate) {
    // (y, z) / -(b'y + h'z): A'y + G'z ~ 0, z in K, b'y + h'z = -1.
    const double scale = metrics.certificate_primal_scale;
    result.x = Vector::Zero(n);
    result.s = Vector::Zero(m);
    result.y = u.y / scale;
    result.z = u.z / scale;
    result.objective_primal = inf;
    result.objective_dual = inf;
    result.dimacs_errors.fill(nan);
  } else if (dual_certificate) {
    // x / -c'x: A x ~ 0, s = -G x in K (the iterate's slack), c'x = -1.
    const double scale = metrics.certificate_dual_scale;
    result.x = u.x / scale;
    result.s = u.s / scale;
    result.y = Vector::Zero(p);
    result.z = Vector::Zero(m);
    result.objective_primal = -inf;
    result.objective_dual = -inf;
    result.dimacs_errors.fill(nan);
  } else {
    result.x = u.x / it_.tau;
    result.y = u.y / it_.tau;
    result.z = u.z / it_.tau;
    result.s = u.s / it_.tau;
    // The iterate's s differs from the slack of x by the residual: say when x itself is outside K.
    const double margin = cones_.margin_if_outside(problem_.h - problem_.G * result.x);
    if (margin < 0.0)
      result.message +=
          fmt::format("; x violates h - G x in K (smallest eigenvalue {:.2e})", margin);
    result.objective_primal = problem_.c.dot(result.x) + problem_.objective_offset;
    result.objective_dual =
        -problem_.b.dot(result.y) - problem_.h.dot(result.z) + problem_.objective_offset;
    result.dimacs_errors = dimacs_errors(problem_, result.x, result.y, result.z, result.s);
  }
  timings_.finish_s += seconds_since(finish_start);
  result.solve_time_s = seconds_since(start_);
  result.timings = timings_;
  SolveTimings& t = result.timings;
  t.other_s = std::max(0.0, result.solve_time_s - t.setup_s - t.residuals_s - t.factor_s -
                                t.kkt_solve_s - t.step_length_s - t.scaling_s - t.finish_s);
  if (logging()) log() << result.full_report() << '\n';
  return result;
}

}  // namespace qshape::solver::detail
