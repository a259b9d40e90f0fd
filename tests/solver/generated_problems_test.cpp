// SCS-style random problems with a known optimal pair, solved by every built-in backend: the
// cone mixes by dense, sparse_ldl and schur (the diagonal_sum backend refuses them, naming the
// structure it lacks), and planted problems of the diagonal-sum structure
// (diagonal_sum_structure.hpp) by diagonal_sum and the generic three. The answers are checked by
// the independent verifier and against the value of the planted pair, and the backends against
// the dense one.
#include <cmath>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "qshape/solver/diagonal_sum_structure.hpp"
#include "qshape/solver/solve.hpp"
#include "solver_test_support.hpp"

using namespace qshape::solver;
using namespace qshape::solver::testing;

namespace {

using Mix = ConeMix;

const std::vector<Mix>& mixes() {
  static const std::vector<Mix> all = {
      {"lp", {{ConeKind::nonnegative, 12}}, 6, 2},
      {"lp without equalities", {{ConeKind::nonnegative, 10}}, 5, 0},
      {"socp", {{ConeKind::second_order, 4}, {ConeKind::second_order, 6}}, 5, 1},
      {"sdp", {{ConeKind::psd, 4}}, 6, 1},
      {"sdp two blocks", {{ConeKind::psd, 3}, {ConeKind::psd, 5}}, 8, 0},
      {"lp + socp", {{ConeKind::nonnegative, 5}, {ConeKind::second_order, 5}}, 6, 2},
      {"socp + sdp", {{ConeKind::second_order, 5}, {ConeKind::psd, 3}}, 6, 1},
      {"lp + socp + sdp",
       {{ConeKind::nonnegative, 6},
        {ConeKind::second_order, 4},
        {ConeKind::psd, 3},
        {ConeKind::second_order, 1}},
       8,
       2},
  };
  return all;
}

// A planted problem with the structure of diagonal_sum_structure.hpp: x = svec(X), X of order
// L + 1; cones psd(L + 1) with G rows -I, a second-order cone of order 3 and an orthant of 2 rows
// whose G rows touch only the last row of X; A has one row per diagonal k of the leading L x L
// block (tau_k on its entries, a corner term on even k, a border term when k % 3 == 1) and one
// row on the border.
GeneratedProblem planted_diagonal_sum_problem(Index L, std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.5, 2.0);
  const Index n = L + 1, size = svec_size(n);
  GeneratedProblem g = planted_cone_pair(
      {{ConeKind::psd, n}, {ConeKind::second_order, 3}, {ConeKind::nonnegative, 2}}, rng);
  std::vector<Eigen::Triplet<double>> a, gt;
  Index row = 0;
  for (Index k = 0; k < L; ++k, ++row) {
    const double tau = uniform(rng) * (k % 2 == 0 ? 1.0 : -1.0);
    for (Index t = 0; t + k < L; ++t)
      a.emplace_back(row, svec_index(n, t + k, t), tau * svec_factor(t + k, t));
    if (k % 2 == 0) a.emplace_back(row, svec_index(n, L, L), normal(rng));
    if (k % 3 == 1) a.emplace_back(row, svec_index(n, L, k), normal(rng));
  }
  for (Index j = 0; j <= L; ++j) a.emplace_back(row, svec_index(n, L, j), normal(rng));
  ++row;
  for (Index q = 0; q < size; ++q) gt.emplace_back(q, q, -1.0);
  for (Index r = size; r < size + 5; ++r)
    for (Index j = 0; j <= L; ++j) gt.emplace_back(r, svec_index(n, L, j), normal(rng));
  SparseMatrix A(row, size), G(size + 5, size);
  A.setFromTriplets(a.begin(), a.end());
  G.setFromTriplets(gt.begin(), gt.end());
  plant_optimum(g, A, G, rng);
  return g;
}

// The checks of a planted problem's solution: the independent verifier, and the planted value.
void check_planted_solution(const GeneratedProblem& g, const SolveResult& r) {
  const ConicProblem& P = g.problem;
  REQUIRE(r.status == SolverStatus::optimal);
  const Verification v = verify_solution(P, r);
  const double scale = 1.0 + std::abs(g.optimal_value);
  CHECK(v.primal_residual < 1e-7 * (1.0 + P.h.lpNorm<Eigen::Infinity>()));
  CHECK(v.dual_residual < 1e-7 * (1.0 + P.c.lpNorm<Eigen::Infinity>()));
  CHECK(v.s_margin > -1e-8);
  CHECK(v.z_margin > -1e-8);
  CHECK(std::abs(v.gap) < 1e-7 * scale);
  CHECK(std::abs(r.objective_primal - g.optimal_value) < 1e-7 * scale);
  CHECK(std::abs(r.objective_dual - g.optimal_value) < 1e-7 * scale);
}

}  // namespace

