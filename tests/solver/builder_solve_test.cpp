// Problems built with ProblemBuilder (builder.hpp) and solved, against independent references:
// the same problem written by hand in ConicProblem form, closed-form optima (an LP vertex, a
// min-norm point, the largest eigenvalue, the Lovasz theta of the 5-cycle) and CSDP on the
// SDPA export.
#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>

#include <catch2/catch.hpp>

#include "qfilter_csdp_support.hpp"
#include "qshape/solver/builder.hpp"
#include "qshape/solver/solve.hpp"
#include "solver_test_support.hpp"

using namespace qshape::solver;
using qshape::solver::testing::sparse;
using qshape::solver::testing::verify_solution;

namespace {

using Expr = LinearExpression;

void require_optimal(const ConicProblem& P, const SolveResult& r) {
  INFO(r.full_report());
  REQUIRE(r.status == SolverStatus::optimal);
  const auto v = verify_solution(P, r);
  CHECK(v.primal_residual < 1e-7);
  CHECK(v.dual_residual < 1e-7);
  CHECK(v.s_margin > -1e-8);
  CHECK(v.z_margin > -1e-8);
}

bool same(const SparseMatrix& a, const SparseMatrix& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() && Eigen::MatrixXd(a) == Eigen::MatrixXd(b);
}

// min -x1 - x2  s.t.  x1 + 2 x2 <= 4,  3 x1 + x2 <= 6,  x >= 0: x = (8/5, 6/5), value -14/5
// (both rows active), as in handmade_problems_test.cpp.
struct VertexLp {
  ProblemBuilder builder{"vertex lp"};
  VariableBlock x = builder.add_vector("x", 2);
  explicit VertexLp(bool maximise) {
    builder.add_less_equal(Expr(x[0]) + 2.0 * x[1], 4.0, "row1");
    builder.add_less_equal(3.0 * Expr(x[0]) + x[1], 6.0, "row2");
    builder.add_greater_equal(x[0], 0.0, "x0 >= 0");
    builder.add_greater_equal(x[1], 0.0, "x1 >= 0");
    if (maximise)
      builder.maximize(Expr::sum(x));
    else
      builder.minimize(-Expr::sum(x));
  }
};

}  // namespace

TEST_CASE("builder: LP equals the hand-written form and its vertex", "[builder][lp]") {
  const BuiltProblem built = VertexLp(false).builder.build();
  Eigen::MatrixXd G(4, 2);
  G << 1, 2, 3, 1, -1, 0, 0, -1;
  CHECK(built.problem.c == Vector::Constant(2, -1.0));
  CHECK(same(built.problem.G, sparse(G)));
  CHECK(built.problem.h == (Vector(4) << 4, 6, 0, 0).finished());
  CHECK(built.problem.A.rows() == 0);
  REQUIRE(built.problem.cones.size() == 1);
  CHECK(built.problem.cones[0].kind == ConeKind::nonnegative);
  CHECK(built.problem.cones[0].dim == 4);

  const SolveResult r = solve(built.problem);
  require_optimal(built.problem, r);
  CHECK(built.primal_objective(r) == Approx(-14.0 / 5.0).epsilon(1e-7));
  const Vector x = built.value(r, "x");
  CHECK(x(0) == Approx(1.6).epsilon(1e-6));
  CHECK(x(1) == Approx(1.2).epsilon(1e-6));
  // Multipliers of the active rows from c + G'z = 0 with z = 0 on the bounds:
  // z1 + 3 z2 = 1, 2 z1 + z2 = 1, i.e. (2/5, 1/5).
  CHECK(built.dual(r, "row1")(0) == Approx(0.4).epsilon(1e-6));
  CHECK(built.dual(r, "row2")(0) == Approx(0.2).epsilon(1e-6));
  CHECK(std::abs(built.dual(r, "x0 >= 0")(0)) < 1e-7);
}

TEST_CASE("builder: maximise reports the objective in the original sense", "[builder][lp]") {
  const BuiltProblem built = VertexLp(true).builder.build();
  CHECK(built.sense == ObjectiveSense::maximize);
  CHECK(built.problem.c == Vector::Constant(2, -1.0));  // minimised: -(x1 + x2)
  const SolveResult r = solve(built.problem);
  require_optimal(built.problem, r);
  CHECK(r.objective_primal == Approx(-14.0 / 5.0).epsilon(1e-7));
  CHECK(built.primal_objective(r) == Approx(14.0 / 5.0).epsilon(1e-7));
  CHECK(built.dual_objective(r) == Approx(14.0 / 5.0).epsilon(1e-7));

  // A constant in a maximised objective goes to objective_offset, negated, and comes back.
  ProblemBuilder b;
  const VariableBlock t = b.add_scalar("t");
  b.add_less_equal(t[0], 2.0, "cap");
  b.maximize(3.0 * Expr(t[0]) + Expr(5.0));
  const BuiltProblem p = b.build();
  CHECK(p.problem.objective_offset == -5.0);
  const SolveResult rt = solve(p.problem);
  require_optimal(p.problem, rt);
  CHECK(p.primal_objective(rt) == Approx(11.0).epsilon(1e-7));
}

