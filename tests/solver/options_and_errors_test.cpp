// Options::validate, status names, dimension errors through solve(), the limits and callbacks,
// a custom backend through the factory, and concurrent solves.
#include <atomic>
#include <limits>
#include <random>
#include <sstream>
#include <thread>

#include <catch2/catch.hpp>

#include "qshape/solver/kkt_backend.hpp"
#include "qshape/solver/solve.hpp"
#include "solver_test_support.hpp"

using namespace qshape::solver;
using namespace qshape::solver::testing;

namespace {

GeneratedProblem small_problem(unsigned seed) {
  std::mt19937 rng(seed);
  return generate_problem(
      {{ConeKind::nonnegative, 4}, {ConeKind::second_order, 3}, {ConeKind::psd, 2}}, 5, 1, rng);
}

// Wraps the dense backend and counts the calls (a stand-in for a structured backend).
class CountingBackend final : public KktBackend {
 public:
  explicit CountingBackend(std::atomic<int>& factors)
      : inner_(make_dense_backend({})), factors_(factors) {}
  std::string_view name() const override { return "counting"; }
  void analyze(const ConicProblem& p) override { inner_->analyze(p); }
  FactorStatus factor(const ConeScaling& s, const Regularization& r) override {
    ++factors_;
    return inner_->factor(s, r);
  }
  void solve(const Vector& rx, const Vector& ry, const Vector& rz, Vector& dx, Vector& dy,
             Vector& dz) override {
    inner_->solve(rx, ry, rz, dx, dy, dz);
  }
  Regularization used_regularization() const override { return inner_->used_regularization(); }

 private:
  std::unique_ptr<KktBackend> inner_;
  std::atomic<int>& factors_;
};

}  // namespace

TEST_CASE("Status names are snake_case", "[options]") {
  CHECK(to_string(SolverStatus::optimal) == "optimal");
  CHECK(to_string(SolverStatus::almost_primal_infeasible) == "almost_primal_infeasible");
  CHECK(to_string(SolverStatus::dual_infeasible) == "dual_infeasible");
  CHECK(to_string(SolverStatus::numerical_error) == "numerical_error");
  CHECK(to_string(SolverStatus::interrupted) == "interrupted");
}

TEST_CASE("Options::validate names the offending field", "[options]") {
  REQUIRE_NOTHROW(Options{}.validate());
  auto fails_on = [](auto mutate, const char* field) {
    Options o;
    mutate(o);
    CHECK_THROWS_WITH(o.validate(), Catch::Contains(field));
  };
  fails_on([](Options& o) { o.max_iterations = -1; }, "options.max_iterations");
  fails_on([](Options& o) { o.tolerances.gap_rel = 0.0; }, "options.tolerances.gap_rel");
  fails_on([](Options& o) { o.tolerances.feasibility = std::nan(""); },
           "options.tolerances.feasibility");
  fails_on([](Options& o) { o.reduced_tolerances.infeasibility = -1.0; },
           "options.reduced_tolerances.infeasibility");
  fails_on([](Options& o) { o.equilibration_iterations = -2; }, "options.equilibration_iterations");
  fails_on([](Options& o) { o.equilibration_min_scale = 2.0; }, "options.equilibration_min_scale");
  fails_on([](Options& o) { o.static_regularization = -1e-8; }, "options.static_regularization");
  fails_on([](Options& o) { o.dynamic_growth = 1.0; }, "options.dynamic_growth");
  fails_on([](Options& o) { o.refinement_max_steps = -1; }, "options.refinement_max_steps");
  fails_on([](Options& o) { o.max_step_fraction = 1.0; }, "options.max_step_fraction");
  fails_on([](Options& o) { o.verbosity = 3; }, "options.verbosity");
  fails_on([](Options& o) { o.time_limit_s = 0.0; }, "options.time_limit_s");
  fails_on([](Options& o) { o.backend = BackendKind::custom; }, "options.custom_backend");
}

TEST_CASE("solve() rejects bad problems and options before solving", "[options]") {
  GeneratedProblem g = small_problem(1);
  ConicProblem P = g.problem;
  P.b = Vector::Zero(3);
  CHECK_THROWS_WITH(solve(P), Catch::Contains("problem.A"));
  P = g.problem;
  P.G.resize(P.G.rows() + 1, P.G.cols());
  CHECK_THROWS_WITH(solve(P), Catch::Contains("problem.G"));
  P = g.problem;
  P.c(0) = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(solve(P), Catch::Contains("problem.c"));
  P = g.problem;
  P.cones.back().dim = 3;
  CHECK_THROWS_WITH(solve(P), Catch::Contains("problem.cones"));
  Options bad;
  bad.max_step_fraction = 0.0;
  CHECK_THROWS_WITH(solve(g.problem, bad), Catch::Contains("options.max_step_fraction"));
}

