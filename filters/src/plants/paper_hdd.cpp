#include "qshape/filters/plants/paper_hdd.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>

#include "qshape/filters/systems/discretize.hpp"

#include "support/argument_checks.hpp"

namespace qshape::filters::plants {

namespace {

using filters::detail::require;

ContinuousStateSpace vcm_model(const PaperHddParameters& p) {
  ModalModel model;
  model.rigid_body_gain = p.vcm_rigid_gain;
  for (const auto& r : p.vcm_resonances) {
    const double w = 2.0 * std::numbers::pi * r.frequency_hz;
    // kappa Kv / (s^2 + ...) = (kappa Kv / w^2) w^2 / (s^2 + ...): a mode of DC gain kappa Kv/w^2.
    model.modes.push_back({r.kappa * p.vcm_rigid_gain / (w * w), r.frequency_hz, r.damping});
  }
  model.validate();
  return to_state_space(model);
}

ContinuousStateSpace ma_model(const PaperHddParameters& p) {
  ModalModel model;
  model.modes = p.ma_modes;
  model.validate();
  const ContinuousStateSpace modes = to_state_space(model);
  Eigen::MatrixXd d(1, 1);
  d(0, 0) = p.ma_feedthrough;
  return ContinuousStateSpace(modes.a(), modes.b(), modes.c(), d);
}

TransferFunction notch_product(const std::vector<std::pair<double, double>>& resonances,
                               double pole_damping, double ts) {
  TransferFunction out = TransferFunction::gain(1.0, ts);
  for (const auto& [f, zeta] : resonances) out = out * resonance_notch(f, zeta, pole_damping, ts);
  return out;
}

}  // namespace

void PaperHddParameters::validate() const {
  require(std::isfinite(sample_rate_hz) && sample_rate_hz > 0.0, "sample_rate_hz must be > 0");
  require(io_delay_fraction >= 0.0 && io_delay_fraction < 1.0,
          "io_delay_fraction must be in [0, 1)");
  require(std::isfinite(vcm_rigid_gain) && vcm_rigid_gain > 0.0, "vcm_rigid_gain must be > 0");
  for (std::size_t i = 0; i < vcm_resonances.size(); ++i) {
    const auto& r = vcm_resonances[i];
    const std::string name = "vcm_resonances[" + std::to_string(i) + "]";
    require(r.frequency_hz > 0.0 && r.frequency_hz < 0.5 * sample_rate_hz,
            name + ".frequency_hz must be in (0, Nyquist)");
    require(r.damping > 0.0 && r.damping < 1.0, name + ".damping must be in (0, 1)");
    require(std::isfinite(r.kappa), name + ".kappa must be finite");
  }
  for (std::size_t i = 0; i < ma_modes.size(); ++i) {
    const auto& r = ma_modes[i];
    const std::string name = "ma_modes[" + std::to_string(i) + "]";
    require(r.frequency_hz > 0.0 && r.frequency_hz < 0.5 * sample_rate_hz,
            name + ".frequency_hz must be in (0, Nyquist)");
    require(r.damping > 0.0 && r.damping < 1.0, name + ".damping must be in (0, 1)");
  }
  require(std::isfinite(ma_feedthrough), "ma_feedthrough must be finite");
  require(notch_pole_damping > 0.0 && notch_pole_damping < 1.0,
          "notch_pole_damping must be in (0, 1)");
}

TransferFunction resonance_notch(double frequency_hz, double resonance_damping, double pole_damping,
                                 double sample_time) {
  require(sample_time > 0.0 && std::isfinite(sample_time), "sample_time must be > 0");
  require(frequency_hz > 0.0 && frequency_hz < 0.5 / sample_time,
          "frequency_hz must be in (0, Nyquist)");
  require(resonance_damping > 0.0 && resonance_damping < 1.0,
          "resonance_damping must be in (0, 1)");
  require(pole_damping > 0.0 && pole_damping < 1.0, "pole_damping must be in (0, 1)");
  const double w = 2.0 * std::numbers::pi * frequency_hz;
  auto pair = [&](double zeta) {
    const std::complex<double> p =
        std::exp(std::complex<double>(-zeta * w, w * std::sqrt(1.0 - zeta * zeta)) * sample_time);
    return Polynomial::from_roots({p, std::conj(p)});
  };
  Polynomial num = pair(resonance_damping);
  const Polynomial den = pair(pole_damping);
  num *= den.evaluate(1.0).real() / num.evaluate(1.0).real();  // unit DC gain
  return TransferFunction(num, den, sample_time);
}

PaperHddPlant make_paper_hdd_plant(const PaperHddParameters& parameters) {
  parameters.validate();
  const double ts = parameters.sample_time();
  const double delay = parameters.io_delay_fraction * ts;
  const ContinuousStateSpace vcm = vcm_model(parameters);
  const ContinuousStateSpace ma = ma_model(parameters);
  StateSpace vcm_d = discretize_zoh(vcm, ts, delay);
  StateSpace ma_d = discretize_zoh(ma, ts, delay);
  std::vector<std::pair<double, double>> vcm_res;
  for (const auto& r : parameters.vcm_resonances) vcm_res.emplace_back(r.frequency_hz, r.damping);
  std::vector<std::pair<double, double>> ma_res;
  for (const auto& r : parameters.ma_modes) ma_res.emplace_back(r.frequency_hz, r.damping);
  TransferFunction vcm_n = notch_product(vcm_res, parameters.notch_pole_damping, ts);
  TransferFunction ma_n = notch_product(ma_res, parameters.notch_pole_damping, ts);
  StateSpace p1 = series(vcm_d, to_state_space(vcm_n));
  StateSpace p2 = series(ma_d, to_state_space(ma_n));
  return PaperHddPlant{parameters, vcm, ma, vcm_d, ma_d, vcm_n, ma_n, p1, p2};
}

}  // namespace qshape::filters::plants