// min x1 + 2 x2 + 3 x3 s.t. x1 + x2 + x3 = 1, x >= 0: value 1 at e1; the equality's multiplier
// is y = -1 (c + A'y + G'z = 0 with z1 = 0).
TEST_CASE("builder: LP with an equality and its multiplier", "[builder][lp]") {
  ProblemBuilder b("simplex");
  const VariableBlock x = b.add_vector("x", 3);
  const ConstraintId sum = b.add_equality(Expr::sum(x), 1.0, "sum");
  for (Index i = 0; i < 3; ++i) b.add_greater_equal(x[i], 0.0);
  b.minimize(Expr::weighted_sum(x, Vector::LinSpaced(3, 1, 3)));
  const BuiltProblem built = b.build();
  CHECK(Eigen::MatrixXd(built.problem.A) == Eigen::MatrixXd::Ones(1, 3));
  CHECK(built.problem.b == Vector::Ones(1));
  CHECK(Eigen::MatrixXd(built.problem.G) == -Eigen::MatrixXd::Identity(3, 3));
  const SolveResult r = solve(built.problem);
  require_optimal(built.problem, r);
  CHECK(built.primal_objective(r) == Approx(1.0).epsilon(1e-7));
  CHECK(built.dual(r, sum)(0) == Approx(-1.0).epsilon(1e-6));
  CHECK((built.value(r, x) - Vector::Unit(3, 0)).norm() < 1e-6);
}

// min ||x - x0|| s.t. a'x = beta: x* = x0 + (beta - a'x0) a / ||a||^2, value
// |beta - a'x0| / ||a||. As min t s.t. ||x - x0|| <= t, a'x = beta.
TEST_CASE("builder: min-norm SOCP against its closed form", "[builder][socp]") {
  const Vector a = (Vector(4) << 1.0, -2.0, 0.5, 3.0).finished();
  const Vector x0 = (Vector(4) << 0.3, 0.1, -1.0, 0.2).finished();
  const double beta = 2.5;
  ProblemBuilder b("min norm");
  const VariableBlock x = b.add_vector("x", 4);
  const VariableBlock t = b.add_scalar("t");
  std::vector<Expr> shifted;
  for (Index i = 0; i < 4; ++i) shifted.push_back(Expr(x[i]) - Expr(x0(i)));
  b.add_second_order_cone(t[0], shifted, "norm");
  b.add_equality(Expr::weighted_sum(x, a), beta, "plane");
  b.minimize(t[0]);
  const BuiltProblem built = b.build();
  REQUIRE(built.problem.cones.size() == 1);
  CHECK(built.problem.cones[0].kind == ConeKind::second_order);
  CHECK(built.problem.cones[0].dim == 5);
  CHECK(built.problem.h.tail(4) == -x0);

  const SolveResult r = solve(built.problem);
  require_optimal(built.problem, r);
  const double residual = beta - a.dot(x0);
  CHECK(built.primal_objective(r) == Approx(std::abs(residual) / a.norm()).epsilon(1e-7));
  const Vector expected = x0 + residual / a.squaredNorm() * a;
  CHECK((built.value(r, x) - expected).norm() < 1e-6);
}

