#pragma once
// The metrics of the sweep base "run", read off one computed case study (compute_case_study):
//
//   stable, stability_verdict, spectral_radius      Theorem 1 / the implemented loop's poles
//   mu_peak, mu_peak_hz                             robust stability, the mu of (12)
//   pes_3sigma_baseline, pes_3sigma_ddob, pes_reduction_ratio (baseline / ddob), and
//   spectrum_outside_ddob                           the simulated PES (nm)
//   qI_depth_db        20 log10 |S_ddob / S_baseline| at Q_I's centre (I = 1, 2)
//   qI_s_ddob_db, qI_s_baseline_db                  20 log10 |S| there, with and without DDOBs
//   peak_db, peak_hz   the largest amplification max_f |S_ddob / S_baseline| and where it is
//   s_peak_db_ddob, s_peak_hz_ddob, s_peak_db_baseline   max_f |S| with and without DDOBs
//   qI_status, qI_gamma (||K||_inf), qI_hinf_sensitivity_factor (||1 - z^-mI Q_I||_inf),
//   qI_db_dc, qI_db_nyquist, qI_db_other_center (|Q_I| at the other centre, both enabled),
//   qI_constraint_margin_db (max over the bounds of achieved - limit), qI_iterations,
//   qI_solve_time_s                                 the Q designs
//
// Frequency maxima are over the config's log grid (output.frequency_points, up to fs/2). A metric
// that does not apply (a disabled channel, the PES of an unstable loop) is null.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "case_study/case_study.hpp"

namespace qshape::experiments {

const std::vector<std::string>& run_metric_names();
// The defaults: deterministic metrics only (no solve times), so rows repeat byte for byte.
const std::vector<std::string>& run_default_metric_names();

// Every metric of run_metric_names() (null where it does not apply).
nlohmann::json run_metrics(const CaseStudyConfig& config, const CaseStudyComputation& computed);

}  // namespace qshape::experiments
