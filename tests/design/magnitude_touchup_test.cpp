// Exact restoration of the magnitude bounds (19) after a solve (magnitude_touchup.hpp): violated
// bounds of deliberately perturbed optimal taps are met again, checked through Q as a transfer
// function (q_from_taps, not the routine's own g = 1 - F K), with (15) intact and a change of
// the size of the violation; bounds that hold are left alone.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "qdesign/magnitude_touchup.hpp"
#include "qshape/filters/qdesign/qfilter_design.hpp"

using namespace qshape::filters;

namespace {

// The |Q| point bounds of a spec (all its bounds here).
std::vector<QPointBound> bounds_q(const QFilterSpec& spec) {
  std::vector<QPointBound> out;
  for (const FrequencyBound& b : spec.bounds) out.push_back(std::get<QPointBound>(b));
  return out;
}

double q_magnitude(const QFilterSpec& spec, const Eigen::VectorXd& taps, double hz) {
  const TransferFunction q = q_from_taps(spec.notch_numerator, spec.notch_denominator, spec.delay,
                                         taps, spec.sample_time());
  return std::abs(q.evaluate(2.0 * std::numbers::pi * hz / spec.sample_rate_hz));
}

// Largest |coefficient| of z^0 .. z^-(m-1) of A_nf - B_nf K: (15).
double causality_residual(const QFilterSpec& spec, const Eigen::VectorXd& taps) {
  Polynomial k(std::vector<double>(taps.data(), taps.data() + taps.size()));
  const Polynomial x = spec.notch_denominator - spec.notch_numerator * k;
  double r = 0.0;
  for (int i = 0; i < spec.delay; ++i) r = std::max(r, std::abs(x[static_cast<std::size_t>(i)]));
  return r;
}

}  // namespace

TEST_CASE("violated magnitude bounds are restored exactly, (15) kept", "[qfilter][touchup]") {
  QFilterSpec spec = QFilterSpec::paper_notch(26400.0, 1000.0, 0.952400111309246, 2, 24);
  spec.bounds = {QPointBound{0.0, -100.0}, QPointBound{6000.0, -40.0}, QPointBound{13200.0, -60.0}};
  const QFilterDesign d = design_optimal_qfilter(spec);
  REQUIRE(has_design(d.status));
  for (const QPointBound& mc : bounds_q(spec))
    REQUIRE(q_magnitude(spec, d.taps, mc.hz) <= mc.limit() * (1.0 + 1e-6));

  // Push the DC and the 6 kHz values out by 1e-3 of their bounds along free taps.
  Eigen::VectorXd bad = d.taps;
  bad(spec.delay) -= 1e-3 * std::get<QPointBound>(spec.bounds[0]).limit();
  bad(spec.delay + 3) += 2e-3 * std::get<QPointBound>(spec.bounds[1]).limit();
  const int violated_before =
      (q_magnitude(spec, bad, 0.0) > std::get<QPointBound>(spec.bounds[0]).limit()) +
      (q_magnitude(spec, bad, 6000.0) > std::get<QPointBound>(spec.bounds[1]).limit()) +
      (q_magnitude(spec, bad, 13200.0) > std::get<QPointBound>(spec.bounds[2]).limit());
  REQUIRE(violated_before >= 1);

  const detail::MagnitudeTouchup fixed = detail::touch_up_magnitude_bounds(spec, bad);
  CHECK(fixed.corrected_constraints == violated_before);
  for (const QPointBound& mc : bounds_q(spec)) {
    INFO(mc.hz << " Hz: " << 20.0 * std::log10(q_magnitude(spec, fixed.taps, mc.hz)) << " dB");
    CHECK(q_magnitude(spec, fixed.taps, mc.hz) <= mc.limit());
  }
  CHECK(causality_residual(spec, fixed.taps) <= 1e-12);
  CHECK((fixed.taps.head(spec.delay) - bad.head(spec.delay)).norm() == 0.0);
  // Least norm: no bigger than the perturbation that caused the violation.
  CHECK((fixed.taps - bad).norm() <= 1e-3 * std::get<QPointBound>(spec.bounds[0]).limit() +
                                         2e-3 * std::get<QPointBound>(spec.bounds[1]).limit());
  CHECK(fixed.taps_change_l1 == Approx((fixed.taps - bad).lpNorm<1>()).epsilon(1e-12));

  // Taps that meet every bound come back untouched.
  const detail::MagnitudeTouchup same = detail::touch_up_magnitude_bounds(spec, d.taps);
  CHECK(same.corrected_constraints == 0);
  CHECK((same.taps - d.taps).norm() == 0.0);
}

TEST_CASE("a restoration that cannot meet every bound leaves the taps alone",
          "[qfilter][touchup]") {
  // m = 2, nk = 2: one free tap cannot satisfy both -50 dB bounds (the infeasible reference row).
  QFilterSpec spec = QFilterSpec::paper_notch(26400.0, 1000.0, 0.952400111309246, 2, 2);
  const QFilterDesign closed = design_optimal_qfilter(spec);
  CHECK(closed.status == QFilterStatus::infeasible);
  // (15): k_1, k_2 from the power series of A_nf / B_nf; the free tap k_3 = 0 violates a bound.
  const Polynomial& a = spec.notch_denominator;
  const Polynomial& b = spec.notch_numerator;
  Eigen::VectorXd taps = Eigen::VectorXd::Zero(3);
  taps(0) = a[0] / b[0];
  taps(1) = (a[1] - b[1] * taps(0)) / b[0];
  REQUIRE(causality_residual(spec, taps) <= 1e-12);
  REQUIRE(std::max(q_magnitude(spec, taps, 0.0) / std::get<QPointBound>(spec.bounds[0]).limit(),
                   q_magnitude(spec, taps, 13200.0) /
                       std::get<QPointBound>(spec.bounds[1]).limit()) > 1.0);
  const detail::MagnitudeTouchup out = detail::touch_up_magnitude_bounds(spec, taps);
  CHECK(out.corrected_constraints == 0);
  CHECK((out.taps - taps).norm() == 0.0);
}
