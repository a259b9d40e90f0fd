// The Solver object (qshape/solver/solver.hpp) against cold solves: sequences of problems of one
// shape (values of A and G, c, b and h changing) re-solved by one Solver give exactly what
// solve(problem) gives, field by field and bit for bit (timings aside); the planted optima give a
// closed-form check of the objective. Updates of the wrong size, with NaN or with another
// sparsity pattern throw std::invalid_argument naming the field.
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "qshape/filters/qdesign/qfilter_reduced_problem.hpp"
#include "qshape/filters/qdesign/qfilter_spec.hpp"
#include "qshape/solver/kkt_backend.hpp"
#include "qshape/solver/solve.hpp"
#include "qshape/solver/solver.hpp"
#include "solver_test_support.hpp"

using namespace qshape::solver;
using namespace qshape::solver::testing;

namespace {

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

bool same_bits(const Vector& a, const Vector& b) {
  return a.size() == b.size() &&
         (a.size() == 0 || std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0);
}

// Every field but the timings (wall clock) agrees exactly.
void check_identical(const SolveResult& warm, const SolveResult& cold) {
  INFO("cold: " << cold.brief_report() << "\nwarm: " << warm.brief_report());
  CHECK(warm.status == cold.status);
  CHECK(warm.iterations == cold.iterations);
  CHECK(warm.backend == cold.backend);
  CHECK(warm.message == cold.message);
  CHECK(same_bits(warm.x, cold.x));
  CHECK(same_bits(warm.y, cold.y));
  CHECK(same_bits(warm.z, cold.z));
  CHECK(same_bits(warm.s, cold.s));
  CHECK(same_bits(warm.objective_primal, cold.objective_primal));
  CHECK(same_bits(warm.objective_dual, cold.objective_dual));
  for (std::size_t k = 0; k < cold.dimacs_errors.size(); ++k)
    CHECK(same_bits(warm.dimacs_errors[k], cold.dimacs_errors[k]));
  REQUIRE(warm.history.size() == cold.history.size());
  for (std::size_t k = 0; k < cold.history.size(); ++k) {
    const IterationRecord &w = warm.history[k], &c = cold.history[k];
    INFO("iteration " << k);
    CHECK(w.iteration == c.iteration);
    CHECK(w.refinement_steps == c.refinement_steps);
    for (auto field :
         {&IterationRecord::primal_objective, &IterationRecord::dual_objective,
          &IterationRecord::gap, &IterationRecord::primal_residual, &IterationRecord::dual_residual,
          &IterationRecord::tau, &IterationRecord::kappa, &IterationRecord::kappa_over_tau,
          &IterationRecord::mu, &IterationRecord::sigma, &IterationRecord::step,
          &IterationRecord::regularization, &IterationRecord::kkt_residual})
      CHECK(same_bits(w.*field, c.*field));
  }
}

// G with the same pattern and every value multiplied by a factor in [0.5, 1.5].
SparseMatrix perturbed(SparseMatrix M, std::mt19937& rng) {
  std::uniform_real_distribution<double> factor(0.5, 1.5);
  M.makeCompressed();
  for (Index k = 0; k < M.nonZeros(); ++k) M.valuePtr()[k] *= factor(rng);
  return M;
}

// A sequence of points of one shape: the first is generate_problem's, each further one has new
// values of A and G (same pattern) and a new planted optimum (so new c, b and h).
std::vector<GeneratedProblem> sequence(const std::vector<ConeSpec>& cones, Index n, Index p,
                                       int length, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<GeneratedProblem> out{generate_problem(cones, n, p, rng)};
  while (static_cast<int>(out.size()) < length) {
    const ConicProblem& first = out.front().problem;
    GeneratedProblem g = planted_cone_pair(cones, rng);
    plant_optimum(g, perturbed(first.A, rng), perturbed(first.G, rng), rng);
    out.push_back(std::move(g));
  }
  return out;
}

// One Solver through the sequence, by the three single updates, against cold solves.
void run_sequence(const std::vector<GeneratedProblem>& points, const Options& options) {
  Solver solver(points.front().problem, options);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const ConicProblem& P = points[k].problem;
    INFO("point " << k);
    if (k > 0) {
      solver.update_values(P.A, P.G);
      solver.update_rhs(P.b, P.h);
      solver.update_objective(P.c);
    }
    const SolveResult warm = solver.solve();
    const SolveResult cold = solve(P, options);
    check_identical(warm, cold);
    CHECK(warm.status == SolverStatus::optimal);
    // The planted pair's value, a closed form independent of either route.
    CHECK(std::abs(warm.objective_primal - points[k].optimal_value) <
          1e-6 * (1.0 + std::abs(points[k].optimal_value)));
  }
}

}  // namespace

TEST_CASE("Solver re-solves an SOCP sequence exactly as cold solves", "[solver_object]") {
  const std::vector<ConeSpec> cones = {
      {ConeKind::nonnegative, 4}, {ConeKind::second_order, 4}, {ConeKind::second_order, 5}};
  const auto points = sequence(cones, 7, 2, 5, 11);
  for (BackendKind backend :
       {BackendKind::automatic, BackendKind::dense, BackendKind::sparse_ldl}) {
    INFO("backend " << static_cast<int>(backend));
    Options options;
    options.backend = backend;
    run_sequence(points, options);
  }
  // A custom backend (here the sparse one through the factory) is built once by the Solver and
  // gets update_values() for every change of data.
  int built = 0;
  Options custom;
  custom.backend = BackendKind::custom;
  custom.custom_backend = [&built](const ConicProblem&) {
    ++built;
    return make_sparse_ldl_backend({});
  };
  run_sequence(points, custom);
  CHECK(built == 1 + static_cast<int>(points.size()));  // the Solver's and one per cold solve
}

