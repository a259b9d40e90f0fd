// The model fit (qshape::filters::fit) side by side in one run:
//   model_set/single_start   the 200 noisy random models of tests/reference/plants/fit_models
//                            with one start (the SK fit alone: vector_fitting_iterations = 0,
//                            perturbed_starts = 0), as the fit was before the multi-start
//   model_set/multi_start    the same with the default options (SK, vector fitting, perturbed)
//   paper_nominal            fit_paper_nominal_models: the paper's P1 and P2 fits and their NMP
//                            zero replacement (filters/plants/paper_nominal.hpp)
// Time: wall-clock of the fits only; the reference refinement from each true model
// (refine_frequency_response) runs with the timer paused.
// Counters (model_set): success (fraction of models whose final cost is within 1.02x of the
// best of the fit and the true-model refinement), worst_ratio, mean_ratio, warned (fraction with
// a FitResult::warning), seconds_per_fit. paper_nominal: p1_starts_at_best, p2_starts_at_best.
//
// Example: fit_bench --benchmark_out=fit.json --benchmark_out_format=json
#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "fit_model_set.hpp"
#include "qshape/filters/fit/model_fit.hpp"
#include "qshape/filters/plants/paper_hdd.hpp"
#include "qshape/filters/plants/paper_nominal.hpp"
#include "support/allocator_context.hpp"
#include "support/blas_context.hpp"

namespace {

namespace fit = qshape::filters::fit;

const std::vector<qshape::testing::FitModelCase>& model_set() {
  static const std::vector<qshape::testing::FitModelCase> cases =
      qshape::testing::FitModelReader(QSHAPE_FIT_MODELS).read(1.0 / 26400.0);
  return cases;
}

void bench_model_set(benchmark::State& state, bool multi_start) {
  const auto& cases = model_set();
  int within = 0;
  int warned = 0;
  int fits = 0;
  double worst = 1.0;
  double sum = 0.0;
  double fit_seconds = 0.0;
  for (auto _ : state) {
    for (const auto& c : cases) {
      fit::FitOptions o = c.options();
      if (!multi_start) {
        o.vector_fitting_iterations = 0;
        o.perturbed_starts = 0;
      }
      const auto start = std::chrono::steady_clock::now();
      const fit::FitResult r = fit::fit_frequency_response(c.noisy, o);
      fit_seconds +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      state.PauseTiming();
      const fit::FitResult t = fit::refine_frequency_response(c.noisy, c.options(), c.num, c.den);
      const double ratio = r.final_cost / std::min(r.final_cost, t.final_cost);
      within += ratio <= 1.02 ? 1 : 0;
      warned += r.warning.empty() ? 0 : 1;
      worst = std::max(worst, ratio);
      sum += ratio;
      ++fits;
      state.ResumeTiming();
    }
  }
  state.counters["success"] = static_cast<double>(within) / fits;
  state.counters["worst_ratio"] = worst;
  state.counters["mean_ratio"] = sum / fits;
  state.counters["warned"] = static_cast<double>(warned) / fits;
  state.counters["seconds_per_fit"] = fit_seconds / fits;
}

void bench_paper_nominal(benchmark::State& state) {
  const auto plant = qshape::filters::plants::make_paper_hdd_plant();
  int p1 = 0;
  int p2 = 0;
  for (auto _ : state) {
    const auto models = qshape::filters::plants::fit_paper_nominal_models(plant);
    p1 = models.p1_fit.starts_at_best;
    p2 = models.p2_fit.starts_at_best;
    benchmark::DoNotOptimize(models.p1_hat);
  }
  state.counters["p1_starts_at_best"] = p1;
  state.counters["p2_starts_at_best"] = p2;
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::RegisterBenchmark("model_set/single_start", bench_model_set, false)
      ->Unit(benchmark::kSecond)
      ->UseRealTime()
      ->Iterations(1);
  benchmark::RegisterBenchmark("model_set/multi_start", bench_model_set, true)
      ->Unit(benchmark::kSecond)
      ->UseRealTime()
      ->Iterations(1);
  benchmark::RegisterBenchmark("paper_nominal", bench_paper_nominal)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime()
      ->MinTime(2.0);
  benchmark::Initialize(&argc, argv);
  qshape::bench::tune_allocator_and_add_context();
  qshape::bench::add_blas_context();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
