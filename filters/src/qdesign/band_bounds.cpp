// The band kinds of frequency_bound.hpp: |Q| and |1 - z^-m Q| bounded on a whole band through
// the Gram-matrix LMIs of band_gram_lmi.hpp, checked on a refined grid.
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "qdesign/band_gram_lmi.hpp"
#include "qshape/filters/qdesign/frequency_bound.hpp"
#include "qshape/filters/qdesign/qfilter_design.hpp"

namespace qshape::filters {
namespace {

// The LMIs bound the magnitude by lmi_level(level) = level (1 - 1e-5) - 1e-8, not by the level
// itself. The engine meets its cone and equality residuals to about 1e-9 in absolute terms; the
// Gram form spreads that over the L + 2 coefficients of S1, and restoring (15) exactly moves the
// first m taps by as much. The designed |Q| then ends up to about 2e-9 above the LMIs' bound at
// the band's peak: a few 1e-6 of the level at -50 dB, 2e-5 at -80 dB. The margin keeps the
// designed Q itself within the bound; gamma rises by at most about the same fraction.
double lmi_level(double level) {
  constexpr double kRelativeMargin = 1e-5;
  constexpr double kAbsoluteMargin = 1e-8;
  return std::max(level * (1.0 - kRelativeMargin) - kAbsoluteMargin, 0.5 * level);
}

double to_rad(const QFilterSpec& spec, double hz) {
  return 2.0 * std::numbers::pi * hz / spec.sample_rate_hz;
}

// 64 points per coefficient of E over the band, at least 64.
int band_grid_points(const QFilterSpec& spec) {
  const int length = std::max<int>(static_cast<int>(spec.notch_numerator.size()) + spec.fir_order,
                                   static_cast<int>(spec.notch_denominator.size()));
  return 64 * std::max(length, 1);
}

template <class Magnitude>
ConstraintCheck band_check(std::string_view kind, double low_hz, double high_hz, double limit_db,
                           double limit, const QFilterSpec& spec, const Magnitude& magnitude) {
  ConstraintCheck c;
  c.kind = std::string(kind);
  c.limit_db = limit_db;
  c.band_hz = std::array<double, 2>{low_hz, high_hz};
  const detail::BandPeak peak = detail::band_peak(magnitude, to_rad(spec, low_hz),
                                                  to_rad(spec, high_hz), band_grid_points(spec));
  // Clamped: the conversion back from rad/sample may land a rounding error outside the band.
  c.hz = std::clamp(peak.w * spec.sample_rate_hz / (2.0 * std::numbers::pi), low_hz, high_hz);
  c.achieved_db = 20.0 * std::log10(peak.value);
  c.outcome = peak.value <= limit * (1.0 + 1e-6) ? CheckOutcome::passed : CheckOutcome::failed;
  return c;
}

std::string band_text(std::string_view kind, double low_hz, double high_hz, double limit_db) {
  return std::string(kind) + ":" + detail::format_bound_number(low_hz) + "-" +
         detail::format_bound_number(high_hz) + ":" + detail::format_bound_number(limit_db);
}

std::string band_description(std::string_view what, double low_hz, double high_hz,
                             double limit_db) {
  return std::string(what) + " <= " + detail::format_bound_number(limit_db) + " dB on " +
         detail::format_bound_number(low_hz) + "-" + detail::format_bound_number(high_hz) + " Hz";
}

}  // namespace

namespace detail {

BandSumOfSquares band_sum_of_squares(const QBandBound& bound, const QFilterSpec& spec) {
  return {band_fir_of_q(spec), spec.notch_denominator, lmi_level(bound.limit()),
          to_rad(spec, bound.low_hz), to_rad(spec, bound.high_hz)};
}

BandSumOfSquares band_sum_of_squares(const SensitivityBandBound& bound, const QFilterSpec& spec) {
  return {band_fir_of_sensitivity(spec), spec.notch_denominator, lmi_level(bound.limit()),
          to_rad(spec, bound.low_hz), to_rad(spec, bound.high_hz)};
}

}  // namespace detail

double QBandBound::limit() const {
  return std::pow(10.0, limit_db / 20.0);
}

BoundLmis QBandBound::lmis(const QFilterSpec& spec) const {
  const detail::BandSumOfSquares b = detail::band_sum_of_squares(*this, spec);
  return detail::band_gram_lmis(b.e, b.a, b.level, b.w1, b.w2);
}

ConstraintCheck QBandBound::check(const QFilterSpec& spec, const TransferFunction& q) const {
  return band_check(kind, low_hz, high_hz, limit_db, limit(), spec,
                    [&](double w) { return std::abs(q.evaluate(w)); });
}

void QBandBound::validate(double sample_rate_hz, const std::string& field) const {
  detail::validate_band(low_hz, high_hz, limit_db, sample_rate_hz, field);
}

std::string QBandBound::to_string() const {
  return band_text(kind, low_hz, high_hz, limit_db);
}

std::string QBandBound::describe() const {
  return band_description("|Q|", low_hz, high_hz, limit_db);
}

double SensitivityBandBound::limit() const {
  return std::pow(10.0, limit_db / 20.0);
}

BoundLmis SensitivityBandBound::lmis(const QFilterSpec& spec) const {
  const detail::BandSumOfSquares b = detail::band_sum_of_squares(*this, spec);
  return detail::band_gram_lmis(b.e, b.a, b.level, b.w1, b.w2);
}

ConstraintCheck SensitivityBandBound::check(const QFilterSpec& spec,
                                            const TransferFunction& q) const {
  return band_check(kind, low_hz, high_hz, limit_db, limit(), spec, [&](double w) {
    return std::abs(1.0 - std::polar(1.0, -w * spec.delay) * q.evaluate(w));
  });
}

void SensitivityBandBound::validate(double sample_rate_hz, const std::string& field) const {
  detail::validate_band(low_hz, high_hz, limit_db, sample_rate_hz, field);
}

std::string SensitivityBandBound::to_string() const {
  return band_text(kind, low_hz, high_hz, limit_db);
}

std::string SensitivityBandBound::describe() const {
  return band_description("|1 - z^-m Q|", low_hz, high_hz, limit_db);
}

}  // namespace qshape::filters
