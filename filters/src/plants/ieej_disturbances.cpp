#include "qshape/filters/plants/ieej_disturbances.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "qshape/filters/systems/discretize.hpp"

namespace qshape::filters::plants {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// y = C x[n] of the ZOH discretisation at h of `model`, driven by the benchmark noise of `seed`,
// from rest; out += gain * y.
void add_filtered_noise(const ContinuousStateSpace& model, double h, std::uint32_t seed,
                        Eigen::VectorXd& out) {
  const StateSpace d = discretize_zoh(model, h);
  const Eigen::MatrixXd& a = d.a();
  const Eigen::VectorXd b = d.b().col(0);
  const Eigen::RowVectorXd c = d.c().row(0);
  std::mt19937 generator(seed);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(d.states());
  Eigen::VectorXd next(d.states());
  for (Eigen::Index n = 0; n < out.size(); ++n) {
    out[n] += c.dot(x);
    next.noalias() = a * x;
    next += b * (numpy_legacy_uniform(generator) - 0.5);
    x.swap(next);
  }
}

// (s^2 + 2 zn wn s + wn^2) / (s^2 + 2 zd wd s + wd^2) = 1 + (c1 s + c0) / (s^2 + 2 zd wd s + wd^2),
// realised with the first state scaled by wd (entries O(w), not O(w^2)).
ContinuousStateSpace biquad(double wn, double zn, double wd, double zd) {
  Eigen::MatrixXd a(2, 2), b(2, 1), c(1, 2), d(1, 1);
  a << 0.0, wd, -wd, -2.0 * zd * wd;
  b << 0.0, 1.0;
  c << (wn * wn - wd * wd) / wd, 2.0 * zn * wn - 2.0 * zd * wd;
  d << 1.0;
  return ContinuousStateSpace(a, b, c, d);
}

// The series `first` then `second` (SISO).
ContinuousStateSpace series(const ContinuousStateSpace& first, const ContinuousStateSpace& second) {
  const Eigen::Index n1 = first.states(), n2 = second.states();
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n1 + n2, n1 + n2);
  a.topLeftCorner(n1, n1) = first.a();
  a.bottomLeftCorner(n2, n1) = second.b() * first.c();
  a.bottomRightCorner(n2, n2) = second.a();
  Eigen::MatrixXd b(n1 + n2, 1);
  b << first.b(), second.b() * first.d();
  Eigen::MatrixXd c(1, n1 + n2);
  c << second.d() * first.c(), second.c();
  return ContinuousStateSpace(a, b, c, second.d() * first.d());
}

}  // namespace

double numpy_legacy_uniform(std::mt19937& generator) {
  // numpy's random_sample: (a >> 5) * 2^26 + (b >> 6), divided by 2^53.
  const std::uint32_t a = generator() >> 5;
  const std::uint32_t b = generator() >> 6;
  return (a * 67108864.0 + b) / 9007199254740992.0;
}

void IeejDisturbanceOptions::validate() const {
  if (fine_steps_per_sample < 1) throw std::invalid_argument("fine_steps_per_sample: must be >= 1");
}

ContinuousStateSpace ieej_fan_mode_model(const IeejFanMode& mode) {
  if (!(mode.frequency_hz > 0.0)) throw std::invalid_argument("fan mode: freq_hz must be > 0");
  const double w = kTwoPi * mode.frequency_hz;
  // gain / (s^2 + 2 zeta w s + w^2) with the state x1 = w * displacement.
  Eigen::MatrixXd a(2, 2), b(2, 1), c(1, 2), d = Eigen::MatrixXd::Zero(1, 1);
  a << 0.0, w, -w, -2.0 * mode.damping * w;
  b << 0.0, 1.0;
  c << mode.gain / w, 0.0;
  return ContinuousStateSpace(a, b, c, d);
}

ContinuousStateSpace ieej_rotational_vibration_model(const IeejDisturbances& dist) {
  const double wz = kTwoPi * dist.rv_zero_hz, wp = kTwoPi * dist.rv_pole_hz;
  // gain (s + wz)/(s + wp) = gain (1 + (wz - wp)/(s + wp)).
  Eigen::MatrixXd a(1, 1), b(1, 1), c(1, 1), d(1, 1);
  a << -wp;
  b << 1.0;
  c << dist.rv_gain * (wz - wp);
  d << dist.rv_gain;
  const ContinuousStateSpace lead(a, b, c, d);
  return series(lead, biquad(kTwoPi * dist.rv_num_frequency_hz, dist.rv_num_damping,
                             kTwoPi * dist.rv_den_frequency_hz, dist.rv_den_damping));
}

IeejDisturbanceRecord generate_ieej_disturbances(const IeejBenchmark& benchmark, int samples,
                                                 const IeejDisturbanceOptions& options) {
  options.validate();
  if (samples < 1) throw std::invalid_argument("samples: must be >= 1");
  const IeejDisturbances& dist = benchmark.disturbances;
  if (dist.rro_data.empty()) throw std::invalid_argument("rro_data: empty");
  IeejDisturbanceRecord r;
  r.sample_time = benchmark.sample_time;
  r.fine_step = benchmark.sample_time / options.fine_steps_per_sample;
  const Eigen::Index fine = static_cast<Eigen::Index>(samples) * options.fine_steps_per_sample;
  r.fan = Eigen::VectorXd::Zero(fine);
  for (const IeejFanMode& mode : dist.fan_modes) {
    add_filtered_noise(ieej_fan_mode_model(mode), r.fine_step,
                       static_cast<std::uint32_t>(mode.noise_seed) + options.seed_offset, r.fan);
  }
  // The benchmark draws the rotational-vibration noise with seed 1 (its description).
  r.rotational = Eigen::VectorXd::Zero(fine);
  add_filtered_noise(ieej_rotational_vibration_model(dist), r.fine_step, 1u + options.seed_offset,
                     r.rotational);
  r.rro.resize(samples);
  const std::size_t period = dist.rro_data.size();
  for (int k = 0; k < samples; ++k)
    r.rro[k] = dist.rro_data[static_cast<std::size_t>(k) % period] * dist.rro_scale;
  return r;
}

}  // namespace qshape::filters::plants