// lambda_max(A) = min t s.t. t I - A >= 0; the LMI's dual is v v' for the top eigenvector v.
TEST_CASE("builder: largest eigenvalue as an SDP", "[builder][sdp]") {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd M(5, 5);
  for (Index i = 0; i < 25; ++i) M.data()[i] = normal(rng);
  const Eigen::MatrixXd A = 0.5 * (M + M.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(A);

  ProblemBuilder b("lambda max");
  const VariableBlock t = b.add_scalar("t");
  b.add_lmi(-A, {{t[0], Eigen::MatrixXd::Identity(5, 5)}}, "tI - A");
  b.minimize(t[0]);
  const BuiltProblem built = b.build();
  const SolveResult r = solve(built.problem);
  require_optimal(built.problem, r);
  CHECK(built.primal_objective(r) == Approx(eig.eigenvalues()(4)).epsilon(1e-7));
  const Vector v = eig.eigenvectors().col(4);
  CHECK((built.lmi_dual(r, "tI - A") - v * v.transpose()).norm() < 1e-5);
}

// theta(C5) = max <J, X> s.t. trace X = 1, X_ij = 0 on the edges, X >= 0; equals sqrt(5).
TEST_CASE("builder: Lovasz theta of the 5-cycle", "[builder][sdp]") {
  ProblemBuilder b("theta C5");
  const VariableBlock X = b.add_symmetric_matrix("X", 5);
  Expr trace, total;
  for (Index i = 0; i < 5; ++i) {
    trace.add(X.entry(i, i));
    for (Index j = 0; j < 5; ++j) total.add(X.entry(i, j));
  }
  b.add_equality(trace, 1.0, "trace");
  for (Index i = 0; i < 5; ++i)
    b.add_equality(X.entry(i, (i + 1) % 5), 0.0, "edge " + std::to_string(i));
  b.maximize(total);
  const BuiltProblem built = b.build();
  const SolveResult r = solve(built.problem);
  require_optimal(built.problem, r);
  CHECK(built.primal_objective(r) == Approx(std::sqrt(5.0)).epsilon(1e-7));
  const Eigen::MatrixXd Xv = built.matrix_value(r, X);
  CHECK(Xv.trace() == Approx(1.0).epsilon(1e-7));
  CHECK(std::abs(Xv(1, 0)) < 1e-7);
  CHECK(Xv.sum() == Approx(std::sqrt(5.0)).epsilon(1e-7));
  CHECK(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Xv).eigenvalues()(0) > -1e-8);
}

// A random SDP with a dense LMI, a sparse LMI and a bound, strictly feasible both ways (F0 > 0;
// c_i = <F_i, Z0> for Z0 > 0 makes the dual strictly feasible), against CSDP on the SDPA export.
TEST_CASE("builder: random SDP against CSDP", "[builder][sdp][csdp]") {
  if (!qshape::testing::find_csdp()) {
    WARN("skipped: csdp not installed");
    return;
  }
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  auto random_symmetric = [&](Index n) {
    Eigen::MatrixXd M(n, n);
    for (Index i = 0; i < n * n; ++i) M.data()[i] = normal(rng);
    return Eigen::MatrixXd(0.5 * (M + M.transpose()));
  };
  ProblemBuilder b("random sdp");
  const VariableBlock x = b.add_vector("x", 3);
  std::vector<ProblemBuilder::DenseLmiTerm> dense_terms;
  std::vector<ProblemBuilder::SparseLmiTerm> sparse_terms;
  Vector c = Vector::Zero(3);
  const Eigen::MatrixXd Z1 = Eigen::MatrixXd::Identity(4, 4),
                        Z2 = 2.0 * Eigen::MatrixXd::Identity(3, 3);
  for (Index i = 0; i < 3; ++i) {
    dense_terms.push_back({x[i], random_symmetric(4)});
    Eigen::MatrixXd S = random_symmetric(3);
    S(0, 2) = S(2, 0) = 0.0;  // a real zero pattern
    sparse_terms.push_back({x[i], sparse(S)});
    c(i) = (dense_terms.back().matrix * Z1).trace() + (S * Z2).trace();
  }
  c(0) -= 1.0;  // c + G'z = 0 with the bound's multiplier z = 1 > 0
  b.add_lmi(Eigen::MatrixXd::Identity(4, 4), dense_terms, "dense");
  b.add_lmi(sparse(Eigen::MatrixXd::Identity(3, 3)), sparse_terms, "sparse");
  b.add_less_equal(x[0], 0.5, "bound");
  b.minimize(Expr::weighted_sum(x, c));
  const BuiltProblem built = b.build();

  const SolveResult r = solve(built.problem);
  require_optimal(built.problem, r);
  const auto reference = qshape::testing::run_csdp(built.problem);
  INFO("csdp return code " << reference.return_code << "\n" << reference.log);
  REQUIRE(reference.outcome == qshape::testing::CsdpOutcome::solved);
  const double csdp_objective = c.dot(reference.x);
  CHECK(built.primal_objective(r) == Approx(csdp_objective).epsilon(1e-7).margin(1e-8));
  // CSDP stops at a relative gap near 1e-8, where x is known to about its square root.
  CHECK((built.value(r, x) - reference.x).norm() < 1e-4 * (1.0 + reference.x.norm()));
}