TEST_CASE("Random problems with a planted optimum are solved by every backend",
          "[solve][generated]") {
  std::mt19937 rng(2024);
  for (const Mix& mix : mixes()) {
    for (int trial = 0; trial < 3; ++trial) {
      const GeneratedProblem g = generate_problem(mix.cones, mix.n, mix.p, rng);
      const ConicProblem& P = g.problem;
      SolveResult reference;
      for (BackendKind backend :
           {BackendKind::dense, BackendKind::sparse_ldl, BackendKind::schur}) {
        Options options;
        options.backend = backend;
        const SolveResult r = solve(P, options);
        INFO(mix.name << " trial " << trial << " backend " << r.backend << ": " << r.full_report());
        check_planted_solution(g, r);
        const double scale = 1.0 + std::abs(g.optimal_value);
        if (backend == BackendKind::dense) {
          reference = r;
        } else {
          CHECK(std::abs(r.objective_primal - reference.objective_primal) < 1e-7 * scale);
        }
      }
      // These problems lack the one-block diagonal-sum structure: the diagonal_sum backend
      // refuses them with the reason, before iterating.
      INFO(mix.name << " trial " << trial << ": diagonal_sum backend");
      REQUIRE(diagonal_sum_mismatch(P).has_value());
      Options diagonal_sum;
      diagonal_sum.backend = BackendKind::diagonal_sum;
      CHECK_THROWS_WITH(solve(P, diagonal_sum),
                        Catch::Contains("diagonal_sum backend: the problem lacks the structure"));
    }
  }
}

TEST_CASE("Planted diagonal-sum problems are solved by the diagonal_sum backend and the others",
          "[solve][generated][diagonal_sum]") {
  std::mt19937 rng(2026);
  for (const Index L : {4, 7, 12}) {
    for (int trial = 0; trial < 2; ++trial) {
      const GeneratedProblem g = planted_diagonal_sum_problem(L, rng);
      INFO("L " << L << " trial " << trial);
      const auto mismatch = diagonal_sum_mismatch(g.problem);
      INFO(mismatch.value_or("has the diagonal-sum structure"));
      REQUIRE_FALSE(mismatch.has_value());
      const double scale = 1.0 + std::abs(g.optimal_value);
      SolveResult reference;
      for (BackendKind backend : {BackendKind::diagonal_sum, BackendKind::dense,
                                  BackendKind::sparse_ldl, BackendKind::schur}) {
        Options options;
        options.backend = backend;
        const SolveResult r = solve(g.problem, options);
        INFO("backend " << r.backend << ": " << r.full_report());
        check_planted_solution(g, r);
        if (backend == BackendKind::diagonal_sum) {
          CHECK(r.backend == "diagonal_sum");
          reference = r;
        } else {
          CHECK(std::abs(r.objective_primal - reference.objective_primal) < 1e-7 * scale);
        }
      }
    }
  }
}

TEST_CASE("Equilibration off gives the same answers", "[solve][generated]") {
  std::mt19937 rng(99);
  const GeneratedProblem g = generate_problem(mixes().back().cones, 8, 2, rng);
  Options options;
  options.equilibrate = false;
  const SolveResult r = solve(g.problem, options);
  INFO(r.full_report());
  REQUIRE(r.status == SolverStatus::optimal);
  CHECK(std::abs(r.objective_primal - g.optimal_value) < 1e-7 * (1 + std::abs(g.optimal_value)));
}

TEST_CASE("Badly scaled data are equilibrated", "[solve][generated]") {
  std::mt19937 rng(5);
  GeneratedProblem g = generate_problem(mixes()[5].cones, 6, 2, rng);
  ConicProblem& P = g.problem;
  // Scale variable 0 by 1e4 and the equality rows by 1e-3: same optimal value.
  Vector col = Vector::Ones(P.num_variables());
  col(0) = 1e4;
  P.A = (1e-3 * P.A * col.asDiagonal()).eval();
  P.b *= 1e-3;
  P.G = (P.G * col.asDiagonal()).eval();
  P.c = col.asDiagonal() * P.c;
  const SolveResult r = solve(P);
  INFO(r.full_report());
  REQUIRE(r.status == SolverStatus::optimal);
  CHECK(std::abs(r.objective_primal - g.optimal_value) < 1e-6 * (1 + std::abs(g.optimal_value)));
}