TEST_CASE("Limits and the interrupt callback give their statuses", "[options]") {
  const GeneratedProblem g = small_problem(2);
  Options options;
  options.max_iterations = 2;
  SolveResult r = solve(g.problem, options);
  CHECK(r.status == SolverStatus::max_iterations);
  CHECK(r.iterations == 2);
  CHECK(r.history.size() == 3);
  options.max_iterations = 200;
  int calls = 0;
  options.interrupt = [&calls]() { return ++calls >= 3; };
  r = solve(g.problem, options);
  CHECK(r.status == SolverStatus::interrupted);
  CHECK(calls == 3);
  // Reduced tolerances are accepted at the iteration limit: a loose "almost" set with a tight
  // full set and few iterations.
  Options almost;
  almost.tolerances = {1e-14, 1e-14, 1e-14, 1e-14};
  almost.reduced_tolerances = {1e-3, 1e-3, 1e-3, 1e-3};
  almost.max_iterations = 8;
  r = solve(g.problem, almost);
  INFO(r.full_report());
  CHECK(r.status == SolverStatus::almost_optimal);
}

TEST_CASE("Verbose solves write the log to the given stream", "[options]") {
  const GeneratedProblem g = small_problem(3);
  std::ostringstream log;
  Options options;
  options.verbosity = 1;
  options.log_stream = &log;
  const SolveResult r = solve(g.problem, options);
  REQUIRE(r.status == SolverStatus::optimal);
  CHECK(log.str().find("iter") != std::string::npos);
  CHECK(log.str().find("optimal") != std::string::npos);
  CHECK(r.brief_report().find("optimal") == 0);
}

TEST_CASE("A custom backend is used through the factory", "[options][backend]") {
  const GeneratedProblem g = small_problem(4);
  std::atomic<int> factors{0};
  Options options;
  options.backend = BackendKind::custom;
  options.custom_backend = [&factors](const ConicProblem&) {
    return std::make_unique<CountingBackend>(factors);
  };
  const SolveResult r = solve(g.problem, options);
  REQUIRE(r.status == SolverStatus::optimal);
  CHECK(r.backend == "counting");
  // The starting point, one per iteration and one for the final feasibility polish.
  CHECK(factors.load() == r.iterations + 2);
  CHECK(std::abs(r.objective_primal - g.optimal_value) < 1e-7 * (1 + std::abs(g.optimal_value)));
  options.custom_backend = [](const ConicProblem&) { return std::unique_ptr<KktBackend>(); };
  CHECK_THROWS_WITH(solve(g.problem, options), Catch::Contains("options.custom_backend"));
}

TEST_CASE("Automatic backend selection follows the structure", "[options][backend]") {
  const GeneratedProblem small = small_problem(5);
  CHECK(select_backend(small.problem) == BackendKind::dense);
  // A long sparse LP goes to the sparse backend.
  ConicProblem lp;
  const Index n = 400;
  lp.c = Vector::Ones(n);
  lp.A.resize(0, n);
  lp.b.resize(0);
  SparseMatrix G(n, n);
  G.setIdentity();
  lp.G = -G;
  lp.h = Vector::Zero(n);
  lp.cones = {{ConeKind::nonnegative, n}};
  CHECK(select_backend(lp) == BackendKind::sparse_ldl);
  const SolveResult r = solve(lp);
  CHECK(r.status == SolverStatus::optimal);
  CHECK(r.backend == "sparse_ldl");
  CHECK(std::abs(r.objective_primal) < 1e-7);
}

TEST_CASE("Concurrent solves from many threads agree", "[options][threads]") {
  const GeneratedProblem g = small_problem(6);
  const SolveResult serial = solve(g.problem);
  REQUIRE(serial.status == SolverStatus::optimal);
  std::vector<SolveResult> results(4);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < results.size(); ++t)
    threads.emplace_back([&, t]() {
      Options options;
      options.backend = t % 2 == 0 ? BackendKind::dense : BackendKind::sparse_ldl;
      results[t] = solve(g.problem, options);
    });
  for (std::thread& thread : threads) thread.join();
  for (const SolveResult& r : results) {
    CHECK(r.status == SolverStatus::optimal);
    CHECK(std::abs(r.objective_primal - serial.objective_primal) < 1e-7);
  }
}
