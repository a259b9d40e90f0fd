#pragma once
// The inverse scaling (W'W)^{-1} of one cone, in the form the reduced Schur complement consumes.
//
// Eliminating dz from the KKT system (dz = (W'W)^{-1}(G dx - rz)) leaves the matrix
//     M = G' (W'W)^{-1} G = sum over cones k of G_k' H_k G_k,   H_k = (W_k'W_k)^{-1},
// where G_k are the rows of G that belong to cone k. Each cone kind has a structured H_k:
//   - nonnegative:  H = diag(diagonal).
//   - second_order: H = diag(diagonal) + U C U', U = low_rank (dim x r), C = core (r x r,
//                   symmetric, possibly indefinite). The NT scaling of Q^n has r <= 2.
//   - psd:          H svec(F) = svec(V F V) with V = congruence (dim x dim, symmetric), so that
//                   svec(F_i)' H svec(F_j) = <F_i, V F_j V> = trace(F_i V F_j V); or, with a
//                   second symmetric matrix R = congruence_right (the hkm_dual direction, V = Z,
//                   R = S^{-1}), H svec(F) = svec((V F R + R F V) / 2) and
//                   svec(F_i)' H svec(F_j) = trace(F_i V F_j R) (symmetric in i, j by cyclicity).
#include <vector>

#include "qshape/solver/cone_scaling.hpp"
#include "qshape/solver/problem.hpp"

namespace qshape::solver::schur {

struct ConeInverseScaling {
  Vector diagonal;             // nonnegative, second_order: length dim
  Eigen::MatrixXd low_rank;    // second_order: dim x r (r may be 0)
  Eigen::MatrixXd core;        // second_order: r x r
  Eigen::MatrixXd congruence;  // psd: V, dim x dim
  // psd: R, dim x dim, or empty for R = V (the NT direction).
  Eigen::MatrixXd congruence_right;
};

// The engine's NT scaling (cone_scaling.hpp) in this form, reusing out's storage:
//   nonnegative:  H^{-1} = diag(1 / w^2);
//   second_order: H^{-1} = eta^{-2} (2 (J w_bar)(J w_bar)' - J): diagonal -J / eta^2,
//                 low_rank = J w_bar, core = 2 / eta^2;
//   psd:          H^{-1} svec(U) = svec(V_inv U V_inv): congruence = V_inv; for hkm_dual
//                 H^{-1} svec(U) = svec((Z U S^{-1} + S^{-1} U Z) / 2): congruence = Z,
//                 congruence_right = S^{-1} (PsdScaling::Z and V_inv).
void inverse_scalings_from(const ConeScaling& scaling, std::vector<ConeInverseScaling>& out);

// Throws std::invalid_argument naming `scalings[k].<field>` when the data does not fit the cones.
void check_inverse_scalings(const std::vector<ConeSpec>& cones,
                            const std::vector<ConeInverseScaling>& scalings);

// out = (W'W)^{-1} in for the whole cone product (in and out have the cone rows' length).
void apply_inverse_scaling(const std::vector<ConeSpec>& cones,
                           const std::vector<ConeInverseScaling>& scalings,
                           const Eigen::Ref<const Vector>& in, Eigen::Ref<Vector> out);

}  // namespace qshape::solver::schur
