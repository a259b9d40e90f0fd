#pragma once
// The state and the steps of the homogeneous interior-point method (internal): the class behind
// run_homogeneous_ipm (homogeneous_ipm.hpp). Its iteration is in homogeneous_ipm.cpp, the end of
// a solve (polish, status, result, iteration log) in homogeneous_ipm_finish.cpp.
#include <chrono>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cones/cone_set.hpp"
#include "engine/convergence.hpp"
#include "engine/equilibration.hpp"
#include "engine/feasibility_polish.hpp"
#include "engine/kkt_solver.hpp"
#include "engine/prepared_problem.hpp"
#include "qshape/solver/cone_scaling.hpp"
#include "qshape/solver/kkt_backend.hpp"
#include "qshape/solver/settings.hpp"
#include "qshape/solver/solution.hpp"

namespace qshape::solver::detail {

// A search direction, with the scaled parts W^{-T} ds and W dz the Mehrotra term needs.
struct Direction {
  Vector dx, dy, dz, ds;
  double dtau = 0.0, dkappa = 0.0;
  Vector ds_scaled, dz_scaled;
};

// What solve_direction computes: everything, or all but dx and ds (the predictor: its dx enters
// only through c'dx in dtau, and its step and second-order term use W dz and -lambda - W dz).
enum class DirectionParts { all, without_x };

// Residuals of the embedding at the current iterate (equilibrated data).
struct Residuals {
  Vector rx, ry, rz;
  double rtau = 0.0;
};

class HomogeneousIpm {
 public:
  HomogeneousIpm(PreparedProblem& prepared, const Options& options,
                 std::chrono::steady_clock::time_point start)
      : problem_(prepared.problem()),
        options_(options),
        start_(start),
        equilibration_(prepared.equilibration),
        scaled_(prepared.scaled),
        direction_(prepared.direction),
        cones_(scaled_.cones, direction_),
        scaling_(scaled_.cones),
        lambda_(Vector::Zero(scaled_.num_cone_rows())),
        backend_(prepared.backend.get()) {
    kkt_.emplace(scaled_, *backend_, options_, direction_);
  }

  SolveResult run();

 private:
  bool initial_point();
  void compute_residuals();
  double complementarity() const;  // mu
  Metrics evaluate_unscaled() const;
  bool update_scaling();
  bool factor();
  void solve_constant_column();
  void form_h_inverse_rz();
  Vector complementarity_term(const Vector& ds_rhs) const;
  void solve_direction(double eta, const Vector& w_lambda_div, double dkappa_rhs,
                       DirectionParts parts, Direction& d);
  void scale_direction(Direction& d) const;
  double max_step(const Direction& d) const;
  double max_step_scaled(const Direction& d) const;
  double limit_by_tau_kappa(const Direction& d, double alpha) const;
  void take_step(const Direction& d, double alpha);
  // Fills sigma and the predictor's step length alpha_affine.
  bool predictor_corrector(double mu, Direction& combined, double& sigma, double& alpha_affine);
  double step_fraction(double alpha_affine) const;
  bool switch_to_dense_backend(int iteration);
  std::optional<SolverStatus> stop_request(int iteration, std::string& message) const;
  void record(int iteration, const Metrics& m, double mu);
  // Whether to log now: verbosity 1 and log_delay_s passed (the header is printed once, then).
  bool logging();
  void log_header() const;
  void log_iteration(const IterationRecord& r) const;
  PolishContext polish_context() const;
  bool confirm_optimal(const Metrics& metrics);
  SolverStatus polish(SolverStatus status, Metrics& metrics, std::string& message);
  SolveResult finish(SolverStatus status, const std::string& message, int iterations,
                     Metrics metrics);
  std::ostream& log() const { return options_.log_stream ? *options_.log_stream : std::cerr; }

  const ConicProblem& problem_;
  const Options& options_;
  std::chrono::steady_clock::time_point start_;
  const Equilibration& equilibration_;
  const ConicProblem& scaled_;
  PsdDirection direction_;  // resolved (PreparedProblem::direction)
  ConeSet cones_;
  ConeScaling scaling_;
  Vector lambda_;        // W z = W^{-T} s of the NT cones (the other PSD blocks' segments unused)
  KktBackend* backend_;  // the prepared backend, or fallback_ after a switch to dense
  std::unique_ptr<KktBackend> fallback_;
  std::optional<KktSolver> kkt_;
  Iterate it_;
  Residuals res_;
  KktVector constant_;          // K0^{-1} (-c, b, h) for the current factorisation; x may be empty
  double constant_c_dx_ = 0.0;  // c' constant_.x
  Vector h_inverse_rz_;         // H^{-1} res_.rz (form_h_inverse_rz; hkm_dual only)
  std::vector<IterationRecord> history_;
  int last_refinement_steps_ = 0;
  // The iterate with the smallest max(primal residual, dual residual, relative gap), returned
  // instead of the last one when the solve ends without meeting the full tolerances.
  Iterate best_;
  Metrics best_metrics_;
  double best_merit_ = std::numeric_limits<double>::infinity();
  // The feasibility polish of it_, when it was computed for the stopping test.
  std::optional<PolishedPoint> polished_;
  std::string backend_switch_;  // why the KKT solves moved to the dense backend, if they did
  SolveTimings timings_;
  bool log_started_ = false;
};

}  // namespace qshape::solver::detail
