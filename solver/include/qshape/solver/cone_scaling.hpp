#pragma once
// The Nesterov-Todd scaling W of one iterate (s, z), block diagonal over the cones of K.
//
// Convention (as CVXOPT): W is the NT scaling with
//     W z = W^{-T} s = lambda        (lambda: the scaled point),
// except in the PSD blocks of the HKM directions, where one of W z and W^{-T} s is e (below);
// and H := W'W maps z to s (H z = s), H^{-1} = W^{-1} W^{-T}. The KKT matrix of every
// iteration has -H as its (z, z) block (see kkt_backend.hpp); eliminating dz gives
//     dz = H^{-1} (G dx - rz),   M = G' H^{-1} G = sum_k G_k' H_k^{-1} G_k.
//
// Per cone k (rows offset(k) .. offset(k) + size - 1 of s and z):
//   nonnegative(n):  W = diag(w), w_i = sqrt(s_i / z_i).
//                    H = diag(w^2),  H^{-1} = diag(1 / w^2).
//   second_order(n): with J = diag(1, -1, ..., -1), w_bar = (w0, w1) with w_bar' J w_bar = 1,
//                    W = eta [ w0  w1' ; w1  I + w1 w1' / (1 + w0) ]   (symmetric, W = W'),
//                    H = W^2 = eta^2 (2 w_bar w_bar' - J),
//                    H^{-1} = eta^{-2} (2 (J w_bar)(J w_bar)' - J)    (diagonal -J/eta^2 plus
//                    a rank one term; G_k' H^{-1} G_k = eta^{-2} (2 q q' - G_k' J G_k),
//                    q = G_k' J w_bar).
//                    eta = (s'Js / z'Jz)^{1/4}.
//   psd(n):          an invertible n x n matrix R with, for symmetric Z, U, S,
//                    W svec(Z)      = svec(R' Z R),       W^{-1} svec(U)  = svec(R^{-T} U R^{-1}),
//                    W' svec(U)     = svec(R U R'),       W^{-T} svec(S)  = svec(R^{-1} S R^{-T}),
//                    H svec(Z)      = svec(V Z V),        V = R R'   (V Z V = S: V is the NT
//                                                                     scaling point),
//                    H^{-1} svec(U) = svec(V_inv U V_inv), V_inv = V^{-1} = R^{-T} R^{-1},
//                    and R' Z R = R^{-1} S R^{-T} = diag(lambda) (lambda of this block is the
//                    svec of a diagonal matrix). So svec(F_i)' H^{-1} svec(F_j) =
//                    trace(F_i V_inv F_j V_inv), the SDPA/CSDP Schur complement entry.
//   psd, HKM direction (psd_direction.hpp): R = Lz^{-T} with Z = Lz Lz', so that
//                    W Z = R'ZR = I and W^{-T} S = R^{-1} S R^{-T} = Lz' S Lz (not diagonal);
//                    W, W', W^{-1}, W^{-T} as above, V = R R' = Z^{-1}, and
//                    H svec(U)      = svec((S U V + V U S) / 2)   (H Z = S still holds),
//                    while H^{-1} (a Lyapunov solve) is not available. Then
//                    svec(A_i)' H svec(A_j) = trace(A_i S A_j Z^{-1}), the HKM Schur entry.
//   psd, hkm_dual:   the roles exchanged: R = Ls with S = Ls Ls', so that W^{-T} S = I and
//                    W Z = Ls' Z Ls; V = R R' = S, V_inv = S^{-1}, and
//                    H^{-1} svec(U) = svec((Z U V_inv + V_inv U Z) / 2)   (H^{-1} S = Z),
//                    while H is not available. svec(F_i)' H^{-1} svec(F_j) =
//                    trace(F_i Z F_j S^{-1}), CSDP's Schur entry for SDPA files (X = Z).
#include <cstdint>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "qshape/solver/problem.hpp"
#include "qshape/solver/psd_direction.hpp"

