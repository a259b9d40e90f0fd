#include "qshape/filters/systems/transfer_function.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "support/argument_checks.hpp"

namespace qshape::filters {
namespace {

// Roots in z of N or D written over the common power z^K: the polynomial's own roots plus
// K - degree roots at the origin.
std::vector<std::complex<double>> roots_over_common_degree(const Polynomial& p, int common) {
  std::vector<std::complex<double>> r = p.roots();
  r.insert(r.end(), static_cast<std::size_t>(common - p.degree()), 0.0);
  return r;
}

}  // namespace

void require_same_sample_time(double a, double b, const char* context) {
  if (std::abs(a - b) > 1e-12 * std::max(std::abs(a), std::abs(b))) {
    throw std::invalid_argument(std::string(context) + ": sample_time mismatch (" +
                                std::to_string(a) + " s vs " + std::to_string(b) + " s)");
  }
}

TransferFunction::TransferFunction(Polynomial numerator, Polynomial denominator, double sample_time)
    : num_(std::move(numerator)), den_(std::move(denominator)), ts_(sample_time) {
  detail::require_positive_sample_time(ts_);
  if (den_[0] == 0.0) {
    throw std::invalid_argument(
        "denominator[0]: leading denominator coefficient (of z^0) is zero; the model would not be "
        "causal");
  }
}

TransferFunction::TransferFunction(std::vector<double> numerator, std::vector<double> denominator,
                                   double sample_time)
    : TransferFunction(Polynomial(std::move(numerator), "numerator"),
                       Polynomial(std::move(denominator), "denominator"), sample_time) {}

TransferFunction::TransferFunction(std::initializer_list<double> numerator,
                                   std::initializer_list<double> denominator, double sample_time)
    : TransferFunction(std::vector<double>(numerator), std::vector<double>(denominator),
                       sample_time) {}

TransferFunction TransferFunction::gain(double k, double sample_time) {
  return TransferFunction(Polynomial(std::vector<double>{k}, "k"), Polynomial::constant(1.0),
                          sample_time);
}

TransferFunction TransferFunction::delay(int m, double sample_time) {
  return TransferFunction(Polynomial::delay(m), Polynomial::constant(1.0), sample_time);
}

std::complex<double> TransferFunction::evaluate(double w) const {
  const std::complex<double> z_inverse = std::polar(1.0, -w);
  return num_.evaluate(z_inverse) / den_.evaluate(z_inverse);
}

std::complex<double> TransferFunction::evaluate_z(std::complex<double> z) const {
  if (z == 0.0) throw std::invalid_argument("z: evaluation at z = 0 (z^-1 infinite)");
  const std::complex<double> z_inverse = 1.0 / z;
  return num_.evaluate(z_inverse) / den_.evaluate(z_inverse);
}

double TransferFunction::dc_gain() const {
  return num_.evaluate(1.0).real() / den_.evaluate(1.0).real();
}

std::vector<std::complex<double>> TransferFunction::poles() const {
  return roots_over_common_degree(den_, std::max(num_.degree(), den_.degree()));
}

std::vector<std::complex<double>> TransferFunction::zeros() const {
  if (num_.is_zero()) return {};
  return roots_over_common_degree(num_, std::max(num_.degree(), den_.degree()));
}

bool TransferFunction::is_stable(double margin) const {
  const auto p = poles();
  return std::all_of(p.begin(), p.end(), [&](auto r) { return std::abs(r) < 1.0 - margin; });
}

int TransferFunction::relative_degree(double relative_tolerance) const {
  if (num_.is_zero())
    throw std::invalid_argument("numerator: zero numerator has no relative degree");
  return num_.leading_zeros(relative_tolerance);
}

bool TransferFunction::is_minimum_phase(double margin) const {
  const auto z = zeros();
  return std::all_of(z.begin(), z.end(), [&](auto r) { return std::abs(r) < 1.0 - margin; });
}

TransferFunction TransferFunction::normalized() const {
  return TransferFunction(num_ / den_[0], den_ / den_[0], ts_);
}

TransferFunction series(const TransferFunction& first, const TransferFunction& second) {
  require_same_sample_time(first.sample_time(), second.sample_time(), "series");
  return TransferFunction(first.numerator() * second.numerator(),
                          first.denominator() * second.denominator(), first.sample_time());
}

TransferFunction parallel(const TransferFunction& a, const TransferFunction& b) {
  require_same_sample_time(a.sample_time(), b.sample_time(), "parallel");
  return TransferFunction(a.numerator() * b.denominator() + b.numerator() * a.denominator(),
                          a.denominator() * b.denominator(), a.sample_time());
}

TransferFunction feedback(const TransferFunction& g, const TransferFunction& h, int sign) {
  require_same_sample_time(g.sample_time(), h.sample_time(), "feedback");
  if (sign != 1 && sign != -1) throw std::invalid_argument("sign: must be +1 or -1");
  // g / (1 - sign g h) = Ng Dh / (Dg Dh - sign Ng Nh).
  Polynomial den = g.denominator() * h.denominator() -
                   static_cast<double>(sign) * (g.numerator() * h.numerator());
  if (den[0] == 0.0) {
    throw std::invalid_argument(
        "feedback: algebraic loop is not well posed (1 - sign g h = 0 at "
        "z = infinity)");
  }
  return TransferFunction(g.numerator() * h.denominator(), std::move(den), g.sample_time());
}

TransferFunction operator*(const TransferFunction& a, const TransferFunction& b) {
  return series(b, a);
}
TransferFunction operator+(const TransferFunction& a, const TransferFunction& b) {
  return parallel(a, b);
}
TransferFunction operator-(const TransferFunction& a, const TransferFunction& b) {
  return parallel(a, -1.0 * b);
}
TransferFunction operator*(double k, const TransferFunction& a) {
  return TransferFunction(k * a.numerator(), a.denominator(), a.sample_time());
}

TransferFunction inverse_with_delay(const TransferFunction& plant, int m, double margin) {
  if (plant.numerator().is_zero()) {
    throw std::invalid_argument("plant: zero numerator cannot be inverted");
  }
  const int r = plant.relative_degree();
  if (m < r) {
    throw std::invalid_argument("m: delay " + std::to_string(m) +
                                " is less than the plant's relative degree " + std::to_string(r) +
                                "; z^-m P^-1 would not be causal");
  }
  if (!plant.is_minimum_phase(margin)) {
    throw std::invalid_argument(
        "plant: non-minimum-phase model (a zero on or outside the unit circle) has no stable "
        "inverse");
  }
  // z^-m D / (z^-r N') = z^-(m-r) D / N' with N'(0) != 0.
  return TransferFunction(plant.denominator().shifted(m - r), plant.numerator().shifted(-r),
                          plant.sample_time());
}

}  // namespace qshape::filters
