#pragma once
// Result of one call to solve().
#include <array>
#include <string>
#include <vector>

#include "qshape/solver/problem.hpp"
#include "qshape/solver/psd_direction.hpp"
#include "qshape/solver/status.hpp"

namespace qshape::solver {

// One line of the iteration log, for the UNSCALED problem at the iterate (x, y, z, s) / tau.
struct IterationRecord {
  int iteration = 0;
  double primal_objective = 0.0;  // c'x/tau + objective_offset
  double dual_objective = 0.0;    // (-b'y - h'z)/tau + objective_offset
  double gap = 0.0;               // primal_objective - dual_objective
  double primal_residual = 0.0;   // relative, as in the stopping test (see solve.hpp)
  double dual_residual = 0.0;     // relative, as in the stopping test
  double tau = 0.0;
  double kappa = 0.0;
  double kappa_over_tau = 0.0;
  double mu = 0.0;              // (s'z + tau kappa) / (degree of K + 1), equilibrated problem
  double sigma = 0.0;           // centring parameter of the step taken at this iteration
  double step = 0.0;            // step length taken at this iteration
  double regularization = 0.0;  // static regularisation used by the factorisation
  int refinement_steps = 0;     // iterative-refinement steps of the last KKT solve
  double kkt_residual = 0.0;    // its relative residual ||r - K0 d||_inf / (1 + ||r||_inf)
};

// Wall-clock seconds of the phases of one solve, in the manner of Clarabel's timers: where the
// time of solve_time_s goes. The phases do not overlap; other_s is the rest (Jordan products,
// the complementarity terms, scaled directions, the iteration log).
struct SolveTimings {
  double setup_s = 0.0;        // validation, equilibration, backend analysis, initial point
  double residuals_s = 0.0;    // residuals, unscaled metrics and the stopping tests
  double factor_s = 0.0;       // KKT factorisations (with a fallback's refactorisation)
  double kkt_solve_s = 0.0;    // KKT solves with their iterative refinement
  double step_length_s = 0.0;  // steps to the cone boundaries
  double scaling_s = 0.0;      // the steps taken and the NT scalings at the new iterates
  double finish_s = 0.0;       // feasibility polish, unscaling, DIMACS errors
  double other_s = 0.0;        // solve_time_s minus the phases above

  // One line: every phase in milliseconds.
  std::string report() const;
};

struct SolveResult {
  SolverStatus status = SolverStatus::numerical_error;
  // optimal / almost_optimal / max_iterations / numerical_error / interrupted: the returned
  //   iterate (x, y, z, s)/tau of the unscaled problem after the final feasibility polish
  //   (solve.hpp); when x was projected, s = h - G x. "optimal" needs the cone violation of x,
  //   -lambda_min(h - G x) / max(1, ||h||), within the feasibility tolerance; message reports a
  //   negative smallest eigenvalue of h - G x.
  // primal_infeasible (and almost_): x and s are zero vectors and (y, z) is the certificate,
  //   normalised to b'y + h'z = -1.
  // dual_infeasible (and almost_): y and z are zero vectors, x is the certificate normalised to
  //   c'x = -1 and s = -G x.
  Vector x, y, z, s;
  // Objectives (including problem.objective_offset) of the last iterate divided by tau; NaN
  // for the infeasible statuses.
  double objective_primal = 0.0;  // c'x + offset
  double objective_dual = 0.0;    // -b'y - h'z + offset
  int iterations = 0;
  double solve_time_s = 0.0;  // wall clock of the whole call
  SolveTimings timings;       // solve_time_s by phase
  // Mittelmann's six DIMACS errors for this form (see dimacs.hpp), of (x, y, z, s) above;
  // NaN for the infeasible statuses.
  std::array<double, 6> dimacs_errors{};
  std::vector<IterationRecord> history;
  std::string backend;  // KktBackend::name() of the backend used
  // The PSD search direction taken (Options::psd_direction resolved; never automatic).
  PsdDirection psd_direction = PsdDirection::nesterov_todd;
  std::string message;  // why it stopped, in words

  // One line: status, objectives, iterations, time, max DIMACS error, backend (direction).
  std::string brief_report() const;
  // Several lines: the brief report plus every DIMACS error, the time by phase and the message.
  std::string full_report() const;
};

}  // namespace qshape::solver
