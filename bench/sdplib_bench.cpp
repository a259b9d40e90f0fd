// SDPLIB timings: qshape's engine against CSDP and SDPA on the files of ../shared/sdplib, side by
// side in one run (for each problem: qshape, then csdp, then sdpa).
//
// Time measured: CPU time of the solve (user + system), not wall clock, because the benchmark
// machines are shared; wall clock is reported as the counter wall_s. qshape: thread CPU time of
// read_sdpa_file + solve in this process. CSDP/SDPA: rusage of the child process (which includes
// reading the file and process start-up, about a millisecond), run single-threaded
// (bench/support/process_timer.hpp; sdpa -numThreads 1) to match qshape.
// Skipped: csdp or sdpa when /usr/bin/csdp or /usr/bin/sdpa is absent; everything without
// ../shared/sdplib.
//
// Besides Google Benchmark's own output, writes a table of time ratios (qshape / other) and their
// geometric means: --table_out=PATH (default sdplib_bench_table) writes PATH.json and PATH.csv.
// Example: sdplib_bench --benchmark_filter='truss|hinf' --table_out=/tmp/sdplib
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include "qshape/solver/io/sdpa_format.hpp"
#include "qshape/solver/solve.hpp"
#include "support/allocator_context.hpp"
#include "support/blas_context.hpp"
#include "support/process_timer.hpp"

namespace {

namespace fs = std::filesystem;
using namespace qshape::solver;
using qshape::bench::ProcessRun;
using qshape::bench::run_process;
using qshape::bench::thread_cpu_seconds;

constexpr const char* csdp_binary = "/usr/bin/csdp";
constexpr const char* sdpa_binary = "/usr/bin/sdpa";

void bench_qshape(benchmark::State& state, fs::path file) {
  SolverStatus status = SolverStatus::numerical_error;
  int iterations = 0;
  for (auto _ : state) {
    const auto wall_start = std::chrono::steady_clock::now();
    const double cpu_start = thread_cpu_seconds();
    const io::ProblemFile problem = io::read_sdpa_file(file);
    const SolveResult result = solve(problem.problem);
    state.SetIterationTime(thread_cpu_seconds() - cpu_start);
    state.counters["wall_s"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    status = result.status;
    iterations = result.iterations;
  }
  state.counters["solved"] = is_solved(status) ? 1 : 0;
  state.counters["ipm_iterations"] = iterations;
  state.SetLabel(std::string(to_string(status)));
}

void bench_process(benchmark::State& state, std::vector<std::string> argv) {
  if (!fs::exists(argv[0])) {
    state.SkipWithError((argv[0] + " not installed").c_str());
    for (auto _ : state) {
    }
    return;
  }
  ProcessRun run;
  for (auto _ : state) {
    run = run_process(argv);
    state.SetIterationTime(run.cpu_s);
    state.counters["wall_s"] = run.wall_s;
  }
  state.counters["exit_code"] = run.exit_code;
}

// Records every run (name -> seconds per iteration) for the ratio table.
class TableReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.error_occurred || run.run_type != Run::RT_Iteration) continue;
      // Keyed by the registered name "solver/problem" (without "/iterations:1/manual_time").
      const std::string& name = run.run_name.function_name;
      seconds_[name] = run.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(run.time_unit);
      if (!run.report_label.empty()) labels_[name] = run.report_label;
    }
    ConsoleReporter::ReportRuns(runs);
  }
  const std::map<std::string, double>& seconds() const { return seconds_; }
  const std::map<std::string, std::string>& labels() const { return labels_; }

 private:
  std::map<std::string, double> seconds_;
  std::map<std::string, std::string> labels_;
};

std::string benchmark_name(const std::string& solver, const std::string& problem) {
  return solver + "/" + problem;
}

