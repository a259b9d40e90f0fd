#pragma once
// Step 4: the CSV files and figures of the case study (Figs. 4-8 of the paper, the two Q filters,
// and mu with the weights). Every figure's data goes to <name>.csv next to it.
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "case_study/loop_analysis_step.hpp"
#include "case_study/simulation_step.hpp"
#include "case_study/written_files.hpp"
#include "config/case_study_config.hpp"

namespace qshape::experiments {

// One curve of Fig. 6: S with a single DDOB whose Q is centred at center_hz.
struct Figure6Curve {
  std::string actuator;  // "VCM" or "MA"
  double center_hz = 0.0;
  Eigen::VectorXcd sensitivity;  // on LoopAnalysis::f_hz
};

struct CaseStudyCurves {
  const LoopAnalysis* loop = nullptr;
  std::vector<Figure6Curve> figure6;
  const PesSimulation* baseline = nullptr;
  const PesSimulation* ddob = nullptr;
};

// Writes every table (and, when config.figures, every figure) into out_dir, appending to
// `written` as it goes so a failure can say what exists.
void write_case_study_outputs(const CaseStudyConfig& config, const CaseStudyCurves& curves,
                              const std::filesystem::path& out_dir, WrittenFiles& written);

}  // namespace qshape::experiments
