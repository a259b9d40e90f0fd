#pragma once
// Real polynomials in the backward-shift operator z^-1.
//
// COEFFICIENT CONVENTION (used by every type in qshape::filters):
//   a Polynomial with coefficients {c_0, c_1, ..., c_n} is
//       p(z^-1) = c_0 + c_1 z^-1 + c_2 z^-2 + ... + c_n z^-n,
//   i.e. coefficients are stored in ASCENDING powers of z^-1, as in the paper
//   (B_nf = b_1 + b_2 z^-1 + ...). Index k of the storage multiplies z^-k.
#include <complex>
#include <initializer_list>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace qshape::filters {

class Polynomial {
 public:
  // The zero polynomial, stored as {0}.
  Polynomial();
  // Coefficients in ascending powers of z^-1. Throws std::invalid_argument naming `name` when the
  // vector is empty or holds a non-finite value.
  explicit Polynomial(std::vector<double> coefficients, std::string_view name = "coefficients");
  explicit Polynomial(const Eigen::VectorXd& coefficients, std::string_view name = "coefficients");
  Polynomial(std::initializer_list<double> coefficients);

  // The constant polynomial c.
  static Polynomial constant(double c);
  // The pure delay z^-m (m >= 0).
  static Polynomial delay(int m);
  // leading * prod_i (1 - r_i z^-1): the polynomial whose roots in z (see roots()) are r_i. The
  // complex roots must come in conjugate pairs (tolerance 1e-12 relative), so the result is real.
  static Polynomial from_roots(const std::vector<std::complex<double>>& roots,
                               double leading = 1.0);

  // Highest stored power of z^-1 (size() - 1); not reduced for zero trailing coefficients.
  int degree() const { return static_cast<int>(c_.size()) - 1; }
  std::size_t size() const { return c_.size(); }
  // c_k, the coefficient of z^-k; zero for k beyond degree() (k must be >= 0).
  double operator[](std::size_t k) const { return k < c_.size() ? c_[k] : 0.0; }
  const std::vector<double>& coefficients() const { return c_; }
  Eigen::VectorXd to_vector() const;

  // True when every coefficient has |c_k| <= tolerance.
  bool is_zero(double tolerance = 0.0) const;
  // Number of leading coefficients c_0, c_1, ... with |c_k| <= tolerance * max|c| (the m of a
  // factor z^-m). Equals size() for the zero polynomial.
  int leading_zeros(double relative_tolerance = 0.0) const;
  // Drops trailing (highest power of z^-1) coefficients with |c_k| <= relative_tolerance * max|c|;
  // keeps at least one coefficient.
  Polynomial trimmed(double relative_tolerance = 0.0) const;
  // z^-m p (m leading zero coefficients) for m >= 0; for m < 0, z^|m| p: removes the -m leading
  // coefficients, which must be exactly zero.
  Polynomial shifted(int m) const;
  // c_n + c_{n-1} z^-1 + ... + c_0 z^-n (z^-n p(z)).
  Polynomial reversed() const;
  // p(alpha z^-1): coefficients c_k alpha^k.
  Polynomial scaled_argument(double alpha) const;

  // p at a given value of z^-1 (Horner).
  std::complex<double> evaluate(std::complex<double> z_inverse) const;
  // p(e^{-j w}), i.e. on the unit circle z = e^{j w}, w in rad/sample.
  std::complex<double> evaluate_unit_circle(double w) const;
  Eigen::VectorXcd evaluate_unit_circle(const Eigen::VectorXd& w) const;

  // Roots in z of z^n p(z^-1) = c_0 z^n + c_1 z^(n-1) + ... + c_n with n = degree() (the same
  // convention as numpy.roots(c)): leading zero coefficients drop roots at infinity, trailing zero
  // coefficients give roots at z = 0. Eigenvalues of the companion matrix (balanced), each
  // polished by Newton steps on the original coefficients. Throws for the zero polynomial.
  std::vector<std::complex<double>> roots() const;

  Polynomial operator-() const;
  Polynomial& operator+=(const Polynomial& other);
  Polynomial& operator-=(const Polynomial& other);
  Polynomial& operator*=(const Polynomial& other);  // convolution of coefficients
  Polynomial& operator*=(double s);
  Polynomial& operator/=(double s);  // throws for s == 0

 private:
  std::vector<double> c_;
};

Polynomial operator+(Polynomial a, const Polynomial& b);
Polynomial operator-(Polynomial a, const Polynomial& b);
Polynomial operator*(const Polynomial& a, const Polynomial& b);
Polynomial operator*(Polynomial a, double s);
Polynomial operator*(double s, Polynomial a);
Polynomial operator/(Polynomial a, double s);
// Exact coefficient-wise equality after padding with zeros.
bool operator==(const Polynomial& a, const Polynomial& b);

// Positive power p^k (k >= 0), by repeated convolution.
Polynomial power(const Polynomial& p, int k);

}  // namespace qshape::filters