void write_table(const TableReporter& reporter, const std::vector<std::string>& problems,
                 const std::string& prefix) {
  nlohmann::json rows = nlohmann::json::array();
  std::ofstream csv(prefix + ".csv");
  csv << "problem,qshape_status,qshape_s,csdp_s,sdpa_s,ratio_vs_csdp,ratio_vs_sdpa\n";
  std::map<std::string, std::pair<double, int>> log_sums;  // other -> (sum log ratio, count)
  const auto find = [&](const std::string& solver, const std::string& problem) {
    const auto it = reporter.seconds().find(benchmark_name(solver, problem));
    return it == reporter.seconds().end() ? std::nan("") : it->second;
  };
  for (const std::string& problem : problems) {
    const double q = find("qshape", problem);
    if (std::isnan(q)) continue;
    const auto label = reporter.labels().find(benchmark_name("qshape", problem));
    const std::string status = label == reporter.labels().end() ? "" : label->second;
    nlohmann::json row{{"problem", problem}, {"qshape_status", status}, {"qshape_s", q}};
    csv << problem << "," << status << "," << q;
    for (const std::string other : {"csdp", "sdpa"}) {
      const double t = find(other, problem);
      const double ratio = q / t;
      row[other + "_s"] = std::isnan(t) ? nlohmann::json(nullptr) : nlohmann::json(t);
      row["ratio_vs_" + other] =
          std::isfinite(ratio) ? nlohmann::json(ratio) : nlohmann::json(nullptr);
      csv << "," << (std::isnan(t) ? "" : std::to_string(t));
      if (std::isfinite(ratio) && ratio > 0) {
        log_sums[other].first += std::log(ratio);
        ++log_sums[other].second;
      }
    }
    csv << "," << row["ratio_vs_csdp"].dump() << "," << row["ratio_vs_sdpa"].dump() << "\n";
    rows.push_back(row);
  }
  nlohmann::json table{{"time", "CPU seconds per solve (see sdplib_bench.cpp)"}, {"rows", rows}};
  for (const auto& [other, sums] : log_sums) {
    const double geomean = std::exp(sums.first / sums.second);
    table["geometric_mean_ratio_vs_" + other] = geomean;
    table["problems_compared_vs_" + other] = sums.second;
    std::cout << "geometric mean time ratio qshape / " << other << " = " << geomean << " over "
              << sums.second << " problems" << (other == "csdp" ? " (target <= 1.0)" : "") << "\n";
  }
  std::ofstream(prefix + ".json") << table.dump(2) << "\n";
  std::cout << "wrote " << prefix << ".json and " << prefix << ".csv\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::string table_prefix = "sdplib_bench_table";
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--table_out=", 0) == 0) {
      table_prefix = arg.substr(12);
    } else {
      args.push_back(argv[i]);
    }
  }
  const fs::path dir = fs::path(QSHAPE_SHARED_DIR) / "sdplib";
  std::vector<std::string> problems;
  if (fs::exists(dir)) {
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.path().extension() == ".dat-s") problems.push_back(entry.path().stem().string());
  } else {
    std::cerr << "sdplib_bench: " << dir << " not found: nothing to time\n";
  }
  std::sort(problems.begin(), problems.end());
  for (const std::string& problem : problems) {
    const fs::path file = dir / (problem + ".dat-s");
    benchmark::RegisterBenchmark(("qshape/" + problem).c_str(), bench_qshape, file)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1);
    benchmark::RegisterBenchmark(("csdp/" + problem).c_str(), bench_process,
                                 std::vector<std::string>{csdp_binary, file.string()})
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1);
    benchmark::RegisterBenchmark(("sdpa/" + problem).c_str(), bench_process,
                                 std::vector<std::string>{sdpa_binary, "-ds", file.string(), "-o",
                                                          "/dev/null", "-numThreads", "1"})
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1);
  }
  int count = static_cast<int>(args.size());
  benchmark::Initialize(&count, args.data());
  qshape::bench::tune_allocator_and_add_context();
  qshape::bench::add_blas_context();
  TableReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  write_table(reporter, problems, table_prefix);
  benchmark::Shutdown();
  return 0;
}
