// Many point bounds on |Q|: the paper's notch Q filter (26.4 kHz, f0 1 kHz, bw 400 Hz, m 2, -50 dB
// at DC and Nyquist) with p more bounds |Q| <= -40 dB spread evenly over 6-13.2 kHz, designed by
// design_optimal_qfilter with its defaults (reduced form, diagonal-sum backend, HKM). Each bound
// is a second-order cone of three rows touching only the border of the PSD block, so the cost
// should grow about linearly in p (the target: p = 2048 at most 8x p = 256 at n_k 32).
//
// Counters: design seconds (wall, verification included), iterations, gamma, not_ok (designs
// not optimal or failing a verification check). Compare the rows of one run.
//
// Example: qfilter_bounds_bench --nk 32 --bounds 64,256,1024,2048
//          --benchmark_out=/tmp/bounds.json --benchmark_out_format=json
#include <chrono>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <CLI/CLI.hpp>

#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "support/bench_command_line.hpp"
#include "support/benchmark_start.hpp"

namespace qf = qshape::filters;

namespace {

qf::QFilterSpec bounds_bench_spec(int nk, int bounds) {
  qf::QFilterSpec spec = qf::QFilterSpec::paper_notch_bandwidth(26400.0, 1000.0, 400.0, 2, nk);
  for (int i = 0; i < bounds; ++i) {
    const double hz = bounds == 1 ? 6000.0 : 6000.0 + 7200.0 * i / (bounds - 1);
    spec.bounds.push_back(qf::QPointBound{hz, -40.0});
  }
  return spec;
}

void bench_bounds(benchmark::State& state, int nk, int bounds) {
  const qf::QFilterSpec spec = bounds_bench_spec(nk, bounds);
  double seconds = 0.0, iterations = 0.0, gamma = 0.0;
  int not_ok = 0, rounds = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const qf::QFilterDesign d = qf::design_optimal_qfilter(spec, qf::QFilterSolveOptions{});
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    iterations += d.iterations;
    gamma = d.gamma;
    not_ok += d.status != qf::QFilterStatus::optimal ||
              d.verification.overall() == qf::CheckOutcome::failed;
    ++rounds;
  }
  state.counters["design_s"] = seconds / rounds;
  state.counters["iterations"] = iterations / rounds;
  state.counters["gamma"] = gamma;
  state.counters["not_ok"] = not_ok;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> nks = {32};
  std::vector<int> bounds = {64, 256, 1024, 2048};
  int iterations = 3;
  qshape::bench::BenchCommandLine command_line(
      "Optimal Q filters with many point bounds on |Q|, p against time");
  CLI::App& app = command_line.app();
  app.add_option("--nk", nks, "FIR orders n_k")->delimiter(',')->check(CLI::Range(2, 4096));
  app.add_option("--bounds", bounds, "Numbers p of bounds between 6 and 13.2 kHz")
      ->delimiter(',')
      ->check(CLI::Range(1, 100000));
  app.add_option("--iterations", iterations, "Designs per row")->check(CLI::Range(1, 1000));
  if (const auto stop = command_line.parse(argc, argv)) return *stop;
  for (const int nk : nks)
    for (const int p : bounds)
      benchmark::RegisterBenchmark(
          ("qfilter_bounds/nk:" + std::to_string(nk) + "/p:" + std::to_string(p)).c_str(),
          bench_bounds, nk, p)
          ->Iterations(iterations)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
  std::vector<std::string> rest = app.remaining();
  if (!qshape::bench::start_benchmarks(argv[0], rest)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
