#include "qshape/filters/qdesign/qfilter_spec.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "qshape/filters/systems/elementary_filters.hpp"

namespace qshape::filters {
namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("QFilterSpec." + message);
}

}  // namespace

QFilterSpec QFilterSpec::paper_notch(double sample_rate_hz, double center_hz, double alpha,
                                     int delay, int fir_order) {
  if (!(std::isfinite(sample_rate_hz) && sample_rate_hz > 0.0))
    throw std::invalid_argument("sample_rate_hz: must be finite and positive");
  const TransferFunction f = notch(center_hz, alpha, 1.0 / sample_rate_hz);
  QFilterSpec spec;
  spec.sample_rate_hz = sample_rate_hz;
  spec.notch_numerator = f.numerator();
  spec.notch_denominator = f.denominator();
  spec.delay = delay;
  spec.fir_order = fir_order;
  spec.bounds = paper_default_bounds(sample_rate_hz);
  return spec;
}

QFilterSpec QFilterSpec::paper_notch_bandwidth(double sample_rate_hz, double center_hz,
                                               double bandwidth_hz, int delay, int fir_order) {
  if (!(std::isfinite(sample_rate_hz) && sample_rate_hz > 0.0))
    throw std::invalid_argument("sample_rate_hz: must be finite and positive");
  const double alpha = notch_alpha_from_bandwidth(bandwidth_hz, 1.0 / sample_rate_hz);
  return paper_notch(sample_rate_hz, center_hz, alpha, delay, fir_order);
}

TransferFunction QFilterSpec::notch_filter() const {
  return TransferFunction(notch_numerator, notch_denominator, sample_time());
}

void QFilterSpec::validate() const {
  require(std::isfinite(sample_rate_hz) && sample_rate_hz > 0.0,
          "sample_rate_hz: must be finite and positive");
  require(fir_order >= 0, "fir_order: must be >= 0, got " + std::to_string(fir_order));
  require(delay >= 0, "delay: must be >= 0, got " + std::to_string(delay));
  require(delay <= fir_order + 1, "delay: m = " + std::to_string(delay) +
                                      " exceeds fir_order + 1 = " + std::to_string(fir_order + 1) +
                                      ": causality (15) has m equations for nk + 1 taps");
  for (std::size_t i = 0; i < bounds.size(); ++i)
    validate_bound(bounds[i], sample_rate_hz, "QFilterSpec.bounds[" + std::to_string(i) + "]");
  require(notch_denominator[0] != 0.0, "notch_denominator[0]: must be nonzero");
  const TransferFunction f = notch_filter();
  // Margin 1e-7: a double root on the unit circle is computed with an error of about sqrt(eps).
  require(f.is_stable(1e-7),
          "notch_denominator: A_nf is unstable (a root on, within 1e-7 of, or outside |z| = 1)");
  if (delay >= 1)
    require(notch_numerator[0] != 0.0,
            "notch_numerator[0]: B_nf[0] = 0 with delay >= 1 leaves causality (15) unsolvable");
  if (objective == QFilterObjective::weighted_sensitivity_hinf) {
    require(weight.has_value(), "weight: required by objective weighted_sensitivity_hinf");
    require(std::abs(weight->sample_time() - sample_time()) <= 1e-12 * sample_time(),
            "weight: sample time differs from 1/sample_rate_hz");
    require(weight->is_stable(), "weight: W is unstable");
  } else {
    require(!weight.has_value(),
            "weight: given, but the objective is not weighted_sensitivity_hinf");
  }
}

}  // namespace qshape::filters
