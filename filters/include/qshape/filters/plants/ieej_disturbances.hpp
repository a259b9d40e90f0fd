#pragma once
// The disturbances of the IEEJ dual-stage HDD benchmark (plants/ieej_benchmark.hpp), generated as
// the benchmark's simulation does (its `description` fields; PyHDDBenchmark
// function_simulation.py):
//   - fan-induced vibration d_p (head position): sum over the modes of
//       gain_i / (s^2 + 2 zeta_i w_i s + w_i^2),  w_i = 2 pi freq_hz_i,
//     each driven by its own uniform noise in [-0.5, 0.5) (seed noise_seed_i);
//   - rotational vibration d_f (VCM input):
//       gain (s + 2 pi zero_hz)/(s + 2 pi pole_hz) (s^2 + 2 zn wn s + wn^2)/(s^2 + 2 zd wd s +
//       wd^2),
//     driven by uniform noise in [-0.5, 0.5) (seed 1);
//   - repeatable run-out r[k] = rro_data[k mod samples_per_revolution] * rro_scale, added to the
//     measured error once per servo sector (Ts).
// The noise is sampled on the fine grid h = Ts / fine_steps_per_sample (the benchmark: Ts / 20)
// and every filter is discretised there by ZOH, started from rest. As in the benchmark, each
// filter's output is C x[n], the state after the noise up to n - 1; the rotational filter is
// biproper and, as in the benchmark's simulation, its feedthrough is not applied.
//
// Reproducibility: the noise of seed s is the sequence of numpy.random.seed(s);
// numpy.random.rand() - 0.5 (numpy's legacy MT19937 seeding, which is std::mt19937(s), and its
// 53-bit doubles (a >> 5, b >> 6) of two 32-bit draws), so the records are the benchmark's own.
// seed_offset != 0 adds to every seed to draw other realisations.
#include <cstdint>
#include <random>

#include <Eigen/Core>

#include "qshape/filters/plants/ieej_benchmark.hpp"
#include "qshape/filters/systems/continuous.hpp"

namespace qshape::filters::plants {

struct IeejDisturbanceOptions {
  int fine_steps_per_sample = 20;  // Ts / h, >= 1 (the benchmark: 20)
  std::uint32_t seed_offset = 0;   // added to every benchmark seed
  // Throws std::invalid_argument naming the field.
  void validate() const;
};

struct IeejDisturbanceRecord {
  Eigen::VectorXd fan;         // d_p at every fine step [m] (samples * fine_steps_per_sample)
  Eigen::VectorXd rotational;  // d_f at every fine step [VCM input unit, A]
  Eigen::VectorXd rro;         // r at every sample [m] (samples)
  double sample_time = 0.0;    // Ts
  double fine_step = 0.0;      // h
};

// `samples` servo samples (>= 1) of all three disturbances. Throws std::invalid_argument naming
// "samples" or an option.
IeejDisturbanceRecord generate_ieej_disturbances(const IeejBenchmark& benchmark, int samples,
                                                 const IeejDisturbanceOptions& options = {});

// The continuous shaping filters (unit-variance input is not assumed: they are the benchmark's
// transfer functions as stated above).
ContinuousStateSpace ieej_fan_mode_model(const IeejFanMode& mode);
ContinuousStateSpace ieej_rotational_vibration_model(const IeejDisturbances& disturbances);

// One uniform draw in [0, 1) as numpy.random.rand() of the legacy RandomState does, from a
// std::mt19937 seeded with the same integer.
double numpy_legacy_uniform(std::mt19937& generator);

}  // namespace qshape::filters::plants
