#pragma once
// The interface every cone of K implements (internal). Vectors are the cone's own rows of s/z.
//
// Jordan algebra conventions (e = unit element, u o v = Jordan product):
//   orthant:  u o v = (u_i v_i),                     e = (1, ..., 1)
//   SOC:      u o v = (u'v, u0 v1 + v0 u1),          e = (1, 0, ..., 0)
//   PSD:      u o v = svec((U V + V U) / 2),         e = svec(I)
// so that for the NT scaled point lambda = W z = W^{-T} s, lambda o lambda is the scaled
// complementarity and s'z = e'(lambda o lambda).
#include <cstdint>
#include <memory>

#include <Eigen/Core>

#include "qshape/solver/cone_scaling.hpp"
#include "qshape/solver/problem.hpp"

namespace qshape::solver::detail {

using VectorRef = Eigen::Ref<Vector>;
using ConstVectorRef = Eigen::Ref<const Vector>;

// Which side of the point (s, z) a scaling was computed at a vector belongs to.
enum class ScalingSide : std::uint8_t { s, z };

class Cone {
 public:
  virtual ~Cone() = default;
  virtual ConeKind kind() const = 0;
  virtual Index size() const = 0;    // rows in s
  virtual Index degree() const = 0;  // barrier parameter

  virtual void unit_element(VectorRef e) const = 0;
  // Smallest spectral value of v: min v_i, t - ||u||, lambda_min(smat(v)). v in int K <=> > 0.
  virtual double margin(ConstVectorRef v) const = 0;
  // v in int K, as margin(v) > 0 decides it; the PSD cone by a Cholesky factorisation (the test
  // the engine's scaling applies) instead of an eigenvalue to full relative accuracy.
  virtual bool in_interior(ConstVectorRef v) const { return margin(v) > 0.0; }

  // Scaling of the interior pair (s, z): fills `block` and the scaled points lambda_s = W^{-T} s
  // and lambda_z = W z (equal for NT, the direction of every cone but the PSD cone's HKM); an
  // empty lambda_z asks for lambda_s alone, and the PSD cone's HKM and hkm_dual scalings take
  // both empty for the scaling alone (their scaled points cost two triangular products, which
  // the engine's unscaled route of those directions never reads). Returns false (and leaves
  // block unspecified) when s or z is not strictly inside the cone numerically. The PSD cone's NT
  // scaling leaves R^{-1} empty for InverseFactor::omitted; the others form everything regardless.
  virtual bool update_scaling(ConstVectorRef s, ConstVectorRef z, ConeScaling::Block& block,
                              VectorRef lambda_s, VectorRef lambda_z,
                              InverseFactor inverse) const = 0;

  virtual void jordan_product(ConstVectorRef u, ConstVectorRef v, VectorRef out) const = 0;
  // out = lambda \ v, i.e. the solution of lambda o out = v, for lambda in int K.
  virtual void jordan_division(ConstVectorRef lambda, ConstVectorRef v, VectorRef out) const = 0;
  // sup { alpha >= 0 : v + alpha dv in K } for v in int K (+inf if the ray stays in K).
  virtual double max_step(ConstVectorRef v, ConstVectorRef dv) const = 0;
  // What the engine's step needs: some alpha <= max_step(v, dv) with v + alpha dv in int K
  // verified, short of max_step by about 1e-3 relative at most. The PSD cone gets it from a few
  // O(n^2) Lanczos steps and one Cholesky test instead of an O(n^3) tridiagonalisation, and
  // falls back to max_step when the test fails. Default: max_step itself.
  virtual double max_step_lower_bound(ConstVectorRef v, ConstVectorRef dv) const {
    return max_step(v, dv);
  }
  // The same for v the `side` of the point `block` was computed at, whose work (the PSD cone's
  // Cholesky factor) it may reuse; the result is that of max_step_lower_bound(v, dv).
  virtual double max_step_lower_bound_at(ConstVectorRef v, ConstVectorRef dv,
                                         const ConeScaling::Block& block, ScalingSide side) const {
    static_cast<void>(block), static_cast<void>(side);
    return max_step_lower_bound(v, dv);
  }
  // The z-rows term of the combined direction when the KKT solves take their z-rows multiplied
  // by H^{-1} (KktBackend::inverse_z_rows): W^{-1}(lambda_s \ r) with Mehrotra's target
  //   r = -lambda_s o lambda_z - (W^{-T} ds_a) o (W dz_a) + sigma_mu e,
  // from the unscaled affine direction (ds_a, dz_a) and the scaling `block` of this iterate.
  // Default: through the scaled vectors (cone.cpp).
  virtual void inverse_combined_term(ConstVectorRef ds_a, ConstVectorRef dz_a, double sigma_mu,
                                     ConstVectorRef lambda_s, ConstVectorRef lambda_z,
                                     const ConeScaling::Block& block, VectorRef out) const;
  // The same target in the usual form of the z-rows (H applied): W'(lambda_z \ r), which the
  // engine takes from the unscaled affine direction when some cone is not NT (the PSD cone's HKM
  // override needs neither W nor the scaled points). Default: through the scaled vectors.
  virtual void combined_term(ConstVectorRef ds_a, ConstVectorRef dz_a, double sigma_mu,
                             ConstVectorRef lambda_s, ConstVectorRef lambda_z,
                             const ConeScaling::Block& block, VectorRef out) const;
};

std::unique_ptr<Cone> make_nonnegative_cone(Index dim);
std::unique_ptr<Cone> make_second_order_cone(Index dim);
std::unique_ptr<Cone> make_psd_cone(Index order, PsdDirection direction);
// The PSD cones take `direction`, the others NT.
std::unique_ptr<Cone> make_cone(const ConeSpec& spec, PsdDirection direction);

// Products with the scaling of one cone (out = op(W) in), in the cone's file; ConeScaling uses
// them, so the maths of each cone lives in one place.
void apply_scaling(const NonnegativeScaling& w, ScalingOperator op, ConstVectorRef in,
                   VectorRef out);
void apply_scaling(const SecondOrderScaling& w, ScalingOperator op, ConstVectorRef in,
                   VectorRef out);
void apply_scaling(const PsdScaling& w, ScalingOperator op, ConstVectorRef in, VectorRef out);
// V_inv = R^{-T} R^{-1} of a PSD scaling: the cached matrix, or formed from R_inv when empty.
Eigen::MatrixXd inverse_gram_of_scaling(const PsdScaling& w);

Eigen::MatrixXd dense_scaling(const NonnegativeScaling& w, ScalingOperator op);
Eigen::MatrixXd dense_scaling(const SecondOrderScaling& w, ScalingOperator op);
Eigen::MatrixXd dense_scaling(const PsdScaling& w, ScalingOperator op);

}  // namespace qshape::solver::detail
