#pragma once
// The public benchmark case (experiments/configs/ieej-benchmark.toml): DDOBs on the
// IEEJ dual-stage HDD benchmark.
//   1. the benchmark's plants for every case, its controllers Cd_vcm, Cd_pzt and multirate filters
//      Fm_vcm, Fm_pzt, and the nominal models P̂1, P̂2 fitted on the nominal case (ieej_models);
//   2. its fan-induced vibration, rotational vibration and RRO disturbances (seeded: the
//      benchmark's own noise records, plants/ieej_disturbances.hpp);
//   3. the baseline simulation of the nominal case, and the DDOB bands at its PES peaks;
//   4. the optimal Q filters and the DDOBs, designed once on the nominal case (Theorem 1);
//   5. for every case: the poles of the implemented loop, the sensitivity and the mu of (12);
//   6. for every case: the multirate simulation with and without the DDOBs, 3 sigma PES;
//   7. CSV and figures; 8. summary.json (with the table of the cases) and a one-screen summary.
#include <filesystem>
#include <string>
#include <vector>

#include "case_study/case_study.hpp"
#include "case_study/ieej_computation.hpp"
#include "case_study/ieej_design.hpp"
#include "config/case_study_config.hpp"

namespace qshape::experiments {

struct IeejCaseStudySummary {
  std::string config_source;
  std::string data_file;
  double sample_rate_hz = 0.0;
  int multirate_factor = 0;
  int substeps = 0;
  std::string nominal_case;
  int m1 = 0, m2 = 0;
  double p1_hat_max_relative_error = 0.0, p1_hat_band_hz = 0.0;
  double p2_hat_max_relative_error = 0.0, p2_hat_band_hz = 0.0;
  bool p1_hat_zeros_replaced = false, p2_hat_zeros_replaced = false;
  IeejBand band1, band2;
  QFilterSummary q1, q2;
  std::string theorem1_verdict;
  StabilityStatement theorem1_statement;  // the loop with P = P̂, in words
  std::vector<std::string> theorem1_messages;
  double theorem1_spectral_radius = 0.0;
  std::vector<IeejCaseRow> cases;
  std::vector<std::string> figures;
  std::vector<std::string> data_files;
  double elapsed_s = 0.0;
};

// Runs the benchmark case into out_dir. Errors as run_case_study (case_study.hpp): bad input
// (config, infeasible Q specification, unstable design) throws std::invalid_argument naming the
// key and what to change; nothing half-written is left under a final name, and the message lists
// what was written.
IeejCaseStudySummary run_ieej_case_study(const CaseStudyConfig& config,
                                         const std::filesystem::path& out_dir,
                                         const CaseStudyProgressCallback& progress = {});

std::string ieej_summary_json(const IeejCaseStudySummary& summary, const CaseStudyConfig& config);
std::string ieej_summary_text(const IeejCaseStudySummary& summary);
// The table of the cases as CSV (one row per case).
std::string ieej_cases_csv(const IeejCaseStudySummary& summary);

}  // namespace qshape::experiments
