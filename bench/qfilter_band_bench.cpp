// Band bounds against the point lists they replace: the paper's notch Q filter (26.4 kHz, f0 1 kHz,
// bw 400 Hz, m 2, -50 dB at DC) with |Q| <= -50 dB above 11 kHz and |Q| <= -30 dB on 6-8 kHz,
// given three ways, side by side in each iteration (the routes alternate which goes first):
//
//   points     the point list of experiments/configs/paper.toml (11, 12, 12.7 kHz and Nyquist)
//              and 6, 7, 8 kHz at -30 dB
//   one_band   q-band:11000-13200:-50 and the three -30 dB points
//   two_bands  q-band:11000-13200:-50 and q-band:6000-8000:-30
//
// Counters per route: wall seconds per design (design_optimal_qfilter with its defaults: every
// route on the structured backend, the bands as further diagonal-sum blocks), the solver's part of
// it (_solve_s), iterations, and the ratios band / points of the whole designs. not_ok counts
// designs that were not optimal or failed a verification check.
//
// Up to --general_max_nk, each round also solves the two-band problem by general solvers, from
// the reduced form's SDPA dual (build_qfilter_reduced_sdpa_dual, one LMI per Gram block):
//   generic_dual  the generic engine in process (Schur backend, CSDP's direction hkm_dual), wall
//                 seconds of solver::solve;
//   csdp_dual     CSDP 6.2 as a single-threaded process on the file (CPU seconds, start-up and
//                 file reading included), when /usr/bin/csdp is installed;
// with their iterations, not_ok (not optimal / not "success") and their ratios to two_bands_solve_s
// (the engine's part of the two-band design, QFilterDesign::solve_time_s: no problem building and
// no verification, which the general solvers do not do either).
//
// Example: qfilter_band_bench --nk 8,16,32,64,128 --benchmark_out=/tmp/band.json
//          --benchmark_out_format=json
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <CLI/CLI.hpp>

#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "qshape/filters/qdesign/qfilter_reduced_problem.hpp"
#include "qshape/solver/io/sdpa_format.hpp"
#include "qshape/solver/solve.hpp"
#include "support/bench_command_line.hpp"
#include "support/benchmark_start.hpp"
#include "support/external_sdp_solver.hpp"

namespace qf = qshape::filters;
namespace qs = qshape::solver;
namespace fs = std::filesystem;

