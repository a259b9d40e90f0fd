// What a sweep file may name for each base experiment: its parameters with their defaults and
// its metrics (ExperimentDescriptor). Kept apart from the evaluators that compute the metrics, so
// reading a sweep file (sweep_spec.cpp) needs none of the computations; the sweep-file fuzzer
// (fuzz/sweep_file_fuzzer.cpp) builds on that.
#include <stdexcept>

#include "sweep/point_evaluator.hpp"
#include "sweep/qfilter_evaluator.hpp"
#include "sweep/run_evaluator.hpp"
#include "sweep/run_metrics.hpp"
#include "sweep/run_parameters.hpp"

namespace qshape::experiments {
namespace {

// Parameters of the base, with the paper's defaults (fs 26.4 kHz, VCM DDOB at 1 kHz).
nlohmann::json qfilter_default_parameters() {
  return {{"fs_hz", 26400.0},
          {"f0_hz", 1000.0},
          {"bw_hz", 400.0},
          {"alpha", 0.0},  // > 0 overrides bw_hz
          {"m", 2},
          {"nk", 32},
          {"dc_db", -50.0},
          {"nyquist_db", -50.0},
          {"constraints",
           nlohmann::json::array()},  // extra [[hz, db], "KIND:HZ:DB", {on, band_hz, db}]
          {"objective", "k"},         // "k" or "sensitivity"
          {"method", "optimal"},      // "optimal" or "chen-tomizuka"
          {"grid_points", 2000}};
}

const std::vector<std::string>& qfilter_metric_names() {
  static const std::vector<std::string> names = {
      "gamma",       "hinf_k",       "hinf_sensitivity_factor",
      "q_db_dc",     "q_db_nyquist", "constraint_margin_db",
      "depth_db",    "peak_db",      "peak_hz",
      "iterations",  "solve_time_s", "q_stable",
      "verification"};
  return names;
}

}  // namespace

const std::vector<std::string>& run_metric_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = {"stable",
                                  "stability_verdict",
                                  "spectral_radius",
                                  "mu_peak",
                                  "mu_peak_hz",
                                  "pes_3sigma_baseline",
                                  "pes_3sigma_ddob",
                                  "pes_reduction_ratio",
                                  "spectrum_outside_ddob",
                                  "peak_db",
                                  "peak_hz",
                                  "s_peak_db_ddob",
                                  "s_peak_hz_ddob",
                                  "s_peak_db_baseline",
                                  "position_3sigma_baseline",
                                  "position_3sigma_ddob",
                                  "pzt_max_baseline",
                                  "pzt_max_ddob",
                                  "mu_baseline_peak"};
    for (const char* q : {"q1", "q2"}) {
      for (const char* m :
           {"_center_hz", "_depth_db", "_s_ddob_db", "_s_baseline_db", "_status", "_gamma",
            "_hinf_sensitivity_factor", "_db_dc", "_db_nyquist", "_db_other_center",
            "_constraint_margin_db", "_iterations", "_solve_time_s"})
        n.push_back(std::string(q) + m);
    }
    return n;
  }();
  return names;
}

const std::vector<std::string>& run_default_metric_names() {
  static const std::vector<std::string> names = {"stable",
                                                 "mu_peak",
                                                 "pes_3sigma_baseline",
                                                 "pes_3sigma_ddob",
                                                 "pes_reduction_ratio",
                                                 "q1_depth_db",
                                                 "q2_depth_db",
                                                 "peak_db",
                                                 "peak_hz",
                                                 "q1_gamma",
                                                 "q2_gamma",
                                                 "q1_iterations",
                                                 "q2_iterations"};
  return names;
}

ExperimentDescriptor qfilter_experiment_descriptor() {
  return {"qfilter",
          qfilter_default_parameters(),
          qfilter_metric_names(),
          {"gamma", "hinf_sensitivity_factor", "q_db_dc", "q_db_nyquist", "depth_db", "peak_db",
           "peak_hz", "iterations", "solve_time_s"}};
}

ExperimentDescriptor run_experiment_descriptor() {
  return {"run", run_default_parameters(), run_metric_names(), run_default_metric_names()};
}

ExperimentDescriptor describe_experiment(std::string_view base) {
  if (base == "qfilter") return qfilter_experiment_descriptor();
  if (base == "run") return run_experiment_descriptor();
  throw std::invalid_argument("unknown base experiment '" + std::string(base) +
                              "' (expected \"qfilter\" or \"run\")");
}

}  // namespace qshape::experiments
