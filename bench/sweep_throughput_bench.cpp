// Sweep throughput: optimal Q-filter design points at n_k = 32 with the paper's
// constraints (-50 dB at DC and Nyquist), run through the sweep runner exactly as
// `qshape sweep` runs them (point generation, thread pool, evaluation with its verification,
// atomic points.csv/jsonl), with --jobs 1 and --jobs 2 side by side in one run.
//
//   sweep/jobs:J   one whole sweep of --points points per iteration (wall time, UseRealTime);
//                  counters points_per_s and seconds_per_point.
//
// The points vary f0 over [500, 3500] Hz (bandwidth 400 Hz, m 2), so no two solves are the same
// problem. Each iteration writes a fresh sweep directory under --work_dir (removed afterwards).
// The scaling 2 jobs / 1 job is the ratio of the two rows' points_per_s from the same run.
//
// Example: sweep_throughput_bench --points=200 --benchmark_out=/tmp/sweep.json
//          --benchmark_out_format=json
#include <atomic>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "support/bench_command_line.hpp"
#include "support/benchmark_start.hpp"
#include "sweep/point_evaluator.hpp"
#include "sweep/sweep_runner.hpp"
#include "sweep/sweep_spec.hpp"

namespace fs = std::filesystem;
namespace qe = qshape::experiments;

namespace {

struct ThroughputOptions {
  int points = 200;
  int nk = 32;
  fs::path work_dir = fs::temp_directory_path() / "qshape_sweep_throughput";
};

std::string sweep_text(const ThroughputOptions& o) {
  return fmt::format(
      "name = \"throughput\"\n"
      "base = \"qfilter\"\n"
      "metrics = [\"gamma\", \"hinf_sensitivity_factor\", \"q_db_dc\", \"q_db_nyquist\"]\n"
      "[parameters]\n"
      "fs_hz = 26400.0\nbw_hz = 400.0\nm = 2\nnk = {}\n"
      "[axes]\n"
      "f0_hz = {{ from = 500.0, to = 3500.0, count = {} }}\n",
      o.nk, o.points);
}

void bench_sweep(benchmark::State& state, const ThroughputOptions* options, int jobs) {
  const qe::SweepSpec spec =
      qe::parse_sweep_spec(sweep_text(*options), "throughput.toml", qe::describe_experiment);
  const std::unique_ptr<qe::PointEvaluator> evaluator = qe::make_point_evaluator(spec);
  static std::atomic<int> run_counter{0};
  long long points = 0, not_ok = 0;
  double seconds = 0.0;
  for (auto _ : state) {
    const fs::path out =
        options->work_dir / fmt::format("jobs{}_{}", jobs, run_counter.fetch_add(1));
    qe::SweepRunOptions run;
    run.jobs = jobs;
    const qe::SweepRunSummary summary = qe::run_sweep(spec, *evaluator, out, run);
    points += summary.evaluated;
    not_ok += summary.not_ok;
    seconds += summary.seconds;
    state.PauseTiming();
    fs::remove_all(out);
    state.ResumeTiming();
  }
  state.counters["points_per_s"] = seconds > 0.0 ? static_cast<double>(points) / seconds : 0.0;
  state.counters["seconds_per_point"] = points > 0 ? seconds / static_cast<double>(points) : 0.0;
  state.counters["points"] = static_cast<double>(points);
  state.counters["not_ok"] = static_cast<double>(not_ok);
  state.counters["jobs"] = jobs;
  state.counters["nk"] = options->nk;
}

}  // namespace

int main(int argc, char** argv) {
  ThroughputOptions options;
  qshape::bench::BenchCommandLine command_line(
      "Sweep throughput: Q-filter design points per second, 1 and 2 jobs");
  CLI::App& app = command_line.app();
  app.add_option("--points", options.points, "Points per sweep (f0 from 500 to 3500 Hz)")
      ->check(CLI::Range(2, 1000000));
  app.add_option("--nk", options.nk, "FIR order n_k of every point")->check(CLI::Range(1, 4096));
  app.add_option("--work_dir", options.work_dir, "Scratch directory for the sweep outputs");
  if (const auto stop = command_line.parse(argc, argv)) return *stop;
  fs::create_directories(options.work_dir);
  for (int jobs : {1, 2}) {
    benchmark::RegisterBenchmark(fmt::format("sweep/jobs:{}", jobs).c_str(), bench_sweep, &options,
                                 jobs)
        ->Unit(benchmark::kSecond)
        ->UseRealTime()
        ->Iterations(1);
  }
  std::vector<std::string> rest = app.remaining();
  if (!qshape::bench::start_benchmarks(argv[0], rest)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  fs::remove_all(options.work_dir);
  return 0;
}
