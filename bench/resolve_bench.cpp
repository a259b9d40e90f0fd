// Re-solving problems of one shape: one solver::Solver object (qshape/solver/solver.hpp) against
// cold solve() calls, side by side in one run.
//
//   resolve/cold           solve(problem) for each of --points points
//   resolve/solver_object  one Solver built on the first point, then update(point) + solve()
//
// The points are the paper's notch Q filter (26.4 kHz, f0 1 kHz, m 2) at n_k = --nk, reduced
// form (diagonal_sum backend), with the DC bound swept over --points levels from -60 to -40 dB
// and -50 dB at Nyquist: one problem shape, h changes from point to point. The problems are
// built once, before timing; a row times its --points solves (wall time, UseRealTime); counters
// seconds_per_point, not_ok and identical (1 when every field of every result but the timings
// equals the other route's, bit for bit). The speed-up is the ratio of the two rows'
// seconds_per_point from the same run, and, less exposed to the machine's drift:
//
//   resolve/interleaved    both routes point by point, alternating which goes first; counters
//                          thread CPU seconds per point of each route, their mean set-up
//                          times (SolveResult::timings.setup_s) and the ratios
//
// Example: resolve_bench --benchmark_out=/tmp/resolve.json --benchmark_out_format=json
#include <cstring>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "qshape/filters/qdesign/qfilter_reduced_problem.hpp"
#include "qshape/filters/qdesign/qfilter_spec.hpp"
#include "qshape/solver/solve.hpp"
#include "qshape/solver/solver.hpp"
#include "support/bench_command_line.hpp"
#include "support/benchmark_start.hpp"
#include "support/process_timer.hpp"

namespace qs = qshape::solver;

