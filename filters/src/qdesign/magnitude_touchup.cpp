#include "qdesign/magnitude_touchup.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include <Eigen/QR>

namespace qshape::filters::detail {
namespace {

using Complex = std::complex<double>;

// A violated value is pulled to this fraction of its bound, clear of the verification's rounding.
constexpr double kTargetFraction = 1.0 - 1e-9;

// z^-1 on the unit circle for a bound at hz; DC and Nyquist exactly real, as in the builders.
Complex unit_point(const QFilterSpec& spec, double hz) {
  if (hz == 0.0) return 1.0;
  if (hz == 0.5 * spec.sample_rate_hz) return -1.0;
  return std::polar(1.0, -2.0 * std::numbers::pi * hz / spec.sample_rate_hz);
}

// g(theta) = 1 - F K at z^-1 (|g| = |Q| there) and its row d g / d theta_j = -F z^-j.
struct BoundValue {
  Complex g;
  Eigen::RowVectorXcd gradient;
};

BoundValue bound_value(const QFilterSpec& spec, double hz, const Eigen::VectorXd& taps) {
  const Complex zinv = unit_point(spec, hz);
  const Complex f = spec.notch_numerator.evaluate(zinv) / spec.notch_denominator.evaluate(zinv);
  BoundValue v{1.0, Eigen::RowVectorXcd(taps.size())};
  Complex power = 1.0;
  for (Eigen::Index j = 0; j < taps.size(); ++j) {
    v.g -= f * taps(j) * power;
    v.gradient(j) = -f * power;
    power *= zinv;
  }
  return v;
}

}  // namespace

MagnitudeTouchup touch_up_magnitude_bounds(const QFilterSpec& spec, const Eigen::VectorXd& taps) {
  MagnitudeTouchup out{taps, 0.0, 0};
  const Eigen::Index first_free = spec.delay;  // (15) fixes taps 0 .. m-1
  const Eigen::Index free_taps = taps.size() - first_free;
  if (free_taps <= 0 || spec.constraints.empty()) return out;

  // One real row per real quantity: Re and Im of every bound (Im only off DC and Nyquist).
  std::vector<Eigen::RowVectorXd> rows;
  std::vector<double> rhs;
  int violated = 0;
  for (const MagnitudeConstraint& mc : spec.constraints) {
    const BoundValue v = bound_value(spec, mc.hz, taps);
    const double magnitude = std::abs(v.g);
    Complex change = 0.0;  // target - g: zero for the bounds that hold
    if (magnitude > mc.eps()) {
      change = v.g * (kTargetFraction * mc.eps() / magnitude - 1.0);
      ++violated;
    }
    const Eigen::RowVectorXcd grad = v.gradient.tail(free_taps);
    rows.push_back(grad.real());
    rhs.push_back(change.real());
    const bool real_point = mc.hz == 0.0 || mc.hz == 0.5 * spec.sample_rate_hz;
    if (!real_point) {
      rows.push_back(grad.imag());
      rhs.push_back(change.imag());
    }
  }
  if (violated == 0) return out;
  Eigen::MatrixXd jacobian(static_cast<Eigen::Index>(rows.size()), free_taps);
  Eigen::VectorXd r(static_cast<Eigen::Index>(rhs.size()));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    jacobian.row(static_cast<Eigen::Index>(i)) = rows[i];
    r(static_cast<Eigen::Index>(i)) = rhs[i];
  }
  // Least-norm solution of J delta = r (minimum ||delta||_2 among the exact solutions).
  const Eigen::VectorXd delta = jacobian.completeOrthogonalDecomposition().solve(r);
  if (!delta.allFinite()) return out;
  Eigen::VectorXd corrected = taps;
  corrected.tail(free_taps) += delta;
  for (const MagnitudeConstraint& mc : spec.constraints)
    if (std::abs(bound_value(spec, mc.hz, corrected).g) > mc.eps()) return out;
  out.taps = std::move(corrected);
  out.taps_change_l1 = delta.lpNorm<1>();
  out.corrected_constraints = violated;
  return out;
}

}  // namespace qshape::filters::detail
