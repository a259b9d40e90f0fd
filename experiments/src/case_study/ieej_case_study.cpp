#include "case_study/ieej_case_study.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "case_study/case_study_errors.hpp"
#include "case_study/ieej_figures.hpp"
#include "case_study/ieej_simulation.hpp"
#include "case_study/written_files.hpp"
#include "plot/atomic_file.hpp"
#include "qshape/filters/systems/frequency_response.hpp"

namespace qshape::experiments {
namespace {

constexpr int kSteps = 8;

QFilterSummary summarize(const IeejBand& band, int delay, int n_k,
                         const std::optional<filters::QFilterDesign>& d) {
  QFilterSummary s;
  s.center_hz = band.center_hz;
  s.bandwidth_hz = band.bandwidth_hz;
  s.delay = delay;
  s.n_k = n_k;
  if (!d) {
    s.status = "disabled";
    s.db_dc = s.db_nyquist = s.gamma = s.hinf_sensitivity_factor = std::nan("");
    s.verification = "not_applicable";
    return s;
  }
  s.status = std::string(filters::to_string(d->status));
  s.gamma = d->gamma;
  s.db_dc = 20.0 * std::log10(std::abs(d->q.evaluate(0.0)));
  s.db_nyquist = 20.0 * std::log10(std::abs(d->q.evaluate(std::numbers::pi)));
  s.hinf_sensitivity_factor = d->verification.hinf_sensitivity_factor;
  s.verification = std::string(filters::to_string(d->verification.overall()));
  return s;
}

}  // namespace

IeejCaseStudySummary run_ieej_case_study(const CaseStudyConfig& config,
                                         const std::filesystem::path& out_dir,
                                         const CaseStudyProgressCallback& progress) {
  const auto start = std::chrono::steady_clock::now();
  config.validate();
  if (config.plant != PlantModel::ieej_benchmark)
    throw std::invalid_argument(config.locate("plant.model") +
                                ": expected \"ieej_benchmark\" for the benchmark case");
  auto report = [&progress](int step, const std::string& message) {
    if (progress) progress(CaseStudyProgress{step, kSteps, message});
  };
  IeejCaseStudySummary summary;
  summary.config_source = config.locations.count("plant.model") != 0
                              ? config.locations.at("plant.model").source
                              : std::string("built-in");
  summary.sample_rate_hz = config.sample_rate_hz;
  summary.substeps = config.ieej.substeps;
  summary.nominal_case = config.ieej.nominal_case;
  summary.m1 = config.m1;
  summary.m2 = config.m2;
  WrittenFiles written;
  std::string stage = "setup";
  try {
    // Everything is computed before the first file is written.
    stage = "step 1 (benchmark models)";
    report(1, "loading the IEEJ benchmark, lifting every case, fitting P̂1, P̂2 on " +
                  config.ieej.nominal_case);
    const IeejModels models = build_ieej_models(config);
    summary.data_file = models.data_file;
    summary.multirate_factor = models.multirate_factor;
    summary.p1_hat_max_relative_error = models.p1_hat.max_relative_error;
    summary.p1_hat_band_hz = models.p1_hat.band_hz;
    summary.p1_hat_zeros_replaced = models.p1_hat.zeros_replaced;
    summary.p2_hat_max_relative_error = models.p2_hat.max_relative_error;
    summary.p2_hat_band_hz = models.p2_hat.band_hz;
    summary.p2_hat_zeros_replaced = models.p2_hat.zeros_replaced;
    const std::size_t nominal = static_cast<std::size_t>(models.nominal);
    const std::size_t n_cases = models.cases.size();

    stage = "step 2 (disturbances)";
    const int fine = models.multirate_factor * config.ieej.substeps;
    report(2, "generating the fan, rotational-vibration and RRO disturbances (" +
                  std::to_string(config.settle_samples + config.samples) + " samples x " +
                  std::to_string(fine) + " fine steps)");
    const filters::plants::IeejDisturbanceRecord disturbances =
        make_ieej_disturbances(config, models);

    stage = "step 3 (baseline of the nominal case)";
    report(3, "simulating the baseline loop of " + config.ieej.nominal_case +
                  " and choosing the DDOB bands at its PES peaks");
    const filters::StateSpace baseline_controller = ieej_baseline_controller(models);
    std::vector<std::optional<IeejRun>> baseline_runs(n_cases), ddob_runs(n_cases);
    baseline_runs[nominal] =
        simulate_ieej_run(config, models, models.cases[nominal], baseline_controller, disturbances);
    summary.band1 = choose_ieej_band(config, 1, baseline_runs[nominal]->spectrum);
    summary.band2 = choose_ieej_band(config, 2, baseline_runs[nominal]->spectrum);

    stage = "step 4 (Q design)";
    report(4, "designing the optimal Q1 (VCM) at " + std::to_string(summary.band1.center_hz) +
                  " Hz and Q2 (PZT) at " + std::to_string(summary.band2.center_hz) + " Hz");
    const IeejDesign design = design_ieej_ddob(config, models, summary.band1, summary.band2);
    summary.q1 = summarize(summary.band1, config.m1, config.q1.n_k, design.q1);
    summary.q2 = summarize(summary.band2, config.m2, config.q2.n_k, design.q2);
    summary.theorem1_verdict = filters::to_string(design.theorem1.verdict);
    summary.theorem1_messages = design.theorem1.messages;
    summary.theorem1_spectral_radius = design.theorem1.spectral_radius;

    stage = "step 5 (stability and mu)";
    report(5, "implemented-loop poles, sensitivity and the mu of (12) for " +
                  std::to_string(n_cases) + " cases");
    const IeejFrequencyGrid grid = make_ieej_grid(config, models, design);
    std::vector<IeejCaseAnalysis> analyses;
    for (const IeejCaseModels& c : models.cases)
      analyses.push_back(analyze_ieej_case(config, models, c, design, grid));
    require_stable_on_nominal(config, design, analyses[nominal]);

    stage = "step 6 (simulations)";
    for (std::size_t k = 0; k < n_cases; ++k) {
      const IeejCaseModels& c = models.cases[k];
      const IeejCaseAnalysis& a = analyses[k];
      IeejCaseRow row;
      row.name = c.info.name;
      row.vcm_freq_factor = c.info.vcm_freq_factor;
      row.pzt_freq_factor = c.info.pzt_freq_factor;
      row.pzt_gain = c.info.pzt_gain;
      row.baseline_poles = a.baseline_poles;
      row.ddob_poles = a.ddob_poles;
      row.stable = a.ddob_poles.verdict != filters::NominalStabilityVerdict::unstable;
      row.mu_peak = a.mu_peak;
      row.mu_peak_hz = a.mu_peak_hz;
      row.mu_baseline_peak = a.mu_baseline_peak;
      report(6, "case " + std::to_string(k + 1) + "/" + std::to_string(n_cases) + " (" + row.name +
                    "): " + (row.stable ? "baseline and DDOB" : "baseline only") + " simulation");
      if (!baseline_runs[k])
        baseline_runs[k] = simulate_ieej_run(config, models, c, baseline_controller, disturbances);
      if (row.stable)
        ddob_runs[k] = simulate_ieej_run(config, models, c, design.ddob_controller, disturbances);
      const IeejRun& b = *baseline_runs[k];
      row.pes_3sigma_baseline_nm = b.pes_3sigma_nm;
      row.position_3sigma_baseline_nm = b.position_3sigma_nm;
      row.pzt_max_baseline_nm = b.pzt_max_nm;
      row.simulated = ddob_runs[k].has_value();
      const double nan = std::nan("");
      row.pes_3sigma_ddob_nm = row.simulated ? ddob_runs[k]->pes_3sigma_nm : nan;
      row.position_3sigma_ddob_nm = row.simulated ? ddob_runs[k]->position_3sigma_nm : nan;
      row.pzt_max_ddob_nm = row.simulated ? ddob_runs[k]->pzt_max_nm : nan;
      row.pes_ratio = row.pes_3sigma_baseline_nm / row.pes_3sigma_ddob_nm;
      summary.cases.push_back(row);
    }

    stage = "step 7 (figures)";
    report(7, config.figures ? "writing CSV files and figures (gnuplot)" : "writing CSV files");
    std::filesystem::create_directories(out_dir);
    // Results of an earlier run must not outlive a failed one.
    std::filesystem::remove(out_dir / "summary.json");
    std::filesystem::remove(out_dir / "ieej_cases.csv");
    IeejCurves curves;
    curves.grid = &grid;
    for (const IeejCaseAnalysis& a : analyses) curves.analyses.push_back(&a);
    curves.nominal = nominal;
    curves.nominal_baseline = &*baseline_runs[nominal];
    curves.nominal_ddob = ddob_runs[nominal] ? &*ddob_runs[nominal] : nullptr;
    if (design.q1) curves.q1 = filters::frequency_response_hz(design.q1->q, grid.f_hz);
    if (design.q2) curves.q2 = filters::frequency_response_hz(design.q2->q, grid.f_hz);
    curves.summary = &summary;
    write_ieej_outputs(config, curves, out_dir, written);
    write_file_atomically(out_dir / "ieej_cases.csv", ieej_cases_csv(summary));
    written.data_files.push_back("ieej_cases.csv");
    summary.figures = written.figures;
    summary.data_files = written.data_files;

    stage = "step 8 (summary)";
    report(8, "writing summary.json");
    summary.elapsed_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    write_file_atomically(out_dir / "summary.json", ieej_summary_json(summary, config));
  } catch (...) {
    rethrow_with_outputs(stage, written, out_dir,
                         "the remaining figures, ieej_cases.csv and summary.json");
  }
  return summary;
}

}  // namespace qshape::experiments
