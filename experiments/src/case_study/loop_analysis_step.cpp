#include "case_study/loop_analysis_step.hpp"

#include <sstream>
#include <stdexcept>

#include "qshape/filters/dob/closed_loop.hpp"
#include "qshape/filters/systems/frequency_response.hpp"

namespace qshape::experiments {

namespace {

filters::TransferFunction zero_q(double ts) {
  return filters::TransferFunction::gain(0.0, ts);
}

}  // namespace

bool maps_from_disturbance_stable(const filters::NominalStabilityReport& r) {
  using filters::NominalStabilityIssue;
  if (r.verdict != filters::NominalStabilityVerdict::unstable) return true;
  // The only poles on or outside the circle are the marginal (z = 1) rigid-body modes of the copy
  // of P̂1 run by the MA observer: uncontrollable from d and n (the copy and P1 see the same u1).
  const bool copies = r.flags.has(NominalStabilityIssue::copy_of_model1_unstable) ||
                      r.flags.has(NominalStabilityIssue::copy_of_model2_unstable);
  const bool other = r.flags.has(NominalStabilityIssue::baseline_unstable) ||
                     r.flags.has(NominalStabilityIssue::q1_unstable) ||
                     r.flags.has(NominalStabilityIssue::q2_unstable) ||
                     r.flags.has(NominalStabilityIssue::inverse1_unstable) ||
                     r.flags.has(NominalStabilityIssue::inverse2_unstable);
  return copies && !other && r.implemented_poles_outside <= r.copy_poles_outside &&
         r.spectral_radius <= 1.0 + 1e-6;
}

filters::Ddob make_case_study_ddob(const CaseStudyPlants& plants, int m1, int m2,
                                   const filters::TransferFunction* q1,
                                   const filters::TransferFunction* q2) {
  const double ts = plants.sample_time;
  filters::DdobChannel ch1{plants.nominal.p1_hat, m1, q1 != nullptr ? *q1 : zero_q(ts)};
  filters::DdobChannel ch2{plants.nominal.p2_hat, m2, q2 != nullptr ? *q2 : zero_q(ts)};
  if (q1 != nullptr && q2 != nullptr) return filters::Ddob::on_both(ch1, ch2);
  if (q1 != nullptr) return filters::Ddob::on_channel1(ch1, plants.nominal.p2_hat);
  if (q2 != nullptr) return filters::Ddob::on_channel2(plants.nominal.p1_hat, ch2);
  return filters::Ddob::on_both(ch1, ch2);  // both Q = 0: the baseline loop
}

filters::Ddob make_baseline_ddob(const CaseStudyPlants& plants, int m1, int m2) {
  return make_case_study_ddob(plants, m1, m2, nullptr, nullptr);
}

Eigen::VectorXd model_error_weight(const Eigen::VectorXcd& p, const Eigen::VectorXcd& p_hat,
                                   double scale, double floor) {
  Eigen::VectorXd w(p.size());
  for (Eigen::Index k = 0; k < p.size(); ++k)
    w[k] = std::max(scale * std::abs(p[k] / p_hat[k] - 1.0), floor);
  return w;
}

Eigen::VectorXcd sensitivity_at(const CaseStudyPlants& plants, const filters::Ddob& ddob,
                                const Eigen::VectorXd& f_hz) {
  const Eigen::VectorXd w = filters::hz_to_rad_per_sample(f_hz, plants.sample_time);
  return filters::ddob_loop_response(plants.plant, plants.controller, ddob, w).sensitivity;
}

LoopAnalysis analyze_case_study_loop(const CaseStudyConfig& config, const CaseStudyPlants& plants,
                                     const filters::Ddob& ddob, UnstableLoopHandling unstable) {
  LoopAnalysis a;
  const double ts = plants.sample_time;
  a.f_hz = filters::log_grid(config.frequency_min_hz, 0.5 * config.sample_rate_hz,
                             config.frequency_points);
  a.w = filters::hz_to_rad_per_sample(a.f_hz, ts);
  // P1, P2 from their state-space models (accurate for the lightly damped 11th-order VCM).
  a.p1 = filters::frequency_response_hz(plants.hdd.p1, a.f_hz);
  a.p2 = filters::frequency_response_hz(plants.hdd.p2, a.f_hz);
  a.p1_hat = filters::frequency_response_hz(plants.nominal.p1_hat, a.f_hz);
  a.p2_hat = filters::frequency_response_hz(plants.nominal.p2_hat, a.f_hz);
  a.q1 = filters::frequency_response_hz(ddob.q_filter(1), a.f_hz);
  a.q2 = filters::frequency_response_hz(ddob.q_filter(2), a.f_hz);

  const filters::Ddob baseline = make_baseline_ddob(plants, config.m1, config.m2);
  a.s_baseline =
      filters::ddob_loop_response(plants.plant, plants.controller, baseline, a.w).sensitivity;
  a.s_ddob = filters::ddob_loop_response(plants.plant, plants.controller, ddob, a.w).sensitivity;

  // mu of (12) with P̂ as the nominal plant: the true P = P̂ (1 + (P/P̂ - 1)) lies in the set
  // P̂ (1 + W Delta) whenever |W| >= |P/P̂ - 1|, so mu < 1 certifies the loop with P. The W terms
  // come from unit weights; the sampled |W_i| multiply them.
  a.w1 = model_error_weight(a.p1, a.p1_hat, config.weight_scale, config.weight_floor);
  a.w2 = model_error_weight(a.p2, a.p2_hat, config.weight_scale, config.weight_floor);
  const filters::TransferFunction unit = filters::TransferFunction::gain(1.0, ts);
  const filters::RobustStabilityCurve unit_mu = filters::robust_stability_mu(
      plants.plant, plants.controller, ddob, unit, unit, a.w, filters::MuFormula::explicit_nominal);
  a.mu_term1 = (unit_mu.channel1_term.array() * a.w1.array()).matrix();
  a.mu_term2 = (unit_mu.channel2_term.array() * a.w2.array()).matrix();
  a.mu = a.mu_term1 + a.mu_term2;
  Eigen::Index peak = 0;
  a.mu_peak = a.mu.maxCoeff(&peak);
  a.mu_peak_hz = a.f_hz[peak];

  a.stability = filters::analyze_nominal_stability(plants.plant, plants.controller, ddob);
  if (unstable == UnstableLoopHandling::reject && !maps_from_disturbance_stable(a.stability)) {
    std::ostringstream msg;
    msg << "the loop with the designed DDOB(s) is unstable (closed-loop spectral radius "
        << a.stability.spectral_radius << ")";
    for (const std::string& m : a.stability.messages) msg << "; " << m;
    msg << ". Change the Q specification: " << config.locate("q1.center_hz") << ", "
        << config.locate("q2.center_hz") << " (or the bandwidths / n_k), or switch a DDOB off "
        << "with q1.enabled / q2.enabled = false.";
    throw std::invalid_argument(msg.str());
  }
  return a;
}

}  // namespace qshape::experiments
