#pragma once
// The REDUCED (P-free) form of the optimal Q-filter problem (paper Sec. 4), written for the conic
// engine with the structure of qshape/solver/diagonal_sum_structure.hpp.
//
// Every objective bounds the H-infinity norm of a ratio g / a of polynomials in z^-1, where the
// FIR g = beta * theta (convolution, length L) is linear in the taps theta (N = nk + 1 of them):
//   k_hinf                     beta = 1,            a = 1              (||K||_inf, LMI (18))
//   sensitivity_hinf           beta = B_nf D,       a = A_nf D         (||F_nf K||_inf)
//   weighted_sensitivity_hinf  beta = B_nf B_W D,   a = A_nf A_W D     (||W F_nf K||_inf)
// with D the equaliser of ReducedFirFactors (a common factor, so g / a is F_nf K or W F_nf K).
// L = max(N + deg beta, deg a + 1) (g is zero-padded when a has the higher degree).
//
// Identity (the KYP lemma for FIRs; Alkire & Vandenberghe 2002): with Phi = [0 | I], E = [I | 0]
// ((L-1) x L), the map P -> E'PE - Phi'PPhi is a bijection from the symmetric (L-1) x (L-1)
// matrices onto the symmetric L x L matrices whose diagonal sums sum_{i-j=k} M_ij (k = 0..L-1)
// all vanish. For k_hinf (L = N, a = 1) the BRL LMI (18) of the realisation A = upper shift,
// B = e_nk, C = reversed taps reads
//     L(P, theta, gamma) = [Phi'PPhi - E'PE - gamma e_{L-1} e_{L-1}', J theta; theta'J, -gamma] <=
//     0,
// so X = -L >= 0 ranges exactly over the PSD matrices X = [Y, b; b', x_c] of order L + 1 with
// diag_0(Y) = x_c, diag_k(Y) = 0 (k >= 1), x_c = gamma and b = -J theta. In general
// ||g / a||_inf <= gamma iff gamma |a|^2 - |g|^2 / gamma >= 0 on the unit circle, iff (Fejer-Riesz,
// Gram matrix of a nonnegative trigonometric polynomial of degree L - 1, Schur complement in
// gamma) some X = [Y, -Jg; -(Jg)', gamma] >= 0 has diag_k(Y) = gamma r_a(k), with the
// autocorrelation r_a(k) = sum_j a_j a_{j+k}. The certificate is then
//     [Phi'PPhi - E'PE - gamma a~ a~', Jg; (Jg)', -gamma] <= 0,   a~ = J (a zero-padded to L),
// with P recovered from Z = Y - gamma a~ a~' (which has zero diagonal sums) by the recursion along
// the diagonals P_ij = Z_ij + P_{i-1,j-1} (0-based, P_{-1,.} = 0), O(L^2). For k_hinf a~ =
// e_{L-1} and the certificate IS the LMI (18). (Any placement of a within a~ gives a valid
// certificate for real coefficients; the reversed one makes k_hinf the special case a = 1.)
//
// Conic problem (engine standard form, qshape/solver/problem.hpp):
//   variables   x = svec(X), X of order n = L + 1 (the library's svec: lower triangle column
//               by column, off-diagonal entries times sqrt(2)), then svec of the band bounds'
//               Gram matrices, if any (blocks "bounds[i].y1", "bounds[i].y2")
//   minimise    x_c = X(L, L)  (= gamma)
//   subject to  rows 0 .. L-1:           diag_k(Y) - r_a(k) x_c = 0                   (KYP)
//               next deg-beta rows:      the border lies in the range of the convolution by beta:
//                                        (J N)' b = 0 for an orthonormal basis N of the left
//                                        null space of the L x N convolution matrix C_beta
//               next m rows:             causality (15) T theta = a_nf, theta = -T^+ J b
//               cone 0:  X in PSD        (G = -I, h = 0)
//               cones 1..: the frequency bounds' cones (frequency_bound.hpp), e.g. for |Q|
//                                        (eps_i, Re(1 - F_nf K), Im(1 - F_nf K)) in SOC(3)  (19)
//                                        with K = sum_j theta_j e^{-j w_i j}, theta = -T^+ J b,
//                                        so these rows touch the border of X only.
//               then per band bound (the band kinds of frequency_bound.hpp): its Gram matrices
//                                        Y1, Y2 as PSD blocks (cones 1, 2, .. before the bound
//                                        cones) and the rows "bounds[i].gram[k]",
//                                        "bounds[i].border[j]", "bounds[i].level" that tie them
//                                        to theta = M b (band_gram_lmi.hpp). The problem then has
//                                        several diagonal-sum blocks and carries a
//                                        solver::DiagonalSumBlocksDescription instead.
// T^+ = (C_beta' C_beta)^{-1} C_beta' is the fixed left inverse (theta = T^+ g exactly when g is in
// the range of C_beta); for k_hinf C_beta = I and theta = -J b directly.
// spec.lmi_form and spec.causality do not apply to this form (there is no P and no tap variable).
// Built with solver::ProblemBuilder (qshape/solver/builder.hpp) under the names: block "X";
// constraints "X" (its PSD cone), "kyp[k]", "range[r]", "causality[i]", "bounds[i][k]" (cone k of
// bounds[i]); the built problem carries a solver::DiagonalSumDescription (without band bounds).
#include <Eigen/Core>

