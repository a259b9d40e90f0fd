// Closed-form Q filters: the unique causal K, Chen-Tomizuka band-pass, Umeno-Hori binomial.
#include "qshape/filters/qdesign/closed_form.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "qshape/filters/qdesign/qfilter_problem.hpp"
#include "qshape/filters/systems/norms.hpp"

namespace qshape::filters {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// A design from given taps on the spec's F_nf: Q = z^m (A_nf - B_nf K)/A_nf, gamma = ||K||_inf.
QFilterDesign design_from_taps(const QFilterSpec& spec, QFilterMethod method,
                               const Eigen::VectorXd& taps, std::string message) {
  QFilterDesign d;
  d.method = method;
  d.status = QFilterStatus::closed_form;
  d.message = std::move(message);
  d.sample_time = spec.sample_time();
  d.delay = spec.delay;
  d.taps = taps;
  const TransferFunction k(Polynomial(std::vector<double>(taps.data(), taps.data() + taps.size())),
                           Polynomial{1.0}, spec.sample_time());
  d.gamma = hinf_norm(k).value;
  d.q = q_from_taps(spec.notch_numerator, spec.notch_denominator, spec.delay, taps,
                    spec.sample_time());
  verify_qfilter(spec, d);
  return d;
}

}  // namespace

QFilterDesign design_causal_unique(const QFilterSpec& spec) {
  spec.validate();
  if (spec.delay < 1) throw std::invalid_argument("QFilterSpec.delay: must be >= 1 for (15)");
  if (spec.fir_order != spec.delay - 1)
    throw std::invalid_argument("QFilterSpec.fir_order: must equal delay - 1 = " +
                                std::to_string(spec.delay - 1) + " for the unique causal K");
  const Eigen::VectorXd taps =
      causal_taps(spec.notch_numerator, spec.notch_denominator, spec.delay);
  return design_from_taps(spec, QFilterMethod::causal_unique, taps,
                          "unique K of causality (15), nk + 1 = m");
}

QFilterSpec chen_tomizuka_spec(const Polynomial& annihilator, double alpha, int delay,
                               double sample_rate_hz,
                               const std::vector<FrequencyBound>& constraints) {
  if (!(std::isfinite(alpha) && alpha >= 0.0 && alpha < 1.0))
    throw std::invalid_argument("alpha: must be in [0, 1)");
  if (annihilator[0] != 1.0)
    throw std::invalid_argument("annihilator[0]: must be 1 (A monic in z^-1)");
  QFilterSpec spec;
  spec.sample_rate_hz = sample_rate_hz;
  spec.notch_numerator = annihilator;
  spec.notch_denominator = annihilator.scaled_argument(alpha);  // A(alpha z^-1)
  spec.delay = delay;
  spec.fir_order = delay > 0 ? delay - 1 : 0;
  spec.bounds = constraints;
  spec.validate();
  return spec;
}

QFilterDesign design_chen_tomizuka_bandpass(const Polynomial& annihilator, double alpha, int delay,
                                            double sample_rate_hz,
                                            const std::vector<FrequencyBound>& constraints) {
  const QFilterSpec spec =
      chen_tomizuka_spec(annihilator, alpha, delay, sample_rate_hz, constraints);
  Eigen::VectorXd taps;
  if (delay == 0) {
    // K = alpha^n with n = deg A: then A(alpha z^-1) - alpha^n A(z^-1) loses its z^-n term.
    taps = Eigen::VectorXd::Constant(1, std::pow(alpha, annihilator.degree()));
  } else {
    // First m terms of A(alpha z^-1)/A(z^-1) = the solution of (15) with nk = m - 1.
    taps = causal_taps(spec.notch_numerator, spec.notch_denominator, delay);
  }
  return design_from_taps(spec, QFilterMethod::chen_tomizuka_bandpass, taps,
                          "Chen-Tomizuka band-pass Q");
}

QFilterDesign design_chen_tomizuka_bandpass(double sample_rate_hz, double center_hz, double alpha,
                                            int delay,
                                            const std::vector<FrequencyBound>& constraints) {
  if (!(std::isfinite(sample_rate_hz) && sample_rate_hz > 0.0))
    throw std::invalid_argument("sample_rate_hz: must be finite and positive");
  if (!(std::isfinite(center_hz) && center_hz > 0.0 && center_hz < 0.5 * sample_rate_hz))
    throw std::invalid_argument("center_hz: must be in (0, fs/2)");
  const double w0 = 2.0 * std::numbers::pi * center_hz / sample_rate_hz;
  return design_chen_tomizuka_bandpass(Polynomial{1.0, -2.0 * std::cos(w0), 1.0}, alpha, delay,
                                       sample_rate_hz, constraints);
}

