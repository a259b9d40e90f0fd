// Hand-made LP, SOCP, SDP and mixed problems with analytic optima, each with an infeasible and
// an unbounded twin whose certificates are checked independently.
#include <cmath>

#include <Eigen/Eigenvalues>

#include <catch2/catch.hpp>

#include "qshape/solver/solve.hpp"
#include "solver_test_support.hpp"

using namespace qshape::solver;
using namespace qshape::solver::testing;

namespace {

// SolveResult::timings: non-overlapping parts of [start, end] of the call, so they are
// non-negative, add up to at most solve_time_s, and with other_s to exactly it; an iteration
// factors and solves at least once.
void check_timings(const SolveResult& r) {
  const SolveTimings& t = r.timings;
  const double phases[] = {t.setup_s,       t.residuals_s, t.factor_s, t.kkt_solve_s,
                           t.step_length_s, t.scaling_s,   t.finish_s};
  double sum = 0.0;
  for (double phase : phases) {
    CHECK(phase >= 0.0);
    sum += phase;
  }
  CHECK(t.other_s >= 0.0);
  CHECK(sum <= r.solve_time_s + 1e-9);
  CHECK(std::abs(sum + t.other_s - r.solve_time_s) <= 1e-9);
  if (r.iterations >= 1) {
    CHECK(t.factor_s > 0.0);
    CHECK(t.kkt_solve_s > 0.0);
  }
  CHECK_THAT(r.full_report(), Catch::Contains("time: setup"));
}

void require_optimal(const ConicProblem& P, const SolveResult& r, double expected) {
  INFO(r.full_report());
  check_timings(r);
  REQUIRE(r.status == SolverStatus::optimal);
  const Verification v = verify_solution(P, r);
  CHECK(v.primal_residual < 1e-7);
  CHECK(v.dual_residual < 1e-7);
  CHECK(v.s_margin > -1e-8);
  CHECK(v.z_margin > -1e-8);
  CHECK(std::abs(v.gap) < 1e-7 * (1.0 + std::abs(expected)));
  CHECK(r.objective_primal == Approx(expected).epsilon(1e-7).margin(1e-7));
  CHECK(r.objective_dual == Approx(expected).epsilon(1e-7).margin(1e-7));
  for (double e : r.dimacs_errors) CHECK(std::abs(e) < 1e-7);
}

void require_primal_infeasible(const ConicProblem& P, const SolveResult& r) {
  INFO(r.full_report());
  check_timings(r);
  REQUIRE(r.status == SolverStatus::primal_infeasible);
  const CertificateCheck c = check_primal_infeasibility(P, r);
  CHECK(c.normalisation == Approx(-1.0).epsilon(1e-9));
  CHECK(c.residual < 1e-7);
  CHECK(c.margin > -1e-9);
}

void require_dual_infeasible(const ConicProblem& P, const SolveResult& r) {
  INFO(r.full_report());
  check_timings(r);
  REQUIRE(r.status == SolverStatus::dual_infeasible);
  const CertificateCheck c = check_dual_infeasibility(P, r);
  CHECK(c.normalisation == Approx(-1.0).epsilon(1e-9));
  CHECK(c.residual < 1e-7);
  CHECK(c.margin > -1e-7);
}

ConicProblem make(const Vector& c, const Eigen::MatrixXd& A, const Vector& b,
                  const Eigen::MatrixXd& G, const Vector& h, std::vector<ConeSpec> cones) {
  ConicProblem P;
  P.c = c;
  P.A = sparse(A);
  P.b = b;
  P.G = sparse(G);
  P.h = h;
  P.cones = std::move(cones);
  return P;
}

const std::vector<BackendKind> kBackends = {BackendKind::dense, BackendKind::sparse_ldl};

}  // namespace

// min -x1 - x2  s.t.  x1 + 2 x2 <= 4,  3 x1 + x2 <= 6,  x >= 0.  Both rows active:
// x = (8/5, 6/5), value -14/5.
TEST_CASE("LP with two active inequalities", "[solve][lp]") {
  Eigen::MatrixXd G(4, 2);
  G << 1, 2, 3, 1, -1, 0, 0, -1;
  const ConicProblem P = make(Vector::Constant(2, -1.0), Eigen::MatrixXd(0, 2), Vector(0), G,
                              (Vector(4) << 4, 6, 0, 0).finished(), {{ConeKind::nonnegative, 4}});
  for (BackendKind backend : kBackends) {
    Options options;
    options.backend = backend;
    const SolveResult r = solve(P, options);
    require_optimal(P, r, -14.0 / 5.0);
    CHECK(r.x(0) == Approx(1.6).epsilon(1e-6));
    CHECK(r.x(1) == Approx(1.2).epsilon(1e-6));
  }
}

