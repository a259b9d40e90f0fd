// The diagonal-sum backend with several blocks (the "diagonal_sum_blocks" structure of
// diagonal_sum_structure.hpp): its KKT solves against the dense K0 of the same scaling (residual
// and an LU solve) for random problems whose rows hold several diagonals of a block and couple
// the blocks' borders, structure detection and the factory's choice, and a whole solve against
// the dense backend.
#include <random>
#include <vector>

#include <Eigen/LU>

#include <catch2/catch.hpp>

#include "kkt_test_support.hpp"
#include "qshape/solver/diagonal_sum_structure.hpp"
#include "qshape/solver/kkt_backend.hpp"
#include "qshape/solver/solve.hpp"
#include "solver_test_support.hpp"
#include "structured/diagonal_sum_blocks_backend.hpp"

using namespace qshape::solver;
using namespace qshape::solver::testing;

namespace {

using Triplet = Eigen::Triplet<double>;

struct BlocksCase {
  std::vector<Index> orders;             // the PSD blocks X_b
  std::vector<Index> second_order_dims;  // cones on the blocks' last rows
};

// Rows per block b (leading order L_b): for each k, sums of two or three complete diagonals
// (k, k + 1, ...) with random coefficients, some with a corner or border entry; then rows that
// couple the borders of consecutive blocks. The other cones' rows touch the last rows of blocks
// 0 and 1.
ConicProblem random_blocks_problem(std::mt19937& rng, const BlocksCase& c) {
  std::uniform_real_distribution<double> uniform(0.5, 2.0);
  std::normal_distribution<double> normal;
  std::vector<Index> offset;
  Index vars = 0;
  for (Index n : c.orders) {
    offset.push_back(vars);
    vars += svec_size(n);
  }
  Vector d(vars);
  for (Index q = 0; q < vars; ++q) d(q) = uniform(rng);
  auto var = [&](std::size_t b, Index i, Index j) {
    return offset[b] + svec_index(c.orders[b], i, j);
  };

  std::vector<Triplet> a;
  Index row = 0;
  for (std::size_t b = 0; b < c.orders.size(); ++b) {
    const Index n = c.orders[b], L = n - 1;
    for (Index k = 0; k < L; ++k, ++row) {
      for (Index diagonal = k; diagonal < std::min(L, k + 1 + k % 3); ++diagonal) {
        const double tau = uniform(rng) * (diagonal % 2 == 0 ? 1.0 : -1.0);
        for (Index t = 0; t + diagonal < L; ++t)
          a.emplace_back(row, var(b, t + diagonal, t),
                         tau * svec_factor(t + diagonal, t) * d(var(b, t + diagonal, t)));
      }
      if (k % 2 == 0) a.emplace_back(row, var(b, L, L), normal(rng) * d(var(b, L, L)));
      if (k % 3 == 1) a.emplace_back(row, var(b, L, k), normal(rng) * d(var(b, L, k)));
    }
  }
  for (std::size_t b = 0; b + 1 < c.orders.size(); ++b, ++row)
    for (std::size_t side : {b, b + 1}) {
      const Index L = c.orders[side] - 1;
      for (Index j = 0; j < L; ++j)
        a.emplace_back(row, var(side, L, j), normal(rng) * d(var(side, L, j)));
    }

  ConicProblem p;
  for (Index n : c.orders) p.cones.push_back({ConeKind::psd, n});
  for (Index dim : c.second_order_dims) p.cones.push_back({ConeKind::second_order, dim});
  std::vector<Triplet> g;
  for (Index q = 0; q < vars; ++q) g.emplace_back(q, q, -d(q));
  Index cone_row = vars;
  for (std::size_t k = c.orders.size(); k < p.cones.size(); ++k)
    for (Index r = 0; r < p.cones[k].size(); ++r, ++cone_row)
      for (std::size_t b = 0; b < std::min<std::size_t>(2, c.orders.size()); ++b) {
        const Index L = c.orders[b] - 1;
        for (Index j = 0; j <= L; ++j) g.emplace_back(cone_row, var(b, L, j), normal(rng));
      }
  p.A.resize(row, vars);
  p.A.setFromTriplets(a.begin(), a.end());
  p.G.resize(cone_row, vars);
  p.G.setFromTriplets(g.begin(), g.end());
  p.b = random_vector(row, rng);
  p.c = random_vector(vars, rng);
  p.h = random_vector(cone_row, rng);
  return p;
}

}  // namespace

