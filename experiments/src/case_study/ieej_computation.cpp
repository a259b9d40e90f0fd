#include "case_study/ieej_computation.hpp"

#include <cmath>
#include <numbers>

namespace qshape::experiments {
namespace {

QFilterSummary summarize(const IeejBand& band, int delay, int n_k,
                         const std::optional<filters::QFilterDesign>& d) {
  QFilterSummary s;
  s.center_hz = band.center_hz;
  s.bandwidth_hz = band.bandwidth_hz;
  s.delay = delay;
  s.n_k = n_k;
  if (!d) {
    s.status = "disabled";
    s.db_dc = s.db_nyquist = s.gamma = s.hinf_sensitivity_factor = std::nan("");
    s.verification = "not_applicable";
    return s;
  }
  s.status = std::string(filters::to_string(d->status));
  s.gamma = d->gamma;
  s.db_dc = 20.0 * std::log10(std::abs(d->q.evaluate(0.0)));
  s.db_nyquist = 20.0 * std::log10(std::abs(d->q.evaluate(std::numbers::pi)));
  s.hinf_sensitivity_factor = d->verification.hinf_sensitivity_factor;
  s.verification = std::string(filters::to_string(d->verification.overall()));
  return s;
}

}  // namespace

IeejNominalDesign design_ieej_nominal(const CaseStudyConfig& config,
                                      const IeejStepCallback& on_step) {
  const auto step = [&on_step](int k, const std::string& message) {
    if (on_step) on_step(k, message);
  };
  step(1, "loading the IEEJ benchmark, lifting every case, fitting P̂1, P̂2 on " +
              config.ieej.nominal_case);
  IeejModels models = build_ieej_models(config);

  const int fine = models.multirate_factor * config.ieej.substeps;
  step(2, "generating the fan, rotational-vibration and RRO disturbances (" +
              std::to_string(config.settle_samples + config.samples) + " samples x " +
              std::to_string(fine) + " fine steps)");
  filters::plants::IeejDisturbanceRecord disturbances = make_ieej_disturbances(config, models);

  step(3, "simulating the baseline loop of " + config.ieej.nominal_case +
              " and choosing the DDOB bands at its PES peaks");
  filters::StateSpace baseline_controller = ieej_baseline_controller(models);
  const IeejCaseModels& nominal = models.cases[static_cast<std::size_t>(models.nominal)];
  IeejRun nominal_baseline =
      simulate_ieej_run(config, models, nominal, baseline_controller, disturbances);
  const IeejBand band1 = choose_ieej_band(config, 1, nominal_baseline.spectrum);
  const IeejBand band2 = choose_ieej_band(config, 2, nominal_baseline.spectrum);

  step(4, "designing the optimal Q1 (VCM) at " + std::to_string(band1.center_hz) +
              " Hz and Q2 (PZT) at " + std::to_string(band2.center_hz) + " Hz");
  IeejDesign design = design_ieej_ddob(config, models, band1, band2);
  QFilterSummary q1 = summarize(band1, config.m1, config.q1.n_k, design.q1);
  QFilterSummary q2 = summarize(band2, config.m2, config.q2.n_k, design.q2);
  IeejFrequencyGrid grid = make_ieej_grid(config, models, design);
  return IeejNominalDesign{std::move(models),
                           std::move(disturbances),
                           std::move(baseline_controller),
                           std::move(nominal_baseline),
                           std::move(design),
                           std::move(q1),
                           std::move(q2),
                           std::move(grid)};
}

IeejCaseResult simulate_ieej_case(const CaseStudyConfig& config, const IeejNominalDesign& n,
                                  std::size_t case_index, const IeejCaseAnalysis& a) {
  const IeejModels& models = n.models;
  const IeejCaseModels& c = models.cases.at(case_index);
  IeejCaseRow row;
  row.name = c.info.name;
  row.vcm_freq_factor = c.info.vcm_freq_factor;
  row.pzt_freq_factor = c.info.pzt_freq_factor;
  row.pzt_gain = c.info.pzt_gain;
  row.baseline_poles = a.baseline_poles;
  row.ddob_poles = a.ddob_poles;
  row.stable = a.ddob_poles.verdict != filters::NominalStabilityVerdict::unstable;
  row.mu_peak = a.mu_peak;
  row.mu_peak_hz = a.mu_peak_hz;
  row.mu_baseline_peak = a.mu_baseline_peak;
  row.s_at_q1 = a.at_q1;
  row.s_at_q2 = a.at_q2;
  IeejRun baseline =
      case_index == static_cast<std::size_t>(models.nominal)
          ? n.nominal_baseline
          : simulate_ieej_run(config, models, c, n.baseline_controller, n.disturbances);
  std::optional<IeejRun> ddob;
  if (row.stable)
    ddob = simulate_ieej_run(config, models, c, n.design.ddob_controller, n.disturbances);
  row.pes_3sigma_baseline_nm = baseline.pes_3sigma_nm;
  row.position_3sigma_baseline_nm = baseline.position_3sigma_nm;
  row.pzt_max_baseline_nm = baseline.pzt_max_nm;
  row.simulated = ddob.has_value();
  const double nan = std::nan("");
  row.pes_3sigma_ddob_nm = row.simulated ? ddob->pes_3sigma_nm : nan;
  row.position_3sigma_ddob_nm = row.simulated ? ddob->position_3sigma_nm : nan;
  row.pzt_max_ddob_nm = row.simulated ? ddob->pzt_max_nm : nan;
  row.pes_ratio = row.pes_3sigma_baseline_nm / row.pes_3sigma_ddob_nm;
  return IeejCaseResult{std::move(row), std::move(baseline), std::move(ddob)};
}

}  // namespace qshape::experiments
