// The memory estimate of a solve (memory_estimate.hpp): the backend choice it steers, and the
// refusal of a problem over the limit before anything large is built.
#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "qshape/solver/kkt_backend.hpp"
#include "qshape/solver/memory_estimate.hpp"
#include "qshape/solver/solve.hpp"
#include "qshape/solver/solver.hpp"
#include "solver_test_support.hpp"

using namespace qshape::solver;
using namespace qshape::solver::testing;

namespace {

// An SDPA-form shape (x = y, one column of G per constraint matrix, one entry each), enough for
// select_backend and the estimates, which read only sizes and patterns.
ConicProblem sdpa_shape(Index variables, const std::vector<Index>& block_orders) {
  ConicProblem problem;
  for (const Index d : block_orders) problem.cones.push_back({ConeKind::psd, d});
  const Index rows = cone_offsets(problem.cones).back();
  problem.c = Vector::Ones(variables);
  problem.h = Vector::Zero(rows);
  problem.b.resize(0);
  problem.A.resize(0, variables);
  std::vector<Eigen::Triplet<double>> entries;
  for (Index j = 0; j < variables; ++j) entries.emplace_back((7 * j) % rows, j, 1.0);
  problem.G.resize(rows, variables);
  problem.G.setFromTriplets(entries.begin(), entries.end());
  return problem;
}

}  // namespace

TEST_CASE(
    "automatic takes the Schur backend beyond n = 2000 when the KKT's dense PSD block is "
    "larger than M",
    "[memory][backend]") {
  // One block of order 70: its svec size is 2485, a dense 2485^2 square (6.2e6 entries) in the
  // sparse KKT pattern, against M of order 2101 (4.4e6 entries).
  const ConicProblem theta_like = sdpa_shape(2101, {70});
  CHECK(select_backend(theta_like) == BackendKind::schur);
  const double s = 70.0 * 71.0 / 2.0;
  CHECK(estimate_solve_memory(theta_like, BackendKind::sparse_ldl).backend_bytes >= 8.0 * s * s);
  CHECK(estimate_solve_memory(theta_like, BackendKind::schur).backend_bytes >=
        8.0 * 2101.0 * 2101.0);
  // 35 blocks of order 10 (svec size 55): 1e5 dense entries in all, far below M's 4.4e6, so the
  // sparse KKT matrix stays the choice, as it was before the estimate.
  const ConicProblem many_small = sdpa_shape(2101, std::vector<Index>(35, 10));
  CHECK(select_backend(many_small) == BackendKind::sparse_ldl);
  // At n <= 2000 SDPA-form problems keep the Schur backend whatever the sizes.
  CHECK(select_backend(sdpa_shape(1500, std::vector<Index>(35, 10))) == BackendKind::schur);
}

TEST_CASE("a problem over the memory limit is refused before it is built, naming the limit",
          "[memory]") {
  std::mt19937 rng(20261221);
  // One PSD block of order 30 (svec size 465) and an orthant: the sparse KKT matrix holds a
  // dense 465^2 block, about 8 MB at 38 bytes an entry; M of order 20 is 3 KB.
  const GeneratedProblem g =
      generate_problem({{ConeKind::psd, 30}, {ConeKind::nonnegative, 5}}, 20, 2, rng);
  const double sparse = estimate_solve_memory(g.problem, BackendKind::sparse_ldl).total_bytes();
  const double schur = estimate_solve_memory(g.problem, BackendKind::schur).total_bytes();
  REQUIRE(sparse >= 8.0 * 465.0 * 465.0);
  REQUIRE(schur < sparse / 4.0);

  Options options;
  options.memory_limit_bytes = static_cast<std::size_t>((schur + sparse) / 2.0);
  options.backend = BackendKind::sparse_ldl;
  try {
    static_cast<void>(solve(g.problem, options));
    FAIL("solve() accepted a problem over the memory limit");
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    CHECK_THAT(what, Catch::StartsWith("problem: "));
    CHECK_THAT(what, Catch::Contains("sparse_ldl backend"));
    CHECK_THAT(what, Catch::Contains("options.memory_limit_bytes"));
    CHECK_THAT(what, Catch::Contains("the schur backend"));
  }
  CHECK_THROWS_AS(Solver(g.problem, options), std::invalid_argument);

  // The Schur route fits under the same limit and reaches the planted optimum.
  options.backend = BackendKind::schur;
  const SolveResult result = solve(g.problem, options);
  INFO(result.full_report());
  REQUIRE(result.status == SolverStatus::optimal);
  CHECK(result.objective_primal == Approx(g.optimal_value).epsilon(1e-6).margin(1e-7));
}

TEST_CASE("the machine's memory is the default limit, and bytes print in binary units",
          "[memory]") {
  const double machine = machine_memory_bytes();
  CHECK(machine > 0.0);  // Linux: sysconf(_SC_PHYS_PAGES) at least
  CHECK(memory_limit_bytes(Options{}) == machine);
  Options options;
  options.memory_limit_bytes = 3 * 1048576;
  CHECK(memory_limit_bytes(options) == 3.0 * 1048576.0);
  CHECK(format_bytes(512.0 * 1048576.0) == "512 MiB");
  CHECK(format_bytes(3.5 * 1073741824.0) == "3.5 GiB");
  CHECK(format_bytes(1.25 * 1099511627776.0) == "1.2 TiB");
}