#include <memory>
#include "qshape/filters/qdesign/qfilter_spec.hpp"
#include "qshape/filters/systems/polynomial.hpp"

#include "qshape/solver/builder.hpp"
#include "qshape/solver/problem.hpp"

namespace qshape::filters {

// The factors g = beta * theta and a of the objective (see above), and L.
//
// For the sensitivity objectives both carry an equaliser D of a: beta = B_nf D (times B_W), a =
// A_nf D (times A_W), which leaves g / a and its H-infinity norm as they are. A notch's poles sit
// at radius alpha near 1, so |A_nf| falls to about (1 - alpha) at f0 (|A_nf|^2 spans 3e4 for the
// paper's notch), and so do the Gram rows of gamma |a|^2 - |g|^2 >= 0: the solver's dual measure
// piled up at f0, and the iterations stalled with X indefinite by 2e-5 and gamma 5 % low. With D
// (a truncated 1 / A_nf, qfilter_reduced_problem.cpp) |a| on the unit circle stays within a
// factor ((1 + 0.3) / (1 - 0.3))^2 = 3.4 per notch, for deg D = 2n more Gram rows (n = 24 for
// alpha 0.952, at most nk + 1).
struct ReducedFirFactors {
  Polynomial numerator{1.0};    // beta (trailing zeros trimmed)
  Polynomial denominator{1.0};  // a (trailing zeros trimmed)
  Polynomial equaliser{1.0};    // D (1 for k_hinf), a factor of both
  int fir_length = 1;           // L = max(N + deg beta, deg a + 1)
};
// Throws std::invalid_argument naming the field for a bad spec (calls spec.validate()).
ReducedFirFactors reduced_fir_factors(const QFilterSpec& spec);

// Where each quantity sits in the reduced conic problem.
struct QFilterReducedLayout {
  solver::Index fir_length = 0;        // L
  solver::Index order = 0;             // n = L + 1, the order of X
  solver::Index corner_index = 0;      // svec index of x_c = X(L, L)
  solver::Index range_row_offset = 0;  // first border-range row (count range_rows = L - N)
  solver::Index range_rows = 0;
  solver::Index causality_row_offset = 0;  // first causality row (count = delay m)
  solver::Index causality_rows = 0;
  int psd_cone = 0;              // X
  int first_magnitude_cone = 1;  // then the cones of bounds[0], bounds[1], ... in order

  // svec index of the border entry b_j = X(L, j), j = 0 .. L-1.
  solver::Index border_index(solver::Index j) const;
};

struct QFilterReducedProblem {
  QFilterSpec spec;
  solver::ConicProblem problem;
  QFilterReducedLayout layout;
  solver::ProblemLayout builder_layout;  // the builder's blocks and constraints, by name
  // The diagonal-sum description (qshape/solver/diagonal_sum_structure.hpp), for
  // solver::Options::known_structure.
  std::shared_ptr<const solver::StructureDescription> structure;
  ReducedFirFactors factors;
  Eigen::MatrixXd taps_from_fir;  // T^+, N x L: theta = T^+ g (identity for k_hinf)
  Eigen::VectorXd fixed_taps;     // causal_taps(...), length m

