// ProblemBuilder's standard form checked by a second route: for random x, h - G x of each
// constraint, unpacked here independently of the engine's smat, equals the constraint's
// expressions / matrices evaluated directly; the documented cone order; the structure slot.
#include <cmath>
#include <random>

#include <catch2/catch.hpp>

#include "qshape/solver/builder.hpp"
#include "qshape/solver/diagonal_sum_structure.hpp"
#include "solver_test_support.hpp"

using namespace qshape::solver;
using qshape::solver::testing::random_vector;
using qshape::solver::testing::sparse;

namespace {

using Expr = LinearExpression;

// Unpacks rows [offset, offset + n(n+1)/2) of v as a symmetric matrix: lower triangle column
// by column, off-diagonal entries divided by sqrt(2). Written here, not the engine's smat.
Eigen::MatrixXd unpack(const Vector& v, Index offset, Index n) {
  Eigen::MatrixXd M(n, n);
  Index k = offset;
  for (Index j = 0; j < n; ++j)
    for (Index i = j; i < n; ++i, ++k) M(i, j) = M(j, i) = i == j ? v(k) : v(k) / std::sqrt(2.0);
  return M;
}

Eigen::MatrixXd random_symmetric(Index n, std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd M(n, n);
  for (Index i = 0; i < n * n; ++i) M.data()[i] = normal(rng);
  return 0.5 * (M + M.transpose());
}

SolveResult at(const Vector& x) {
  SolveResult r;
  r.x = x;
  return r;
}

}  // namespace

TEST_CASE("builder: LMI rows reproduce F0 + sum x_i F_i", "[builder][svec]") {
  std::mt19937 rng(3);
  const Index n = 4;
  ProblemBuilder b;
  const VariableBlock x = b.add_vector("x", 3);
  const Eigen::MatrixXd F0 = random_symmetric(n, rng);
  std::vector<Eigen::MatrixXd> F;
  std::vector<ProblemBuilder::DenseLmiTerm> dense_terms;
  std::vector<ProblemBuilder::SparseLmiTerm> sparse_terms;
  for (Index i = 0; i < 3; ++i) {
    F.push_back(random_symmetric(n, rng));
    dense_terms.push_back({x[i], F.back()});
    sparse_terms.push_back({x[i], sparse(F.back())});
  }
  // A variable given twice adds up: x_0 (F_0 + F_0').
  dense_terms.push_back({x[0], F[0]});
  b.add_lmi(F0, dense_terms, "dense");
  b.add_lmi(sparse(F0), sparse_terms, "sparse");
  const BuiltProblem built = b.build();
  const ConstraintLocation& dense = built.layout.constraint("dense");
  const ConstraintLocation& sparse_lmi = built.layout.constraint("sparse");
  REQUIRE(dense.num_rows == 10);
  CHECK(sparse_lmi.first_row == 10);
  for (int trial = 0; trial < 5; ++trial) {
    const Vector xv = random_vector(3, rng);
    const Vector s = built.problem.h - built.problem.G * xv;
    const Eigen::MatrixXd expected_sparse = F0 + xv(0) * F[0] + xv(1) * F[1] + xv(2) * F[2];
    const Eigen::MatrixXd expected_dense = expected_sparse + xv(0) * F[0];
    CHECK((unpack(s, dense.first_row, n) - expected_dense).norm() < 1e-12);
    CHECK((unpack(s, sparse_lmi.first_row, n) - expected_sparse).norm() < 1e-12);
  }
}

