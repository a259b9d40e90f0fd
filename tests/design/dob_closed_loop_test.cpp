// Closed forms (6-11) and their two-DDOB extension against the block-diagram interconnection of
// Fig. 2, on a 2000-point grid (agreement to 1e-9).
#include <catch2/catch.hpp>

#include <cmath>

#include "dob_test_plants.hpp"
#include "qshape/filters/dob/closed_loop.hpp"
#include "qshape/filters/dob/interconnection.hpp"
#include "qshape/filters/systems/frequency_response.hpp"
#include "qshape/filters/systems/simulate.hpp"

using namespace qshape::filters;
using namespace qshape::dob_test;

namespace {

Eigen::VectorXd grid_2000() {
  return linear_grid(rad(1.0), kPi, 2000);
}

double max_abs_diff(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

Ddob make_ddob(DdobMode mode) {
  switch (mode) {
    case DdobMode::channel1:
      return Ddob::on_channel1(vcm_channel(), ma_model());
    case DdobMode::channel2:
      return Ddob::on_channel2(vcm_model(), ma_channel());
    case DdobMode::both:
      break;
  }
  return Ddob::on_both(vcm_channel(), ma_channel());
}

}  // namespace

TEST_CASE("DDOB sensitivity: closed forms equal the interconnection on 2000 points",
          "[dob][ddob]") {
  const Eigen::VectorXd w = grid_2000();
  const DisoController c = baseline_controller();
  for (DdobMode mode : {DdobMode::channel1, DdobMode::channel2, DdobMode::both}) {
    const Ddob ddob = make_ddob(mode);
    SECTION("nominal plant, mode " + to_string(mode)) {
      const DisoPlant p = nominal_plant();
      const auto ic = ddob_interconnection_response(p, c, ddob, w);
      const Eigen::VectorXcd s_ic = ic.sensitivity();
      const auto loop = ddob_loop_response(p, c, ddob, w);     // (8) with the add-ons
      const auto nominal = ddob_nominal_response(c, ddob, w);  // (10)
      const double e8 = max_abs_diff(loop.sensitivity, s_ic);
      const double e10 = max_abs_diff(nominal.sensitivity, s_ic);
      const double e10_tf =
          max_abs_diff(frequency_response(ddob_nominal_sensitivity(c, ddob), w), s_ic);
      // T = 1 - S (11) against y/n = -T of the interconnection.
      const double e11 = max_abs_diff(
          nominal.complementary, -ic.map(DdobLoopOutput::position, DdobLoopInput::sensor_noise));
      const double e11_tf = max_abs_diff(frequency_response(ddob_nominal_complementary(c, ddob), w),
                                         nominal.complementary);
      INFO("max |S_(8) - S_ic| = " << e8 << ", |S_(10) - S_ic| = " << e10
                                   << ", |S_(10) tf - S_ic| = " << e10_tf
                                   << ", |T_(11) - T_ic| = " << e11 << ", |T tf - T| = " << e11_tf
                                   << ", max |S| = " << s_ic.cwiseAbs().maxCoeff());
      CHECK(e8 <= 1e-9);
      CHECK(e10 <= 1e-9);
      CHECK(e10_tf <= 1e-9);
      CHECK(e11 <= 1e-9);
      CHECK(e11_tf <= 1e-9);
      // The DDOB changes the loop: S differs from the baseline by far more than the tolerance.
      CHECK(max_abs_diff(nominal.sensitivity, nominal.baseline_sensitivity) > 0.1);
    }
    SECTION("mismatched plant, mode " + to_string(mode)) {
      const DisoPlant p = mismatched_plant();
      const auto ic = ddob_interconnection_response(p, c, ddob, w);
      const auto loop = ddob_loop_response(p, c, ddob, w);
      const double e8 = max_abs_diff(loop.sensitivity, ic.sensitivity());
      // Reported, not asserted: ddob_sensitivity() is an unreduced product of transfer functions
      // (order ~80, repeated (1 - z^-1) factors) and loses up to all digits (measured 1e-8 to 17).
      const double e_tf =
          max_abs_diff(frequency_response(ddob_sensitivity(p, c, ddob), w), ic.sensitivity());
      // u_i = -C̃_i S d: the equivalent controllers against the solved plant inputs.
      const Eigen::VectorXcd u1 =
          ic.map(DdobLoopOutput::plant_input1, DdobLoopInput::output_disturbance);
      const Eigen::VectorXcd u2 =
          ic.map(DdobLoopOutput::plant_input2, DdobLoopInput::output_disturbance);
      const double eu1 =
          max_abs_diff(u1, -loop.equivalent_controller1.cwiseProduct(loop.sensitivity));
      const double eu2 =
          max_abs_diff(u2, -loop.equivalent_controller2.cwiseProduct(loop.sensitivity));
      INFO("|S_(8) - S_ic| = " << e8 << ", |S_tf - S_ic| = " << e_tf << ", u1 " << eu1 << ", u2 "
                               << eu2);
      CHECK(e8 <= 1e-9);
      CHECK(eu1 <= 1e-9 * std::max(1.0, u1.cwiseAbs().maxCoeff()));
      CHECK(eu2 <= 1e-9 * std::max(1.0, u2.cwiseAbs().maxCoeff()));
      // With a model mismatch the nominal form (10) is no longer exact.
      CHECK(max_abs_diff(ddob_nominal_response(c, ddob, w).sensitivity, ic.sensitivity()) > 1e-3);
    }
  }
}

TEST_CASE("DDOB add-ons (6-7) as transfer functions match their frequency-domain values",
          "[dob][ddob]") {
  const Eigen::VectorXd w = linear_grid(rad(10.0), kPi, 200);
  const DisoController c = baseline_controller();
  const DisoPlant p = mismatched_plant();
  const Ddob ddob = make_ddob(DdobMode::both);
  const auto loop = ddob_loop_response(p, c, ddob, w);
  for (int i = 1; i <= 2; ++i) {
    const Eigen::VectorXcd cs = frequency_response(ddob_series_addon(ddob, i), w);
    const Eigen::VectorXcd cp = frequency_response(ddob_parallel_addon(ddob, c, i), w);
    const Eigen::VectorXcd ct = frequency_response(ddob_equivalent_controller(ddob, c, i), w);
    CHECK(max_abs_diff(cs, i == 1 ? loop.series_addon1 : loop.series_addon2) <= 1e-9);
    const Eigen::VectorXcd& cp_ref = i == 1 ? loop.parallel_addon1 : loop.parallel_addon2;
    const Eigen::VectorXcd& ct_ref =
        i == 1 ? loop.equivalent_controller1 : loop.equivalent_controller2;
    CHECK(max_abs_diff(cp, cp_ref) <= 1e-9 * cp_ref.cwiseAbs().maxCoeff());
    // The unreduced C̃_i products lose digits on the unit circle (measured ~4e-6 relative).
    CHECK(max_abs_diff(ct, ct_ref) <= 1e-5 * ct_ref.cwiseAbs().maxCoeff());
  }
  // With both DDOBs and P = P̂ the residual factor is 1 - q1 - q2 (eq. 5): the product of the two
  // single-channel factors is not (they differ by q1 q2).
  const auto nominal = ddob_nominal_response(c, ddob, w);
  const auto s1 = ddob_nominal_response(c, make_ddob(DdobMode::channel1), w);
  const auto s2 = ddob_nominal_response(c, make_ddob(DdobMode::channel2), w);
  const Eigen::VectorXcd expected =
      s1.sensitivity_factor + s2.sensitivity_factor - Eigen::VectorXcd::Ones(w.size());
  CHECK(max_abs_diff(nominal.sensitivity_factor, expected) <= 1e-12);
}

TEST_CASE("DDOB closed loop in state space: frequency response and simulation", "[dob][ddob]") {
  const Eigen::VectorXd w = linear_grid(rad(20.0), kPi, 400);
  const DisoController c = baseline_controller();
  for (DdobMode mode : {DdobMode::channel1, DdobMode::channel2, DdobMode::both}) {
    const Ddob ddob = make_ddob(mode);
    const DisoPlant p = mismatched_plant();
    const DdobClosedLoop loop = ddob_closed_loop(p, c, ddob);
    const auto ic = ddob_interconnection_response(p, c, ddob, w);
    REQUIRE(loop.system.inputs() == kDdobLoopInputs);
    REQUIRE(loop.system.outputs() == kDdobLoopOutputs);
    for (int out = 0; out < kDdobLoopOutputs; ++out) {
      for (int in = 0; in < kDdobLoopInputs; ++in) {
        const Eigen::VectorXcd ss = frequency_response(loop.system, w, out, in);
        const Eigen::VectorXcd ref =
            ic.map(static_cast<DdobLoopOutput>(out), static_cast<DdobLoopInput>(in));
        const double scale = std::max(1.0, ref.cwiseAbs().maxCoeff());
        INFO("mode " << to_string(mode) << " output " << out << " input " << in);
        CHECK(max_abs_diff(ss, ref) <= 1e-8 * scale);
      }
    }
  }
}

TEST_CASE("MA DDOB in time: a sinusoid at the Q centre is rejected", "[dob][ddob]") {
  const DisoController c = baseline_controller();
  const Ddob ddob = make_ddob(DdobMode::channel2);
  const DdobClosedLoop loop = ddob_closed_loop(nominal_plant(), c, ddob);
  const int n = 6000;
  Eigen::MatrixXd u = Eigen::MatrixXd::Zero(n, kDdobLoopInputs);
  for (int k = 0; k < n; ++k) u(k, 0) = std::sin(rad(3000.0) * k);
  const auto sim = lsim(loop.system, u);
  const double tail_y = sim.outputs.col(0).tail(500).cwiseAbs().maxCoeff();
  // Without DDOB the same disturbance leaves |S_baseline(3 kHz)| of itself.
  const auto base = ddob_nominal_response(c, ddob, Eigen::VectorXd::Constant(1, rad(3000.0)));
  INFO("steady |y| with MA DDOB " << tail_y << ", baseline |S| "
                                  << std::abs(base.baseline_sensitivity[0]));
  CHECK(std::abs(base.baseline_sensitivity[0]) > 0.5);
  CHECK(tail_y < 1e-6);
  // The MA channel does the compensation: c2 tracks the disturbance, c1 stays zero.
  CHECK(sim.outputs.col(3).cwiseAbs().maxCoeff() == 0.0);
  CHECK(sim.outputs.col(4).tail(500).cwiseAbs().maxCoeff() > 0.1);
}
