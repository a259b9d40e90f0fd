#include "case_study/ieej_design.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "case_study/loop_analysis_step.hpp"
#include "case_study/q_design_step.hpp"
#include "qshape/filters/dob/ddob_controller.hpp"
#include "qshape/filters/dob/robust_stability.hpp"
#include "qshape/filters/systems/frequency_response.hpp"

namespace qshape::experiments {
namespace {

filters::TransferFunction zero_q(double ts) {
  return filters::TransferFunction::gain(0.0, ts);
}

filters::Ddob make_ddob(const IeejModels& m, int m1, int m2, const filters::TransferFunction* q1,
                        const filters::TransferFunction* q2) {
  const double ts = m.sample_time;
  filters::DdobChannel ch1{m.p1_hat.model, m1, q1 != nullptr ? *q1 : zero_q(ts)};
  filters::DdobChannel ch2{m.p2_hat.model, m2, q2 != nullptr ? *q2 : zero_q(ts)};
  if (q1 != nullptr && q2 != nullptr) return filters::Ddob::on_both(ch1, ch2);
  if (q1 != nullptr) return filters::Ddob::on_channel1(ch1, m.p2_hat.model);
  if (q2 != nullptr) return filters::Ddob::on_channel2(m.p1_hat.model, ch2);
  return filters::Ddob::on_both(ch1, ch2);  // both Q = 0: the baseline loop
}

std::string channel_key(int channel) {
  return channel == 1 ? "q1" : "q2";
}

}  // namespace

std::string change_q_hint(const CaseStudyConfig& config, const IeejBand& band1,
                          const IeejBand& band2) {
  std::ostringstream msg;
  msg << "Change the Q specification:";
  for (int i = 1; i <= 2; ++i) {
    const IeejBand& b = i == 1 ? band1 : band2;
    if (!b.enabled) continue;
    const std::string k = channel_key(i);
    msg << " " << config.locate(k + ".center_hz");
    if (b.automatic)
      msg << " (auto: " << b.center_hz << " Hz from "
          << config.locate(i == 1 ? "ieej.vcm_search_hz" : "ieej.pzt_search_hz") << ")";
    msg << ", " << config.locate(k + ".bandwidth_hz") << " or " << config.locate(k + ".n_k") << ";";
  }
  msg << " bound |Q| where P/P̂ - 1 is large with " << config.locate("constraints.extra")
      << "; or switch a DDOB off with q1.enabled / q2.enabled = false.";
  return msg.str();
}

void require_stable_on_nominal(const CaseStudyConfig& config, const IeejDesign& design,
                               const IeejCaseAnalysis& nominal) {
  if (nominal.ddob_poles.verdict != filters::NominalStabilityVerdict::unstable) return;
  std::ostringstream msg;
  msg << "the DDOB designed on the nominal case " << config.ieej.nominal_case
      << " makes the benchmark's " << config.ieej.nominal_case
      << " loop unstable (implemented-loop spectral radius "
      << nominal.ddob_poles.spectral_radius_without_copies << ", "
      << nominal.ddob_poles.poles_on_or_outside
      << " poles on or outside the unit circle; the model error P/P̂ - 1 breaks Theorem 1's "
         "premise). "
      << change_q_hint(config, design.band1, design.band2);
  throw std::invalid_argument(msg.str());
}

IeejBand choose_ieej_band(const CaseStudyConfig& config, int channel,
                          const filters::PowerSpectralDensity& pes) {
  const QChannelConfig& q = channel == 1 ? config.q1 : config.q2;
  IeejBand band;
  band.enabled = q.enabled;
  band.automatic = q.auto_center;
  band.bandwidth_hz = q.bandwidth_hz;
  band.center_hz = q.center_hz;
  band.search_low_hz = channel == 1 ? config.ieej.vcm_search_low_hz : config.ieej.pzt_search_low_hz;
  band.search_high_hz =
      channel == 1 ? config.ieej.vcm_search_high_hz : config.ieej.pzt_search_high_hz;
  Eigen::Index best = -1;
  if (band.automatic) {
    for (Eigen::Index k = 1; k < pes.frequency_hz.size(); ++k) {
      const double f = pes.frequency_hz[k];
      if (f < band.search_low_hz || f > band.search_high_hz) continue;
      if (best < 0 || pes.density[k] > pes.density[best]) best = k;
    }
    if (best < 0)
      throw std::invalid_argument(
          config.locate(channel == 1 ? "ieej.vcm_search_hz" : "ieej.pzt_search_hz") +
          ": the search range holds no bin of the PES spectrum (bin width " +
          std::to_string(pes.bin_width_hz()) + " Hz); widen it");
    band.center_hz = pes.frequency_hz[best];
  } else {
    // The density at the bin nearest the configured centre (for the report).
    best = static_cast<Eigen::Index>(std::lround(q.center_hz / pes.bin_width_hz()));
    best = std::min<Eigen::Index>(best, pes.density.size() - 1);
  }
  band.peak_psd_db = 10.0 * std::log10(std::max(pes.density[best], 1e-300));
  return band;
}

IeejDesign design_ieej_ddob(const CaseStudyConfig& config, const IeejModels& models,
                            const IeejBand& band1, const IeejBand& band2) {
  std::optional<filters::QFilterDesign> q1, q2;
  const bool both = band1.enabled && band2.enabled;
  std::vector<filters::FrequencyBound> at_q2, at_q1;
  if (both) {
    at_q2.push_back(filters::QPointBound{band2.center_hz, config.other_center_db});
    at_q1.push_back(filters::QPointBound{band1.center_hz, config.other_center_db});
  }
  if (band1.enabled)
    q1 = design_bandpass_q(
        config, {"q1", band1.center_hz, band1.bandwidth_hz, config.m1, config.q1.n_k, at_q2});
  if (band2.enabled)
    q2 = design_bandpass_q(
        config, {"q2", band2.center_hz, band2.bandwidth_hz, config.m2, config.q2.n_k, at_q1});
  filters::Ddob ddob =
      make_ddob(models, config.m1, config.m2, q1 ? &q1->q : nullptr, q2 ? &q2->q : nullptr);
  filters::Ddob baseline = make_ddob(models, config.m1, config.m2, nullptr, nullptr);

  // Theorem 1: the loop with P = P̂ (the premise "exact model"); the implemented loops with the
  // true plants of the cases are checked by ieej_loop_poles().
  const filters::DisoPlant nominal{models.p1_hat.model, models.p2_hat.model};
  filters::NominalStabilityReport theorem1 =
      filters::analyze_nominal_stability(nominal, models.controller, ddob);
  if (!maps_from_disturbance_stable(theorem1)) {
    std::ostringstream msg;
    msg << "the DDOB design on the nominal case " << config.ieej.nominal_case
        << " is unstable with P = P̂ (Theorem 1; spectral radius " << theorem1.spectral_radius
        << ")";
    for (const std::string& m : theorem1.messages) msg << "; " << m;
    using filters::NominalStabilityIssue;
    if (theorem1.flags.has(NominalStabilityIssue::baseline_unstable)) {
      // Not the Q filters: the benchmark's controllers do not stabilise the fitted models.
      msg << ". The loop of the nominal models with the benchmark's controllers is unstable: "
             "refit them over a wider band, "
          << config.locate("ieej.vcm_fit_band_hz") << " / " << config.locate("ieej.pzt_fit_band_hz")
          << ", or change " << config.locate("plant.m1") << " / " << config.locate("plant.m2")
          << ".";
      throw std::invalid_argument(msg.str());
    }
    msg << ". " << change_q_hint(config, band1, band2);
    throw std::invalid_argument(msg.str());
  }
  filters::StateSpace controller = filters::ddob_controller(models.controller, ddob);
  return IeejDesign{band1,
                    band2,
                    std::move(q1),
                    std::move(q2),
                    std::move(ddob),
                    std::move(baseline),
                    std::move(theorem1),
                    std::move(controller)};
}

IeejLoopPoles ieej_loop_poles(const filters::StateSpace& closed_loop, int copy_integrators) {
  Eigen::VectorXcd poles = closed_loop.poles();
  IeejLoopPoles r;
  // The copies' poles at z = 1 are the `copy_integrators` poles nearest z = 1. A defective double
  // pole there is computed only to about sqrt(eps ||A||) (~1e-5 for the lifted benchmark loop,
  // whose A spans entries from 1e-10 to 1e10), on either side of the unit circle.
  std::vector<Eigen::Index> order(static_cast<std::size_t>(poles.size()));
  for (Eigen::Index k = 0; k < poles.size(); ++k) order[static_cast<std::size_t>(k)] = k;
  std::sort(order.begin(), order.end(), [&poles](Eigen::Index a, Eigen::Index b) {
    return std::abs(poles[a] - 1.0) < std::abs(poles[b] - 1.0);
  });
  std::vector<bool> copy(static_cast<std::size_t>(poles.size()), false);
  for (int i = 0; i < copy_integrators && i < static_cast<int>(order.size()); ++i) {
    const Eigen::Index k = order[static_cast<std::size_t>(i)];
    if (std::abs(poles[k] - 1.0) < 1e-3) {
      copy[static_cast<std::size_t>(k)] = true;
      ++r.copy_poles;
    }
  }
  for (Eigen::Index k = 0; k < poles.size(); ++k) {
    const double radius = std::abs(poles[k]);
    r.spectral_radius = std::max(r.spectral_radius, radius);
    if (copy[static_cast<std::size_t>(k)]) continue;
    r.spectral_radius_without_copies = std::max(r.spectral_radius_without_copies, radius);
    if (radius >= 1.0 - 1e-9) ++r.poles_on_or_outside;
  }
  if (r.poles_on_or_outside > 0) {
    r.verdict = filters::NominalStabilityVerdict::unstable;
  } else if (r.copy_poles > 0) {
    r.verdict = filters::NominalStabilityVerdict::hidden_modes_unstable;
  } else {
    r.verdict = filters::NominalStabilityVerdict::stable;
  }
  return r;
}

IeejFrequencyGrid make_ieej_grid(const CaseStudyConfig& config, const IeejModels& models,
                                 const IeejDesign& design) {
  IeejFrequencyGrid g;
  const double ts = models.sample_time;
  g.f_hz = filters::log_grid(config.frequency_min_hz, 0.5 * config.sample_rate_hz * (1.0 - 1e-9),
                             config.frequency_points);
  g.w = filters::hz_to_rad_per_sample(g.f_hz, ts);
  // (12) uses P̂ and C only; the unit-weight terms are scaled by each case's |W_i| later.
  const filters::DisoPlant nominal{models.p1_hat.model, models.p2_hat.model};
  const filters::TransferFunction unit = filters::TransferFunction::gain(1.0, ts);
  const auto with = filters::robust_stability_mu(nominal, models.controller, design.ddob, unit,
                                                 unit, g.w, filters::MuFormula::explicit_nominal);
  const auto without =
      filters::robust_stability_mu(nominal, models.controller, design.baseline, unit, unit, g.w,
                                   filters::MuFormula::explicit_nominal);
  g.mu_term1 = with.channel1_term;
  g.mu_term2 = with.channel2_term;
  g.mu_baseline_term1 = without.channel1_term;
  g.mu_baseline_term2 = without.channel2_term;
  return g;
}

IeejCaseAnalysis analyze_ieej_case(const CaseStudyConfig& config, const IeejModels& models,
                                   const IeejCaseModels& c, const IeejDesign& design,
                                   const IeejFrequencyGrid& grid) {
  IeejCaseAnalysis a;
  const int substeps = config.ieej.substeps;
  const filters::StateSpace base_loop = filters::multirate_closed_loop(
      make_ieej_loop(models, c, ieej_baseline_controller(models), substeps));
  const filters::StateSpace ddob_loop =
      filters::multirate_closed_loop(make_ieej_loop(models, c, design.ddob_controller, substeps));
  // The PZT observer's copy of P̂1 brings the two rigid-body poles fixed at z = 1 by the fit.
  a.baseline_poles = ieej_loop_poles(base_loop, 0);
  a.ddob_poles = ieej_loop_poles(ddob_loop, design.ddob.is_active(2) ? 2 : 0);
  a.s_baseline = filters::frequency_response(base_loop, grid.w, 0, 0);
  a.s_ddob = filters::frequency_response(ddob_loop, grid.w, 0, 0);
  const auto at_centre = [&](const IeejBand& band, SensitivityAt& at) {
    if (!band.enabled) return;
    const Eigen::VectorXd w = filters::hz_to_rad_per_sample(
        Eigen::VectorXd::Constant(1, band.center_hz), models.sample_time);
    at.baseline_db = filters::magnitude_db(filters::frequency_response(base_loop, w, 0, 0))[0];
    at.ddob_db = filters::magnitude_db(filters::frequency_response(ddob_loop, w, 0, 0))[0];
  };
  at_centre(design.band1, a.at_q1);
  at_centre(design.band2, a.at_q2);
  const Eigen::VectorXcd g1 = filters::frequency_response(c.g1, grid.w);
  const Eigen::VectorXcd g2 = filters::frequency_response(c.g2, grid.w);
  const Eigen::VectorXcd p1 = filters::frequency_response(models.p1_hat.model, grid.w);
  const Eigen::VectorXcd p2 = filters::frequency_response(models.p2_hat.model, grid.w);
  a.w1 = model_error_weight(g1, p1, config.weight_scale, config.weight_floor);
  a.w2 = model_error_weight(g2, p2, config.weight_scale, config.weight_floor);
  a.mu = (grid.mu_term1.array() * a.w1.array() + grid.mu_term2.array() * a.w2.array()).matrix();
  Eigen::Index peak = 0;
  a.mu_peak = a.mu.maxCoeff(&peak);
  a.mu_peak_hz = grid.f_hz[peak];
  a.mu_baseline_peak = (grid.mu_baseline_term1.array() * a.w1.array() +
                        grid.mu_baseline_term2.array() * a.w2.array())
                           .maxCoeff();
  return a;
}

}  // namespace qshape::experiments
