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

// A point bound |g(theta)| <= level, g = alpha + beta' theta: an SOC(3) cone of a frequency bound
// (level, Re g, Im g) with a constant first row. Cones of other shapes are left to the solver.
struct PointBound {
  double level;
  Complex alpha;
  Eigen::RowVectorXcd beta;
  bool real_point;  // Im g is identically zero (DC and Nyquist)
  Complex value(const Eigen::VectorXd& taps) const { return alpha + (beta * taps)(0); }
};

std::vector<PointBound> point_bounds(const QFilterSpec& spec) {
  std::vector<PointBound> out;
  for (const FrequencyBound& bound : spec.bounds)
    for (const BoundCone& c : bound_cones(bound, spec)) {
      if (c.cone.kind != solver::ConeKind::second_order || c.cone.dim != 3 ||
          !c.taps.row(0).isZero(0.0))
        continue;
      PointBound p{
          c.constant(0), Complex(c.constant(1), c.constant(2)),
          c.taps.row(1).cast<Complex>() + Complex(0.0, 1.0) * c.taps.row(2).cast<Complex>(),
          c.constant(2) == 0.0 && c.taps.row(2).isZero(0.0)};
      out.push_back(std::move(p));
    }
  return out;
}

}  // namespace

MagnitudeTouchup touch_up_magnitude_bounds(const QFilterSpec& spec, const Eigen::VectorXd& taps) {
  MagnitudeTouchup out{taps, 0.0, 0};
  const Eigen::Index first_free = spec.delay;  // (15) fixes taps 0 .. m-1
  const Eigen::Index free_taps = taps.size() - first_free;
  const std::vector<PointBound> bounds = point_bounds(spec);
  if (free_taps <= 0 || bounds.empty()) return out;

  // One real row per real quantity: Re and Im of every bound (Im only off DC and Nyquist).
  std::vector<Eigen::RowVectorXd> rows;
  std::vector<double> rhs;
  int violated = 0;
  for (const PointBound& b : bounds) {
    const Complex g = b.value(taps);
    const double magnitude = std::abs(g);
    Complex change = 0.0;  // target - g: zero for the bounds that hold
    if (magnitude > b.level) {
      change = g * (kTargetFraction * b.level / magnitude - 1.0);
      ++violated;
    }
    const Eigen::RowVectorXcd grad = b.beta.tail(free_taps);
    rows.push_back(grad.real());
    rhs.push_back(change.real());
    if (!b.real_point) {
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
  for (const PointBound& b : bounds)
    if (std::abs(b.value(corrected)) > b.level) return out;
  out.taps = std::move(corrected);
  out.taps_change_l1 = delta.lpNorm<1>();
  out.corrected_constraints = violated;
  return out;
}

}  // namespace qshape::filters::detail
