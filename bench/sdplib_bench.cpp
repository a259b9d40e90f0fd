// SDPLIB timings: qshape's engine against CSDP and SDPA on the files of one SDPLIB directory of
// ../shared, side by side in one run (for each problem: qshape, csdp, sdpa, then optionally the
// qshape command line as a process).
//
// Time measured: CPU time of the solve (user + system), not wall clock, because the benchmark
// machines are shared; wall clock is reported as the counter wall_s. qshape: thread CPU time of
// read_sdpa_file + solve in this process. CSDP/SDPA: rusage of the child process (which includes
// reading the file and process start-up, about a millisecond), run single-threaded
// (bench/support/process_timer.hpp; sdpa -numThreads 1) to match qshape. Children also report
// their peak resident set size (counter max_rss_mb, MiB, from their rusage, taken by
// support/rusage_launcher.cpp so that this process's own memory is not counted in).
//
// Flags (besides Google Benchmark's own, e.g. --benchmark_filter):
//   --set=sdplib|sdplib-large  the directory of ../shared to read (default sdplib).
//   --problems=a,b,c           only these problems (file stems).
//   --qshape_binary=PATH       also run `PATH solve --json FILE` (build/release/experiments/qshape)
//                              as a child like CSDP: rows qshape_process/<problem>, so qshape's
//                              whole-process CPU time and peak memory compare with CSDP's.
//   --timeout_s=S              wall-clock limit of every child; a child that reaches it is
//                              killed and its row reported as timed_out (an error, not a time).
//                              The in-process solve takes it as Options::time_limit_s.
//   --table_out=PATH           the ratio table (qshape / other, and their geometric means),
//                              PATH.json and PATH.csv (default sdplib_bench_table); columns in
//                              support/sdplib_table.hpp.
// Skipped: csdp or sdpa when /usr/bin/csdp or /usr/bin/sdpa is absent; everything, with a
// message, when the directory of the set is absent.
// Example: sdplib_bench --set=sdplib-large --problems=qap8,mcp250-2 --timeout_s=120
//            --qshape_binary=build/release/experiments/qshape --table_out=/tmp/sdplib_large
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "qshape/solver/io/sdpa_format.hpp"
#include "qshape/solver/solve.hpp"
#include "support/bench_command_line.hpp"
#include "support/benchmark_start.hpp"
#include "support/external_sdp_solver.hpp"
#include "support/process_timer.hpp"
#include "support/sdplib_table.hpp"

