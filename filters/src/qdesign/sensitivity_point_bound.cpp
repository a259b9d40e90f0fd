// |1 - z^-m Q| <= eta at one frequency: 1 - z^-m Q = F_nf K by (13), so the bound is
// |F_nf(w) v(w)' theta| <= eta with v_j = e^{-jwj}, one SOC(3) with no constant term.
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

#include "qshape/filters/qdesign/frequency_bound.hpp"
#include "qshape/filters/qdesign/qfilter_design.hpp"

namespace qshape::filters {

double SensitivityPointBound::limit() const {
  return std::pow(10.0, limit_db / 20.0);
}

std::vector<BoundCone> SensitivityPointBound::cones(const QFilterSpec& spec) const {
  return {detail::point_cone(limit(), 0.0, detail::notch_times_tap_phases(spec, hz))};
}

ConstraintCheck SensitivityPointBound::check(const QFilterSpec& spec,
                                             const TransferFunction& q) const {
  ConstraintCheck c;
  c.kind = std::string(kind);
  c.hz = hz;
  c.limit_db = limit_db;
  const double w = 2.0 * std::numbers::pi * hz / spec.sample_rate_hz;
  // From the designed Q alone: 1 - e^{-jwm} Q(e^{jw}).
  const std::complex<double> s = 1.0 - std::polar(1.0, -w * spec.delay) * q.evaluate(w);
  const double mag = std::abs(s);
  c.achieved_db = 20.0 * std::log10(mag);
  c.outcome = mag <= limit() * (1.0 + 1e-6) ? CheckOutcome::passed : CheckOutcome::failed;
  return c;
}

void SensitivityPointBound::validate(double sample_rate_hz, const std::string& field) const {
  detail::validate_point(hz, limit_db, sample_rate_hz, field);
}

std::string SensitivityPointBound::to_string() const {
  return std::string(kind) + ":" + detail::format_bound_number(hz) + ":" +
         detail::format_bound_number(limit_db);
}

std::string SensitivityPointBound::describe() const {
  return "|1 - z^-m Q| <= " + detail::format_bound_number(limit_db) + " dB at " +
         detail::format_bound_number(hz) + " Hz";
}

}  // namespace qshape::filters
