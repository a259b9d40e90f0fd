// ProblemBuilder's bad input: each case throws std::invalid_argument naming the constraint or
// variable block and the field.
#include <limits>

#include <catch2/catch.hpp>

#include "qshape/solver/builder.hpp"
#include "solver_test_support.hpp"

using namespace qshape::solver;
using Catch::Contains;
using qshape::solver::testing::sparse;

namespace {
using Expr = LinearExpression;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

TEST_CASE("builder errors: variable blocks", "[builder][errors]") {
  ProblemBuilder b;
  const VariableBlock x = b.add_vector("x", 2);
  CHECK_THROWS_WITH(b.add_scalar("x"), Contains("variable block \"x\": duplicate name"));
  CHECK_THROWS_WITH(b.add_vector("", 2), Contains("variable block: name must not be empty"));
  CHECK_THROWS_WITH(b.add_vector("y", 0), Contains("variable block \"y\": size must be >= 1"));
  CHECK_THROWS_WITH(b.add_symmetric_matrix("Z", 0), Contains("\"Z\": matrix order must be >= 1"));
  CHECK_THROWS_WITH(x[2], Contains("variable block \"x\": index 2 out of range"));
  CHECK_THROWS_WITH(x.entry(0, 0), Contains("variable block \"x\": is not a matrix block"));
  const VariableBlock X = b.add_symmetric_matrix("X", 2);
  CHECK_THROWS_WITH(X.entry(2, 0), Contains("variable block \"X\": entry (2, 0) out of range"));
  CHECK_THROWS_WITH(Expr::weighted_sum(x, Vector::Ones(3)),
                    Contains("variable block \"x\": 3 coefficients for a block of size 2"));
  // A PSD matrix variable's cone is a constraint under the block's name.
  b.add_equality(x[0], 1.0, "c");
  CHECK_THROWS_WITH(b.add_symmetric_matrix("c", 2), Contains("constraint \"c\": duplicate name"));
  BuilderOptions options;
  options.symmetry_tolerance = -1.0;
  CHECK_THROWS_WITH(ProblemBuilder("p", options), Contains("BuilderOptions.symmetry_tolerance"));
  CHECK_THROWS_WITH(ProblemBuilder().build(), Contains("build: the problem has no variables"));
}

TEST_CASE("builder errors: affine constraints", "[builder][errors]") {
  ProblemBuilder b;
  const VariableBlock x = b.add_vector("x", 2);
  b.add_less_equal(x[0], 1.0, "first");
  CHECK_THROWS_WITH(b.add_less_equal(x[1], 1.0, "first"),
                    Contains("constraint \"first\": duplicate name"));
  CHECK_THROWS_WITH(b.add_equality(x[0], kNaN, "eq"), Contains("constraint \"eq\": rhs is NaN"));
  CHECK_THROWS_WITH(b.add_greater_equal(x[0], kInf), Contains("constraint #1: rhs is NaN or Inf"));
  CHECK_THROWS_WITH(b.add_less_equal(Expr().add_term(x[1], kNaN), 0.0, "le"),
                    Contains("constraint \"le\": lhs: coefficient of x[1] is NaN"));
  CHECK_THROWS_WITH(b.add_less_equal(Expr(x[1]) + Expr(kInf), 0.0, "le"),
                    Contains("constraint \"le\": lhs: constant is NaN or Inf"));
  CHECK_THROWS_WITH(b.add_second_order_cone(x[0], {x[1], Expr(Variable{})}, "soc"),
                    Contains("constraint \"soc\": entries[1]: unknown variable handle"));
  ProblemBuilder other;
  const VariableBlock y = other.add_vector("y", 2);
  CHECK_THROWS_WITH(Expr(y[0]) + Expr(x[1]),
                    Contains("LinearExpression: combines variables of two different"));
  CHECK_THROWS_WITH(b.add_second_order_cone(y[0], {}, "soc"),
                    Contains("constraint \"soc\": bound: variable of another ProblemBuilder"));
  CHECK_THROWS_WITH(b.minimize(y[1]), Contains("objective: variable of another ProblemBuilder"));
  CHECK_THROWS_WITH(b.maximize(Expr(kNaN)), Contains("objective: constant is NaN or Inf"));
  // Failed additions leave nothing behind: 1 row.
  CHECK(b.build().problem.num_cone_rows() == 1);
}

TEST_CASE("builder errors: LMIs", "[builder][errors]") {
  ProblemBuilder b;
  const VariableBlock x = b.add_vector("x", 2);
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(3, 3);
  Eigen::MatrixXd skew = I;
  skew(0, 1) = 1e-3;
  CHECK_THROWS_WITH(b.add_lmi(Eigen::MatrixXd::Identity(3, 2), {}, "lmi"),
                    Contains("constraint \"lmi\": F0: must be square and non-empty, is 3x2"));
  CHECK_THROWS_WITH(b.add_lmi(I, {{x[0], I}, {x[1], Eigen::MatrixXd::Identity(2, 2)}}, "lmi"),
                    Contains("constraint \"lmi\": terms[1].matrix: is 2x2 but F0 is 3x3"));
  CHECK_THROWS_WITH(b.add_lmi(I, {{x[0], skew}}, "lmi"),
                    Contains("constraint \"lmi\": terms[0].matrix: not symmetric"));
  CHECK_THROWS_WITH(b.add_lmi(sparse(skew), {}, "lmi"),
                    Contains("constraint \"lmi\": F0: not symmetric"));
  Eigen::MatrixXd bad = I;
  bad(2, 2) = kNaN;
  CHECK_THROWS_WITH(b.add_lmi(I, {{x[0], bad}}, "lmi"),
                    Contains("constraint \"lmi\": terms[0].matrix: NaN or Inf entry"));
  CHECK_THROWS_WITH(b.add_lmi(sparse(I), {{x[1], sparse(bad)}}),
                    Contains("constraint #0: terms[0].matrix: NaN or Inf entry"));
  CHECK_THROWS_WITH(b.add_lmi(I, {{Variable{}, I}}, "lmi"),
                    Contains("constraint \"lmi\": terms[0].variable: unknown variable handle"));
  ProblemBuilder other;
  const VariableBlock y = other.add_scalar("y");
  CHECK_THROWS_WITH(b.add_lmi(sparse(I), {{y[0], sparse(I)}}, "lmi"),
                    Contains("\"lmi\": terms[0].variable: variable of another ProblemBuilder"));
  // Asymmetry within the relative tolerance is accepted and averaged away, as svec does.
  Eigen::MatrixXd nearly = 1e6 * I;
  nearly(0, 1) = 1e-6;
  b.add_lmi(nearly, {{x[0], I}}, "nearly");
  const BuiltProblem built = b.build();
  CHECK(built.problem.h(1) == Approx(std::sqrt(2.0) * 0.5e-6));
}

TEST_CASE("builder errors: reading results", "[builder][errors]") {
  ProblemBuilder b;
  const VariableBlock x = b.add_vector("x", 2);
  const ConstraintId le = b.add_less_equal(x[0], 1.0, "le");
  const BuiltProblem built = b.build();
  SolveResult r;
  r.x = Vector::Zero(3);
  CHECK_THROWS_WITH(built.value(r, x), Contains("result.x: has 3 entries, the problem needs 2"));
  r.x = Vector::Zero(2);
  r.z = Vector::Zero(1);
  CHECK_THROWS_WITH(built.value(r, "y"), Contains("variable block \"y\": unknown"));
  CHECK_THROWS_WITH(built.dual(r, "ge"), Contains("constraint \"ge\": unknown"));
  CHECK_THROWS_WITH(built.lmi_dual(r, le), Contains("constraint \"le\": is not an LMI"));
  ProblemBuilder other;
  const VariableBlock ox = other.add_vector("x", 2);
  const ConstraintId foreign = other.add_less_equal(ox[0], 1.0);
  CHECK_THROWS_WITH(built.value(r, ox), Contains("variable block \"x\": foreign handle"));
  CHECK_THROWS_WITH(built.dual(r, foreign), Contains("constraint #0: unknown or foreign handle"));
  CHECK_THROWS_WITH(built.value(r, Expr(ox[1])), Contains("expression: uses variables of another"));
  CHECK(built.dual(r, le).size() == 1);
}