namespace {

qf::QFilterSpec band_bench_spec(int nk, std::vector<qf::FrequencyBound> extra) {
  qf::QFilterSpec spec = qf::QFilterSpec::paper_notch_bandwidth(26400.0, 1000.0, 400.0, 2, nk);
  spec.bounds = {qf::QPointBound{0.0, -50.0}};
  for (qf::FrequencyBound& b : extra) spec.bounds.push_back(std::move(b));
  return spec;
}

struct BandRoute {
  const char* name;
  qf::QFilterSpec spec;
  double seconds = 0.0;
  double solve_seconds = 0.0;  // the engine's part (QFilterDesign::solve_time_s)
  double iterations = 0.0;
  int not_ok = 0;
};

struct GeneralSolvers {
  int max_nk = 128;          // largest n_k of the general solvers' rows
  fs::path work_dir;         // where the SDPA file and CSDP's output go
  double timeout_s = 600.0;  // CSDP's wall-clock limit
};

// The general solvers' totals over the rounds (see the header).
struct GeneralRuns {
  double generic_s = 0.0, generic_iterations = 0.0;
  int generic_not_ok = 0;
  double csdp_s = 0.0, csdp_iterations = 0.0;
  int csdp_not_ok = 0;
  bool csdp = false;
};

void run_general_solvers(const qf::QFilterReducedSdpaDual& dual, const fs::path& file,
                         const GeneralSolvers& general, GeneralRuns& runs) {
  qs::Options options;
  options.backend = qs::BackendKind::schur;
  options.psd_direction = qs::PsdDirection::hkm_dual;
  const auto start = std::chrono::steady_clock::now();
  const qs::SolveResult r = qs::solve(dual.problem, options);
  runs.generic_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  runs.generic_iterations += r.iterations;
  runs.generic_not_ok += r.status != qs::SolverStatus::optimal;
  if (!runs.csdp) return;
  fs::path output = file;
  output.replace_extension(".csdp.out");
  const qshape::bench::ExternalSdpRun run = qshape::bench::run_external_sdp_solver(
      qshape::bench::ExternalSdpSolver::csdp, file, output, general.timeout_s);
  runs.csdp_s += run.process.cpu_s;
  runs.csdp_iterations += run.report.iterations;
  runs.csdp_not_ok += run.report.status != "success";
}

void bench_band_routes(benchmark::State& state, int nk, const GeneralSolvers& general) {
  const std::vector<qf::FrequencyBound> mid_points = {qf::QPointBound{6000.0, -30.0},
                                                      qf::QPointBound{7000.0, -30.0},
                                                      qf::QPointBound{8000.0, -30.0}};
  std::vector<qf::FrequencyBound> points = mid_points;
  for (const double hz : {11000.0, 12000.0, 12700.0, 13200.0})
    points.push_back(qf::QPointBound{hz, -50.0});
  std::vector<qf::FrequencyBound> one_band = mid_points;
  one_band.push_back(qf::QBandBound{11000.0, 13200.0, -50.0});
  std::vector<BandRoute> routes = {
      {"points", band_bench_spec(nk, points)},
      {"one_band", band_bench_spec(nk, one_band)},
      {"two_bands", band_bench_spec(nk, {qf::QBandBound{6000.0, 8000.0, -30.0},
                                         qf::QBandBound{11000.0, 13200.0, -50.0}})},
  };
  const bool with_general = nk <= general.max_nk;
  GeneralRuns general_runs;
  general_runs.csdp =
      with_general && qshape::bench::is_installed(qshape::bench::ExternalSdpSolver::csdp);
  qf::QFilterReducedSdpaDual dual;
  const fs::path file = general.work_dir / ("band_nk" + std::to_string(nk) + ".dat-s");
  if (with_general) {
    dual = qf::build_qfilter_reduced_sdpa_dual(qf::build_qfilter_reduced_problem(routes[2].spec));
    if (general_runs.csdp) {
      fs::create_directories(general.work_dir);
      qs::io::write_sdpa_file(dual.problem, file);
    }
  }
  int round = 0;
  for (auto _ : state) {
    for (std::size_t k = 0; k < routes.size(); ++k) {
      BandRoute& r = routes[(k + static_cast<std::size_t>(round)) % routes.size()];
      const auto start = std::chrono::steady_clock::now();
      const qf::QFilterDesign d = qf::design_optimal_qfilter(r.spec, qf::QFilterSolveOptions{});
      r.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      r.solve_seconds += d.solve_time_s;
      r.iterations += d.iterations;
      r.not_ok += d.status != qf::QFilterStatus::optimal ||
                  d.verification.overall() == qf::CheckOutcome::failed;
    }
    if (with_general) run_general_solvers(dual, file, general, general_runs);
    ++round;
  }
  const double n = static_cast<double>(round);
  for (const BandRoute& r : routes) {
    state.counters[std::string(r.name) + "_s"] = r.seconds / n;
    state.counters[std::string(r.name) + "_solve_s"] = r.solve_seconds / n;
    state.counters[std::string(r.name) + "_iterations"] = r.iterations / n;
    state.counters[std::string(r.name) + "_not_ok"] = r.not_ok;
  }
  state.counters["ratio_one_band_over_points"] = routes[1].seconds / routes[0].seconds;
  state.counters["ratio_two_bands_over_points"] = routes[2].seconds / routes[0].seconds;
  if (!with_general) return;
  state.counters["generic_dual_s"] = general_runs.generic_s / n;
  state.counters["generic_dual_iterations"] = general_runs.generic_iterations / n;
  state.counters["generic_dual_not_ok"] = general_runs.generic_not_ok;
  state.counters["ratio_generic_dual_over_two_bands"] =
      general_runs.generic_s / routes[2].solve_seconds;
  if (!general_runs.csdp) return;
  state.counters["csdp_dual_s"] = general_runs.csdp_s / n;
  state.counters["csdp_dual_iterations"] = general_runs.csdp_iterations / n;
  state.counters["csdp_dual_not_ok"] = general_runs.csdp_not_ok;
  state.counters["ratio_csdp_dual_over_two_bands"] = general_runs.csdp_s / routes[2].solve_seconds;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> nks = {8, 16, 32, 64, 128};
  int iterations = 2;
  qshape::bench::BenchCommandLine command_line(
      "Band bounds against the point list they replace, side by side");
  CLI::App& app = command_line.app();
  app.add_option("--nk", nks, "FIR orders n_k")->delimiter(',')->check(CLI::Range(2, 4096));
  app.add_option("--iterations", iterations, "Rounds of the three designs per n_k")
      ->check(CLI::Range(1, 1000));
  GeneralSolvers general;
  general.work_dir = fs::temp_directory_path() / "qshape_band_bench";
  app.add_option("--general_max_nk", general.max_nk,
                 "Largest n_k at which the generic engine and CSDP solve the two-band problem too")
      ->capture_default_str();
  app.add_option("--work_dir", general.work_dir, "Directory of the SDPA file and CSDP's output")
      ->capture_default_str();
  app.add_option("--process_timeout_s", general.timeout_s, "CSDP's wall-clock limit")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  if (const auto stop = command_line.parse(argc, argv)) return *stop;
  for (const int nk : nks)
    benchmark::RegisterBenchmark(("qfilter_band/nk:" + std::to_string(nk)).c_str(),
                                 bench_band_routes, nk, general)
        ->Iterations(iterations)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  std::vector<std::string> rest = app.remaining();
  if (!qshape::bench::start_benchmarks(argv[0], rest)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
