// The floor under the structured solve's time: what the kernels that every iteration of the
// conic engine runs cost at the PSD block's order n = n_k + 2, against the whole solve, side by
// side in one run. For each n_k, in this order:
//   kernel_nt_eigen/nk:N   the NT scaling's symmetric eigendecomposition of order n (the engine's
//                          own call: dense/symmetric_eigen.hpp, LAPACK dsyevd with vectors);
//                          every update of the NT scaling of a dense PSD block needs one (the
//                          eigenvalues of Ls' Z Ls, or an SVD of Lz' Ls, which costs more);
//   kernel_gram/nk:N       the diagonal-sum Gram matrix of the scaling point (its 2-D FFT
//                          autocorrelation, structured/diagonal_sum_gram.hpp),
//                          once per factorisation;
//   kernel_product/nk:N    one dense product of order n (the unit the other work is counted in);
//   structured/nk:N        the solve of qfilter_nk_bench's structured family (paper
//                          configuration, BackendKind::diagonal_sum), with the counters
//                          ipm_iterations and floor_s = iterations x (eigen + gram) of this run,
//                          and floor_share = floor_s / the solve's time;
//   design/nk:N            (n_k <= --max_nk_design) design_optimal_qfilter as a sweep point runs
//                          it (build, solve, restoration, verification), counter
//                          outside_solve_s = the design's CPU time minus the solver's wall clock
//                          (build, restoration and verification; on an otherwise idle machine
//                          the two clocks agree on the solve).
// Time is thread CPU time (manual time), one BLAS thread per call (support/blas_context.hpp).
//
// Example: iteration_floor_bench --benchmark_out=/tmp/floor.json --benchmark_out_format=json
//          then python3 bench/iteration_floor_report.py /tmp/floor.json /tmp/floor
//
// This benchmark reads engine internals (solver/src), as the solver tests do: the kernels are
// timed exactly as the engine calls them.
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <CLI/CLI.hpp>
#include <Eigen/Dense>

#include "dense/symmetric_eigen.hpp"
#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "qshape/filters/qdesign/qfilter_reduced_problem.hpp"
#include "qshape/filters/qdesign/qfilter_spec.hpp"
#include "qshape/solver/solve.hpp"
#include "structured/diagonal_sum_gram.hpp"
#include "support/bench_command_line.hpp"
#include "support/benchmark_start.hpp"
#include "support/process_timer.hpp"

