#include "sweep/run_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "output/decibels.hpp"
#include "output/json_number.hpp"
#include "qshape/filters/systems/frequency_response.hpp"

namespace qshape::experiments {
namespace {

using Json = nlohmann::json;

// The Q-design metrics of channel `prefix` ("q1"); `other_hz` > 0 when the other DDOB is enabled.
void q_metrics(const std::string& prefix, const std::optional<filters::QFilterDesign>& design,
               const QFilterSummary& summary, double other_hz, double sample_time, Json& out) {
  for (const char* name :
       {"_status", "_gamma", "_hinf_sensitivity_factor", "_db_dc", "_db_nyquist",
        "_db_other_center", "_constraint_margin_db", "_iterations", "_solve_time_s"})
    out[prefix + name] = nullptr;
  out[prefix + "_status"] = summary.status;  // "disabled" without a design
  if (!design) return;
  out[prefix + "_gamma"] = json_number(design->gamma);
  out[prefix + "_hinf_sensitivity_factor"] =
      json_number(design->verification.hinf_sensitivity_factor);
  out[prefix + "_db_dc"] = json_number(summary.db_dc);
  out[prefix + "_db_nyquist"] = json_number(summary.db_nyquist);
  if (other_hz > 0.0)
    out[prefix + "_db_other_center"] = json_number(
        decibels(std::abs(design->q.evaluate(2.0 * std::numbers::pi * other_hz * sample_time))));
  double margin = -INFINITY;
  for (const auto& c : design->verification.constraints)
    margin = std::max(margin, c.achieved_db - c.limit_db);
  out[prefix + "_constraint_margin_db"] = json_number(margin);
  out[prefix + "_iterations"] = design->iterations;
  out[prefix + "_solve_time_s"] = design->solve_time_s;
}

// The sensitivity metrics at one Q centre (`at` null: not available).
void centre_metrics(const std::string& prefix, const SensitivityAt* at, Json& out) {
  out[prefix + "_depth_db"] = out[prefix + "_s_ddob_db"] = out[prefix + "_s_baseline_db"] = nullptr;
  if (at == nullptr) return;
  out[prefix + "_depth_db"] = json_number(at->ddob_db - at->baseline_db);
  out[prefix + "_s_ddob_db"] = json_number(at->ddob_db);
  out[prefix + "_s_baseline_db"] = json_number(at->baseline_db);
}

const SensitivityAt* paper_centre(const QChannelConfig& channel, const CaseStudySummary& summary) {
  if (!channel.enabled) return nullptr;
  const auto it = summary.sensitivity_db.find(sensitivity_key(channel.center_hz));
  return it == summary.sensitivity_db.end() ? nullptr : &it->second;
}

// The amplification the DDOBs add (the waterbed): max_f |S_ddob / S_baseline| on the grid.
void amplification_metrics(const Eigen::VectorXd& f_hz, const Eigen::VectorXcd& s_ddob,
                           const Eigen::VectorXcd& s_baseline, Json& out) {
  Eigen::Index peak = 0;
  double largest = -INFINITY;
  for (Eigen::Index k = 0; k < f_hz.size(); ++k) {
    const double ratio = std::abs(s_ddob[k] / s_baseline[k]);
    if (ratio > largest) {
      largest = ratio;
      peak = k;
    }
  }
  if (f_hz.size() > 0) {
    out["peak_db"] = json_number(decibels(largest));
    out["peak_hz"] = json_number(f_hz[peak]);
  }
}

// Every metric null, then the Q designs' (shared by both plants).
Json null_metrics() {
  Json out;
  for (const auto& name : run_metric_names()) out[name] = nullptr;
  return out;
}

}  // namespace

Json run_metrics(const CaseStudyConfig& config, const CaseStudyComputation& computed) {
  const CaseStudySummary& s = computed.summary;
  const bool simulated = computed.completion == CaseStudyCompletion::simulated;
  Json out = null_metrics();
  out["stable"] = s.stable;
  out["stability_verdict"] = filters::to_string(s.stability_verdict);
  out["spectral_radius"] = json_number(s.closed_loop_spectral_radius);
  out["mu_peak"] = json_number(s.mu_peak);
  out["mu_peak_hz"] = json_number(s.mu_peak_hz);
  const bool both = config.q1.enabled && config.q2.enabled;
  const double ts = config.sample_time();
  q_metrics("q1", computed.q1, s.q1, both ? config.q2.center_hz : 0.0, ts, out);
  q_metrics("q2", computed.q2, s.q2, both ? config.q1.center_hz : 0.0, ts, out);
  if (config.q1.enabled) out["q1_center_hz"] = config.q1.center_hz;
  if (config.q2.enabled) out["q2_center_hz"] = config.q2.center_hz;
  centre_metrics("q1", paper_centre(config.q1, s), out);
  centre_metrics("q2", paper_centre(config.q2, s), out);
  if (!simulated) return out;
  out["pes_3sigma_baseline"] = json_number(s.pes_3sigma_baseline);
  out["pes_3sigma_ddob"] = json_number(s.pes_3sigma_ddob);
  out["pes_reduction_ratio"] = json_number(s.pes_reduction_ratio);
  out["spectrum_outside_ddob"] = json_number(s.spectrum_check_outside_ddob);
  out["s_peak_db_ddob"] = json_number(s.sensitivity_peak_db_ddob);
  out["s_peak_hz_ddob"] = json_number(s.sensitivity_peak_hz_ddob);
  out["s_peak_db_baseline"] = json_number(s.sensitivity_peak_db_baseline);
  amplification_metrics(computed.loop.f_hz, computed.loop.s_ddob, computed.loop.s_baseline, out);
  return out;
}

Json run_metrics(const IeejNominalDesign& nominal, const IeejCaseAnalysis& analysis,
                 const IeejCaseRow& row) {
  const IeejDesign& d = nominal.design;
  Json out = null_metrics();
  out["stable"] = row.stable;
  out["stability_verdict"] = filters::to_string(row.ddob_poles.verdict);
  out["spectral_radius"] = json_number(row.ddob_poles.spectral_radius);
  out["mu_peak"] = json_number(row.mu_peak);
  out["mu_peak_hz"] = json_number(row.mu_peak_hz);
  out["mu_baseline_peak"] = json_number(row.mu_baseline_peak);
  const bool both = d.band1.enabled && d.band2.enabled;
  const double ts = nominal.models.sample_time;
  q_metrics("q1", d.q1, nominal.q1, both ? d.band2.center_hz : 0.0, ts, out);
  q_metrics("q2", d.q2, nominal.q2, both ? d.band1.center_hz : 0.0, ts, out);
  if (d.band1.enabled) out["q1_center_hz"] = d.band1.center_hz;
  if (d.band2.enabled) out["q2_center_hz"] = d.band2.center_hz;
  centre_metrics("q1", d.band1.enabled ? &row.s_at_q1 : nullptr, out);
  centre_metrics("q2", d.band2.enabled ? &row.s_at_q2 : nullptr, out);
  // The baseline loop is the benchmark's own (stable): its run is there in every case.
  out["pes_3sigma_baseline"] = json_number(row.pes_3sigma_baseline_nm);
  out["position_3sigma_baseline"] = json_number(row.position_3sigma_baseline_nm);
  out["pzt_max_baseline"] = json_number(row.pzt_max_baseline_nm);
  if (!row.simulated) return out;
  out["pes_3sigma_ddob"] = json_number(row.pes_3sigma_ddob_nm);
  out["pes_reduction_ratio"] = json_number(row.pes_ratio);
  out["position_3sigma_ddob"] = json_number(row.position_3sigma_ddob_nm);
  out["pzt_max_ddob"] = json_number(row.pzt_max_ddob_nm);
  const Eigen::VectorXd sd = filters::magnitude_db(analysis.s_ddob);
  const Eigen::VectorXd sb = filters::magnitude_db(analysis.s_baseline);
  Eigen::Index peak = 0;
  if (sd.size() > 0) {
    out["s_peak_db_ddob"] = json_number(sd.maxCoeff(&peak));
    out["s_peak_hz_ddob"] = json_number(nominal.grid.f_hz[peak]);
    out["s_peak_db_baseline"] = json_number(sb.maxCoeff());
  }
  amplification_metrics(nominal.grid.f_hz, analysis.s_ddob, analysis.s_baseline, out);
  return out;
}

}  // namespace qshape::experiments
