// summary.json, ieej_cases.csv and the one-screen summary of the IEEJ benchmark case.
#include <cmath>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "case_study/ieej_case_study.hpp"
#include "output/json_number.hpp"

namespace qshape::experiments {
namespace {

nlohmann::json band_json(const IeejBand& b, const QFilterSummary& q) {
  nlohmann::json j = {{"enabled", b.enabled},
                      {"center_hz", b.center_hz},
                      {"bandwidth_hz", b.bandwidth_hz},
                      {"automatic", b.automatic},
                      {"pes_density_at_center_db", json_number(b.peak_psd_db)},
                      {"q_status", q.status},
                      {"n_k", q.n_k},
                      {"delay", q.delay},
                      {"gamma", json_number(q.gamma)},
                      {"db_dc", json_number(q.db_dc)},
                      {"db_nyquist", json_number(q.db_nyquist)},
                      {"hinf_sensitivity_factor", json_number(q.hinf_sensitivity_factor)},
                      {"verification", q.verification}};
  if (b.automatic) j["search_range_hz"] = {b.search_low_hz, b.search_high_hz};
  return j;
}

// 20 log10 |S| at a DDOB centre with and without the DDOBs (null for a disabled channel).
nlohmann::json at_center(const SensitivityAt& s) {
  return {{"baseline", json_number(s.baseline_db)}, {"ddob", json_number(s.ddob_db)}};
}

std::string verdict(const IeejLoopPoles& p) {
  return filters::to_string(p.verdict);
}

}  // namespace

std::string ieej_summary_json(const IeejCaseStudySummary& s, const CaseStudyConfig& config) {
  nlohmann::json j;
  j["case_study"] = "IEEJ dual-stage HDD benchmark with VCM and PZT DDOBs";
  j["config_source"] = s.config_source;
  j["benchmark_data"] = s.data_file;
  j["sample_rate_hz"] = s.sample_rate_hz;
  j["multirate_factor"] = s.multirate_factor;
  j["fine_steps_per_sample"] = s.multirate_factor * s.substeps;
  j["nominal_case"] = s.nominal_case;
  j["track_pitch_nm"] = config.ieej.track_pitch_nm;
  j["units"] = {{"pes", "nm"}, {"frequency", "Hz"}, {"magnitude", "dB"}};
  j["metrics"] = {
      {"pes_3sigma", "3 sigma of e = d_RRO - y at Ts over the record (simulation.samples)"},
      {"position_3sigma", "3 sigma of the head position y_c at every fine step (the benchmark's)"},
      {"pzt_max", "max |y_pc|, the PZT displacement (the benchmark's)"},
      {"pes_ratio", "pes_3sigma baseline / with DDOB (> 1: the DDOBs reduce the PES)"}};
  j["nominal_models"] = {{"m1", s.m1},
                         {"m2", s.m2},
                         {"p1_hat_max_relative_error", json_number(s.p1_hat_max_relative_error)},
                         {"p1_hat_band_hz", s.p1_hat_band_hz},
                         {"p1_hat_zeros_replaced", s.p1_hat_zeros_replaced},
                         {"p2_hat_max_relative_error", json_number(s.p2_hat_max_relative_error)},
                         {"p2_hat_band_hz", s.p2_hat_band_hz},
                         {"p2_hat_zeros_replaced", s.p2_hat_zeros_replaced}};
  j["band_rule"] =
      "center_hz = \"auto\": the highest bin of the Welch PES spectrum of the baseline loop of "
      "the nominal case within the search range (ieej.vcm_search_hz for the VCM DDOB, "
      "ieej.pzt_search_hz for the PZT DDOB); bandwidth_hz as configured";
  j["vcm_ddob"] = band_json(s.band1, s.q1);
  j["pzt_ddob"] = band_json(s.band2, s.q2);
  j["theorem1"] = {{"maps_from_d_and_n", s.theorem1_statement.disturbance_maps},
                   {"implemented_loop", s.theorem1_statement.implemented_loop},
                   {"explanation", s.theorem1_statement.explanation},
                   {"verdict", s.theorem1_verdict},
                   {"messages", s.theorem1_messages},
                   {"spectral_radius", json_number(s.theorem1_spectral_radius)},
                   {"description", "loop with P = P̂ (the nominal models), Theorem 1"}};
  j["weights"] = {{"definition", "|W_i(f)| = max(scale * |G_i/P̂_i - 1|, floor), G_i of each case"},
                  {"scale", config.weight_scale},
                  {"floor", config.weight_floor}};
  nlohmann::json cases = nlohmann::json::array();
  for (const IeejCaseRow& r : s.cases) {
    cases.push_back(
        {{"case", r.name},
         {"vcm_freq_factor", r.vcm_freq_factor},
         {"pzt_freq_factor", r.pzt_freq_factor},
         {"pzt_gain", r.pzt_gain},
         {"simulated_with_ddob", r.simulated},
         {"pes_3sigma_baseline", json_number(r.pes_3sigma_baseline_nm)},
         {"pes_3sigma_ddob", json_number(r.pes_3sigma_ddob_nm)},
         {"pes_ratio", json_number(r.pes_ratio)},
         {"position_3sigma_baseline", json_number(r.position_3sigma_baseline_nm)},
         {"position_3sigma_ddob", json_number(r.position_3sigma_ddob_nm)},
         {"position_3sigma_baseline_percent_track",
          json_number(100.0 * r.position_3sigma_baseline_nm / config.ieej.track_pitch_nm)},
         {"position_3sigma_ddob_percent_track",
          json_number(100.0 * r.position_3sigma_ddob_nm / config.ieej.track_pitch_nm)},
         {"pzt_max_baseline", json_number(r.pzt_max_baseline_nm)},
         {"pzt_max_ddob", json_number(r.pzt_max_ddob_nm)},
         {"stable", r.stable},
         {"stability_verdict", verdict(r.ddob_poles)},
         {"spectral_radius", json_number(r.ddob_poles.spectral_radius)},
         {"spectral_radius_without_copy_poles",
          json_number(r.ddob_poles.spectral_radius_without_copies)},
         {"copy_poles_at_one", r.ddob_poles.copy_poles},
         {"other_poles_on_or_outside_unit_circle", r.ddob_poles.poles_on_or_outside},
         {"baseline_stability_verdict", verdict(r.baseline_poles)},
         {"baseline_spectral_radius", json_number(r.baseline_poles.spectral_radius)},
         {"mu_peak", json_number(r.mu_peak)},
         {"mu_peak_hz", json_number(r.mu_peak_hz)},
         {"mu_baseline_peak", json_number(r.mu_baseline_peak)},
         {"sensitivity_at_centers_db",
          {{"vcm_ddob", at_center(r.s_at_q1)}, {"pzt_ddob", at_center(r.s_at_q2)}}}});
  }
  j["cases"] = cases;
  j["simulation"] = {{"samples", config.samples},
                     {"settle_samples", config.settle_samples},
                     {"seed_offset", config.ieej.seed_offset},
                     {"welch_segment_length", config.welch_segment_length}};
  j["figures"] = s.figures;
  j["data_files"] = s.data_files;
  j["elapsed_s"] = s.elapsed_s;
  return j.dump(2) + "\n";
}

std::string ieej_cases_csv(const IeejCaseStudySummary& s) {
  std::ostringstream o;
  o << "case,vcm_freq_factor,pzt_freq_factor,pzt_gain,pes_3sigma_baseline_nm,pes_3sigma_ddob_nm,"
       "pes_ratio,position_3sigma_baseline_nm,position_3sigma_ddob_nm,pzt_max_baseline_nm,"
       "pzt_max_ddob_nm,stable,stability_verdict,spectral_radius_without_copy_poles,mu_peak,mu_"
       "peak_hz,"
       "mu_baseline_peak\n";
  for (const IeejCaseRow& r : s.cases) {
    o << fmt::format(
        "{},{},{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{},{},{:.17g},"
        "{:.17g},{:.17g},{:.17g}\n",
        r.name, r.vcm_freq_factor, r.pzt_freq_factor, r.pzt_gain, r.pes_3sigma_baseline_nm,
        r.pes_3sigma_ddob_nm, r.pes_ratio, r.position_3sigma_baseline_nm, r.position_3sigma_ddob_nm,
        r.pzt_max_baseline_nm, r.pzt_max_ddob_nm, r.stable ? "true" : "false",
        verdict(r.ddob_poles), r.ddob_poles.spectral_radius_without_copies, r.mu_peak, r.mu_peak_hz,
        r.mu_baseline_peak);
  }
  return o.str();
}

std::string ieej_summary_text(const IeejCaseStudySummary& s) {
  std::ostringstream o;
  o << fmt::format(
      "qshape run: IEEJ dual-stage benchmark ({}), fs {:g} Hz, Fm at Ts/{}, {:.1f} s\n",
      s.config_source, s.sample_rate_hz, s.multirate_factor, s.elapsed_s);
  o << fmt::format(
      "Nominal    {}: P̂1 m1={} ({:.2f}% max error to {:g} Hz{}), P̂2 m2={} ({:.2f}% to {:g} "
      "Hz{})\n",
      s.nominal_case, s.m1, 100.0 * s.p1_hat_max_relative_error, s.p1_hat_band_hz,
      s.p1_hat_zeros_replaced ? ", NMP zeros replaced" : "", s.m2,
      100.0 * s.p2_hat_max_relative_error, s.p2_hat_band_hz,
      s.p2_hat_zeros_replaced ? ", NMP zeros replaced" : "");
  auto q_line = [&o](const char* name, const IeejBand& b, const QFilterSummary& q) {
    if (!b.enabled) {
      o << fmt::format("{:<11}disabled\n", name);
      return;
    }
    o << fmt::format(
        "{:<11}{:.0f} Hz{} / {:g} Hz, m {}, n_k {}: |Q| DC {:.1f} dB, Nyquist {:.1f} dB ({})\n",
        name, b.center_hz,
        b.automatic
            ? fmt::format(" (PES peak in [{:g}, {:g}] Hz)", b.search_low_hz, b.search_high_hz)
            : std::string(),
        b.bandwidth_hz, q.delay, q.n_k, q.db_dc, q.db_nyquist, q.verification);
  };
  q_line("VCM DDOB", s.band1, s.q1);
  q_line("PZT DDOB", s.band2, s.q2);
  o << fmt::format("Theorem 1  with P = P̂: maps from d and n {}; implemented loop {}: {}\n",
                   s.theorem1_statement.disturbance_maps, s.theorem1_statement.implemented_loop,
                   s.theorem1_statement.explanation);
  o << fmt::format("{:<6} {:>10} {:>10} {:>6} {:>10} {:>10} {:>9} {:>9} {:>22} {:>7} {:>7}\n",
                   "case", "PES base", "PES DDOB", "ratio", "y_c base", "y_c DDOB", "PZT base",
                   "PZT DDOB", "stability (loop poles)", "mu", "mu base");
  o << fmt::format("{:<6} {:>10} {:>10} {:>6} {:>10} {:>10} {:>9} {:>9} {:>22} {:>7} {:>7}\n", "",
                   "3s [nm]", "3s [nm]", "", "3s [nm]", "3s [nm]", "max [nm]", "max [nm]", "",
                   "peak", "peak");
  for (const IeejCaseRow& r : s.cases) {
    o << fmt::format(
        "{:<6} {:>10.3f} {:>10.3f} {:>6.3f} {:>10.3f} {:>10.3f} {:>9.2f} {:>9.2f} {:>22} "
        "{:>7.3f} {:>7.3f}\n",
        r.name, r.pes_3sigma_baseline_nm, r.pes_3sigma_ddob_nm, r.pes_ratio,
        r.position_3sigma_baseline_nm, r.position_3sigma_ddob_nm, r.pzt_max_baseline_nm,
        r.pzt_max_ddob_nm, verdict(r.ddob_poles), r.mu_peak, r.mu_baseline_peak);
  }
  o << fmt::format("Wrote {} figures, {} data files and scripts, ieej_cases.csv, summary.json\n",
                   s.figures.size(), s.data_files.size());
  return o.str();
}

}  // namespace qshape::experiments
