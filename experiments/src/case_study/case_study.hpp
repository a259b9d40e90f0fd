#pragma once
// The main job: reproduce Section 5 of DSCC 2012 on the reconstructed dual-stage plant.
//   1. plants P1, P2, nominal models P̂1 (m1), P̂2 (m2), baseline controller C = [C1, C2];
//   2. optimal band-pass Q1 (VCM DDOB) and Q2 (MA DDOB), Theorem 1 and the mu of (12) with the
//      weights W1, W2 from the model error P vs P̂;
//   3. time simulation of the loop of Fig. 2 with both DDOBs and without (baseline) on the
//      seeded audio-vibration disturbance;
//   4. CSV for every curve and gnuplot figures (Figs. 4-8 and the two Q filters);
//   5. summary.json and a one-screen summary.
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "case_study/figures_step.hpp"
#include "case_study/loop_analysis_step.hpp"
#include "case_study/plants_step.hpp"
#include "case_study/simulation_step.hpp"
#include "case_study/stability_statement.hpp"
#include "config/case_study_config.hpp"
#include "qshape/filters/dob/nominal_stability.hpp"
#include "qshape/filters/qdesign/qfilter_design.hpp"

namespace qshape::experiments {

struct CaseStudyProgress {
  int step = 0;  // 1-based
  int total_steps = 0;
  std::string message;  // what is starting now
};
using CaseStudyProgressCallback = std::function<void(const CaseStudyProgress&)>;

struct SensitivityAt {
  double baseline_db = 0.0;  // 20 log10 |S| without DDOB
  double ddob_db = 0.0;      // with both DDOBs
};

struct QFilterSummary {
  double center_hz = 0.0;
  double bandwidth_hz = 0.0;
  int delay = 0;
  int n_k = 0;
  std::string status;
  double gamma = 0.0;                    // ||K||_inf at the optimum
  double db_dc = 0.0;                    // 20 log10 |Q(1)|
  double db_nyquist = 0.0;               // 20 log10 |Q(-1)|
  double hinf_sensitivity_factor = 0.0;  // ||1 - z^-m Q||_inf
  std::string verification;              // passed / failed
};

struct CaseStudySummary {
  std::string config_source;  // where the config came from (file or built-in)
  double sample_rate_hz = 0.0;
  // Step 1.
  int m1 = 0, m2 = 0;
  double p1_hat_max_relative_error = 0.0;  // over the fit band of P̂1 (after the zero replacement)
  double p1_hat_band_hz = 0.0;
  double p2_hat_max_relative_error = 0.0;
  double p2_hat_band_hz = 0.0;
  double baseline_crossover_hz = 0.0;
  double baseline_phase_margin_deg = 0.0;
  double baseline_gain_margin_db = 0.0;
  // Step 2.
  QFilterSummary q1;
  QFilterSummary q2;
  // Theorem 1 / implemented-loop poles (qshape/filters/dob/nominal_stability.hpp). `stable` is
  // true for the verdict `stable`, and also for `hidden_modes_unstable`, where the maps from d and
  // n (all the simulation and S see) are stable and only copies of the marginally stable P̂1
  // rigid body inside the observer are not; the verdict and its messages are reported as well.
  bool stable = false;
  StabilityStatement stability_statement;  // both judgements in words (stability_statement.hpp)
  filters::NominalStabilityVerdict stability_verdict = filters::NominalStabilityVerdict::unstable;
  std::vector<std::string> stability_messages;
  double closed_loop_spectral_radius = 0.0;
  double mu_peak = 0.0;
  double mu_peak_hz = 0.0;
  double w1_peak = 0.0, w2_peak = 0.0;  // max |W_i| over the grid
  // Keyed by the Q centre in Hz as printed ("1000", "3000").
  std::map<std::string, SensitivityAt> sensitivity_db;
  double sensitivity_peak_db_baseline = 0.0;
  double sensitivity_peak_db_ddob = 0.0;
  double sensitivity_peak_hz_ddob = 0.0;
  // Step 3.
  double pes_3sigma_baseline = 0.0;  // nm
  double pes_3sigma_ddob = 0.0;
  double pes_reduction_ratio = 0.0;  // baseline / ddob
  // Simulated PES spectrum vs |S|^2 x disturbance spectrum: checked bins and the fraction outside
  // the +-3.29 sigma (99.9 %) chi-square interval, for each run.
  int spectrum_check_bins = 0;
  double spectrum_check_outside_baseline = 0.0;
  double spectrum_check_outside_ddob = 0.0;
  double welch_degrees_of_freedom = 0.0;
  // Outputs, relative to the output directory.
  std::vector<std::string> figures;
  std::vector<std::string> data_files;
  double elapsed_s = 0.0;
};

// The key of CaseStudySummary::sensitivity_db for a Q centre (the centre in Hz as printed).
std::string sensitivity_key(double center_hz);

// What compute_case_study computes beyond the main loop (steps 1-3, 5-6).
enum class Figure6Designs {
  design,  // step 4: the six extra Q designs and their sensitivities (`qshape run`)
  skip,    // a sweep point, which draws no figure
};

struct CaseStudyComputeOptions {
  Figure6Designs figure6 = Figure6Designs::design;
  // `report`: an unstable loop with DDOBs is a result (completion stopped_unstable), not an error.
  UnstableLoopHandling unstable_loop = UnstableLoopHandling::reject;
};

enum class CaseStudyCompletion {
  simulated,         // every step ran
  stopped_unstable,  // the loop with DDOBs is unstable: nothing after the stability test ran
};

// Everything the case study computes before it writes a file.
struct CaseStudyComputation {
  CaseStudyCompletion completion = CaseStudyCompletion::simulated;
  // All of it but the output files and elapsed_s; after stopped_unstable, the fields of steps 1-2,
  // the stability fields and mu only.
  CaseStudySummary summary;
  std::optional<filters::QFilterDesign> q1, q2;  // nullopt for a disabled channel
  LoopAnalysis loop;
  std::vector<Figure6Curve> figure6;                   // empty with Figure6Designs::skip
  PesSimulation baseline_simulation, ddob_simulation;  // empty after stopped_unstable
};

// Steps 1-6 without writing anything. Throws as run_case_study does (without the note on files).
CaseStudyComputation compute_case_study(const CaseStudyConfig& config,
                                        const CaseStudyComputeOptions& options = {},
                                        const CaseStudyProgressCallback& progress = {});
// Steps 2-6 on plants built by build_case_study_plants(config) (or by an equal config: a sweep
// builds them once and shares them read-only between points).
CaseStudyComputation compute_case_study(const CaseStudyConfig& config,
                                        const CaseStudyPlants& plants,
                                        const CaseStudyComputeOptions& options = {},
                                        const CaseStudyProgressCallback& progress = {});

// Runs the pipeline (compute_case_study, then the files) into out_dir, created if needed. Bad
// input (config error, infeasible Q specification, unstable design) throws std::invalid_argument
// naming the config key and what to change; other failures throw std::runtime_error. On failure
// nothing half-written is left under a final name, and the message lists what was written and
// what was not.
CaseStudySummary run_case_study(const CaseStudyConfig& config, const std::filesystem::path& out_dir,
                                const CaseStudyProgressCallback& progress = {});

// The summary as JSON text (the acceptance keys of the case study plus the details above).
std::string summary_json(const CaseStudySummary& summary, const CaseStudyConfig& config);
// The one-screen human summary.
std::string summary_text(const CaseStudySummary& summary);

}  // namespace qshape::experiments