// min x1 + 2 x2 + 3 x3 s.t. x1 + x2 + x3 = 1, x >= 0: value 1 at e1. Twins: sum = -1
// (infeasible), and min -x1 s.t. x1 - x2 = 0, x >= 0 (unbounded).
TEST_CASE("LP on the simplex and its twins", "[solve][lp]") {
  const Eigen::MatrixXd A = Eigen::MatrixXd::Ones(1, 3);
  const Eigen::MatrixXd G = -Eigen::MatrixXd::Identity(3, 3);
  const std::vector<ConeSpec> cones{{ConeKind::nonnegative, 3}};
  const ConicProblem P =
      make(Vector::LinSpaced(3, 1, 3), A, Vector::Ones(1), G, Vector::Zero(3), cones);
  const ConicProblem infeasible =
      make(Vector::LinSpaced(3, 1, 3), A, -Vector::Ones(1), G, Vector::Zero(3), cones);
  Eigen::MatrixXd A2(1, 2);
  A2 << 1, -1;
  const ConicProblem unbounded =
      make((Vector(2) << -1, 0).finished(), A2, Vector::Zero(1), -Eigen::MatrixXd::Identity(2, 2),
           Vector::Zero(2), {{ConeKind::nonnegative, 2}});
  for (BackendKind backend : kBackends) {
    Options options;
    options.backend = backend;
    require_optimal(P, solve(P, options), 1.0);
    require_primal_infeasible(infeasible, solve(infeasible, options));
    require_dual_infeasible(unbounded, solve(unbounded, options));
  }
}

// min c'x s.t. ||x|| <= 1 (s = (1, x) in Q^4): x = -c/||c||, value -||c|| = -3.
// Twins: x1 = 2 as well (infeasible); min -x1 s.t. (x1, x2) in Q^2 (unbounded).
TEST_CASE("SOCP over the unit ball and its twins", "[solve][socp]") {
  const Vector c = (Vector(3) << 1, -2, 2).finished();
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(4, 3);
  G.bottomRows(3) = -Eigen::MatrixXd::Identity(3, 3);
  const Vector h = (Vector(4) << 1, 0, 0, 0).finished();
  const std::vector<ConeSpec> ball{{ConeKind::second_order, 4}};
  const ConicProblem P = make(c, Eigen::MatrixXd(0, 3), Vector(0), G, h, ball);
  const ConicProblem infeasible =
      make(c, (Eigen::MatrixXd(1, 3) << 1, 0, 0).finished(), Vector::Constant(1, 2.0), G, h, ball);
  const ConicProblem unbounded =
      make((Vector(2) << -1, 0).finished(), Eigen::MatrixXd(0, 2), Vector(0),
           -Eigen::MatrixXd::Identity(2, 2), Vector::Zero(2), {{ConeKind::second_order, 2}});
  for (BackendKind backend : kBackends) {
    Options options;
    options.backend = backend;
    const SolveResult r = solve(P, options);
    require_optimal(P, r, -3.0);
    CHECK((r.x + c / 3.0).norm() < 1e-6);
    require_primal_infeasible(infeasible, solve(infeasible, options));
    require_dual_infeasible(unbounded, solve(unbounded, options));
  }
}