void BinomialLowpassSpec::validate() const {
  auto fail = [](const std::string& m) { throw std::invalid_argument("BinomialLowpassSpec." + m); };
  if (!(std::isfinite(sample_rate_hz) && sample_rate_hz > 0.0))
    fail("sample_rate_hz: must be finite and positive");
  if (order < 1) fail("order: must be >= 1");
  if (numerator_order < 0 || numerator_order >= order)
    fail("numerator_order: must be in [0, order - 1]");
  if (!(std::isfinite(cutoff_hz) && cutoff_hz > 0.0 && cutoff_hz < 0.5 * sample_rate_hz))
    fail("cutoff_hz: must be in (0, fs/2)");
  if (delay < 0) fail("delay: must be >= 0");
  for (std::size_t i = 0; i < constraints.size(); ++i)
    validate_bound(constraints[i], sample_rate_hz,
                   "BinomialLowpassSpec.constraints[" + std::to_string(i) + "]");
}

namespace {
double binomial(int n, int k) {
  double c = 1.0;
  for (int i = 1; i <= k; ++i) c = c * (n - k + i) / i;
  return c;
}
}  // namespace

std::vector<double> binomial_lowpass_numerator_s(const BinomialLowpassSpec& spec) {
  spec.validate();
  const double tau = 1.0 / (2.0 * std::numbers::pi * spec.cutoff_hz);
  std::vector<double> n(static_cast<std::size_t>(spec.numerator_order) + 1);
  for (int k = 0; k <= spec.numerator_order; ++k)
    n[static_cast<std::size_t>(k)] = binomial(spec.order, k) * std::pow(tau, k);
  return n;
}

std::vector<double> binomial_lowpass_denominator_s(const BinomialLowpassSpec& spec) {
  spec.validate();
  const double tau = 1.0 / (2.0 * std::numbers::pi * spec.cutoff_hz);
  std::vector<double> d(static_cast<std::size_t>(spec.order) + 1);
  for (int k = 0; k <= spec.order; ++k)
    d[static_cast<std::size_t>(k)] = binomial(spec.order, k) * std::pow(tau, k);  // (tau s + 1)^N
  return d;
}

QFilterDesign design_binomial_lowpass(const BinomialLowpassSpec& spec) {
  spec.validate();
  const double ts = 1.0 / spec.sample_rate_hz;
  const double c = 2.0 / ts;
  // p(s) = sum_k p_k s^k -> (1 + z^-1)^N p(c (1 - z^-1)/(1 + z^-1))
  //       = sum_k p_k c^k (1 - z^-1)^k (1 + z^-1)^(N-k), N = order for both polynomials.
  auto tustin = [&](const std::vector<double>& p) {
    Polynomial out{0.0};
    const Polynomial minus{1.0, -1.0};
    const Polynomial plus{1.0, 1.0};
    for (std::size_t k = 0; k < p.size(); ++k) {
      const int ki = static_cast<int>(k);
      out += p[k] * std::pow(c, ki) * (power(minus, ki) * power(plus, spec.order - ki));
    }
    return out;
  };
  Polynomial num = tustin(binomial_lowpass_numerator_s(spec));
  Polynomial den = tustin(binomial_lowpass_denominator_s(spec));
  const double d0 = den[0];
  num /= d0;
  den /= d0;

  QFilterDesign d;
  d.method = QFilterMethod::binomial_lowpass;
  d.status = QFilterStatus::closed_form;
  d.message = "Umeno-Hori binomial low-pass Q, Tustin";
  d.sample_time = ts;
  d.delay = spec.delay;
  d.gamma = kNan;
  d.q = TransferFunction(num, den, ts);
  QFilterSpec check;
  check.sample_rate_hz = spec.sample_rate_hz;
  check.delay = spec.delay;
  check.fir_order = spec.delay > 0 ? spec.delay - 1 : 0;
  check.bounds = spec.constraints;
  verify_qfilter(check, d);
  return d;
}

}  // namespace qshape::filters
