#pragma once
// Closed-form SISO Q filters, the baselines of the optimal design. Each returns a QFilterDesign
// (status closed_form, iterations 0) verified against the same checks as the optimal design, so
// benchmarks compare like with like.
#include <vector>

#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "qshape/filters/qdesign/qfilter_spec.hpp"

namespace qshape::filters {

// (a) The unique K of causality (15) when nk + 1 = m (m >= 1): the first m coefficients of the
// power series A_nf / B_nf. spec.fir_order must equal spec.delay - 1 ("fir_order"); the spec's
// objective is ignored (gamma is ||K||_inf). The magnitude constraints are checked, not imposed.
QFilterDesign design_causal_unique(const QFilterSpec& spec);

// (b) Chen & Tomizuka narrow-band band-pass Q. A(z^-1) (a[0] = 1, degree n) has its zeros at the
// disturbance frequencies; F_nf = A(z^-1)/A(alpha z^-1), 0 <= alpha < 1, and
//   m = 0:  K = alpha^n,   Q = [A(alpha z^-1) - alpha^n A(z^-1)] / A(alpha z^-1)
//           (1 - Q = alpha^n F_nf; the alpha^n cancels the z^-n coefficient of the numerator);
//   m > 0:  1 - z^-m Q = F_nf K with K = k_1 + ... + k_m z^-(m-1) the first m terms of the power
//           series A(alpha z^-1)/A(z^-1); these are exactly the taps that make the coefficients of
//           z^0 .. z^-(m-1) of A(alpha z^-1) - A(z^-1) K vanish, i.e. (15) with nk = m - 1, so
//           Q = z^m [A(alpha z^-1) - A(z^-1) K] / A(alpha z^-1) is causal.
// Wherever A(e^{-jw}) = 0, z^-m Q = 1 exactly. `constraints` are checked, not imposed.
QFilterDesign design_chen_tomizuka_bandpass(const Polynomial& annihilator, double alpha, int delay,
                                            double sample_rate_hz,
                                            const std::vector<FrequencyBound>& constraints = {});
// The same for the single frequency of the paper's notch, A = 1 - 2 cos(w0) z^-1 + z^-2,
// w0 = 2 pi center_hz / fs.
QFilterDesign design_chen_tomizuka_bandpass(double sample_rate_hz, double center_hz, double alpha,
                                            int delay,
                                            const std::vector<FrequencyBound>& constraints = {});
// The spec whose F_nf = A(z^-1)/A(alpha z^-1), with nk = max(m - 1, 0) (the spec the band-pass
// design is verified against).
QFilterSpec chen_tomizuka_spec(const Polynomial& annihilator, double alpha, int delay,
                               double sample_rate_hz,
                               const std::vector<FrequencyBound>& constraints = {});

// (c) Binomial low-pass Q of Umeno and Hori,
//   Q(s) = sum_{k=0}^{r} C(N, k) (tau s)^k / (tau s + 1)^N,   0 <= r < N,
// unit DC gain, relative degree N - r, discretised with Tustin s = (2/Ts)(1 - z^-1)/(1 + z^-1)
// (substituted into both polynomials, exact in the coefficients). `delay` is the m of the DOB
// (1 - z^-m Q is the sensitivity factor reported in the verification).
struct BinomialLowpassSpec {
  double sample_rate_hz = 0.0;              // > 0
  int order = 3;                            // N >= 1
  int numerator_order = 0;                  // r, 0 <= r < N
  double cutoff_hz = 0.0;                   // tau = 1 / (2 pi cutoff_hz); 0 < cutoff_hz < fs/2
  int delay = 0;                            // m >= 0
  std::vector<FrequencyBound> constraints;  // checked, not imposed
  void validate() const;                    // std::invalid_argument naming the field
};
// Q(s) as numerator and denominator in ascending powers of s.
std::vector<double> binomial_lowpass_numerator_s(const BinomialLowpassSpec& spec);
std::vector<double> binomial_lowpass_denominator_s(const BinomialLowpassSpec& spec);
QFilterDesign design_binomial_lowpass(const BinomialLowpassSpec& spec);

}  // namespace qshape::filters
