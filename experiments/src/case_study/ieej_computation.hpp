#pragma once
// IEEJ benchmark case, the computation without the output files, in two parts shared by
// `qshape run` (run_ieej_case_study) and the sweep base "run" (one case per point):
//   the design, once: steps 1-4 (models, disturbances, the baseline run of the nominal case and
//   its DDOB bands, the Q filters and the DDOB) and the frequency grid of step 5;
//   one case against it: steps 5-6 (implemented-loop poles, S and mu; the simulations).
#include <cmath>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "case_study/case_study.hpp"
#include "case_study/ieej_design.hpp"
#include "case_study/ieej_models.hpp"
#include "case_study/ieej_simulation.hpp"
#include "config/case_study_config.hpp"

namespace qshape::experiments {

// One row of the table of the cases (summary.json "cases", ieej_cases.csv).
struct IeejCaseRow {
  std::string name;
  double vcm_freq_factor = 1.0, pzt_freq_factor = 1.0, pzt_gain = 1.0;
  bool simulated = false;  // false when the loop with DDOBs is unstable (then NaN below)
  double pes_3sigma_baseline_nm = 0.0;
  double pes_3sigma_ddob_nm = 0.0;
  double pes_ratio = 0.0;                    // baseline / ddob (> 1: the DDOBs help)
  double position_3sigma_baseline_nm = 0.0;  // the benchmark's 3 sigma of y_c (fine grid)
  double position_3sigma_ddob_nm = 0.0;
  double pzt_max_baseline_nm = 0.0;  // the benchmark's max |y_pc|
  double pzt_max_ddob_nm = 0.0;
  IeejLoopPoles baseline_poles;
  IeejLoopPoles ddob_poles;
  bool stable = false;  // the maps from d_p and d_RRO are stable (verdict stable or hidden modes)
  double mu_peak = 0.0, mu_peak_hz = 0.0;
  double mu_baseline_peak = 0.0;
  SensitivityAt s_at_q1{NAN, NAN}, s_at_q2{NAN, NAN};  // |S| at the DDOB centres (dB)
};

// Steps 1-4, designed on config.ieej.nominal_case, and the grid of step 5. Read-only once built.
struct IeejNominalDesign {
  IeejModels models;
  filters::plants::IeejDisturbanceRecord disturbances;
  filters::StateSpace baseline_controller;  // [Cd_vcm; Cd_pzt]
  IeejRun nominal_baseline;                 // step 3: the baseline run of the nominal case
  IeejDesign design;                        // bands, Q filters, DDOB, Theorem 1
  QFilterSummary q1, q2;                    // the Q filters as summary.json reports them
  IeejFrequencyGrid grid;
};

// Called as each step starts (1-4), with what it does.
using IeejStepCallback = std::function<void(int step, const std::string& message)>;

// Throws what build_ieej_models and design_ieej_ddob throw (ieej_models.hpp, ieej_design.hpp).
IeejNominalDesign design_ieej_nominal(const CaseStudyConfig& config,
                                      const IeejStepCallback& on_step = {});

// Step 6 of one case, given its analysis (analyze_ieej_case): the baseline run (the nominal
// case's from step 3) and, when the loop with DDOBs is stable, the run with DDOBs.
struct IeejCaseResult {
  IeejCaseRow row;
  IeejRun baseline;
  std::optional<IeejRun> ddob;  // empty when the loop with DDOBs is unstable
};

IeejCaseResult simulate_ieej_case(const CaseStudyConfig& config, const IeejNominalDesign& nominal,
                                  std::size_t case_index, const IeejCaseAnalysis& analysis);

}  // namespace qshape::experiments
