// |Q| <= eps at one frequency: on the unit circle |Q| = |z^-m Q| = |1 - F_nf K|, so with
// K(e^{jw}) = sum_j k_j e^{-jwj} the bound is |1 - F_nf(w) v(w)' theta| <= eps, one SOC(3).
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "qshape/filters/qdesign/frequency_bound.hpp"
#include "qshape/filters/qdesign/qfilter_design.hpp"

namespace qshape::filters {

double QPointBound::limit() const {
  return std::pow(10.0, limit_db / 20.0);
}

std::vector<BoundCone> QPointBound::cones(const QFilterSpec& spec) const {
  return {detail::point_cone(limit(), 1.0, -detail::notch_times_tap_phases(spec, hz))};
}

ConstraintCheck QPointBound::check(const QFilterSpec& spec, const TransferFunction& q) const {
  ConstraintCheck c;
  c.kind = std::string(kind);
  c.hz = hz;
  c.limit_db = limit_db;
  const double mag = std::abs(q.evaluate(2.0 * std::numbers::pi * hz / spec.sample_rate_hz));
  c.achieved_db = 20.0 * std::log10(mag);
  c.outcome = mag <= limit() * (1.0 + 1e-6) ? CheckOutcome::passed : CheckOutcome::failed;
  return c;
}

void QPointBound::validate(double sample_rate_hz, const std::string& field) const {
  detail::validate_point(hz, limit_db, sample_rate_hz, field);
}

std::string QPointBound::to_string() const {
  return std::string(kind) + ":" + detail::format_bound_number(hz) + ":" +
         detail::format_bound_number(limit_db);
}

std::string QPointBound::describe() const {
  return "|Q| <= " + detail::format_bound_number(limit_db) + " dB at " +
         detail::format_bound_number(hz) + " Hz";
}

}  // namespace qshape::filters