TEST_CASE("builder: affine rows give s = h - G x as documented", "[builder][svec]") {
  std::mt19937 rng(5);
  ProblemBuilder b;
  const VariableBlock x = b.add_vector("x", 3);
  const VariableBlock X = b.add_symmetric_matrix("X", 3);
  const Expr e1 = 2.0 * Expr(x[0]) - Expr(x[2]) + Expr(0.5);
  const Expr e2 = Expr(x[1]) + 3.0 * X.entry(2, 0) - Expr(1.0);
  // Added out of the cone order on purpose.
  b.add_lmi(Eigen::MatrixXd::Identity(2, 2), {{x[1], Eigen::MatrixXd::Ones(2, 2)}}, "lmi");
  b.add_second_order_cone(e1, {e2, X.entry(1, 1)}, "soc");
  b.add_less_equal(e1, 4.0, "le");
  b.add_equality(e2, -2.0, "eq");
  b.add_greater_equal(e2, 1.5, "ge");
  const BuiltProblem built = b.build();

  // Cone order: PSD variable, nonnegative (le, ge), second order, LMI.
  const auto& cones = built.problem.cones;
  REQUIRE(cones.size() == 4);
  CHECK((cones[0].kind == ConeKind::psd && cones[0].dim == 3));
  CHECK((cones[1].kind == ConeKind::nonnegative && cones[1].dim == 2));
  CHECK((cones[2].kind == ConeKind::second_order && cones[2].dim == 3));
  CHECK((cones[3].kind == ConeKind::psd && cones[3].dim == 2));
  const ProblemLayout& L = built.layout;
  CHECK(L.constraint("X").first_row == 0);
  CHECK(L.constraint("le").first_row == 6);
  CHECK(L.constraint("ge").first_row == 7);
  CHECK(L.constraint("ge").cone == 1);
  CHECK(L.constraint("soc").first_row == 8);
  CHECK(L.constraint("lmi").first_row == 11);
  CHECK(L.constraint("eq").first_row == 0);
  CHECK(L.constraint("eq").cone == -1);
  CHECK(L.block("X").offset() == 3);
  CHECK(L.block("X").size() == 6);

  for (int trial = 0; trial < 5; ++trial) {
    const Vector xv = random_vector(9, rng);
    const SolveResult r = at(xv);
    const Vector s = built.problem.h - built.problem.G * xv;
    // X's entries from its own svec, unpacked here, against entry(i, j).
    const Eigen::MatrixXd Xv = unpack(xv, 3, 3);
    for (Index i = 0; i < 3; ++i)
      for (Index j = 0; j < 3; ++j) CHECK(built.value(r, X.entry(i, j)) == Approx(Xv(i, j)));
    CHECK((unpack(s, 0, 3) - Xv).norm() < 1e-12);
    const double v1 = 2.0 * xv(0) - xv(2) + 0.5;
    const double v2 = xv(1) + 3.0 * Xv(2, 0) - 1.0;
    CHECK(s(6) == Approx(4.0 - v1));
    CHECK(s(7) == Approx(v2 - 1.5));
    CHECK(s(8) == Approx(v1));
    CHECK(s(9) == Approx(v2));
    CHECK(s(10) == Approx(Xv(1, 1)));
    CHECK(
        (unpack(s, 11, 2) - (Eigen::MatrixXd::Identity(2, 2) + xv(1) * Eigen::MatrixXd::Ones(2, 2)))
            .norm() < 1e-12);
    CHECK((built.problem.A * xv - built.problem.b)(0) == Approx(v2 + 2.0));
    CHECK((built.matrix_value(r, X) - Xv).norm() < 1e-12);
  }
}

namespace {

// The structure slot with the diagonal-sum description of diagonal_sum_structure.hpp.
class DiagonalSum final : public StructureDescription {
 public:
  std::string kind() const override { return "diagonal_sum"; }
  std::optional<std::string> mismatch(const ConicProblem& problem) const override {
    return diagonal_sum_mismatch(problem);
  }
};

// X >= 0 of order 3 with its leading 2 x 2 block through its diagonal sums, a corner bound.
ProblemBuilder diagonal_sum_problem(bool extra_variable) {
  ProblemBuilder b("diagonal sums");
  const VariableBlock X = b.add_symmetric_matrix("X", 3);
  b.add_equality(X.entry(0, 0) + X.entry(1, 1), 1.0, "k = 0");
  b.add_equality(X.entry(1, 0), 0.2, "k = 1");
  b.add_less_equal(X.entry(2, 2), 1.0, "corner");
  b.minimize(-Expr(X.entry(2, 1)));
  if (extra_variable) b.add_scalar("t");
  b.set_structure(std::make_shared<DiagonalSum>());
  return b;
}

}  // namespace

TEST_CASE("builder: a structure description is carried and checked", "[builder][structure]") {
  const BuiltProblem built = diagonal_sum_problem(false).build();
  REQUIRE(built.structure != nullptr);
  CHECK(built.structure->kind() == "diagonal_sum");
  CHECK(!diagonal_sum_mismatch(built.problem).has_value());
  CHECK_THROWS_WITH(diagonal_sum_problem(true).build(),
                    Catch::StartsWith("structure (diagonal_sum): "));
}