TEST_CASE("Solver re-solves a small SDPA-form SDP sequence exactly as cold solves",
          "[solver_object]") {
  // One PSD block of order 10 and an orthant: select_backend picks schur (SDPLIB-like form).
  const std::vector<ConeSpec> cones = {{ConeKind::psd, 10}, {ConeKind::nonnegative, 3}};
  const auto points = sequence(cones, 9, 1, 4, 12);
  REQUIRE(select_backend(points.front().problem) == BackendKind::schur);
  for (BackendKind backend : {BackendKind::automatic, BackendKind::sparse_ldl}) {
    INFO("backend " << static_cast<int>(backend));
    Options options;
    options.backend = backend;
    run_sequence(points, options);
  }
}

TEST_CASE("Solver re-solves a Q-filter bound sweep exactly as cold solves", "[solver_object]") {
  // The paper's notch with its DC bound swept (Nyquist at -50 dB): the reduced problems have one
  // shape and the diagonal-sum backend, as in a sweep over bound levels.
  auto problem_at = [](double level_db) {
    auto spec =
        qshape::filters::QFilterSpec::paper_notch(26400.0, 1000.0, 0.952400111309246, 2, 12);
    spec.bounds = {qshape::filters::QPointBound{0.0, level_db},
                   qshape::filters::QPointBound{13200.0, -50.0}};
    return qshape::filters::build_qfilter_reduced_problem(spec).problem;
  };
  const ConicProblem first = problem_at(-60.0);
  Solver solver(first);
  std::vector<double> objectives;
  for (double level : {-60.0, -55.0, -50.0, -45.0}) {
    INFO("level " << level << " dB");
    const ConicProblem P = problem_at(level);
    REQUIRE(solver.has_shape_of(P));
    solver.update(P);
    const SolveResult warm = solver.solve();
    const SolveResult cold = solve(P);
    CHECK(cold.backend == "diagonal_sum");
    check_identical(warm, cold);
    objectives.push_back(cold.objective_primal);
  }
  // The bound is active: the points differ (a looser bound, a smaller optimum).
  for (std::size_t k = 1; k < objectives.size(); ++k) CHECK(objectives[k] < objectives[k - 1]);

  // Values that break the diagonal-sum structure (G = -diag(d) on the PSD rows; one sign
  // flipped, same pattern) make the automatic choice another backend: the Solver follows it, and
  // returns to diagonal_sum with the structure.
  const ConicProblem P = problem_at(-50.0);
  ConicProblem flipped = P;
  flipped.G.coeffRef(0, 0) = -flipped.G.coeff(0, 0);
  REQUIRE(select_backend(flipped) != BackendKind::diagonal_sum);
  for (const ConicProblem* next : {static_cast<const ConicProblem*>(&flipped), &P}) {
    solver.update(*next);
    const SolveResult cold = solve(*next);
    INFO("backend " << cold.backend);
    check_identical(solver.solve(), cold);
  }
}

TEST_CASE("Solver updates are checked and name the field", "[solver_object]") {
  const auto points =
      sequence({{ConeKind::nonnegative, 3}, {ConeKind::second_order, 3}}, 4, 1, 2, 13);
  const ConicProblem& P = points.front().problem;
  Solver solver(P);
  const SolveResult before = solver.solve();
  const double nan = std::nan("");

  CHECK_THROWS_WITH(solver.update_objective(Vector::Ones(5)), Catch::StartsWith("c: has 5"));
  Vector c_nan = P.c;
  c_nan(1) = nan;
  CHECK_THROWS_WITH(solver.update_objective(c_nan), Catch::StartsWith("c: contains NaN"));
  CHECK_THROWS_WITH(solver.update_rhs(Vector::Zero(2), P.h), Catch::StartsWith("b: has 2"));
  Vector h_nan = P.h;
  h_nan(0) = nan;
  CHECK_THROWS_WITH(solver.update_rhs(P.b, h_nan), Catch::StartsWith("h: contains NaN"));

  SparseMatrix g_nan = P.G;
  g_nan.makeCompressed();
  g_nan.valuePtr()[0] = nan;
  CHECK_THROWS_WITH(solver.update_values(P.A, g_nan), Catch::StartsWith("G: contains NaN"));
  SparseMatrix a_wide(P.A.rows(), P.A.cols() + 1);
  CHECK_THROWS_WITH(solver.update_values(a_wide, P.G), Catch::StartsWith("A: is 1 x 5"));
  // One entry more (or one fewer) is another pattern, even with value zero.
  Eigen::MatrixXd g_dense = Eigen::MatrixXd(P.G);
  Index zero_row = -1, zero_col = -1;
  for (Index j = 0; j < g_dense.cols() && zero_row < 0; ++j)
    for (Index i = 0; i < g_dense.rows() && zero_row < 0; ++i)
      if (g_dense(i, j) == 0.0) zero_row = i, zero_col = j;
  REQUIRE(zero_row >= 0);
  SparseMatrix g_more = P.G;
  g_more.coeffRef(zero_row, zero_col) = 1.0;
  CHECK_THROWS_WITH(solver.update_values(P.A, g_more),
                    Catch::StartsWith("G: the sparsity pattern changed"));
  ConicProblem more_entries = P;
  more_entries.G = g_more;
  CHECK_FALSE(solver.has_shape_of(more_entries));
  ConicProblem other_cones = P;
  other_cones.cones = {{ConeKind::nonnegative, 6}};
  CHECK_THROWS_WITH(solver.update(other_cones), Catch::StartsWith("cones: differ"));

  // Nothing was changed by the refused updates.
  check_identical(solver.solve(), before);
  CHECK(same_bits(solver.problem().h, P.h));
}
