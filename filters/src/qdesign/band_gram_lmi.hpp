#pragma once
// The exact band bound |E(e^{jw})| <= level |A(e^{jw})| for all w in [w1, w2] (internal), as two
// LMIs in the taps and Gram-matrix variables.
//
// R = level^2 |A|^2 - |E|^2 is a real trigonometric polynomial of degree L (E = e_0 + .. + e_L
// z^-L, deg A <= L). With x = cos w, R is a polynomial of degree L in x, nonnegative on
// [cos w2, cos w1] exactly when (Lukacs; the trigonometric form in Dumitrescu, "Positive
// Trigonometric Polynomials and Signal Processing Applications", Sec. 1.3)
//     R = S1 + D S2,   D(w) = (cos w - cos w2)(cos w1 - cos w) = d0 + 2 d1 cos w + 2 d2 cos 2w,
// with S1, S2 nonnegative trigonometric polynomials of degrees L + 1 and L - 1. (For even L,
// degrees L and L - 2 suffice; for odd L the identity x - a = ((x - a)^2 + (x - a)(b - x))/(b - a)
// turns Lukacs's (x - a) f^2 + (b - x) g^2 into these degrees, so one size serves every L.)
// S1 and S2 are Gram forms: S(w) = s_0 + 2 sum_k s_k cos kw with s_k = diag_k(G) the sum of the
// k-th subdiagonal of a PSD G. Divided by the level and with S1's Gram G1 = Y11 - e e' / level:
//     Y1 = [Y11, e; e', level] >= 0  (order L + 3; e zero-padded to L + 2),   Y2 >= 0 (order L),
//     diag_k(Y11) + (d * s2)_k = level r_A(k),   k = 0 .. L + 1,
// with r_A(k) = sum_j a_j a_{j+k} and (d * s2)_k = sum_{t=-2..2} d_|t| s2_|k-t| (s2_q = 0 for
// q >= L). Each identity is solved for the first entry Y11(k, 0) of its diagonal, so the LMIs
// are affine in the taps and the free entries: Y11(i, j) for 1 <= j <= i <= L + 1, then Y2(i, j)
// for 0 <= j <= i < L, column by column.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "qshape/filters/qdesign/frequency_bound.hpp"
#include "qshape/filters/systems/polynomial.hpp"
#include "qshape/solver/builder.hpp"

namespace qshape::filters::detail {

// E = constant + taps theta, coefficients in ascending powers of z^-1.
struct BandFir {
  Eigen::VectorXd constant;  // length L + 1
  Eigen::MatrixXd taps;      // (L + 1) x (nk + 1)
};

// r_A(k) = sum_j a_j a_{j+k}, the autocorrelation of A's coefficients (0 for k > deg A).
double autocorrelation(const Polynomial& a, solver::Index k);

// E = A_nf - B_nf K (for |Q|) or B_nf K (for |1 - z^-m Q|), zero-padded to deg A_nf.
BandFir band_fir_of_q(const QFilterSpec& spec);
BandFir band_fir_of_sensitivity(const QFilterSpec& spec);

// The LMIs "y1" and "y2" above for band edges w1 < w2 in [0, pi] (rad/sample), level > 0.
BoundLmis band_gram_lmis(const BandFir& e, const Polynomial& a, double level, double w1, double w2);

// The bounds as both formulations constrain them: bands of one kind and one level that overlap or
// touch become one band, their union, at the place of the first (the others are nullopt; other
// bounds are copied). Two such bands constrain their shared frequencies twice, and the duplicate
// leaves the dual without a unique value: |Q| <= -50 dB on 11-12 and 12-13.2 kHz at n_k 128 ended
// almost_optimal in 39 iterations, the one band 11-13.2 kHz optimal in 28.
std::vector<std::optional<FrequencyBound>> merged_band_bounds(
    const std::vector<FrequencyBound>& bounds);

// One band bound's data: level |A| >= |E| on [w1, w2].
struct BandSumOfSquares {
  BandFir e;
  Polynomial a;
  double level = 0.0;
  double w1 = 0.0;
  double w2 = 0.0;
};
// The data of the two band kinds (band_bounds.cpp), the margin of lmi_level included.
BandSumOfSquares band_sum_of_squares(const QBandBound& bound, const QFilterSpec& spec);
BandSumOfSquares band_sum_of_squares(const SensitivityBandBound& bound, const QFilterSpec& spec);

// The same bound with Y1 and Y2 as PSD matrix variables "prefix.y1" and "prefix.y2" and the
// identities as equality rows (the diagonal-sum blocks of
// qshape/solver/diagonal_sum_structure.hpp):
//     diag_k(Y11) + sum_t c_{k,t} diag_t(Y2) = level r_A(k)   "prefix.gram[k]",  k = 0 .. L + 1,
//     Y1(L + 2, i) - (E's taps theta)_i = E's constant_i      "prefix.border[i]", i = 0 .. L + 1,
//     Y1(L + 2, L + 2) = level                                "prefix.level",
// with diag_t(Y2) the full t-th diagonal sum of Y2 and c_{k,t} = d_|k-t| + d_(k+t) (t > 0) or d_k
// (t = 0) as in band_gram_lmis. `theta` holds the nk + 1 taps as expressions.
void add_band_gram_blocks(const BandSumOfSquares& band,
                          const std::vector<solver::LinearExpression>& theta,
                          const std::string& prefix, solver::ProblemBuilder& builder);

// The largest value of `magnitude` on [w1, w2]: a uniform grid of `points` (>= 2) points, then a
// golden-section search in the two grid intervals around each local maximum within 2 % of the
// grid's largest value (and the largest four). Returns (value, w).
struct BandPeak {
  double value = 0.0;
  double w = 0.0;
};
template <class Magnitude>
BandPeak band_peak(const Magnitude& magnitude, double w1, double w2, int points);

}  // namespace qshape::filters::detail

#include "qdesign/band_peak_impl.hpp"
