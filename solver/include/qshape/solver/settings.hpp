#pragma once
// Options of one call to solve(). There is no global state: every call gets its own Options, so
// any number of solves may run concurrently in different threads.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <limits>
#include <memory>

#include "qshape/solver/problem.hpp"
#include "qshape/solver/psd_direction.hpp"

namespace qshape::solver {

class KktBackend;
class StructureDescription;  // builder.hpp

// Which implementation of the per-iteration KKT solve (see kkt_backend.hpp) to use.
enum class BackendKind {
  automatic,     // by structure, see select_backend() in kkt_backend.hpp
  dense,         // Eigen, dense LDL' of the full KKT matrix in NT-scaled variables (small problems)
  sparse_ldl,    // SuiteSparse AMD + LDL' of the sparse quasi-definite KKT matrix
  schur,         // SDPA/CSDP-style reduced Schur complement with dense Cholesky
  diagonal_sum,  // PSD blocks with diagonal-sum (Toeplitz) constraints: the reduced Q-filter
                 // problem, one block, or several with band bounds (diagonal_sum_structure.hpp)
  custom,        // Options::custom_backend builds it (e.g. a structured Q-filter backend)
};

// How far the combined direction is followed: a fraction of the step to the boundary.
enum class StepFractionRule : std::uint8_t {
  // predictor_adaptive when some PSD block takes an HKM direction (hkm or hkm_dual), else fixed.
  automatic,
  fixed,  // Options::max_step_fraction
  // min(max_step_fraction, 0.9 + 0.09 alpha_affine), alpha_affine the predictor's step (SDPT3's
  // rule): after a short predictor step the iterate keeps farther from the boundary. The HKM
  // iterates of the Q-filter problems alternate long and short steps at a fixed 0.99 (14
  // iterations at n_k 16 where NT takes 9); with this rule they take 9.
  predictor_adaptive,
};

// Builds a backend for the (equilibrated) problem; used when backend == BackendKind::custom.
using KktBackendFactory =
    std::function<std::unique_ptr<KktBackend>(const ConicProblem& scaled_problem)>;

// Stopping tolerances, all relative to the data of the UNSCALED problem (see solve.hpp).
struct Tolerances {
  double gap_abs = 1e-8;        // |c'x - (-b'y - h'z)| <= gap_abs, or
  double gap_rel = 1e-8;        //   ... <= gap_rel * max(1, min(|pobj|, |dobj|))
  double feasibility = 1e-8;    // primal and dual residuals, relative (see solve.hpp)
  double infeasibility = 1e-8;  // residual of a normalised infeasibility certificate

  // Throws std::invalid_argument naming `<prefix>.<field>` unless all are finite and > 0.
  void validate(const char* prefix) const;
};

struct Options {
  int max_iterations = 200;  // >= 0; max_iterations reached -> almost_* or max_iterations
  Tolerances tolerances{};   // full accuracy: optimal / primal_infeasible / dual_infeasible
  // Reduced accuracy accepted at the iteration limit or on stagnation: the almost_* statuses.
  Tolerances reduced_tolerances{5e-5, 5e-5, 1e-4, 5e-5};

  // Ruiz equilibration of [A; G] (rows per cone block, columns per variable).
  bool equilibrate = true;
  int equilibration_iterations = 10;      // >= 0
  double equilibration_min_scale = 1e-4;  // clamp of each scaling factor, 0 < min <= 1
  double equilibration_max_scale = 1e4;   // 1 <= max

  // Static regularisation of the quasi-definite KKT matrix: +delta on the (x,x) diagonal and
  // -delta on the (y,y) and (z,z) diagonals, delta = static_regularization (absolute) +
  // static_regularization_proportional * max |diagonal of K|.
  double static_regularization = 1e-8;                  // >= 0
  double static_regularization_proportional = 4.9e-32;  // >= 0 (about eps^2)
  // Dynamic regularisation: on a pivot of the wrong sign or with |d| < dynamic_threshold the
  // backend enlarges the regularisation by dynamic_growth and refactors (at most
  // dynamic_max_retries times), then reports failure -> numerical_error.
  bool dynamic_regularization = true;
  double dynamic_threshold = 1e-13;  // > 0
  double dynamic_growth = 100.0;     // > 1
  int dynamic_max_retries = 8;       // >= 0

  // Iterative refinement of every KKT solve against the unregularised matrix.
  int refinement_max_steps = 10;       // >= 0
  double refinement_rel_tol = 1e-13;   // stop when ||residual|| <= rel_tol * (1 + ||rhs||)
  double refinement_stop_ratio = 5.0;  // stop when a step improves the residual less than this

  double max_step_fraction = 0.99;  // fraction of the step to the boundary, in (0, 1)
  StepFractionRule step_fraction_rule = StepFractionRule::automatic;
  // Search direction in the PSD blocks (psd_direction.hpp). hkm needs a backend that applies H
  // itself: sparse_ldl, diagonal_sum or custom (automatic picks among them); dense and schur
  // apply W^{-T} or H^{-1}, which HKM does not form, and automatic's dense fallback is off.
  // hkm_dual forms H^{-1} but not H: it needs the schur backend (automatic picks it) or a custom
  // one that offers KktBackend::solve_inverse_z_rows.
  // automatic (the default) resolves per problem (resolve_psd_direction, kkt_backend.hpp).
  PsdDirection psd_direction = PsdDirection::automatic;

  int verbosity = 0;                   // 0 silent, 1 one log line per iteration and a summary
  std::ostream* log_stream = nullptr;  // log destination; nullptr -> std::cerr (verbosity > 0)
  // With verbosity 1, the log starts once the solve has run this long (>= 0, seconds): its
  // header, the iterations from then on and the final report. A caller that wants progress on
  // long solves only sets about 1; 0 logs from the start.
  double log_delay_s = 0.0;

  double time_limit_s = std::numeric_limits<double>::infinity();  // > 0, wall clock
  // Refuse (std::invalid_argument) a problem whose estimated memory on its backend exceeds this
  // many bytes (memory_estimate.hpp); 0 (default) means this machine's memory.
  std::size_t memory_limit_bytes = 0;
  // Polled once per iteration; returning true stops the solve with status interrupted. Must be
  // safe to call from the solving thread.
  std::function<bool()> interrupt;

  BackendKind backend = BackendKind::automatic;
  KktBackendFactory custom_backend;  // required when backend == BackendKind::custom
  // What the caller knows of the problem's structure (BuiltProblem::structure of builder.hpp),
  // or null (default). With backend == automatic a description of kind "diagonal_sum" (or
  // "diagonal_sum_blocks") selects
  // BackendKind::diagonal_sum without detecting the structure again; automatic's dense fallback
  // stays. Other kinds are ignored.
  std::shared_ptr<const StructureDescription> known_structure;

  // Throws std::invalid_argument naming the offending field ("options.<field>").
  void validate() const;
};

}  // namespace qshape::solver
