#pragma once
// Internal: the frequencies where |H(e^{jw})| = gamma for a SISO H = N(z^-1) / D(z^-1), as the
// real roots of a Chebyshev series (the level-set crossing test of hinf_norm for transfer
// functions: an n x n real eigenproblem instead of the 2n x 2n QZ of the state-space route).
#include <optional>
#include <vector>

#include "qshape/filters/systems/transfer_function.hpp"

namespace qshape::filters::detail {

// With b the coefficients of N (any polynomial in z^-1 with real coefficients) and x = cos w,
//   |N(e^{jw})|^2 = r(0) + 2 sum_{k>=1} r(k) cos(k w) = sum_k c_k T_k(x),
//   r(k) = sum_i b_i b_{i+k} (autocorrelation),  c_0 = r(0),  c_k = 2 r(k),
// because cos(k w) = T_k(cos w). The same holds for |D|^2, so
//   f(x) = |N|^2 / gamma^2 - |D|^2 = sum_{k=0}^{n} (cN_k / gamma^2 - cD_k) T_k(x),
// n = max(deg N, deg D), vanishes exactly where |H| = gamma, and the crossings on [0, pi] are
// w = acos(x) for the real roots x of f in [-1, 1]. Those are eigenvalues of the colleague
// matrix (Good 1961; Specht 1960; Trefethen, Approximation Theory and Approximation Practice,
// ch. 18): from x T_0 = T_1, x T_k = (T_{k-1} + T_{k+1}) / 2 and, at a root,
// T_n = -(1/c_n) sum_{k<n} c_k T_k, the vector v = (T_0(x), ..., T_{n-1}(x)) satisfies x v = C v
// with C tridiagonal (1 at (0, 1), 1/2 elsewhere off the diagonal) minus c_k / (2 c_n) in its
// last row. C^T is upper Hessenberg, so after a diagonal balancing it goes straight into the
// real Schur QR iteration (no Hessenberg reduction).
class ChebyshevCrossings {
 public:
  explicit ChebyshevCrossings(const TransferFunction& h);

  // Candidate angles in [0, pi] where |H(e^{jw})| may equal gamma (> 0), unsorted. The set
  // contains every crossing up to rounding and may contain spurious points (near-real complex
  // roots, roots just outside [-1, 1]), which the level-set iteration tolerates: it evaluates |H|
  // directly at the midpoints between consecutive candidates. Returns nullopt when the QR
  // iteration on the colleague matrix does not converge.
  std::optional<std::vector<double>> angles(double gamma) const;

 private:
  std::vector<double> numerator_;    // Chebyshev coefficients of |N|^2, padded to n + 1
  std::vector<double> denominator_;  // of |D|^2, padded to n + 1
};

}  // namespace qshape::filters::detail
