#pragma once
// IEEJ benchmark case, step 7: CSV and figures. Every figure's data goes to <name>.csv next to it.
//   ieej_pes_spectra    PES spectra of the nominal case, baseline and with DDOBs (Welch)
//   ieej_three_sigma    3 sigma PES (and the benchmark's 3 sigma y_c) of every case
//   ieej_sensitivity    S of the nominal case with and without DDOBs
//   ieej_q_filters      |Q1|, |Q2|
//   ieej_mu             the mu of (12) of every case
#include <filesystem>
#include <string>
#include <vector>

#include "case_study/figures_step.hpp"
#include "case_study/ieej_case_study.hpp"
#include "case_study/ieej_simulation.hpp"

namespace qshape::experiments {

struct IeejCurves {
  const IeejFrequencyGrid* grid = nullptr;
  std::vector<const IeejCaseAnalysis*> analyses;  // one per case, in summary.cases order
  std::size_t nominal = 0;                        // index of the nominal case
  const IeejRun* nominal_baseline = nullptr;
  const IeejRun* nominal_ddob = nullptr;  // may be null (not simulated)
  Eigen::VectorXcd q1, q2;                // on grid->f_hz, empty for a disabled channel
  const IeejCaseStudySummary* summary = nullptr;
};

void write_ieej_outputs(const CaseStudyConfig& config, const IeejCurves& curves,
                        const std::filesystem::path& out_dir, WrittenFiles& written);

}  // namespace qshape::experiments