// min <C, X> s.t. trace X = 1, X >= 0 (x = svec X, s = x): value lambda_min(C) = 1 for
// C = [2 1; 1 2]. Twins: trace X = -1 (infeasible); min X11 - X22 with no constraint (unbounded).
TEST_CASE("SDP over the spectraplex and its twins", "[solve][sdp]") {
  const double r2 = std::sqrt(2.0);
  const Vector c = (Vector(3) << 2, r2, 2).finished();
  const Eigen::MatrixXd A = (Eigen::MatrixXd(1, 3) << 1, 0, 1).finished();
  const Eigen::MatrixXd G = -Eigen::MatrixXd::Identity(3, 3);
  const std::vector<ConeSpec> cone{{ConeKind::psd, 2}};
  const ConicProblem P = make(c, A, Vector::Ones(1), G, Vector::Zero(3), cone);
  const ConicProblem infeasible = make(c, A, -Vector::Ones(1), G, Vector::Zero(3), cone);
  const ConicProblem unbounded = make((Vector(3) << 1, 0, -1).finished(), Eigen::MatrixXd(0, 3),
                                      Vector(0), G, Vector::Zero(3), cone);
  for (BackendKind backend : kBackends) {
    Options options;
    options.backend = backend;
    const SolveResult r = solve(P, options);
    require_optimal(P, r, 1.0);
    // X = v v' with v the eigenvector (1, -1)/sqrt(2): svec X = (1/2, -sqrt(2)/2, 1/2).
    CHECK((r.x - Vector((Vector(3) << 0.5, -r2 / 2, 0.5).finished())).norm() < 1e-6);
    require_primal_infeasible(infeasible, solve(infeasible, options));
    require_dual_infeasible(unbounded, solve(unbounded, options));
  }
}

// The SDPA form: max t s.t. C - t I >= 0, i.e. min -t with h = svec C, G = svec I: value
// -lambda_min(C), checked against Eigen's eigenvalue solver.
TEST_CASE("SDP in SDPA form gives the smallest eigenvalue", "[solve][sdp]") {
  Eigen::MatrixXd C(3, 3);
  C << 4, 1, 0, 1, 3, 1, 0, 1, 2;
  const double lambda_min = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(C).eigenvalues()(0);
  const ConicProblem P = make(-Vector::Ones(1), Eigen::MatrixXd(0, 1), Vector(0),
                              svec(Eigen::MatrixXd::Identity(3, 3)), svec(C), {{ConeKind::psd, 3}});
  for (BackendKind backend : kBackends) {
    Options options;
    options.backend = backend;
    require_optimal(P, solve(P, options), -lambda_min);
  }
}

// Variables (x1, x2, x3): min x3 s.t. x3 = x1 + x2, ||(x1, x2)|| <= 1, x1 >= -1/2 and
// [1 x1; x1 1] >= 0. The orthant row is active: x1 = -1/2, x2 = -sqrt(3)/2.
// Twins: x1 >= 2 instead (infeasible); without the ball (unbounded in x2).
TEST_CASE("Mixed orthant, SOC and PSD problem and its twins", "[solve][mixed]") {
  const double r2 = std::sqrt(2.0);
  const Vector c = (Vector(3) << 0, 0, 1).finished();
  const Eigen::MatrixXd A = (Eigen::MatrixXd(1, 3) << 1, 1, -1).finished();
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(7, 3);
  G(0, 0) = -1;  // orthant: x1 + 1/2 >= 0
  G(2, 0) = -1;  // SOC rows 1..3: (1, x1, x2)
  G(3, 1) = -1;
  G(5, 0) = -r2;  // PSD rows 4..6: svec [1 x1; x1 1]
  Vector h(7);
  h << 0.5, 1, 0, 0, 1, 0, 1;
  const std::vector<ConeSpec> cones{
      {ConeKind::nonnegative, 1}, {ConeKind::second_order, 3}, {ConeKind::psd, 2}};
  const ConicProblem P = make(c, A, Vector::Zero(1), G, h, cones);
  Vector h_infeasible = h;
  h_infeasible(0) = -2.0;
  const ConicProblem infeasible = make(c, A, Vector::Zero(1), G, h_infeasible, cones);
  Eigen::MatrixXd G_unbounded(4, 3);
  G_unbounded << G.row(0), G.row(4), G.row(5), G.row(6);
  const ConicProblem unbounded =
      make(c, A, Vector::Zero(1), G_unbounded, (Vector(4) << 0.5, 1, 0, 1).finished(),
           {{ConeKind::nonnegative, 1}, {ConeKind::psd, 2}});
  for (BackendKind backend : kBackends) {
    Options options;
    options.backend = backend;
    const SolveResult r = solve(P, options);
    require_optimal(P, r, -0.5 - std::sqrt(0.75));
    CHECK(r.x(0) == Approx(-0.5).epsilon(1e-6));
    require_primal_infeasible(infeasible, solve(infeasible, options));
    require_dual_infeasible(unbounded, solve(unbounded, options));
  }
}
