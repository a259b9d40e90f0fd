#pragma once
// The optimal Q-filter problem (paper Sec. 4, (15)-(19)) written for the conic engine
// (qshape/solver/problem.hpp):
//
//   variables  x = [theta (free taps), gamma, svec(P)]
//   minimise   gamma
//   subject to causality (15)                 -> equality rows (or substituted, see CausalityForm)
//              -M(theta, gamma, P) in PSD       -> one PSD cone of order N + 2, the BRL LMI (18)
//              P in PSD (optional)              -> LmiForm::p_form_with_positivity
//              the cones of every frequency bound (frequency_bound.hpp); for |Q| <= eps_i:
//              (eps_i, Re(1 - F K), Im(1 - F K)) in SOC(3) at w_i        -> (19)
//
// M = [A'PA - P, A'PB, C'; B'PA, B'PB - gamma, D; C, D, -gamma] for the realisation (A, B, C, D)
// of the system whose H-infinity norm is minimised (K, or K after F_nf, or K after W F_nf). A and
// B are fixed, C and D are linear in the taps, so M is affine in x.
//
// Built with solver::ProblemBuilder (qshape/solver/builder.hpp), which fixes the order of the
// cones: P >= 0 (when asked for), then the bounds' second-order cones, then the LMI (18) (and in
// SDPA form the bounds' 2x2 blocks after it). The builder's names: blocks "taps" (the free taps;
// absent when none is free), "gamma" ("t" in the feasibility problem), "P"; constraints
// "causality[i]", "brl", "P" (the positivity cone), "bounds[i][k]" (cone k of bounds[i]),
// "bounded" (feasibility).
#include <Eigen/Core>

#include "qshape/filters/qdesign/qfilter_spec.hpp"
#include "qshape/filters/systems/state_space.hpp"
#include "qshape/solver/builder.hpp"
#include "qshape/solver/problem.hpp"

namespace qshape::filters {

// Realisation of the cascade u -> G -> K, G = 1 (k_hinf), F_nf (sensitivity_hinf) or W F_nf.
// State x = [xi (the states of G, r of them); w_1 .. w_nk (w_nk = v[k-1], ..., w_1 = v[k-nk],
// v the output of G)]:
//   A = [A_G, 0; e_nk C_G, S],  B = [B_G; e_nk D_G],  S = the upper shift (ones above the
//   diagonal), C(theta) = [k_1 C_G, k_{nk+1}, k_nk, ..., k_2],  D(theta) = k_1 D_G.
// Note the REVERSED tap order in C: with A the upper shift and B = e_nk, state w_i holds
// v[k - (nk + 1 - i)], so the coefficient of w_i is k_{nk+2-i}; the order [k_2 ... k_{nk+1}]
// printed under (18) in the paper does not reproduce K's impulse response.
struct BrlRealisation {
  Eigen::MatrixXd a;          // N x N
  Eigen::MatrixXd b;          // N x 1
  Eigen::MatrixXd c_of_taps;  // N x (nk+1): C(theta)' = c_of_taps * theta
  Eigen::VectorXd d_of_taps;  // nk+1:       D(theta)  = d_of_taps' * theta
  double sample_time = 1.0;
  int states() const { return static_cast<int>(a.rows()); }
  // The realisation at the given taps.
  StateSpace at(const Eigen::VectorXd& taps) const;
};

// The realisation of K alone (G = 1): A = upper shift (nk x nk), B = e_nk, C reversed taps.
BrlRealisation fir_realisation(int fir_order, double sample_time);
// The realisation used by the spec's objective.
BrlRealisation objective_realisation(const QFilterSpec& spec);

// The first m taps fixed by (15): the first m coefficients of the power series A_nf / B_nf,
// obtained by forward substitution on the lower-triangular Toeplitz system (exact up to rounding).
// Requires B_nf[0] != 0 when m >= 1.
Eigen::VectorXd causal_taps(const Polynomial& notch_numerator, const Polynomial& notch_denominator,
                            int delay);
// The m x (nk+1) matrix T and right side a of (15): T theta = a.
Eigen::MatrixXd causality_matrix(const Polynomial& notch_numerator, int delay, int fir_order);
Eigen::VectorXd causality_rhs(const Polynomial& notch_denominator, int delay);

// M(theta, gamma, P) of (18) for a realisation (order N + 2).
Eigen::MatrixXd brl_lmi(const BrlRealisation& realisation, const Eigen::VectorXd& taps,
                        double gamma, const Eigen::MatrixXd& p);

// Where each quantity sits in the conic problem.
struct QFilterLayout {
  solver::Index free_tap_offset = 0;  // first free tap in x
  solver::Index free_tap_count = 0;   // nk+1 (equality_rows) or nk+1-m (substituted)
  solver::Index first_free_tap = 0;   // index in theta of the first free tap (0 or m)
  solver::Index gamma_index = 0;
  solver::Index p_offset = 0;    // svec(P) occupies [p_offset, p_offset + svec_size(p_order))
  solver::Index p_order = 0;     // N
  int lmi_cone = 0;              // index in problem.cones of the BRL PSD cone
  int positivity_cone = -1;      // P >= 0 cone, or -1
  int first_magnitude_cone = 0;  // then the cones of bounds[0], bounds[1], ... in order
};

struct QFilterConicProblem {
  QFilterSpec spec;
  solver::ConicProblem problem;
  QFilterLayout layout;
  solver::ProblemLayout builder_layout;  // the builder's blocks and constraints, by name
  BrlRealisation realisation;
  Eigen::VectorXd fixed_taps;  // causal_taps(...), length m

  // Full tap vector theta (nk+1) from a solution x: the free taps from x, and the first m taps
  // replaced by fixed_taps, so (15) holds exactly whatever the solver's equality residual (the
  // row space of (15) is spanned by the first m coordinates, so this is the orthogonal projection
  // onto the affine set of causal taps).
  Eigen::VectorXd taps(const Eigen::VectorXd& x) const;
  double gamma(const Eigen::VectorXd& x) const { return x(layout.gamma_index); }
  Eigen::MatrixXd p(const Eigen::VectorXd& x) const;
  // The point x of this problem for given taps, gamma and P (the inverse of the three maps above).
  Eigen::VectorXd point(const Eigen::VectorXd& taps, double gamma, const Eigen::MatrixXd& p) const;
};

// Builds the conic problem. Calls spec.validate() first (std::invalid_argument on bad input).
QFilterConicProblem build_qfilter_problem(const QFilterSpec& spec);

// The same problem in the form SDPA files can hold (what solver::io::write_sdpa accepts): causality
// substituted (no equality rows), and every SOC(3) cone (t, u1, u2) of (19) written as the 2x2 PSD
// cone [t + u1, u2; u2, t - u1] >= 0, which holds iff t >= ||(u1, u2)||. Same variables and
// optimum as build_qfilter_problem with CausalityForm::substituted (the bounds' cones follow the
// LMI (18) here).
QFilterConicProblem build_qfilter_sdpa_problem(const QFilterSpec& spec);

// The feasibility part alone: causality and the magnitude cones, with objective
// min t s.t. (t, theta) in SOC (bounded, so an infeasible specification is certified by the
// solver and a feasible one has a finite optimum). Used to search the smallest feasible nk.
// Layout: x = [free taps, t]; no LMI, no P.
QFilterConicProblem build_qfilter_feasibility_problem(const QFilterSpec& spec);

}  // namespace qshape::filters
