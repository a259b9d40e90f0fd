// The optimal Q filter solved by the conic engine (reduced or P form), and the search for the
// smallest feasible nk.
#include <algorithm>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "qdesign/band_feasibility.hpp"
#include "qdesign/structure_options.hpp"

#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "qshape/filters/qdesign/qfilter_memory.hpp"
#include "qshape/filters/qdesign/qfilter_reduced_problem.hpp"
#include "qshape/filters/qdesign/qfilter_solver_cache.hpp"
#include "qshape/solver/solve.hpp"

namespace qshape::filters {
namespace {

enum class Feasibility { feasible, infeasible, undecided };

Feasibility feasibility(const QFilterSpec& spec, int fir_order, const QFilterSolveOptions& options,
                        QFilterStatus& last_status) {
  QFilterSpec trial = spec;
  trial.fir_order = fir_order;
  const QFilterConicProblem built = build_qfilter_feasibility_problem(trial);
  solver::Options solver_options = options.solver;
  if (solver_options.backend == solver::BackendKind::diagonal_sum)
    solver_options.backend = solver::BackendKind::automatic;  // no diagonal-sum structure here
  const solver::SolveResult r = solver::solve(built.problem, solver_options);
  last_status = qfilter_status_from_solver(r.status);
  switch (last_status) {
    case QFilterStatus::optimal:
    case QFilterStatus::almost_optimal:
      return Feasibility::feasible;
    case QFilterStatus::infeasible:
    case QFilterStatus::almost_infeasible:
      return Feasibility::infeasible;
    default:
      return Feasibility::undecided;
  }
}

// Solves a built problem (P form or reduced) and turns its solution into a design; without a
// design and without an infeasibility certificate, the message gets the solver's reason.
// With a cache, its Solver solves (same result as solver::solve with the cache's options).
// A structure description of the built problem (the reduced form's) is handed to the engine, so
// that BackendKind::automatic need not detect it again.
template <class BuiltProblem>
QFilterDesign solve_built(const BuiltProblem& built, const solver::Options& options,
                          VerificationLevel verification, QFilterSolverCache* cache = nullptr) {
  std::shared_ptr<const solver::StructureDescription> structure;
  if constexpr (requires { built.structure; }) structure = built.structure;
  const solver::SolveResult r = [&] {
    if (cache != nullptr) return cache->solve(built.problem, structure);
    solver::Options with_structure = options;
    detail::adapt_to_structure(with_structure, structure.get());
    with_structure.known_structure = structure;
    return solver::solve(built.problem, with_structure);
  }();
  QFilterDesign design = design_from_solution(built, qfilter_status_from_solver(r.status), r.x,
                                              r.iterations, r.solve_time_s, verification);
  design.solver_backend = r.backend;
  design.psd_direction = options.psd_direction;  // the cache's, when there is one
  if (!has_design(design.status) && design.status != QFilterStatus::infeasible &&
      design.status != QFilterStatus::almost_infeasible)
    design.message += ": " + r.message;
  return design;
}

// The verification's check that the achieved objective is gamma (to 1e-6) failed.
bool objective_missed(const QFilterDesign& design) {
  return has_design(design.status) &&
         (design.verification.objective_check == CheckOutcome::failed ||
          design.verification.hinf_k_check == CheckOutcome::failed);
}

// The reduced form bounds ||g / a||_inf through gamma |a|^2 - |g|^2 / gamma >= 0 (see
// qfilter_reduced_problem.hpp): a cone violation delta of the returned X moves the achieved norm
// by about L delta / (2 gamma min |a|^2), and the notch's poles near the unit circle make min |a|^2
// small (~5e-4 for the paper's notch), so the engine's 1e-8 tolerances can leave the sensitivity
// objectives 1e-6 off gamma. Such a design is solved again with tolerances ten times tighter, at
// most twice; a retry is kept only when it is optimal and meets the check.
constexpr int kMaxTightenings = 2;

// The retries are one-off cold solves (other tolerances than the cache's Solver).
QFilterDesign solve_reduced(const QFilterReducedProblem& built, const solver::Options& options,
                            VerificationLevel verification, QFilterSolverCache* cache = nullptr) {
  QFilterDesign design = solve_built(built, options, verification, cache);
  solver::Options tightened = options;
  double earlier_time_s = 0.0;
  int earlier_iterations = 0;
  for (int attempt = 0; attempt < kMaxTightenings && objective_missed(design); ++attempt) {
    earlier_time_s += design.solve_time_s;
    earlier_iterations += design.iterations;
    solver::Tolerances& t = tightened.tolerances;
    t.gap_abs /= 10.0;
    t.gap_rel /= 10.0;
    t.feasibility /= 10.0;
    QFilterDesign retry = solve_built(built, tightened, verification);
    if (retry.status != QFilterStatus::optimal || objective_missed(retry)) continue;
    retry.message += fmt::format(
        "; solved again with tolerances {:.0e} (at {:.0e} the achieved objective missed gamma "
        "by more than 1e-6; {} earlier iterations)",
        t.feasibility, t.feasibility * 10.0, earlier_iterations);
    retry.solve_time_s += earlier_time_s;
    return retry;
  }
  return design;
}

}  // namespace

solver::BackendKind default_reduced_backend() {
  return solver::BackendKind::diagonal_sum;
}

std::string_view to_string(QFilterDirection direction) {
  switch (direction) {
    case QFilterDirection::automatic:
      return "automatic";
    case QFilterDirection::nesterov_todd:
      return "nt";
    case QFilterDirection::hkm:
      return "hkm";
  }
  return "unknown";
}

solver::Options engine_options(const QFilterSolveOptions& options) {
  solver::Options engine = options.solver;
  // The design's limit binds the engine's own estimate too (unless the engine has its own).
  if (engine.memory_limit_bytes == 0) engine.memory_limit_bytes = options.memory_limit_bytes;
  switch (options.direction) {
    case QFilterDirection::automatic: {
      // HKM where the backend applies H itself (settings.hpp): not the dense or schur backends.
      const bool applies_h = engine.backend != solver::BackendKind::dense &&
                             engine.backend != solver::BackendKind::schur;
      engine.psd_direction = options.formulation == QFilterFormulation::reduced && applies_h
                                 ? solver::PsdDirection::hkm
                                 : solver::PsdDirection::nesterov_todd;
      break;
    }
    case QFilterDirection::nesterov_todd:
      engine.psd_direction = solver::PsdDirection::nesterov_todd;
      break;
    case QFilterDirection::hkm:
      engine.psd_direction = solver::PsdDirection::hkm;
      break;
  }
  return engine;
}

void QFilterSolveOptions::validate() const {
  if (direction != QFilterDirection::automatic && direction != QFilterDirection::nesterov_todd &&
      direction != QFilterDirection::hkm)
    throw std::invalid_argument("options.direction: unknown value");
  engine_options(*this).validate();
  if (formulation != QFilterFormulation::reduced && formulation != QFilterFormulation::p_form)
    throw std::invalid_argument("options.formulation: unknown value");
  if (formulation == QFilterFormulation::p_form &&
      solver.backend == solver::BackendKind::diagonal_sum)
    throw std::invalid_argument(
        "options.solver.backend: diagonal_sum applies to the reduced formulation only");
  if (verification != VerificationLevel::automatic && verification != VerificationLevel::full &&
      verification != VerificationLevel::fast)
    throw std::invalid_argument("options.verification: unknown value");
}

namespace {

// Infeasible without a solve (band_feasibility.hpp): the certificate is a frequency.
QFilterDesign infeasible_without_solve(const QFilterSpec& spec, const std::string& reason) {
  QFilterDesign design;
  design.method = QFilterMethod::optimal;
  design.status = QFilterStatus::infeasible;
  design.sample_time = spec.sample_time();
  design.delay = spec.delay;
  design.gamma = std::numeric_limits<double>::quiet_NaN();
  design.q = TransferFunction::gain(0.0, spec.sample_time());
  design.message = "infeasible: " + reason;
  return design;
}

QFilterDesign design_optimal(const QFilterSpec& spec, const QFilterSolveOptions& options,
                             QFilterSolverCache* cache) {
  check_design_memory(spec, options);  // validates spec; before the problem is built
  if (const auto reason = detail::impossible_band(spec))
    return infeasible_without_solve(spec, *reason);
  const solver::Options engine = engine_options(options);
  if (options.formulation == QFilterFormulation::p_form)
    return solve_built(build_qfilter_problem(spec), engine, options.verification, cache);
  // With BackendKind::automatic the engine takes the diagonal-sum structure from the problem's
  // description (select_backend gives default_reduced_backend()), and keeps its one safeguard: a
  // small system whose refined structured solves lose accuracy near the end goes on with dense
  // (NT only: HKM has no dense fallback).
  return solve_reduced(build_qfilter_reduced_problem(spec), engine, options.verification, cache);
}

}  // namespace

QFilterDesign design_optimal_qfilter(const QFilterSpec& spec, const QFilterSolveOptions& options) {
  options.validate();
  return design_optimal(spec, options, nullptr);
}

QFilterDesign design_optimal_qfilter(const QFilterSpec& spec, QFilterSolverCache& cache) {
  return design_optimal(spec, cache.options(), &cache);
}

FirOrderSearch find_smallest_feasible_fir_order(const QFilterSpec& spec, int max_fir_order,
                                                const QFilterSolveOptions& options) {
  options.validate();
  const int lower = std::max(spec.delay - 1, 0);
  if (max_fir_order < lower)
    throw std::invalid_argument("max_fir_order: must be >= max(delay - 1, 0) = " +
                                std::to_string(lower));
  FirOrderSearch out;
  if (detail::impossible_band(spec)) return out;  // infeasible at every nk, nothing to try
  auto decide = [&](int nk) {
    out.tried.push_back(nk);
    return feasibility(spec, nk, options, out.last_status);
  };
  // Doubling: find an infeasible lo and a feasible hi.
  Feasibility f = decide(lower);
  if (f == Feasibility::feasible) {
    out.fir_order = lower;
    return out;
  }
  if (f == Feasibility::undecided) return out;
  int lo = lower;  // infeasible
  int hi = -1;     // feasible
  for (int step = 1;; step *= 2) {
    const int nk = std::min(lower + step, max_fir_order);
    f = decide(nk);
    if (f == Feasibility::undecided) return out;
    if (f == Feasibility::feasible) {
      hi = nk;
      break;
    }
    lo = nk;
    if (nk == max_fir_order) return out;  // none feasible up to the cap
  }
  // Bisection: lo infeasible, hi feasible.
  while (hi - lo > 1) {
    const int mid = lo + (hi - lo) / 2;
    f = decide(mid);
    if (f == Feasibility::undecided) return out;
    (f == Feasibility::feasible ? hi : lo) = mid;
  }
  out.fir_order = hi;
  return out;
}

}  // namespace qshape::filters