  // X = smat(x) (order L + 1).
  Eigen::MatrixXd x_matrix(const Eigen::VectorXd& x) const;
  // g = -J b, length L.
  Eigen::VectorXd fir(const Eigen::VectorXd& x) const;
  // theta = T^+ g with the first m taps replaced by fixed_taps, so (15) holds exactly (its row
  // space is spanned by the first m coordinates: an orthogonal projection onto the causal taps).
  Eigen::VectorXd taps(const Eigen::VectorXd& x) const;
  double gamma(const Eigen::VectorXd& x) const { return x(layout.corner_index); }
  // P ((L-1) x (L-1)) from Z = Y - gamma a~ a~' by the diagonal recursion.
  Eigen::MatrixXd p(const Eigen::VectorXd& x) const;
  // The inverse map: x = svec(-certificate LMI(P, g = beta * taps, gamma)); satisfies the KYP
  // rows exactly for every P, and the other rows when the taps do. Throws std::invalid_argument
  // for a spec with band bounds (their Gram variables are not a function of the taps).
  Eigen::VectorXd point(const Eigen::VectorXd& taps, double gamma, const Eigen::MatrixXd& p) const;
};

// Builds the reduced problem. Calls spec.validate() first (std::invalid_argument on bad input).
QFilterReducedProblem build_qfilter_reduced_problem(const QFilterSpec& spec);

// P from a symmetric L x L matrix Z with zero diagonal sums: the unique P ((L-1) x (L-1)) with
// E'PE - Phi'PPhi = Z, by P_ij = Z_ij + P_{i-1,j-1}. (When the diagonal sums of Z are not exactly
// zero, E'PE - Phi'PPhi differs from Z only in its last row and column, by those sums.)
Eigen::MatrixXd p_from_diagonal_sums(const Eigen::MatrixXd& z);

// The certificate LMI of the reduced form for `spec` at (taps, gamma, P), order L + 1:
//   [Phi'PPhi - E'PE - gamma a~ a~', Jg; (Jg)', -gamma],  g = beta * taps (zero-padded to L).
// For k_hinf it equals brl_lmi(fir_realisation(nk), taps, gamma, P), the LMI (18).
Eigen::MatrixXd reduced_certificate_lmi(const QFilterSpec& spec, const Eigen::VectorXd& taps,
                                        double gamma, const Eigen::MatrixXd& p);

// The reduced problem in a form SDPA files can hold: its conic DUAL
//     maximise -b'y - h'z  s.t.  A'y + G'z + c = 0,  z in K
// with the PSD parts Z_b = smat_b(c + A'y + sum_i G_i' z_i) of z eliminated (h = 0 on the PSD
// cones), one LMI per matrix variable (X, then each band bound's Y1 and Y2), the variables
// u = (y, z_1, .., z_p) (equality multipliers, then 3 per magnitude cone), and each SOC(3)
// z_i = (t, u1, u2) written as the 2x2 PSD block [t + u1, u2; u2, t - u1]. As an SDPA problem it
// reads  minimise  b'y + sum_i h_i'z_i  s.t.  Z_b(u) >= 0, blocks(z_i) >= 0,  so its optimal value
// is MINUS gamma (strong duality: the reduced problem is strictly feasible when the specification
// is). No equality rows and no SOC cones: solver::io::write_sdpa accepts it.
struct QFilterReducedSdpaDual {
  solver::ConicProblem problem;
  solver::Index equality_multipliers = 0;  // y = u.head(this)
  // gamma of the primal from a point u of the dual: -(c_dual' u).
  double gamma(const Eigen::VectorXd& u) const { return -problem.c.dot(u); }
};
QFilterReducedSdpaDual build_qfilter_reduced_sdpa_dual(const QFilterReducedProblem& reduced);

}  // namespace qshape::filters
