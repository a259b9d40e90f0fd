// The n_k sweep: time to solution of the optimal Q filter for the paper configuration
// (fs 26.4 kHz, f0 1 kHz, bw 400 Hz, m 2, -50 dB at DC and Nyquist), every method side by side in
// one run. For each n_k, in this order:
//   structured/nk:N       reduced (P-free) form, structured diagonal-sum backend, NT direction
//   structured_hkm/nk:N   the same with the HKM direction (no eigenproblem per iteration)
//   generic_p/nk:N        P form (LMI (18) with P as variables), generic engine, automatic backend
//   generic_reduced/nk:N  the reduced form's SDPA dual (build_qfilter_reduced_sdpa_dual), generic
//                         engine, automatic backend
//   csdp_p, sdpa_p        CSDP / SDPA processes on the P form's SDPA file
//                         (build_qfilter_sdpa_problem: the file of `qshape qfilter --export-sdpa`)
//   csdp_reduced, sdpa_reduced   the same on the reduced form's SDPA dual file
// and once, before the sweep, the closed-form SISO designs (their order is fixed by the method):
//   closed_causal_unique/nk:1, closed_chen_tomizuka/nk:1, closed_binomial/order:N;
// and after it, the structured method with p magnitude bounds (--bounds, at --bounds_nk):
//   structured_bounds/nk:N/p:P and structured_hkm_bounds/nk:N/p:P.
//
// Time (the benchmark's manual time): CPU seconds of the solve. In process: thread CPU time of
// building the conic problem + solver::solve, the steps of design_optimal_qfilter without the
// verification, which is timed separately once after the timing loop (counter verify_s; it runs
// H-infinity level-set computations that no external solver does). CSDP/SDPA: rusage of the
// child process (file reading and start-up included, about 10 ms), single-threaded (see
// support/process_timer.hpp). Closed forms: thread CPU time of the whole design call, which
// includes its verification. Writing the SDPA files is not timed (counter write_s).
//
// Counters of every row: gamma (NaN where undefined), ipm_iterations (solver iterations),
// time_per_iteration_s (solve CPU / iterations), solved (1/0), nk, wall_s; the label is the status
// (and the KKT backend). Optimal designs add build_s, solve_s, verify_s, lmi_rel (largest
// eigenvalue of the certificate LMI / gamma), hinf_sensitivity (||1 - z^-m Q||_inf), q_dc_db,
// q_nyquist_db; in-process solves add the engine's wall-clock phases of the last solve
// (SolveResult::timings: phase_setup_s, phase_residuals_s, phase_factor_s, phase_kkt_solve_s,
// phase_step_length_s, phase_scaling_s, phase_finish_s, phase_other_s); closed forms add the
// last three. A method is skipped above its cap
// (--max_nk_<method>) and CSDP/SDPA are skipped when /usr/bin/csdp or /usr/bin/sdpa is absent.
//
// Example (quick): qfilter_nk_bench --nk=4,8,16 --work_dir=/tmp/qnk
//                  --benchmark_out=/tmp/qnk/run.json --benchmark_out_format=json
// bench/run_qfilter_nk.sh builds, runs and turns the JSON into a CSV, a plot and a ratio table.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <CLI/CLI.hpp>

#include "qshape/filters/qdesign/closed_form.hpp"
#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "qshape/filters/qdesign/qfilter_problem.hpp"
#include "qshape/filters/qdesign/qfilter_reduced_problem.hpp"
#include "qshape/filters/qdesign/qfilter_spec.hpp"
#include "qshape/filters/systems/elementary_filters.hpp"
#include "qshape/solver/io/sdpa_format.hpp"
#include "qshape/solver/solve.hpp"
#include "support/bench_command_line.hpp"
#include "support/benchmark_start.hpp"
#include "support/external_sdp_solver.hpp"
#include "support/process_timer.hpp"

