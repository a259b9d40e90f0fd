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
// route on the structured backend, the bands as further diagonal-sum blocks), iterations, and the
// ratios band / points. not_ok counts designs that were not optimal or failed a verification
// check.
//
// Example: qfilter_band_bench --nk 8,16,32,64,128 --benchmark_out=/tmp/band.json
//          --benchmark_out_format=json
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
  double iterations = 0.0;
  int not_ok = 0;
};

void bench_band_routes(benchmark::State& state, int nk) {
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
  int round = 0;
  for (auto _ : state) {
    for (std::size_t k = 0; k < routes.size(); ++k) {
      BandRoute& r = routes[(k + static_cast<std::size_t>(round)) % routes.size()];
      const auto start = std::chrono::steady_clock::now();
      const qf::QFilterDesign d = qf::design_optimal_qfilter(r.spec, qf::QFilterSolveOptions{});
      r.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      r.iterations += d.iterations;
      r.not_ok += d.status != qf::QFilterStatus::optimal ||
                  d.verification.overall() == qf::CheckOutcome::failed;
    }
    ++round;
  }
  const double n = static_cast<double>(round);
  for (const BandRoute& r : routes) {
    state.counters[std::string(r.name) + "_s"] = r.seconds / n;
    state.counters[std::string(r.name) + "_iterations"] = r.iterations / n;
    state.counters[std::string(r.name) + "_not_ok"] = r.not_ok;
  }
  state.counters["ratio_one_band_over_points"] = routes[1].seconds / routes[0].seconds;
  state.counters["ratio_two_bands_over_points"] = routes[2].seconds / routes[0].seconds;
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
  if (const auto stop = command_line.parse(argc, argv)) return *stop;
  for (const int nk : nks)
    benchmark::RegisterBenchmark(("qfilter_band/nk:" + std::to_string(nk)).c_str(),
                                 bench_band_routes, nk)
        ->Iterations(iterations)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  std::vector<std::string> rest = app.remaining();
  if (!qshape::bench::start_benchmarks(argv[0], rest)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
