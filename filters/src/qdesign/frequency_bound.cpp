// Dispatch over the frequency-bound kinds and the helpers the point kinds share.
#include "qshape/filters/qdesign/frequency_bound.hpp"

#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "qshape/filters/qdesign/qfilter_spec.hpp"

namespace qshape::filters {

static_assert(FrequencyBoundKind<QPointBound>);
static_assert(FrequencyBoundKind<SensitivityPointBound>);
static_assert(FrequencyBoundKind<QBandBound>);
static_assert(FrequencyBoundKind<SensitivityBandBound>);

std::string_view kind_of(const FrequencyBound& bound) {
  return std::visit([](const auto& b) -> std::string_view { return b.kind; }, bound);
}
std::vector<BoundCone> bound_cones(const FrequencyBound& bound, const QFilterSpec& spec) {
  return std::visit([&](const auto& b) { return b.cones(spec); }, bound);
}
BoundLmis bound_lmis(const FrequencyBound& bound, const QFilterSpec& spec) {
  return std::visit([&](const auto& b) { return b.lmis(spec); }, bound);
}
bool has_bound_lmis(const std::vector<FrequencyBound>& bounds) {
  for (const FrequencyBound& b : bounds)
    if (std::visit([](const auto& k) { return k.owns_lmis; }, b)) return true;
  return false;
}
ConstraintCheck check_bound(const FrequencyBound& bound, const QFilterSpec& spec,
                            const TransferFunction& q) {
  return std::visit([&](const auto& b) { return b.check(spec, q); }, bound);
}
void validate_bound(const FrequencyBound& bound, double sample_rate_hz, const std::string& field) {
  std::visit([&](const auto& b) { b.validate(sample_rate_hz, field); }, bound);
}
std::string to_string(const FrequencyBound& bound) {
  return std::visit([](const auto& b) { return b.to_string(); }, bound);
}
std::string describe(const FrequencyBound& bound) {
  return std::visit([](const auto& b) { return b.describe(); }, bound);
}

std::vector<FrequencyBound> paper_default_bounds(double sample_rate_hz) {
  return {QPointBound{0.0, -50.0}, QPointBound{0.5 * sample_rate_hz, -50.0}};
}

namespace detail {

std::string format_bound_number(double v) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, r.ptr);
}

std::complex<double> unit_point(const QFilterSpec& spec, double hz) {
  if (hz == 0.0) return 1.0;
  if (hz == 0.5 * spec.sample_rate_hz) return -1.0;
  return std::polar(1.0, -2.0 * std::numbers::pi * hz / spec.sample_rate_hz);
}

BoundCone point_cone(double level, std::complex<double> alpha, const Eigen::VectorXcd& beta) {
  BoundCone c{{solver::ConeKind::second_order, 3},
              Eigen::VectorXd(3),
              Eigen::MatrixXd::Zero(3, beta.size())};
  c.constant << level, alpha.real(), alpha.imag();
  c.taps.row(1) = beta.real().transpose();
  c.taps.row(2) = beta.imag().transpose();
  return c;
}

Eigen::VectorXcd notch_times_tap_phases(const QFilterSpec& spec, double hz) {
  const std::complex<double> zinv = unit_point(spec, hz);
  const std::complex<double> f =
      spec.notch_numerator.evaluate(zinv) / spec.notch_denominator.evaluate(zinv);
  Eigen::VectorXcd v(spec.fir_order + 1);
  const double w = 2.0 * std::numbers::pi * hz / spec.sample_rate_hz;
  for (int j = 0; j <= spec.fir_order; ++j) {
    // Exact phases at the real points; elsewhere e^{-jwj} directly (no accumulated powers).
    std::complex<double> phase;
    if (zinv == 1.0)
      phase = 1.0;
    else if (zinv == -1.0)
      phase = (j % 2 == 0) ? 1.0 : -1.0;
    else
      phase = std::polar(1.0, -w * j);
    v(j) = f * phase;
  }
  return v;
}

void validate_point(double hz, double limit_db, double sample_rate_hz, const std::string& field) {
  auto require = [&](bool ok, const std::string& m) {
    if (!ok) throw std::invalid_argument(field + m);
  };
  const double nyquist = 0.5 * sample_rate_hz;
  require(std::isfinite(hz), ".hz: not finite");
  require(hz >= 0.0 && hz <= nyquist, ".hz: " + std::to_string(hz) +
                                          " Hz is outside [0, fs/2] = [0, " +
                                          std::to_string(nyquist) + "]");
  require(!std::isnan(limit_db), ".limit_db: NaN");
  require(std::isfinite(limit_db), ".limit_db: must be finite (10^(dB/20) > 0 and bounded)");
}

void validate_band(double low_hz, double high_hz, double limit_db, double sample_rate_hz,
                   const std::string& field) {
  auto require = [&](bool ok, const std::string& m) {
    if (!ok) throw std::invalid_argument(field + m);
  };
  const double nyquist = 0.5 * sample_rate_hz;
  require(std::isfinite(low_hz), ".low_hz: not finite");
  require(std::isfinite(high_hz), ".high_hz: not finite");
  require(low_hz >= 0.0 && low_hz <= nyquist, ".low_hz: " + format_bound_number(low_hz) +
                                                  " Hz is outside [0, fs/2] = [0, " +
                                                  format_bound_number(nyquist) + "]");
  require(high_hz >= 0.0 && high_hz <= nyquist, ".high_hz: " + format_bound_number(high_hz) +
                                                    " Hz is outside [0, fs/2] = [0, " +
                                                    format_bound_number(nyquist) + "]");
  require(low_hz < high_hz, ": the band " + format_bound_number(low_hz) + "-" +
                                format_bound_number(high_hz) +
                                " Hz is empty (its low edge must be below its high edge)");
  require(!std::isnan(limit_db), ".limit_db: NaN");
  require(std::isfinite(limit_db), ".limit_db: must be finite (10^(dB/20) > 0 and bounded)");
}

}  // namespace detail
}  // namespace qshape::filters