namespace qshape::solver {

struct NonnegativeScaling {
  Vector w;  // W = diag(w)
};

struct SecondOrderScaling {
  double eta = 1.0;
  Vector w_bar;  // (w0, w1), w_bar' J w_bar = 1, w0 >= 1
};

struct PsdScaling {
  PsdDirection direction = PsdDirection::nesterov_todd;
  Eigen::MatrixXd R;  // W svec(Z) = svec(R' Z R)
  // R^{-1}; empty when the update was asked for InverseFactor::omitted (then W^{-1}, W^{-T} and
  // H^{-1} cannot be applied).
  Eigen::MatrixXd R_inv;
  // R R' (H = V (x)s V), cached by the engine's scaling update; empty means "form R R'".
  Eigen::MatrixXd V;
  // R^{-T} R^{-1} (H^{-1} = V_inv (x)s V_inv); empty means "form it": the engine leaves it empty,
  // since only H^{-1} needs it (the reduced Schur complement backend), not the iteration itself.
  Eigen::MatrixXd V_inv;
  // The Cholesky factors S = Ls Ls', Z = Lz Lz' (lower triangular) of the point the scaling was
  // computed at; the engine's step lengths from that point reuse them. May be empty.
  Eigen::MatrixXd Ls, Lz;
  // HKM only: the slack S = smat(s) of H(U) = (S U V + V U S) / 2 (V = Z^{-1}); empty for NT,
  // whose H(U) = V U V is the same formula with S = V.
  Eigen::MatrixXd S;
  // hkm_dual only: Z = smat(z) of H^{-1}(U) = (Z U V_inv + V_inv U Z) / 2 (V_inv = S^{-1}).
  Eigen::MatrixXd Z;
};

// Whether a scaling update forms R^{-1} of its PSD blocks. Only W^{-1}, W^{-T} and H^{-1} need
// it; a KKT backend that applies W, W' and H alone (KktBackend::inverse_factor) saves its
// 1.5 matrix products per block and iteration.
enum class InverseFactor : std::uint8_t { formed, omitted };

// Linear maps of the scaling, applied to a vector of cone rows.
enum class ScalingOperator : std::uint8_t {
  W,                    // W
  W_inverse,            // W^{-1}
  W_transpose,          // W'
  W_inverse_transpose,  // W^{-T}
  H,                    // W'W (maps z to s)
  H_inverse,            // W^{-1} W^{-T} (maps s to z)
};

class ConeScaling {
 public:
  using Block = std::variant<NonnegativeScaling, SecondOrderScaling, PsdScaling>;

  ConeScaling() = default;
  // The identity scaling (W = I) for these cones.
  explicit ConeScaling(const std::vector<ConeSpec>& cones);

  const std::vector<ConeSpec>& cones() const { return cones_; }
  std::size_t num_cones() const { return cones_.size(); }
  Index offset(std::size_t k) const { return offsets_[k]; }  // first row of cone k
  Index num_rows() const { return offsets_.back(); }         // m = sum of cone sizes

  const Block& block(std::size_t k) const { return blocks_[k]; }
  Block& block(std::size_t k) { return blocks_[k]; }
  // Typed access; throws std::logic_error when cone k is of another kind.
  const NonnegativeScaling& nonnegative(std::size_t k) const;
  const SecondOrderScaling& second_order(std::size_t k) const;
  const PsdScaling& psd(std::size_t k) const;

  // out = op(W) in, for all cones (in and out of length num_rows(); they must not alias).
  void apply(ScalingOperator op, const Eigen::Ref<const Vector>& in, Eigen::Ref<Vector> out) const;
  // The same for cone k alone (in and out of length cones()[k].size()).
  void apply_block(std::size_t k, ScalingOperator op, const Eigen::Ref<const Vector>& in,
                   Eigen::Ref<Vector> out) const;
  // Dense matrix of H (or H^{-1}) restricted to cone k, size x size, symmetric; for a PSD cone
  // the symmetric Kronecker product V (x)s V in svec coordinates (O(n^4) entries).
  Eigen::MatrixXd dense_block(std::size_t k, ScalingOperator op) const;

 private:
  std::vector<ConeSpec> cones_;
  std::vector<Index> offsets_{0};
  std::vector<Block> blocks_;
};

}  // namespace qshape::solver