TEST_CASE("diagonal_sum blocks backend: KKT solves equal the dense K0 solve",
          "[solver][diagonal_sum]") {
  const std::vector<BlocksCase> cases = {
      {{4, 3}, {}},
      {{5, 6, 4}, {3}},
      {{7, 9, 6}, {3, 3, 4}},
      {{3, 3, 3, 3}, {3}},
  };
  std::mt19937 rng(20261221);
  for (const PsdDirection direction : {PsdDirection::nesterov_todd, PsdDirection::hkm})
    for (const BlocksCase& c : cases) {
      const ConicProblem p = random_blocks_problem(rng, c);
      CAPTURE(to_string(direction), c.orders.size(), c.second_order_dims.size());
      REQUIRE_FALSE(diagonal_sum_blocks_mismatch(p).has_value());
      REQUIRE(diagonal_sum_mismatch(p).has_value());  // not the one-block structure
      const ConeScaling scaling = scaling_for_direction(p.cones, direction, rng);
      const Eigen::MatrixXd K = dense_k0(p, scaling);
      detail::DiagonalSumBlocksBackend backend;
      for (int rhs = 0; rhs < 3; ++rhs) {
        const Vector r = random_vector(K.rows(), rng);
        const KktSolve d = run_backend(backend, p, scaling, no_regularization(), r);
        const Vector residual = K * d.stacked() - r;
        CHECK(residual.norm() <= 1e-9 * r.norm());
        const Vector reference = K.partialPivLu().solve(r);
        CHECK((d.stacked() - reference).norm() <= 1e-8 * reference.norm());
        // dx again from the exact rows alone.
        const Index nx = p.num_variables();
        Vector dx;
        REQUIRE(backend.x_from_exact_rows(r.tail(p.num_cone_rows()), d.dz, dx));
        CHECK((dx - d.dx).norm() <= 1e-12 * (1.0 + d.dx.norm()));
        CHECK(dx.size() == nx);
      }
    }
}

TEST_CASE("diagonal_sum blocks backend: detection, the factory's choice, reasons",
          "[solver][diagonal_sum]") {
  std::mt19937 rng(5);
  const ConicProblem p = random_blocks_problem(rng, {{5, 4}, {3}});
  CHECK(select_backend(p) == BackendKind::diagonal_sum);
  const auto backend = make_kkt_backend(BackendKind::diagonal_sum, p, Options{});
  CHECK(dynamic_cast<const detail::DiagonalSumBlocksBackend*>(backend.get()) != nullptr);
  CHECK(DiagonalSumBlocksDescription().mismatch(p) == std::nullopt);

  // An incomplete diagonal of block 1 (its first row, diagonal 0 of the leading 3 x 3 block).
  ConicProblem incomplete = p;
  const Index block1 = svec_size(5);
  incomplete.A.coeffRef(4, block1 + svec_index(4, 1, 1)) = 0.0;
  incomplete.A.prune(0.0);
  CHECK_THAT(*diagonal_sum_blocks_mismatch(incomplete),
             Catch::Contains("block 1") && Catch::Contains("entries of diagonal 0"));
  // A cone row inside block 0's leading block.
  ConicProblem leading = p;
  leading.G.coeffRef(p.num_variables(), svec_index(5, 2, 1)) = 1.0;
  CHECK_THAT(*diagonal_sum_blocks_mismatch(leading), Catch::Contains("not the last row"));
  // Variables beyond the blocks' svec.
  ConicProblem extra = p;
  extra.A.conservativeResize(extra.A.rows(), extra.A.cols() + 1);
  extra.G.conservativeResize(extra.G.rows(), extra.G.cols() + 1);
  extra.c.conservativeResize(extra.c.size() + 1);
  extra.c(extra.c.size() - 1) = 0.0;
  CHECK_THAT(*diagonal_sum_blocks_mismatch(extra), Catch::Contains("not exactly the svec"));
}

TEST_CASE("diagonal_sum blocks backend: a whole solve equals the dense backend's",
          "[solver][diagonal_sum]") {
  // A feasible, bounded instance: minimise the corners subject to rows that X = Y = I satisfy
  // (b = A svec(I)), so that the optimum is finite and attained.
  std::mt19937 rng(11);
  ConicProblem p = random_blocks_problem(rng, {{6, 5, 4}, {}});
  Vector identity = Vector::Zero(p.num_variables());
  Index o = 0;
  for (const ConeSpec& cone : p.cones) {
    for (Index i = 0; i < cone.dim; ++i) identity(o + svec_index(cone.dim, i, i)) = 1.0;
    o += svec_size(cone.dim);
  }
  // s = h - G x = d .* x with h = 0: x = I / d is interior.
  const Vector d = -Vector(p.G.diagonal());
  p.b = p.A * identity.cwiseQuotient(d);
  p.h = Vector::Zero(p.num_cone_rows());
  p.c = Vector::Zero(p.num_variables());
  o = 0;
  for (const ConeSpec& cone : p.cones) {
    for (Index i = 0; i < cone.dim; ++i) p.c(o + svec_index(cone.dim, i, i)) = 1.0;  // traces
    o += svec_size(cone.dim);
  }
  Options structured;
  structured.backend = BackendKind::diagonal_sum;
  Options dense;
  dense.backend = BackendKind::dense;
  dense.psd_direction = PsdDirection::nesterov_todd;
  const SolveResult a = solve(p, structured);
  const SolveResult b = solve(p, dense);
  INFO(a.message << " / " << b.message);
  REQUIRE(a.status == SolverStatus::optimal);
  REQUIRE(b.status == SolverStatus::optimal);
  CHECK(a.backend == "diagonal_sum");
  CHECK(a.objective_primal == Approx(b.objective_primal).epsilon(1e-7));
}
