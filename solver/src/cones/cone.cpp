// The defaults of the Cone interface that need the scaling's products (cone.hpp).
#include "cones/cone.hpp"

#include <functional>
#include <variant>

namespace qshape::solver::detail {

namespace {

// Mehrotra's scaled target r = -lambda_s o lambda_z - (W^{-T} ds_a) o (W dz_a) + sigma_mu e of
// one cone, and the product `apply` with its scaling block.
struct ScaledTarget {
  Vector r;
  std::function<void(ScalingOperator, ConstVectorRef, VectorRef)> apply;
};

ScaledTarget scaled_target(const Cone& cone, ConstVectorRef ds_a, ConstVectorRef dz_a,
                           double sigma_mu, ConstVectorRef lambda_s, ConstVectorRef lambda_z,
                           const ConeScaling::Block& block) {
  const Index n = cone.size();
  ScaledTarget out;
  out.apply = [&block](ScalingOperator op, ConstVectorRef in, VectorRef result) {
    std::visit([&](const auto& w) { apply_scaling(w, op, in, result); }, block);
  };
  Vector ds_scaled(n), dz_scaled(n), correction(n), e(n);
  out.apply(ScalingOperator::W_inverse_transpose, ds_a, ds_scaled);
  out.apply(ScalingOperator::W, dz_a, dz_scaled);
  cone.jordan_product(ds_scaled, dz_scaled, correction);
  out.r.resize(n);
  cone.jordan_product(lambda_s, lambda_z, out.r);
  cone.unit_element(e);
  out.r = -out.r - correction + sigma_mu * e;
  return out;
}

}  // namespace

void Cone::inverse_combined_term(ConstVectorRef ds_a, ConstVectorRef dz_a, double sigma_mu,
                                 ConstVectorRef lambda_s, ConstVectorRef lambda_z,
                                 const ConeScaling::Block& block, VectorRef out) const {
  const ScaledTarget target = scaled_target(*this, ds_a, dz_a, sigma_mu, lambda_s, lambda_z, block);
  Vector quotient(size());
  jordan_division(lambda_s, target.r, quotient);
  target.apply(ScalingOperator::W_inverse, quotient, out);
}

void Cone::combined_term(ConstVectorRef ds_a, ConstVectorRef dz_a, double sigma_mu,
                         ConstVectorRef lambda_s, ConstVectorRef lambda_z,
                         const ConeScaling::Block& block, VectorRef out) const {
  const ScaledTarget target = scaled_target(*this, ds_a, dz_a, sigma_mu, lambda_s, lambda_z, block);
  Vector quotient(size());
  jordan_division(lambda_z, target.r, quotient);
  target.apply(ScalingOperator::W_transpose, quotient, out);
}

}  // namespace qshape::solver::detail
