#include "case_study/ieej_case_study.hpp"

#include <chrono>
#include <stdexcept>
#include <vector>

#include "case_study/case_study_errors.hpp"
#include "case_study/ieej_computation.hpp"
#include "case_study/ieej_figures.hpp"
#include "case_study/written_files.hpp"
#include "plot/atomic_file.hpp"
#include "qshape/filters/systems/frequency_response.hpp"

namespace qshape::experiments {
namespace {

constexpr int kIeejCaseStudySteps = 8;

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
    if (progress) progress(CaseStudyProgress{step, kIeejCaseStudySteps, message});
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
    const char* const step_names[] = {"", "step 1 (benchmark models)", "step 2 (disturbances)",
                                      "step 3 (baseline of the nominal case)", "step 4 (Q design)"};
    const IeejNominalDesign nominal_design =
        design_ieej_nominal(config, [&](int step, const std::string& message) {
          stage = step_names[step];
          report(step, message);
        });
    const IeejModels& models = nominal_design.models;
    const IeejDesign& design = nominal_design.design;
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
    summary.band1 = design.band1;
    summary.band2 = design.band2;
    summary.q1 = nominal_design.q1;
    summary.q2 = nominal_design.q2;
    summary.theorem1_verdict = filters::to_string(design.theorem1.verdict);
    summary.theorem1_statement = describe_stability(design.theorem1, "VCM", "PZT");
    summary.theorem1_messages = design.theorem1.messages;
    summary.theorem1_spectral_radius = design.theorem1.spectral_radius;

    stage = "step 5 (stability and mu)";
    report(5, "implemented-loop poles, sensitivity and the mu of (12) for " +
                  std::to_string(n_cases) + " cases");
    const IeejFrequencyGrid& grid = nominal_design.grid;
    std::vector<IeejCaseAnalysis> analyses;
    for (const IeejCaseModels& c : models.cases)
      analyses.push_back(analyze_ieej_case(config, models, c, design, grid));
    require_stable_on_nominal(config, design, analyses[nominal]);

    stage = "step 6 (simulations)";
    std::vector<IeejCaseResult> results;
    for (std::size_t k = 0; k < n_cases; ++k) {
      const bool stable =
          analyses[k].ddob_poles.verdict != filters::NominalStabilityVerdict::unstable;
      report(6, "case " + std::to_string(k + 1) + "/" + std::to_string(n_cases) + " (" +
                    models.cases[k].info.name +
                    "): " + (stable ? "baseline and DDOB" : "baseline only") + " simulation");
      results.push_back(simulate_ieej_case(config, nominal_design, k, analyses[k]));
      summary.cases.push_back(results.back().row);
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
    curves.nominal_baseline = &results[nominal].baseline;
    curves.nominal_ddob = results[nominal].ddob ? &*results[nominal].ddob : nullptr;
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