namespace {

namespace qf = qshape::filters;
namespace qs = qshape::solver;
using qshape::bench::thread_cpu_seconds;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

struct FloorOptions {
  std::vector<int> nk_values{32, 64, 96, 128, 256, 512, 1024};
  int max_nk_design = 32;
};

qf::QFilterSpec paper_spec(int nk) {
  return qf::QFilterSpec::paper_notch_bandwidth(26400.0, 1000.0, 400.0, 2, nk);
}

// A symmetric positive definite matrix of order n with eigenvalues spread over [1e-6, 1], like a
// scaling point late in a solve; the eigensolver's cost hardly depends on the spectrum.
Eigen::MatrixXd spread_spd_matrix(Eigen::Index n) {
  const Eigen::MatrixXd random = Eigen::MatrixXd::Random(n, n);
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(random);
  const Eigen::MatrixXd q = qr.householderQ();
  Eigen::VectorXd spectrum(n);
  for (Eigen::Index i = 0; i < n; ++i)
    spectrum(i) = std::pow(10.0, -6.0 * static_cast<double>(i) / static_cast<double>(n - 1));
  return q * spectrum.asDiagonal() * q.transpose();
}

// Mean thread CPU seconds of one kernel call, measured per benchmark iteration (manual time).
struct KernelTimes {
  std::map<int, double> eigen_s, gram_s, product_s;
};

template <class Kernel>
double time_kernel(benchmark::State& state, Kernel&& kernel) {
  double total = 0.0;
  long long calls = 0;
  for (auto _ : state) {
    const double start = thread_cpu_seconds();
    kernel();
    const double seconds = thread_cpu_seconds() - start;
    state.SetIterationTime(seconds);
    total += seconds;
    ++calls;
  }
  return calls > 0 ? total / static_cast<double>(calls) : 0.0;
}

void bench_nt_eigen(benchmark::State& state, int nk, KernelTimes* times) {
  const Eigen::MatrixXd a = spread_spd_matrix(nk + 2);
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
  bool ok = true;
  times->eigen_s[nk] = time_kernel(state, [&] {
    ok = qs::detail::symmetric_eigen_decomposition(a, values, vectors) && ok;
    benchmark::DoNotOptimize(vectors.data());
  });
  if (!ok) state.SkipWithError("symmetric_eigen_decomposition failed");
  state.counters["nk"] = nk;
  state.counters["order"] = nk + 2;
}

void bench_gram(benchmark::State& state, int nk, KernelTimes* times) {
  const Eigen::MatrixXd v = spread_spd_matrix(nk + 2);
  qs::detail::DiagonalSumGram gram(nk + 1);  // leading block of order L = n_k + 1
  times->gram_s[nk] = time_kernel(state, [&] {
    const Eigen::MatrixXd& g = gram.compute(v);
    benchmark::DoNotOptimize(g.data());
  });
  state.counters["nk"] = nk;
  state.counters["order"] = nk + 2;
}

void bench_product(benchmark::State& state, int nk, KernelTimes* times) {
  const Eigen::MatrixXd a = spread_spd_matrix(nk + 2), b = spread_spd_matrix(nk + 2);
  Eigen::MatrixXd c(nk + 2, nk + 2);
  times->product_s[nk] = time_kernel(state, [&] {
    c.noalias() = a * b;
    benchmark::DoNotOptimize(c.data());
  });
  state.counters["nk"] = nk;
  state.counters["order"] = nk + 2;
}

void bench_structured(benchmark::State& state, int nk, const KernelTimes* times) {
  qs::Options options;
  options.backend = qs::BackendKind::diagonal_sum;
  int iterations = 0;
  qs::SolverStatus status = qs::SolverStatus::numerical_error;
  double total = 0.0;
  long long runs = 0;
  for (auto _ : state) {
    const double start = thread_cpu_seconds();
    const qf::QFilterReducedProblem built = qf::build_qfilter_reduced_problem(paper_spec(nk));
    const qs::SolveResult result = qs::solve(built.problem, options);
    const double seconds = thread_cpu_seconds() - start;
    state.SetIterationTime(seconds);
    total += seconds;
    ++runs;
    iterations = result.iterations;
    status = result.status;
  }
  const double solve_s = runs > 0 ? total / static_cast<double>(runs) : 0.0;
  // The kernels of this n_k ran just before (registration order); NaN when filtered out.
  const auto measured = [nk](const std::map<int, double>& seconds) {
    const auto found = seconds.find(nk);
    return found == seconds.end() ? kNan : found->second;
  };
  const double eigen_s = measured(times->eigen_s);
  const double gram_s = measured(times->gram_s);
  const double product_s = measured(times->product_s);
  const double floor_s = iterations * (eigen_s + gram_s);
  state.counters["nk"] = nk;
  state.counters["ipm_iterations"] = iterations;
  state.counters["solve_s"] = solve_s;
  state.counters["eigen_s"] = eigen_s;
  state.counters["gram_s"] = gram_s;
  state.counters["product_s"] = product_s;
  state.counters["floor_s"] = floor_s;
  state.counters["floor_share"] = floor_s / solve_s;
  // The solve's time per iteration in units of one order-n product.
  state.counters["products_per_iteration"] = solve_s / iterations / product_s;
  state.SetLabel(std::string(qs::to_string(status)));
}

// With the default options, as the sweep's Q-filter points call it (automatic backend
// selection: the diagonal-sum backend for the reduced form).
void bench_design(benchmark::State& state, int nk) {
  const qf::QFilterSolveOptions options;
  double total = 0.0, solve_total = 0.0;
  long long runs = 0;
  std::string status;
  for (auto _ : state) {
    const double start = thread_cpu_seconds();
    const qf::QFilterDesign design = qf::design_optimal_qfilter(paper_spec(nk), options);
    const double seconds = thread_cpu_seconds() - start;
    state.SetIterationTime(seconds);
    total += seconds;
    solve_total += design.solve_time_s;
    ++runs;
    status = std::string(qf::to_string(design.status));
  }
  const double design_s = runs > 0 ? total / static_cast<double>(runs) : 0.0;
  const double solve_s = runs > 0 ? solve_total / static_cast<double>(runs) : 0.0;
  state.counters["nk"] = nk;
  state.counters["design_s"] = design_s;
  state.counters["solve_wall_s"] = solve_s;
  state.counters["outside_solve_s"] = design_s - solve_s;
  state.SetLabel(status);
}

void register_benchmarks(const FloorOptions& options, KernelTimes* times) {
  for (const int nk : options.nk_values) {
    const std::string suffix = "/nk:" + std::to_string(nk);
    benchmark::RegisterBenchmark(("kernel_nt_eigen" + suffix).c_str(), bench_nt_eigen, nk, times)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("kernel_gram" + suffix).c_str(), bench_gram, nk, times)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("kernel_product" + suffix).c_str(), bench_product, nk, times)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
    auto* solve =
        benchmark::RegisterBenchmark(("structured" + suffix).c_str(), bench_structured, nk, times)
            ->UseManualTime()
            ->Unit(benchmark::kMillisecond);
    if (nk >= 256) solve->Iterations(1);  // 0.6 s to 30 s per solve
    if (nk <= options.max_nk_design)
      benchmark::RegisterBenchmark(("design" + suffix).c_str(), bench_design, nk)
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond);
  }
}

}  // namespace

int main(int argc, char** argv) {
  FloorOptions options;
  qshape::bench::BenchCommandLine command_line(
      "Per-iteration kernels of the structured solve against the whole solve");
  CLI::App& app = command_line.app();
  app.add_option("--nk", options.nk_values, "Comma-separated FIR orders")
      ->delimiter(',')
      ->check(CLI::Range(1, 4096))
      ->capture_default_str();
  app.add_option("--max_nk_design", options.max_nk_design,
                 "Largest n_k whose whole design (with verification) is timed")
      ->capture_default_str();
  if (const auto stop = command_line.parse(argc, argv)) return *stop;
  std::vector<std::string> rest = app.remaining();
  if (!qshape::bench::start_benchmarks(argv[0], rest)) return 2;
  KernelTimes times;
  register_benchmarks(options, &times);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