namespace {

namespace fs = std::filesystem;
namespace qf = qshape::filters;
namespace qs = qshape::solver;
using qshape::bench::ExternalSdpSolver;
using qshape::bench::thread_cpu_seconds;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// The paper configuration (Sec. 4).
struct PaperConfiguration {
  double sample_rate_hz = 26400.0;
  double center_hz = 1000.0;
  double bandwidth_hz = 400.0;
  int delay = 2;
  qf::QFilterSpec spec(int fir_order) const {
    return qf::QFilterSpec::paper_notch_bandwidth(sample_rate_hz, center_hz, bandwidth_hz, delay,
                                                  fir_order);
  }
};

enum class OptimalMethod { structured, structured_hkm, generic_p, generic_reduced };
enum class SdpaFileForm { p_form, reduced };

std::string_view to_string(OptimalMethod method) {
  switch (method) {
    case OptimalMethod::structured:
      return "structured";
    case OptimalMethod::structured_hkm:
      return "structured_hkm";
    case OptimalMethod::generic_p:
      return "generic_p";
    case OptimalMethod::generic_reduced:
      return "generic_reduced";
  }
  return "unknown";
}

std::string_view to_string(SdpaFileForm form) {
  return form == SdpaFileForm::p_form ? "p" : "reduced";
}

// Everything the benchmark functions read; copied into each registration (no global state).
struct SweepOptions {
  std::vector<int> nk_values{4, 8, 16, 32, 64, 96, 128, 256, 512, 1024};
  // Largest n_k of each method: where one solve takes about a minute or more on the project
  // machine (measured 2026-12-13: generic_p 56 s at 64; CSDP 93 s, SDPA 25 s on the P form at 96;
  // CSDP 19 s on the reduced form at 256), or the end of the sweep.
  std::map<std::string, int> max_nk{{"structured", 1024},  {"structured_hkm", 1024},
                                    {"generic_p", 64},     {"generic_reduced", 512},
                                    {"csdp_p", 96},        {"sdpa_p", 96},
                                    {"csdp_reduced", 256}, {"sdpa_reduced", 256}};
  int max_nk_verify = 256;  // verification (H-infinity level sets, LMI eigenvalues) up to here
  // KKT backend of the structured method: "diagonal_sum" (the structured backend, forced) or
  // "default" (whatever default_reduced_backend() returns).
  std::string structured_backend = "diagonal_sum";
  fs::path work_dir = "qfilter_nk_files";  // SDPA files and solver outputs
  double process_timeout_s = 900.0;
  int binomial_order = 3;
  int binomial_numerator_order = 1;
  double binomial_cutoff_hz = 1000.0;
  bool closed_forms = true;
  // The magnitude-bound sweep (register_bounds_sweep); empty bounds_values skips it.
  int bounds_nk = 128;
  std::vector<int> bounds_values{2, 16, 64, 256};
};

// |Q| in dB at DC and at Nyquist.
void add_q_edges(benchmark::State& state, const qf::TransferFunction& q) {
  state.counters["q_dc_db"] = 20.0 * std::log10(std::abs(q.evaluate(0.0)));
  state.counters["q_nyquist_db"] = 20.0 * std::log10(std::abs(q.evaluate(std::numbers::pi)));
}

void add_verification(benchmark::State& state, const qf::QFilterDesign& design) {
  state.counters["hinf_sensitivity"] = design.verification.hinf_sensitivity_factor;
  if (qf::has_design(design.status)) add_q_edges(state, design.q);
}

// One solve of an optimal-design method: the conic problem, its solution, and (after the
// timing loop) the design recovered from it.
struct OptimalSolve {
  std::optional<qf::QFilterReducedProblem> reduced;
  std::optional<qf::QFilterConicProblem> p_form;
  std::optional<qf::QFilterReducedSdpaDual> dual;
  qs::SolveResult result;
  double build_s = 0.0;
  double solve_s = 0.0;
};

qs::BackendKind structured_backend(const SweepOptions& options) {
  if (options.structured_backend == "diagonal_sum") return qs::BackendKind::diagonal_sum;
  return qf::default_reduced_backend();
}

OptimalSolve solve_optimal(OptimalMethod method, const qf::QFilterSpec& spec,
                           const SweepOptions& options) {
  OptimalSolve run;
  qs::Options solver_options;  // engine defaults, automatic backend
  const double start = thread_cpu_seconds();
  const qs::ConicProblem* problem = nullptr;
  switch (method) {
    case OptimalMethod::structured:
    case OptimalMethod::structured_hkm:
      run.reduced = qf::build_qfilter_reduced_problem(spec);
      problem = &run.reduced->problem;
      solver_options.backend = structured_backend(options);
      if (method == OptimalMethod::structured_hkm)
        solver_options.psd_direction = qs::PsdDirection::hkm;
      break;
    case OptimalMethod::generic_p:
      run.p_form = qf::build_qfilter_problem(spec);
      problem = &run.p_form->problem;
      break;
    case OptimalMethod::generic_reduced:
      run.reduced = qf::build_qfilter_reduced_problem(spec);
      run.dual = qf::build_qfilter_reduced_sdpa_dual(*run.reduced);
      problem = &run.dual->problem;
      break;
  }
  const double built = thread_cpu_seconds();
  run.result = qs::solve(*problem, solver_options);
  run.build_s = built - start;
  run.solve_s = thread_cpu_seconds() - built;
  return run;
}

void bench_optimal(benchmark::State& state, OptimalMethod method, qf::QFilterSpec spec,
                   SweepOptions options) {
  const int nk = spec.fir_order;
  OptimalSolve run;
  for (auto _ : state) {
    const auto wall_start = std::chrono::steady_clock::now();
    run = solve_optimal(method, spec, options);
    state.SetIterationTime(run.build_s + run.solve_s);
    state.counters["wall_s"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  }
  const qs::SolveResult& r = run.result;
  const qf::QFilterStatus status = qf::qfilter_status_from_solver(r.status);
  state.counters["nk"] = nk;
  state.counters["ipm_iterations"] = r.iterations;
  state.counters["build_s"] = run.build_s;
  state.counters["solve_s"] = run.solve_s;
  state.counters["time_per_iteration_s"] = r.iterations > 0 ? run.solve_s / r.iterations : kNan;
  state.counters["solved"] = qs::is_solved(r.status) ? 1 : 0;
  const qs::SolveTimings& t = r.timings;
  state.counters["phase_setup_s"] = t.setup_s;
  state.counters["phase_residuals_s"] = t.residuals_s;
  state.counters["phase_factor_s"] = t.factor_s;
  state.counters["phase_kkt_solve_s"] = t.kkt_solve_s;
  state.counters["phase_step_length_s"] = t.step_length_s;
  state.counters["phase_scaling_s"] = t.scaling_s;
  state.counters["phase_finish_s"] = t.finish_s;
  state.counters["phase_other_s"] = t.other_s;
  double gamma = kNan;
  if (qs::is_solved(r.status)) {
    // The SDPA dual's optimum is -gamma (qfilter_reduced_problem.hpp).
    gamma = run.dual ? run.dual->gamma(r.x)
                     : (run.reduced ? run.reduced->gamma(r.x) : run.p_form->gamma(r.x));
  }
  if (!run.dual && nk <= options.max_nk_verify) {
    const double verify_start = thread_cpu_seconds();
    const qf::QFilterDesign design =
        run.reduced ? qf::design_from_solution(*run.reduced, status, r.x, r.iterations,
                                               r.solve_time_s, qf::VerificationLevel::full)
                    : qf::design_from_solution(*run.p_form, status, r.x, r.iterations,
                                               r.solve_time_s, qf::VerificationLevel::full);
    state.counters["verify_s"] = thread_cpu_seconds() - verify_start;
    state.counters["lmi_rel"] = design.verification.lmi_max_eigenvalue / design.gamma;
    add_verification(state, design);
    // The fast route on the same design, side by side with the full one timed above.
    qf::QFilterDesign fast = design;
    const double fast_start = thread_cpu_seconds();
    qf::verify_qfilter(spec, fast, qf::VerificationLevel::fast);
    state.counters["verify_fast_s"] = thread_cpu_seconds() - fast_start;
    state.counters["verify_routes_agree"] =
        fast.verification.overall() == design.verification.overall() ? 1 : 0;
  }
  state.counters["gamma"] = gamma;
  state.SetLabel(std::string(qs::to_string(r.status)) + " backend=" + r.backend);
}

fs::path write_sdpa_file(SdpaFileForm form, int nk, const SweepOptions& options) {
  const qf::QFilterSpec spec = PaperConfiguration{}.spec(nk);
  fs::create_directories(options.work_dir);
  const fs::path file = options.work_dir / ("qfilter_" + std::string(to_string(form)) + "_nk" +
                                            std::to_string(nk) + ".dat-s");
  if (form == SdpaFileForm::p_form) {
    qs::io::write_sdpa_file(qf::build_qfilter_sdpa_problem(spec).problem, file);
  } else {
    const qf::QFilterReducedProblem reduced = qf::build_qfilter_reduced_problem(spec);
    qs::io::write_sdpa_file(qf::build_qfilter_reduced_sdpa_dual(reduced).problem, file);
  }
  return file;
}

void bench_external(benchmark::State& state, ExternalSdpSolver solver, SdpaFileForm form, int nk,
                    SweepOptions options) {
  const std::string tool(qshape::bench::to_string(solver));
  if (!qshape::bench::is_installed(solver)) {
    state.SkipWithError((qshape::bench::binary_path(solver).string() + " not installed").c_str());
    for (auto _ : state) {
    }
    return;
  }
  const double write_start = thread_cpu_seconds();
  const fs::path file = write_sdpa_file(form, nk, options);
  const double write_s = thread_cpu_seconds() - write_start;
  fs::path output = file;
  output.replace_extension("." + tool + ".out");
  qshape::bench::ExternalSdpRun run;
  for (auto _ : state) {
    run = qshape::bench::run_external_sdp_solver(solver, file, output, options.process_timeout_s);
    state.SetIterationTime(run.process.cpu_s);
    state.counters["wall_s"] = run.process.wall_s;
    if (run.process.outcome != qshape::bench::ProcessOutcome::exited) {
      state.SkipWithError((tool + " " + run.report.status + " after " +
                           std::to_string(run.process.wall_s) + " s wall")
                              .c_str());
      break;
    }
  }
  if (run.process.outcome != qshape::bench::ProcessOutcome::exited) return;
  const qshape::bench::ExternalSdpReport& report = run.report;
  state.counters["nk"] = nk;
  state.counters["write_s"] = write_s;
  state.counters["exit_code"] = run.process.exit_code;
  state.counters["ipm_iterations"] = report.iterations;
  state.counters["time_per_iteration_s"] =
      report.iterations > 0 ? run.process.cpu_s / report.iterations : kNan;
  state.counters["solved"] = report.solved ? 1 : 0;
  state.counters["relative_gap"] = report.relative_gap;
  // P form: the file minimises gamma; reduced: its SDPA dual, whose optimum is -gamma.
  const double sign = form == SdpaFileForm::p_form ? 1.0 : -1.0;
  state.counters["gamma"] = report.solved ? sign * report.objective : kNan;
  state.SetLabel(report.status);
}

// Closed forms are microseconds: Google Benchmark picks the number of iterations.
void bench_closed_form(benchmark::State& state, std::function<qf::QFilterDesign()> design_call,
                       int nk) {
  qf::QFilterDesign design;
  double cpu_s = 0.0;
  for (auto _ : state) {
    const double start = thread_cpu_seconds();
    design = design_call();
    const double elapsed = thread_cpu_seconds() - start;
    state.SetIterationTime(elapsed);
    cpu_s = elapsed;
  }
  state.counters["nk"] = nk;
  state.counters["ipm_iterations"] = 0;
  state.counters["time_per_iteration_s"] = kNan;
  state.counters["design_s"] = cpu_s;
  state.counters["solved"] = qf::has_design(design.status) ? 1 : 0;
  state.counters["gamma"] = design.taps.size() > 0 ? design.gamma : kNan;  // ||K||_inf
  state.counters["constraints_met"] =
      design.verification.constraints_check == qf::CheckOutcome::passed ? 1 : 0;
  add_verification(state, design);
  state.SetLabel(std::string(qf::to_string(design.status)));
}

benchmark::internal::Benchmark* configure(benchmark::internal::Benchmark* b) {
  return b->UseManualTime()->Unit(benchmark::kMillisecond);
}

void register_closed_forms(const SweepOptions& options) {
  const PaperConfiguration paper;
  const int unique_nk = paper.delay - 1;  // causal_unique and Chen-Tomizuka: K has m taps
  const qf::QFilterSpec unique_spec = paper.spec(unique_nk);
  configure(benchmark::RegisterBenchmark(
      ("closed_causal_unique/nk:" + std::to_string(unique_nk)).c_str(), bench_closed_form,
      std::function<qf::QFilterDesign()>(
          [unique_spec] { return qf::design_causal_unique(unique_spec); }),
      unique_nk));
  const double alpha =
      qf::notch_alpha_from_bandwidth(paper.bandwidth_hz, 1.0 / paper.sample_rate_hz);
  configure(benchmark::RegisterBenchmark(
      ("closed_chen_tomizuka/nk:" + std::to_string(unique_nk)).c_str(), bench_closed_form,
      std::function<qf::QFilterDesign()>([paper, alpha] {
        return qf::design_chen_tomizuka_bandpass(paper.sample_rate_hz, paper.center_hz, alpha,
                                                 paper.delay,
                                                 qf::paper_default_bounds(paper.sample_rate_hz));
      }),
      unique_nk));
  qf::BinomialLowpassSpec binomial;
  binomial.sample_rate_hz = paper.sample_rate_hz;
  binomial.order = options.binomial_order;
  binomial.numerator_order = options.binomial_numerator_order;
  binomial.cutoff_hz = options.binomial_cutoff_hz;
  binomial.delay = paper.delay;
  binomial.constraints = qf::paper_default_bounds(paper.sample_rate_hz);
  binomial.validate();
  configure(benchmark::RegisterBenchmark(
      ("closed_binomial/order:" + std::to_string(binomial.order)).c_str(), bench_closed_form,
      std::function<qf::QFilterDesign()>(
          [binomial] { return qf::design_binomial_lowpass(binomial); }),
      -1));
}

void register_sweep(const SweepOptions& options) {
  if (options.closed_forms) register_closed_forms(options);
  for (const int nk : options.nk_values) {
    PaperConfiguration{}.spec(nk).validate();  // nk >= m - 1: std::invalid_argument otherwise
    const auto wanted = [&](const std::string& method) { return nk <= options.max_nk.at(method); };
    const std::string suffix = "/nk:" + std::to_string(nk);
    for (const OptimalMethod method : {OptimalMethod::structured, OptimalMethod::structured_hkm,
                                       OptimalMethod::generic_p, OptimalMethod::generic_reduced}) {
      const std::string name(to_string(method));
      if (!wanted(name)) continue;
      configure(benchmark::RegisterBenchmark((name + suffix).c_str(), bench_optimal, method,
                                             PaperConfiguration{}.spec(nk), options));
    }
    for (const SdpaFileForm form : {SdpaFileForm::p_form, SdpaFileForm::reduced}) {
      for (const ExternalSdpSolver solver : {ExternalSdpSolver::csdp, ExternalSdpSolver::sdpa}) {
        const std::string name =
            std::string(qshape::bench::to_string(solver)) + "_" + std::string(to_string(form));
        if (!wanted(name)) continue;
        configure(benchmark::RegisterBenchmark((name + suffix).c_str(), bench_external, solver,
                                               form, nk, options));
      }
    }
  }
}

// The cost in the number p of magnitude bounds (it should grow linearly in p): the structured
// method at n_k = bounds_nk with the paper's two -50 dB bounds and p - 2 more of -30 dB spread
// evenly over 3 to 13 kHz (the MA band, where |Q| must stay small).
qf::QFilterSpec spec_with_bounds(int nk, int bounds) {
  qf::QFilterSpec spec = PaperConfiguration{}.spec(nk);
  const int extra = bounds - static_cast<int>(spec.bounds.size());
  for (int i = 0; i < extra; ++i)
    spec.bounds.push_back(
        qf::QPointBound{3000.0 + (13000.0 - 3000.0) * i / std::max(1, extra - 1), -30.0});
  spec.validate();
  return spec;
}

void register_bounds_sweep(const SweepOptions& options) {
  for (const int bounds : options.bounds_values)
    for (const OptimalMethod method : {OptimalMethod::structured, OptimalMethod::structured_hkm}) {
      const std::string name =
          method == OptimalMethod::structured ? "structured_bounds" : "structured_hkm_bounds";
      configure(benchmark::RegisterBenchmark(
          (name + "/nk:" + std::to_string(options.bounds_nk) + "/p:" + std::to_string(bounds))
              .c_str(),
          bench_optimal, method, spec_with_bounds(options.bounds_nk, bounds), options));
    }
}

}  // namespace

int main(int argc, char** argv) {
  SweepOptions options;
  qshape::bench::BenchCommandLine command_line(
      "n_k sweep of the optimal Q filter: structured backend, generic engine, "
      "closed forms, CSDP and SDPA side by side");
  CLI::App& app = command_line.app();
  app.add_option("--nk", options.nk_values, "Comma-separated FIR orders")->delimiter(',');
  for (auto& [method, cap] : options.max_nk)
    app.add_option("--max_nk_" + method, cap, "Largest n_k of " + method)->capture_default_str();
  app.add_option("--max_nk_verify", options.max_nk_verify,
                 "Largest n_k whose design is verified after the timing (counter verify_s)")
      ->capture_default_str();
  app.add_option("--structured_backend", options.structured_backend,
                 "diagonal_sum (forced) or default (default_reduced_backend())")
      ->check(CLI::IsMember({"diagonal_sum", "default"}))
      ->capture_default_str();
  app.add_option("--work_dir", options.work_dir, "Directory of the SDPA files and solver outputs")
      ->capture_default_str();
  app.add_option("--process_timeout_s", options.process_timeout_s,
                 "Wall-clock limit of one CSDP/SDPA run")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--binomial_order", options.binomial_order, "N of the binomial low-pass Q")
      ->capture_default_str();
  app.add_option("--binomial_numerator_order", options.binomial_numerator_order,
                 "r of the binomial low-pass Q")
      ->capture_default_str();
  app.add_option("--binomial_cutoff_hz", options.binomial_cutoff_hz,
                 "Cut-off of the binomial low-pass Q")
      ->capture_default_str();
  app.add_option("--closed_forms", options.closed_forms, "Time the closed-form designs (0/1)")
      ->capture_default_str();
  app.add_option("--bounds_nk", options.bounds_nk, "n_k of the magnitude-bound sweep")
      ->capture_default_str();
  app.add_option("--bounds", options.bounds_values,
                 "Comma-separated numbers of magnitude bounds p (>= 2; '' skips the bound sweep)")
      ->delimiter(',');
  if (const auto stop = command_line.parse(argc, argv)) return *stop;
  std::vector<std::string> rest = app.remaining();
  if (!qshape::bench::start_benchmarks(argv[0], rest)) return 2;
  try {
    register_sweep(options);
    register_bounds_sweep(options);
  } catch (const std::invalid_argument& e) {
    std::cerr << "qfilter_nk_bench: " << e.what() << "\n";
    return 2;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
