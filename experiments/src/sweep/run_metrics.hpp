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
//   qI_center_hz       the centre of Q_I (the configured one, or the IEEJ case's "auto" choice)
//   position_3sigma_baseline, position_3sigma_ddob, pzt_max_baseline, pzt_max_ddob,
//   mu_baseline_peak   the IEEJ benchmark's own metrics (nm): 3 sigma of the head position y_c and
//                      max |y_pc| (the PZT stroke); the mu of (12) with Q = 0
//
// Frequency maxima are over the config's log grid (output.frequency_points, up to fs/2). A metric
// that does not apply (a disabled channel, the PES of an unstable loop, spectrum_outside_ddob or
// the benchmark's metrics on the other plant) is null. For an IEEJ case the loop is the
// implemented multirate loop of that case with the DDOBs designed on ieej.nominal_case, exactly
// the row of `qshape run` (summary.json "cases"); its baseline PES is recorded even when the loop
// with DDOBs is unstable.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "case_study/case_study.hpp"
#include "case_study/ieej_computation.hpp"

namespace qshape::experiments {

const std::vector<std::string>& run_metric_names();
// The defaults: deterministic metrics only (no solve times), so rows repeat byte for byte.
const std::vector<std::string>& run_default_metric_names();

// Every metric of run_metric_names() (null where it does not apply).
nlohmann::json run_metrics(const CaseStudyConfig& config, const CaseStudyComputation& computed);
// The same for one case of the IEEJ benchmark (its analysis and simulate_ieej_case row).
nlohmann::json run_metrics(const IeejNominalDesign& nominal, const IeejCaseAnalysis& analysis,
                           const IeejCaseRow& row);

}  // namespace qshape::experiments