namespace {

struct ResolveOptions {
  int points = 100;
  int nk = 32;
};

std::vector<qs::ConicProblem> build_points(const ResolveOptions& o) {
  std::vector<qs::ConicProblem> out;
  for (int k = 0; k < o.points; ++k) {
    const double level = -60.0 + 20.0 * k / (o.points - 1);
    auto spec =
        qshape::filters::QFilterSpec::paper_notch(26400.0, 1000.0, 0.952400111309246, 2, o.nk);
    spec.bounds = {qshape::filters::QPointBound{0.0, level},
                   qshape::filters::QPointBound{13200.0, -50.0}};
    out.push_back(qshape::filters::build_qfilter_reduced_problem(spec).problem);
  }
  return out;
}

std::vector<qs::SolveResult> solve_cold(const std::vector<qs::ConicProblem>& points) {
  std::vector<qs::SolveResult> out;
  out.reserve(points.size());
  for (const qs::ConicProblem& p : points) out.push_back(qs::solve(p));
  return out;
}

std::vector<qs::SolveResult> solve_by_object(const std::vector<qs::ConicProblem>& points) {
  std::vector<qs::SolveResult> out;
  out.reserve(points.size());
  qs::Solver solver(points.front());
  for (const qs::ConicProblem& p : points) {
    solver.update(p);
    out.push_back(solver.solve());
  }
  return out;
}

bool same_bits(const qs::Vector& a, const qs::Vector& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

// Every field but the timings (the history by its objectives, residuals and steps).
bool identical(const qs::SolveResult& a, const qs::SolveResult& b) {
  if (a.status != b.status || a.iterations != b.iterations || a.message != b.message ||
      a.backend != b.backend || !same_bits(a.x, b.x) || !same_bits(a.y, b.y) ||
      !same_bits(a.z, b.z) || !same_bits(a.s, b.s) || a.history.size() != b.history.size() ||
      std::memcmp(&a.objective_primal, &b.objective_primal, sizeof(double)) != 0 ||
      std::memcmp(a.dimacs_errors.data(), b.dimacs_errors.data(), sizeof a.dimacs_errors) != 0)
    return false;
  for (std::size_t k = 0; k < a.history.size(); ++k) {
    const qs::IterationRecord &u = a.history[k], &v = b.history[k];
    if (std::memcmp(&u.primal_objective, &v.primal_objective, sizeof(double)) != 0 ||
        std::memcmp(&u.primal_residual, &v.primal_residual, sizeof(double)) != 0 ||
        std::memcmp(&u.mu, &v.mu, sizeof(double)) != 0 ||
        std::memcmp(&u.step, &v.step, sizeof(double)) != 0)
      return false;
  }
  return true;
}

using Route = std::vector<qs::SolveResult> (*)(const std::vector<qs::ConicProblem>&);

void bench_route(benchmark::State& state, const std::vector<qs::ConicProblem>* points, Route route,
                 Route other) {
  std::vector<qs::SolveResult> results;
  for (auto _ : state) results = route(*points);
  const std::vector<qs::SolveResult> reference = other(*points);  // untimed
  bool same = results.size() == reference.size();
  long long not_ok = 0;
  for (std::size_t k = 0; same && k < results.size(); ++k)
    same = identical(results[k], reference[k]);
  for (const qs::SolveResult& r : results) not_ok += r.status != qs::SolverStatus::optimal;
  const double n = static_cast<double>(points->size()) * static_cast<double>(state.iterations());
  state.counters["seconds_per_point"] =
      benchmark::Counter(n, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["points"] = static_cast<double>(points->size());
  state.counters["not_ok"] = static_cast<double>(not_ok);
  state.counters["identical"] = same ? 1.0 : 0.0;
}

// Both routes point by point, alternating which goes first, so that the machine's drift (its
// speed changes within seconds under load) reaches both alike. Counters per route: thread CPU
// seconds per point (less exposed to the other processes on a shared machine than wall time)
// and the mean SolveResult::timings.setup_s (validation, equilibration, backend analysis and
// initial point; the Solver's excludes update(), which is in its CPU time), with the ratios
// cold / solver_object.
void bench_interleaved(benchmark::State& state, const std::vector<qs::ConicProblem>* points) {
  double cold_s = 0.0, object_s = 0.0, cold_setup_s = 0.0, object_setup_s = 0.0;
  long long n = 0, different = 0;
  for (auto _ : state) {
    qs::Solver solver(points->front());
    for (std::size_t k = 0; k < points->size(); ++k) {
      qs::SolveResult cold, warm;
      for (int turn = 0; turn < 2; ++turn) {
        const double start = qshape::bench::thread_cpu_seconds();
        if ((turn == 0) == (k % 2 == 0)) {
          cold = qs::solve((*points)[k]);
          cold_s += qshape::bench::thread_cpu_seconds() - start;
        } else {
          solver.update((*points)[k]);
          warm = solver.solve();
          object_s += qshape::bench::thread_cpu_seconds() - start;
        }
      }
      cold_setup_s += cold.timings.setup_s;
      object_setup_s += warm.timings.setup_s;
      different += !identical(cold, warm);
      ++n;
    }
  }
  const double points_done = static_cast<double>(n);
  state.counters["cold_cpu_s_per_point"] = cold_s / points_done;
  state.counters["object_cpu_s_per_point"] = object_s / points_done;
  state.counters["ratio_cold_over_object"] = cold_s / object_s;
  state.counters["cold_setup_s"] = cold_setup_s / points_done;
  state.counters["object_setup_s"] = object_setup_s / points_done;
  state.counters["setup_ratio"] = cold_setup_s / object_setup_s;
  state.counters["identical"] = different == 0 ? 1.0 : 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  ResolveOptions options;
  qshape::bench::BenchCommandLine command_line(
      "Re-solves of one problem shape: one Solver object against cold solves");
  CLI::App& app = command_line.app();
  app.add_option("--points", options.points, "Points (DC bound levels from -60 to -40 dB)")
      ->check(CLI::Range(2, 100000));
  app.add_option("--nk", options.nk, "FIR order n_k of every point")->check(CLI::Range(1, 4096));
  if (const auto stop = command_line.parse(argc, argv)) return *stop;
  const std::vector<qs::ConicProblem> points = build_points(options);
  benchmark::RegisterBenchmark("resolve/cold", bench_route, &points, &solve_cold, &solve_by_object)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("resolve/solver_object", bench_route, &points, &solve_by_object,
                               &solve_cold)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("resolve/interleaved", bench_interleaved, &points)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  std::vector<std::string> rest = app.remaining();
  if (!qshape::bench::start_benchmarks(argv[0], rest)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
