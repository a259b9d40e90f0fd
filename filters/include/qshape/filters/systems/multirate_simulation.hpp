#pragma once
// Multirate closed loop of a dual-input single-output (DISO) plant, the structure of the IEEJ
// dual-stage HDD benchmark (plants/ieej_benchmark.hpp):
//
//   e[k]  = r[k] - y(k Ts)                     measured position error, sampled every Ts
//   v[k]  = K e[k]                             discrete controller at Ts, 1 input, 2 outputs
//   w_i[j] = v_i[floor(j / L)]                 v_i held over the L filter samples of one Ts
//   u_i[j] = F_i w_i[j]                        multirate filter i at Ts / L
//   y(t)  = P1 (u1 + d_u1)(t) + P2 (u2 + d_u2)(t) + d(t)
//
// where u_i is applied to the continuous plant P_i through a zero-order hold over Ts / L, and the
// continuous signals are resolved on a fine grid of h = Ts / (L M): the plants are discretised
// exactly (ZOH) at h, and the disturbances d_u1, d_u2 (plant inputs) and d (position) are given
// at every fine step and held over it. r (e.g. the repeatable run-out) is given at Ts.
//
// Order of one fine step n (time t_n = n h), as in the benchmark's own simulation:
//   1. position y_n = C1 x1_n + C2 x2_n + d_n (recorded as the fine position);
//   2. when n is a multiple of L M: e = r - y_n, then the controller output and update;
//   3. when n is a multiple of M: the filters' outputs and updates with the held v;
//   4. x_i,n+1 = Ad_i x_i,n + Bd_i (u_i + d_u_i,n).
// There is no computation delay: u depends on y_n through the feedthroughs of K and F_i.
//
// Seen at the sample instants, the loop is linear time-invariant at Ts (lifting): each actuator
// path v_i[k] -> y(k Ts) is the Ts-rate model lifted_actuator_path(), and the whole loop is
// multirate_closed_loop(), whose poles are the poles of the implemented loop and whose
// frequency response is the sensitivity e / r.
#include <Eigen/Core>

#include "qshape/filters/systems/continuous.hpp"
#include "qshape/filters/systems/state_space.hpp"

namespace qshape::filters {

struct MultirateDisoLoop {
  ContinuousStateSpace plant1;  // P1, SISO, strictly proper (D = 0)
  ContinuousStateSpace plant2;  // P2, SISO, strictly proper
  StateSpace controller;        // K at Ts: input e, outputs (v1, v2)
  StateSpace filter1;           // F1 at Ts / L, SISO
  StateSpace filter2;           // F2 at Ts / L, SISO
  double sample_time = 0.0;     // Ts, > 0 (the controller's clock; used for the discretisation)
  int multirate_factor = 2;     // L >= 1: filter samples per Ts
  int substeps = 10;            // M >= 1: fine plant steps per filter sample

  // Throws std::invalid_argument naming the field: plant1/plant2 (not SISO, D != 0),
  // controller (not 1 input x 2 outputs), filter1/filter2 (not SISO), sample_time,
  // multirate_factor, substeps, and "<block>.sample_time" when a discrete block's stated sample
  // time differs from Ts (controller) or Ts / L (filters) by more than 1e-3 relative (published
  // models carry rounded sample times; Ts and L are what the simulation uses).
  void validate() const;
  int fine_steps_per_sample() const { return multirate_factor * substeps; }
  double fine_step() const { return sample_time / fine_steps_per_sample(); }
};

// Exogenous signals. An empty vector means zero. Fine-rate signals hold samples * L * M values
// (one per fine step), r holds `samples` values.
struct MultirateDisturbances {
  Eigen::VectorXd input1;        // d_u1, added to u1 at every fine step
  Eigen::VectorXd input2;        // d_u2
  Eigen::VectorXd output;        // d, added to the position at every fine step
  Eigen::VectorXd error_offset;  // r, added to the measured error at Ts
};

struct MultirateSimulationOptions {
  bool keep_fine_position = false;  // also return y at every fine step
  bool keep_fine_plant2 = false;    // also return P2 (u2 + d_u2) at every fine step
};

struct MultirateSimulationResult {
  Eigen::VectorXd error;          // e[k], k = 0 .. samples - 1
  Eigen::MatrixXd commands;       // v[k] (samples x 2): the controller outputs
  Eigen::VectorXd fine_position;  // y_n (samples L M), only with keep_fine_position
  Eigen::VectorXd fine_plant2;    // output of P2 alone, only with keep_fine_plant2
};

// Simulates `samples` controller periods from rest. Throws std::invalid_argument naming the loop
// field (validate()), "samples" (< 1) or the disturbance ("input1": wrong length or non-finite).
MultirateSimulationResult simulate_multirate_diso(const MultirateDisoLoop& loop,
                                                  const MultirateDisturbances& disturbances,
                                                  int samples,
                                                  const MultirateSimulationOptions& options = {});

// The Ts-rate model of one actuator path v[k] -> y(k Ts) with v held for L filter samples:
// with (A, B, C, D) the series of the filter and of the plant discretised by ZOH at Ts / L,
//   x[k+1] = A^L x[k] + (I + A + ... + A^(L-1)) B v[k],  y[k] = C x[k] + D v[k],
// states: the filter's, then the plant's. Throws std::invalid_argument naming "plant", "filter",
// "sample_time" or "multirate_factor".
StateSpace lifted_actuator_path(const ContinuousStateSpace& plant, const StateSpace& filter,
                                double sample_time, int multirate_factor);

// The whole loop at the sample instants (lifting), at Ts. Inputs: r (error offset) and d (output
// disturbance at the sample instants); outputs: e, v1, v2. States: the lifted path of actuator 1,
// of actuator 2, then the controller's. Its A holds the poles of the implemented loop; e / r is
// the sensitivity function S = 1 / (1 + G1 K1 + G2 K2). Throws std::invalid_argument as
// validate(), and "loop" when 1 + D_G D_K = 0 (an ill-posed algebraic loop).
StateSpace multirate_closed_loop(const MultirateDisoLoop& loop);

}  // namespace qshape::filters
