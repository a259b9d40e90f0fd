#pragma once
// The product cone K = K_1 x ... x K_q, dispatching each operation block by block.
#include <memory>
#include <vector>

#include "cones/cone.hpp"

namespace qshape::solver::detail {

class ConeSet {
 public:
  // The PSD cones take the search direction `psd_direction`, the others NT.
  explicit ConeSet(const std::vector<ConeSpec>& specs,
                   PsdDirection psd_direction = PsdDirection::nesterov_todd);

  const std::vector<ConeSpec>& specs() const { return specs_; }
  Index num_rows() const { return offsets_.back(); }
  Index degree() const { return degree_; }  // nu = sum of the cone degrees

  void unit_element(VectorRef e) const;
  double margin(ConstVectorRef v) const;  // +inf without cones
  // margin(v) when v is not in int K, +inf when it is: for the checks that only need the value of
  // a violation (end of a solve, DIMACS errors), at the price of a Cholesky factorisation per PSD
  // block instead of an eigenvalue when v is inside (the usual case).
  double margin_if_outside(ConstVectorRef v) const;
  // Moves v into int K, as CVXOPT's starting point: v += (1 + a) e when a = -margin(v) >= 0.
  void shift_to_interior(VectorRef v) const;
  // Whether every cone takes the NT direction (then W z = W^{-T} s in all of them).
  bool nesterov_todd_only() const { return nesterov_todd_only_; }
  // Scaling of all cones and the scaled points lambda_s = W^{-T} s, lambda_z = W z (Cone::
  // update_scaling); false when some (s, z) block is not interior. An empty lambda_z is not
  // formed, and then lambda_s only in the NT cones. `inverse` says whether the PSD blocks form
  // R^{-1} (cone_scaling.hpp).
  bool update_scaling(ConstVectorRef s, ConstVectorRef z, ConeScaling& scaling, VectorRef lambda_s,
                      VectorRef lambda_z, InverseFactor inverse = InverseFactor::formed) const;
  // The same for callers that need the scaling and the NT cones' lambda = W z = W^{-T} s alone:
  // the segments of the PSD blocks of the other directions are left as they are (the engine's
  // unscaled route and the polish read none of them).
  bool update_scaling(ConstVectorRef s, ConstVectorRef z, ConeScaling& scaling, VectorRef lambda,
                      InverseFactor inverse = InverseFactor::formed) const;
  void jordan_product(ConstVectorRef u, ConstVectorRef v, VectorRef out) const;
  void jordan_division(ConstVectorRef lambda, ConstVectorRef v, VectorRef out) const;
  double max_step(ConstVectorRef v, ConstVectorRef dv) const;  // +inf if unbounded
  // min over the cones of Cone::max_step_lower_bound: a verified step, at most ~1e-3 short.
  double max_step_lower_bound(ConstVectorRef v, ConstVectorRef dv) const;
  // The same for v the `side` of the point `scaling` was computed at (Cone::
  // max_step_lower_bound_at): equal results, with the PSD cones' Cholesky factors reused.
  double max_step_lower_bound(ConstVectorRef v, ConstVectorRef dv, const ConeScaling& scaling,
                              ScalingSide side) const;
  // Cone::inverse_combined_term of every cone.
  void inverse_combined_term(ConstVectorRef ds_a, ConstVectorRef dz_a, double sigma_mu,
                             ConstVectorRef lambda_s, ConstVectorRef lambda_z,
                             const ConeScaling& scaling, VectorRef out) const;
  // Cone::combined_term of every cone.
  void combined_term(ConstVectorRef ds_a, ConstVectorRef dz_a, double sigma_mu,
                     ConstVectorRef lambda_s, ConstVectorRef lambda_z, const ConeScaling& scaling,
                     VectorRef out) const;

 private:
  using StepOfCone = double (Cone::*)(ConstVectorRef, ConstVectorRef) const;
  // min over the cones of one of their step functions.
  double smallest_step(ConstVectorRef v, ConstVectorRef dv, StepOfCone step) const;
  using TermOfCone = void (Cone::*)(ConstVectorRef, ConstVectorRef, double, ConstVectorRef,
                                    ConstVectorRef, const ConeScaling::Block&, VectorRef) const;
  // One of the combined-term functions of every cone, block by block.
  void each_cone_term(TermOfCone term, ConstVectorRef ds_a, ConstVectorRef dz_a, double sigma_mu,
                      ConstVectorRef lambda_s, ConstVectorRef lambda_z, const ConeScaling& scaling,
                      VectorRef out) const;

  std::vector<ConeSpec> specs_;
  std::vector<std::unique_ptr<Cone>> cones_;
  std::vector<Index> offsets_;
  Index degree_ = 0;
  PsdDirection psd_direction_;
  bool nesterov_todd_only_ = true;
};

}  // namespace qshape::solver::detail
