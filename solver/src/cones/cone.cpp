// The defaults of the Cone interface that need the scaling's products (cone.hpp).
#include "cones/cone.hpp"

#include <variant>

namespace qshape::solver::detail {

void Cone::inverse_combined_term(ConstVectorRef ds_a, ConstVectorRef dz_a, double sigma_mu,
                                 ConstVectorRef lambda_s, ConstVectorRef lambda_z,
                                 const ConeScaling::Block& block, VectorRef out) const {
  const Index n = size();
  const auto apply = [&](ScalingOperator op, ConstVectorRef in, VectorRef result) {
    std::visit([&](const auto& w) { apply_scaling(w, op, in, result); }, block);
  };
  Vector ds_scaled(n), dz_scaled(n), correction(n), target(n), e(n);
  apply(ScalingOperator::W_inverse_transpose, ds_a, ds_scaled);
  apply(ScalingOperator::W, dz_a, dz_scaled);
  jordan_product(ds_scaled, dz_scaled, correction);
  jordan_product(lambda_s, lambda_z, target);
  unit_element(e);
  target = -target - correction + sigma_mu * e;
  jordan_division(lambda_s, target, correction);
  apply(ScalingOperator::W_inverse, correction, out);
}

}  // namespace qshape::solver::detail