namespace {

namespace fs = std::filesystem;
namespace qb = qshape::bench;
using namespace qshape::solver;

struct BenchOptions {
  std::string set = "sdplib";         // sdplib or sdplib-large, a directory of QSHAPE_SHARED_DIR
  std::vector<std::string> problems;  // file stems; empty: every .dat-s of the set
  fs::path qshape_binary;             // empty: no qshape_process rows
  double timeout_s = std::numeric_limits<double>::infinity();  // per child, wall clock
  std::string table_prefix = "sdplib_bench_table";
  // Throws std::invalid_argument naming the flag.
  void validate() const {
    if (set != "sdplib" && set != "sdplib-large")
      throw std::invalid_argument("--set: must be sdplib or sdplib-large, not " + set);
    if (!qshape_binary.empty() && !fs::is_regular_file(qshape_binary))
      throw std::invalid_argument("--qshape_binary: " + qshape_binary.string() + " not found");
    if (!(timeout_s > 0.0)) throw std::invalid_argument("--timeout_s: must be > 0");
  }
};

constexpr double kMiB = 1024.0 * 1024.0;

// A file for a child's stdout, unique to this process and row; removed by the caller.
fs::path stdout_file(const std::string& solver, const std::string& problem) {
  return fs::temp_directory_path() /
         ("sdplib_bench." + std::to_string(getpid()) + "." + solver + "." + problem + ".out");
}

std::string read_all(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Records a finished child in the benchmark's counters and in `entry`. Returns false (after
// SkipWithError) when it did not exit, so that no time is reported for it.
bool record_process(benchmark::State& state, const qb::ProcessRun& run, qb::SdplibEntry& entry) {
  const bool finished =
      run.outcome == qb::ProcessOutcome::exited || run.outcome == qb::ProcessOutcome::signalled;
  if (finished && run.max_rss_bytes >= 0)
    entry.max_rss_mb = static_cast<double>(run.max_rss_bytes) / kMiB;
  state.counters["wall_s"] = run.wall_s;
  if (std::isfinite(entry.max_rss_mb)) state.counters["max_rss_mb"] = entry.max_rss_mb;
  state.counters["exit_code"] = run.exit_code;
  if (run.outcome == qb::ProcessOutcome::exited) {
    entry.cpu_s = run.cpu_s;
    entry.wall_s = run.wall_s;
    state.SetIterationTime(run.cpu_s);
    return true;
  }
  entry.status = std::string(qb::to_string(run.outcome));
  std::ostringstream message;
  message << entry.status << " after " << run.wall_s << " s wall clock";
  state.SkipWithError(message.str().c_str());
  return false;
}

// The in-process solve gets --timeout_s as its time limit (status max_iterations when reached).
void bench_qshape(benchmark::State& state, fs::path file, double timeout_s,
                  qb::SdplibEntry* entry) {
  Options options;
  options.time_limit_s = timeout_s;
  SolverStatus status = SolverStatus::numerical_error;
  int iterations = 0;
  for (auto _ : state) {
    const auto wall_start = std::chrono::steady_clock::now();
    const double cpu_start = qb::thread_cpu_seconds();
    const io::ProblemFile problem = io::read_sdpa_file(file);
    const SolveResult result = solve(problem.problem, options);
    entry->cpu_s = qb::thread_cpu_seconds() - cpu_start;
    state.SetIterationTime(entry->cpu_s);
    entry->wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    state.counters["wall_s"] = entry->wall_s;
    status = result.status;
    iterations = result.iterations;
  }
  entry->status = std::string(to_string(status));
  entry->iterations = iterations;
  state.counters["solved"] = is_solved(status) ? 1 : 0;
  state.counters["ipm_iterations"] = iterations;
  state.SetLabel(entry->status);
}

void bench_external(benchmark::State& state, qb::ExternalSdpSolver solver, fs::path file,
                    double timeout_s, qb::SdplibEntry* entry) {
  if (!qb::is_installed(solver)) {
    state.SkipWithError((qb::binary_path(solver).string() + " not installed").c_str());
    for (auto _ : state) {
    }
    return;
  }
  const std::string name(qb::to_string(solver));
  const fs::path out = stdout_file(name, file.stem().string());
  for (auto _ : state) {
    const qb::ExternalSdpRun run = qb::run_external_sdp_solver(solver, file, out, timeout_s);
    if (!record_process(state, run.process, *entry)) break;
    entry->status = run.report.status;
    entry->iterations = run.report.iterations;
    state.counters["solved"] = run.report.solved ? 1 : 0;
    state.counters["ipm_iterations"] = run.report.iterations;
    state.SetLabel(entry->status);
  }
  fs::remove(out);
}

// `qshape solve --json FILE` as a child; status and iterations from the JSON on its stdout
// (experiments/src/commands/solve_command.cpp).
void bench_qshape_process(benchmark::State& state, fs::path binary, fs::path file, double timeout_s,
                          qb::SdplibEntry* entry) {
  qb::ProcessOptions options;
  options.stdout_path = stdout_file(qb::kQshapeProcess, file.stem().string());
  options.timeout_s = timeout_s;
  for (auto _ : state) {
    const qb::ProcessRun run =
        qb::run_process({binary.string(), "solve", "--json", file.string()}, options);
    if (!record_process(state, run, *entry)) break;
    const nlohmann::json result =
        nlohmann::json::parse(read_all(options.stdout_path), nullptr, /*allow_exceptions=*/false);
    if (result.is_object() && result.contains("status") && result["status"].is_string()) {
      entry->status = result["status"].get<std::string>();
      entry->iterations = result.value("iterations", -1);
    } else {
      entry->status = "no_output";  // e.g. the file was rejected (exit code 2)
    }
    const bool solved = entry->status == "optimal" || entry->status == "almost_optimal";
    state.counters["solved"] = solved ? 1 : 0;  // is_solved() of the status name
    state.counters["ipm_iterations"] = entry->iterations;
    state.SetLabel(entry->status);
  }
  fs::remove(options.stdout_path);
}

// The problems of the set (sorted stems), restricted to options.problems when given. Throws
// std::invalid_argument for a requested problem without a file.
std::vector<std::string> list_problems(const fs::path& dir, const BenchOptions& options) {
  std::vector<std::string> problems;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".dat-s") problems.push_back(entry.path().stem().string());
  std::sort(problems.begin(), problems.end());
  if (options.problems.empty()) return problems;
  for (const std::string& wanted : options.problems)
    if (!std::binary_search(problems.begin(), problems.end(), wanted))
      throw std::invalid_argument("--problems: no file " + (dir / (wanted + ".dat-s")).string());
  std::vector<std::string> selected = options.problems;
  std::sort(selected.begin(), selected.end());
  selected.erase(std::unique(selected.begin(), selected.end()), selected.end());
  return selected;
}

void register_benchmarks(const fs::path& dir, const std::vector<std::string>& problems,
                         const BenchOptions& options, qb::SdplibResults* results) {
  const auto configure = [](benchmark::internal::Benchmark* b) {
    b->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);
  };
  for (const std::string& problem : problems) {
    const fs::path file = dir / (problem + ".dat-s");
    // std::map never moves its elements, so the pointers stay valid while more are added.
    auto& row = (*results)[problem];
    configure(benchmark::RegisterBenchmark((std::string(qb::kQshape) + "/" + problem).c_str(),
                                           bench_qshape, file, options.timeout_s,
                                           &row[qb::kQshape]));
    for (const auto solver : {qb::ExternalSdpSolver::csdp, qb::ExternalSdpSolver::sdpa}) {
      const std::string name(qb::to_string(solver));
      configure(benchmark::RegisterBenchmark((name + "/" + problem).c_str(), bench_external, solver,
                                             file, options.timeout_s, &row[name]));
    }
    if (!options.qshape_binary.empty())
      configure(benchmark::RegisterBenchmark(
          (std::string(qb::kQshapeProcess) + "/" + problem).c_str(), bench_qshape_process,
          options.qshape_binary, file, options.timeout_s, &row[qb::kQshapeProcess]));
  }
}

