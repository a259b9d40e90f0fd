#include "case_study/case_study.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "case_study/case_study_errors.hpp"
#include "case_study/figures_step.hpp"
#include "case_study/loop_analysis_step.hpp"
#include "case_study/plants_step.hpp"
#include "case_study/q_design_step.hpp"
#include "case_study/simulation_step.hpp"
#include "case_study/written_files.hpp"
#include "plot/atomic_file.hpp"
#include "qshape/filters/systems/frequency_response.hpp"

namespace qshape::experiments {
namespace {

constexpr int kPaperCaseStudySteps = 8;

double db_of(std::complex<double> h) {
  return 20.0 * std::log10(std::abs(h));
}

QFilterSummary summarize_q(const QChannelConfig& c, int delay, const filters::QFilterDesign& d) {
  QFilterSummary s;
  s.center_hz = c.center_hz;
  s.bandwidth_hz = c.bandwidth_hz;
  s.delay = delay;
  s.n_k = c.n_k;
  s.status = std::string(filters::to_string(d.status));
  s.gamma = d.gamma;
  s.db_dc = db_of(d.q.evaluate(0.0));
  s.db_nyquist = db_of(d.q.evaluate(std::numbers::pi));
  s.hinf_sensitivity_factor = d.verification.hinf_sensitivity_factor;
  s.verification = std::string(filters::to_string(d.verification.overall()));
  return s;
}

QFilterSummary disabled_q(const QChannelConfig& c) {
  QFilterSummary s;
  s.center_hz = c.center_hz;
  s.bandwidth_hz = c.bandwidth_hz;
  s.status = "disabled";
  s.db_dc = s.db_nyquist = s.gamma = s.hinf_sensitivity_factor = std::nan("");
  s.verification = "not_applicable";
  return s;
}

// Re-throws the current exception as failing in `stage`, keeping its kind (bad input keeps its
// message, which names the config key, and its exact type).
[[noreturn]] void rethrow_in_stage(const std::string& stage) {
  try {
    throw;
  } catch (const std::invalid_argument&) {
    throw;
  } catch (const CaseStudyNumericalError& e) {
    throw CaseStudyNumericalError(stage + ": " + e.what());
  } catch (const std::exception& e) {
    throw std::runtime_error(stage + ": " + e.what());
  }
}

}  // namespace

std::string sensitivity_key(double center_hz) {
  std::ostringstream s;
  s << center_hz;
  return s.str();
}

CaseStudyComputation compute_case_study(const CaseStudyConfig& config,
                                        const CaseStudyComputeOptions& options,
                                        const CaseStudyProgressCallback& progress) {
  config.validate();
  std::optional<CaseStudyPlants> plants;
  try {
    if (progress)
      progress(CaseStudyProgress{
          1, kPaperCaseStudySteps,
          "building the plants P1, P2, fitting P̂1, P̂2 and the baseline controller"});
    plants.emplace(build_case_study_plants(config));
  } catch (...) {
    rethrow_in_stage("step 1 (plants)");
  }
  return compute_case_study(config, *plants, options, progress);
}

CaseStudyComputation compute_case_study(const CaseStudyConfig& config,
                                        const CaseStudyPlants& plants,
                                        const CaseStudyComputeOptions& options,
                                        const CaseStudyProgressCallback& progress) {
  config.validate();
  auto report = [&progress](int step, const std::string& message) {
    if (progress) progress(CaseStudyProgress{step, kPaperCaseStudySteps, message});
  };
  CaseStudyComputation out;
  CaseStudySummary& summary = out.summary;
  summary.config_source = config.locations.count("plant.model") != 0
                              ? config.locations.at("plant.model").source
                              : std::string("built-in");
  summary.sample_rate_hz = config.sample_rate_hz;
  summary.m1 = config.m1;
  summary.m2 = config.m2;
  summary.p1_hat_max_relative_error = plants.nominal.p1_replacement.max_relative_error_after;
  summary.p2_hat_max_relative_error = plants.nominal.p2_fit.max_relative_error;
  summary.p1_hat_band_hz = filters::plants::PaperNominalOptions{}.p1_band_high_hz;
  summary.p2_hat_band_hz = filters::plants::PaperNominalOptions{}.p2_band_high_hz;
  summary.baseline_crossover_hz = plants.margins.crossover_hz;
  summary.baseline_phase_margin_deg = plants.margins.phase_margin_deg;
  summary.baseline_gain_margin_db = plants.margins.gain_margin_db;
  std::string stage = "step 2 (Q design)";
  try {
    report(2, "designing the optimal band-pass Q1 (VCM) and Q2 (MA)");
    std::optional<filters::QFilterDesign>& q1 = out.q1;
    std::optional<filters::QFilterDesign>& q2 = out.q2;
    // With both DDOBs each Q is also bounded at the other centre (constraints.other_center_db).
    const bool both = config.q1.enabled && config.q2.enabled;
    std::vector<filters::FrequencyBound> at_q2, at_q1;
    if (both) {
      at_q2.push_back(filters::QPointBound{config.q2.center_hz, config.other_center_db});
      at_q1.push_back(filters::QPointBound{config.q1.center_hz, config.other_center_db});
    }
    if (config.q1.enabled)
      q1 = design_bandpass_q(config, {"q1", config.q1.center_hz, config.q1.bandwidth_hz, config.m1,
                                      config.q1.n_k, at_q2});
    if (config.q2.enabled)
      q2 = design_bandpass_q(config, {"q2", config.q2.center_hz, config.q2.bandwidth_hz, config.m2,
                                      config.q2.n_k, at_q1});
    summary.q1 = q1 ? summarize_q(config.q1, config.m1, *q1) : disabled_q(config.q1);
    summary.q2 = q2 ? summarize_q(config.q2, config.m2, *q2) : disabled_q(config.q2);
    const filters::Ddob ddob = make_case_study_ddob(plants, config.m1, config.m2,
                                                    q1 ? &q1->q : nullptr, q2 ? &q2->q : nullptr);

    stage = "step 3 (stability, mu, sensitivity)";
    report(3, "checking Theorem 1 and the mu of (12); sensitivity with and without DDOBs");
    out.loop = analyze_case_study_loop(config, plants, ddob, options.unstable_loop);
    const LoopAnalysis& loop = out.loop;
    summary.stability_verdict = loop.stability.verdict;
    summary.stable = maps_from_disturbance_stable(loop.stability);
    summary.stability_statement = describe_stability(loop.stability, "VCM", "MA");
    summary.stability_messages = loop.stability.messages;
    summary.closed_loop_spectral_radius = loop.stability.spectral_radius;
    summary.mu_peak = loop.mu_peak;
    summary.mu_peak_hz = loop.mu_peak_hz;
    summary.w1_peak = loop.w1.maxCoeff();
    summary.w2_peak = loop.w2.maxCoeff();
    if (!summary.stable) {  // only with UnstableLoopHandling::report
      out.completion = CaseStudyCompletion::stopped_unstable;
      return out;
    }
    {
      std::vector<double> centres;
      if (config.q1.enabled) centres.push_back(config.q1.center_hz);
      if (config.q2.enabled) centres.push_back(config.q2.center_hz);
      const Eigen::VectorXd f = Eigen::Map<const Eigen::VectorXd>(
          centres.data(), static_cast<Eigen::Index>(centres.size()));
      const filters::Ddob baseline = make_baseline_ddob(plants, config.m1, config.m2);
      const Eigen::VectorXcd sb = sensitivity_at(plants, baseline, f);
      const Eigen::VectorXcd sd = sensitivity_at(plants, ddob, f);
      for (Eigen::Index k = 0; k < f.size(); ++k)
        summary.sensitivity_db[sensitivity_key(f[k])] = SensitivityAt{db_of(sb[k]), db_of(sd[k])};
      const Eigen::VectorXd sb_db = filters::magnitude_db(loop.s_baseline);
      const Eigen::VectorXd sd_db = filters::magnitude_db(loop.s_ddob);
      Eigen::Index peak = 0;
      summary.sensitivity_peak_db_baseline = sb_db.maxCoeff();
      summary.sensitivity_peak_db_ddob = sd_db.maxCoeff(&peak);
      summary.sensitivity_peak_hz_ddob = loop.f_hz[peak];
    }

    if (options.figure6 == Figure6Designs::design) {
      stage = "step 4 (Fig. 6 Q sweep)";
      report(4, "designing the six Q filters of Fig. 6");
      for (double c : config.fig6_vcm_centers_hz) {
        const filters::QFilterDesign d = design_bandpass_q(
            config,
            {"figure6.vcm_centers_hz", c, config.q1.bandwidth_hz, config.m1, config.q1.n_k});
        const filters::Ddob one = make_case_study_ddob(plants, config.m1, config.m2, &d.q, nullptr);
        out.figure6.push_back({"VCM", c, sensitivity_at(plants, one, loop.f_hz)});
      }
      for (double c : config.fig6_ma_centers_hz) {
        const filters::QFilterDesign d = design_bandpass_q(
            config, {"figure6.ma_centers_hz", c, config.q2.bandwidth_hz, config.m2, config.q2.n_k});
        const filters::Ddob one = make_case_study_ddob(plants, config.m1, config.m2, nullptr, &d.q);
        out.figure6.push_back({"MA", c, sensitivity_at(plants, one, loop.f_hz)});
      }
    }

    stage = "step 5 (baseline simulation)";
    report(5, "simulating the baseline loop (" + std::to_string(config.samples) + " samples)");
    const filters::DisturbanceRealisation disturbance = make_case_study_disturbance(config);
    out.baseline_simulation =
        simulate_pes(config, plants, make_baseline_ddob(plants, config.m1, config.m2), disturbance);

    stage = "step 6 (DDOB simulation)";
    report(6, "simulating the loop with DDOBs");
    out.ddob_simulation = simulate_pes(config, plants, ddob, disturbance);
    const PesSimulation& baseline_sim = out.baseline_simulation;
    const PesSimulation& ddob_sim = out.ddob_simulation;
    summary.pes_3sigma_baseline = baseline_sim.three_sigma;
    summary.pes_3sigma_ddob = ddob_sim.three_sigma;
    summary.pes_reduction_ratio = baseline_sim.three_sigma / ddob_sim.three_sigma;
    summary.spectrum_check_bins = ddob_sim.check.checked_bins;
    summary.spectrum_check_outside_baseline = baseline_sim.check.outside_fraction;
    summary.spectrum_check_outside_ddob = ddob_sim.check.outside_fraction;
    summary.welch_degrees_of_freedom = ddob_sim.spectrum.degrees_of_freedom;
  } catch (...) {
    rethrow_in_stage(stage);
  }
  return out;
}

CaseStudySummary run_case_study(const CaseStudyConfig& config, const std::filesystem::path& out_dir,
                                const CaseStudyProgressCallback& progress) {
  const auto start = std::chrono::steady_clock::now();
  config.validate();
  auto report = [&progress](int step, const std::string& message) {
    if (progress) progress(CaseStudyProgress{step, kPaperCaseStudySteps, message});
  };
  WrittenFiles written;
  try {
    // Everything is computed before the first file is written, so a bad specification or an
    // unstable design leaves the output directory untouched.
    CaseStudyComputation computed = compute_case_study(config, {}, progress);
    CaseStudySummary& summary = computed.summary;
    CaseStudyCurves curves;
    curves.loop = &computed.loop;
    curves.figure6 = std::move(computed.figure6);
    curves.baseline = &computed.baseline_simulation;
    curves.ddob = &computed.ddob_simulation;
    std::string stage = "step 7 (figures)";
    try {
      report(7, config.figures ? "writing CSV files and figures (gnuplot)" : "writing CSV files");
      std::filesystem::create_directories(out_dir);
      // A summary.json from an earlier run must not outlive a failed one.
      std::filesystem::remove(out_dir / "summary.json");
      write_case_study_outputs(config, curves, out_dir, written);
      summary.figures = written.figures;
      summary.data_files = written.data_files;

      stage = "step 8 (summary)";
      report(8, "writing summary.json");
      summary.elapsed_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      write_file_atomically(out_dir / "summary.json", summary_json(summary, config));
    } catch (...) {
      rethrow_in_stage(stage);
    }
    return summary;
  } catch (...) {
    rethrow_with_outputs("", written, out_dir, "the remaining figures and summary.json");
  }
}

}  // namespace qshape::experiments
