// summary.json and the one-screen summary of the case study.
#include <cmath>
#include <cstdio>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "case_study/case_study.hpp"
#include "output/json_number.hpp"

namespace qshape::experiments {
namespace {

nlohmann::json q_json(const QFilterSummary& q) {
  return {{"center_hz", q.center_hz},
          {"bandwidth_hz", q.bandwidth_hz},
          {"delay", q.delay},
          {"n_k", q.n_k},
          {"status", q.status},
          {"gamma", json_number(q.gamma)},
          {"db_dc", json_number(q.db_dc)},
          {"db_nyquist", json_number(q.db_nyquist)},
          {"hinf_sensitivity_factor", json_number(q.hinf_sensitivity_factor)},
          {"verification", q.verification}};
}

}  // namespace

std::string summary_json(const CaseStudySummary& s, const CaseStudyConfig& config) {
  nlohmann::json j;
  // The acceptance keys of the case study (tests/experiments/case_study_test.cpp).
  j["pes_3sigma_baseline"] = json_number(s.pes_3sigma_baseline);
  j["pes_3sigma_ddob"] = json_number(s.pes_3sigma_ddob);
  j["pes_reduction_ratio"] = json_number(s.pes_reduction_ratio);
  nlohmann::json sens = nlohmann::json::object();
  for (const auto& [hz, v] : s.sensitivity_db)
    sens[hz] = {{"baseline", json_number(v.baseline_db)}, {"ddob", json_number(v.ddob_db)}};
  j["sensitivity_db"] = sens;
  j["q1_db_dc"] = json_number(s.q1.db_dc);
  j["q1_db_nyquist"] = json_number(s.q1.db_nyquist);
  j["q2_db_dc"] = json_number(s.q2.db_dc);
  j["q2_db_nyquist"] = json_number(s.q2.db_nyquist);
  j["stable"] = s.stable;
  j["mu_peak"] = json_number(s.mu_peak);
  j["figures"] = s.figures;
  // Details.
  j["config_source"] = s.config_source;
  j["sample_rate_hz"] = s.sample_rate_hz;
  j["units"] = {{"pes", "nm"}, {"frequency", "Hz"}, {"magnitude", "dB"}};
  j["nominal_models"] = {{"m1", s.m1},
                         {"m2", s.m2},
                         {"p1_hat_max_relative_error", json_number(s.p1_hat_max_relative_error)},
                         {"p1_hat_band_hz", s.p1_hat_band_hz},
                         {"p2_hat_max_relative_error", json_number(s.p2_hat_max_relative_error)},
                         {"p2_hat_band_hz", s.p2_hat_band_hz}};
  j["baseline_loop"] = {{"crossover_hz", json_number(s.baseline_crossover_hz)},
                        {"phase_margin_deg", json_number(s.baseline_phase_margin_deg)},
                        {"gain_margin_db", json_number(s.baseline_gain_margin_db)}};
  j["q1"] = q_json(s.q1);
  j["q2"] = q_json(s.q2);
  // `stable` (above) is the first of the two judgements; both are spelled out here.
  j["stability"] = {{"maps_from_d_and_n", s.stability_statement.disturbance_maps},
                    {"implemented_loop", s.stability_statement.implemented_loop},
                    {"explanation", s.stability_statement.explanation},
                    {"stable_means",
                     "every map from the disturbance d and the noise n to the PES and the inputs "
                     "is stable (Theorem 1); the implemented loop's own poles are judged under "
                     "implemented_loop"},
                    {"verdict", filters::to_string(s.stability_verdict)},
                    {"messages", s.stability_messages},
                    {"closed_loop_spectral_radius", json_number(s.closed_loop_spectral_radius)}};
  j["mu_peak_hz"] = json_number(s.mu_peak_hz);
  j["weights"] = {{"definition", "|W_i(f)| = max(scale * |P_i/P̂_i - 1|, floor)"},
                  {"scale", config.weight_scale},
                  {"floor", config.weight_floor},
                  {"w1_peak", json_number(s.w1_peak)},
                  {"w2_peak", json_number(s.w2_peak)}};
  j["sensitivity_peak_db"] = {{"baseline", json_number(s.sensitivity_peak_db_baseline)},
                              {"ddob", json_number(s.sensitivity_peak_db_ddob)},
                              {"ddob_hz", json_number(s.sensitivity_peak_hz_ddob)}};
  j["spectrum_check"] = {
      {"description",
       "Welch PES spectrum vs |S|^2 x disturbance spectrum; fraction of bins outside the 99.9% "
       "chi-square interval"},
      {"checked_bins", s.spectrum_check_bins},
      {"degrees_of_freedom", json_number(s.welch_degrees_of_freedom)},
      {"outside_fraction_baseline", json_number(s.spectrum_check_outside_baseline)},
      {"outside_fraction_ddob", json_number(s.spectrum_check_outside_ddob)}};
  j["disturbance"] = {{"seed", config.disturbance.seed},
                      {"samples", config.samples},
                      {"settle_samples", config.settle_samples}};
  j["data_files"] = s.data_files;
  j["elapsed_s"] = s.elapsed_s;
  return j.dump(2) + "\n";
}

std::string summary_text(const CaseStudySummary& s) {
  std::ostringstream o;
  auto q_line = [&o](const char* name, const QFilterSummary& q) {
    if (q.status == "disabled") {
      o << fmt::format("{:<11}disabled\n", name);
      return;
    }
    o << fmt::format(
        "{:<11}{:g} Hz / {:g} Hz, m {}, n_k {}: gamma {:.4f}, |Q| DC {:.1f} dB, "
        "Nyquist {:.1f} dB ({})\n",
        name, q.center_hz, q.bandwidth_hz, q.delay, q.n_k, q.gamma, q.db_dc, q.db_nyquist,
        q.verification);
  };
  o << fmt::format("qshape run: DSCC 2012 case study ({}), fs {:g} Hz, {:.1f} s\n", s.config_source,
                   s.sample_rate_hz, s.elapsed_s);
  o << fmt::format(
      "Plants     P̂1 m1={} ({:.1f}% max error to {:g} Hz), P̂2 m2={} ({:.1f}% to {:g} Hz)\n", s.m1,
      100.0 * s.p1_hat_max_relative_error, s.p1_hat_band_hz, s.m2,
      100.0 * s.p2_hat_max_relative_error, s.p2_hat_band_hz);
  o << fmt::format(
      "Baseline   crossover {:.0f} Hz, phase margin {:.1f} deg, gain margin {:.1f} dB\n",
      s.baseline_crossover_hz, s.baseline_phase_margin_deg, s.baseline_gain_margin_db);
  q_line("Q1 (VCM)", s.q1);
  q_line("Q2 (MA)", s.q2);
  const StabilityStatement& st = s.stability_statement;
  o << fmt::format("Stability  maps from d and n to PES and inputs (Theorem 1): {}\n",
                   st.disturbance_maps);
  o << fmt::format("           implemented loop: {}: {}\n", st.implemented_loop, st.explanation);
  o << fmt::format("Robustness mu peak {:.3f} at {:.0f} Hz ({})\n", s.mu_peak, s.mu_peak_hz,
                   s.mu_peak < 1.0 ? "< 1, robustly stable" : ">= 1, robust stability not shown");
  for (const auto& [hz, v] : s.sensitivity_db)
    o << fmt::format(
        "S at {:>5} Hz  baseline {:7.1f} dB, with DDOB {:7.1f} dB ({:.1f} dB deeper)\n", hz,
        v.baseline_db, v.ddob_db, v.baseline_db - v.ddob_db);
  o << fmt::format("S peak     baseline {:.1f} dB, with DDOB {:.1f} dB at {:.0f} Hz\n",
                   s.sensitivity_peak_db_baseline, s.sensitivity_peak_db_ddob,
                   s.sensitivity_peak_hz_ddob);
  o << fmt::format(
      "PES 3sigma baseline {:.3f} nm, with DDOB {:.3f} nm: reduced {:.2f}x "
      "(paper: to less than one half)\n",
      s.pes_3sigma_baseline, s.pes_3sigma_ddob, s.pes_reduction_ratio);
  o << fmt::format(
      "Cross-check PES spectrum vs |S|^2 x disturbance: {:.2f}% / {:.2f}% of {} bins "
      "outside the 99.9% interval (baseline / DDOB)\n",
      100.0 * s.spectrum_check_outside_baseline, 100.0 * s.spectrum_check_outside_ddob,
      s.spectrum_check_bins);
  o << fmt::format("Wrote {} figures, {} data files and scripts, summary.json\n", s.figures.size(),
                   s.data_files.size());
  return o.str();
}

}  // namespace qshape::experiments