// Drops the entries of rows that did not run (filtered out), and the problems left empty.
void drop_unmeasured(qb::SdplibResults& results) {
  for (auto it = results.begin(); it != results.end();) {
    std::erase_if(it->second, [](const auto& item) { return item.second.status.empty(); });
    it = it->second.empty() ? results.erase(it) : std::next(it);
  }
}

}  // namespace

int main(int argc, char** argv) {
  BenchOptions options;
  qb::BenchCommandLine command_line("SDPLIB: qshape against CSDP and SDPA, side by side");
  CLI::App& app = command_line.app();
  app.add_option("--set", options.set, "sdplib or sdplib-large (a directory of ../shared)")
      ->capture_default_str();
  app.add_option("--problems", options.problems, "Only these problems (file stems)")
      ->delimiter(',');
  app.add_option("--qshape_binary", options.qshape_binary,
                 "The qshape command line, also timed as a process (qshape_process rows)");
  app.add_option("--timeout_s", options.timeout_s, "Wall-clock limit of every child process");
  app.add_option("--table_out", options.table_prefix, "Ratio table: PATH.json and PATH.csv")
      ->capture_default_str();
  if (const auto stop = command_line.parse(argc, argv)) return *stop;
  const fs::path dir = fs::path(QSHAPE_SHARED_DIR) / options.set;
  qb::SdplibResults results;
  try {
    options.validate();
    if (!options.qshape_binary.empty()) options.qshape_binary = fs::absolute(options.qshape_binary);
    if (fs::is_directory(dir)) {
      register_benchmarks(dir, list_problems(dir, options), options, &results);
    } else {
      std::cerr << "sdplib_bench: " << dir << " not found: nothing to time\n";
    }
  } catch (const std::invalid_argument& error) {
    std::cerr << "sdplib_bench: error: " << error.what() << "\n";
    return 2;
  }
  std::vector<std::string> rest = app.remaining();
  if (!qb::start_benchmarks(argv[0], rest)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  drop_unmeasured(results);
  try {
    qb::write_sdplib_table(results, options.table_prefix, std::cout);
  } catch (const std::runtime_error& error) {
    std::cerr << "sdplib_bench: error: " << error.what() << "\n";
    benchmark::Shutdown();
    return 1;
  }
  benchmark::Shutdown();
  return 0;
}
