// The defaults of the Cone interface that need the scaling's products (cone.hpp).
#include "cones/cone.hpp"

#include <variant>

namespace qshape::solver::detail {

namespace {

// Which form of the z-rows the term is for (cone.hpp): W'(lambda_z \ r) with H applied, or
// W^{-1}(lambda_s \ r) with the z-rows multiplied by H^{-1}.
enum class ZRows { with_h, with_h_inverse };

// The term through the scaled vectors, with Mehrotra's target
//   r = -lambda_s o lambda_z - (W^{-T} ds_a) o (W dz_a) + sigma_mu e.
void term_through_scaled_vectors(const Cone& cone, ZRows rows, ConstVectorRef ds_a,
                                 ConstVectorRef dz_a, double sigma_mu, ConstVectorRef lambda_s,
                                 ConstVectorRef lambda_z, const ConeScaling::Block& block,
                                 VectorRef out) {
  const Index n = cone.size();
  const auto apply = [&block](ScalingOperator op, ConstVectorRef in, VectorRef result) {
    std::visit([&](const auto& w) { apply_scaling(w, op, in, result); }, block);
  };
  Vector ds_scaled(n), dz_scaled(n), correction(n), target(n), e(n);
  apply(ScalingOperator::W_inverse_transpose, ds_a, ds_scaled);
  apply(ScalingOperator::W, dz_a, dz_scaled);
  cone.jordan_product(ds_scaled, dz_scaled, correction);
  cone.jordan_product(lambda_s, lambda_z, target);
  cone.unit_element(e);
  target = -target - correction + sigma_mu * e;
  const bool inverse = rows == ZRows::with_h_inverse;
  cone.jordan_division(inverse ? lambda_s : lambda_z, target, correction);
  apply(inverse ? ScalingOperator::W_inverse : ScalingOperator::W_transpose, correction, out);
}

}  // namespace

void Cone::inverse_combined_term(ConstVectorRef ds_a, ConstVectorRef dz_a, double sigma_mu,
                                 ConstVectorRef lambda_s, ConstVectorRef lambda_z,
                                 const ConeScaling::Block& block, VectorRef out) const {
  term_through_scaled_vectors(*this, ZRows::with_h_inverse, ds_a, dz_a, sigma_mu, lambda_s,
                              lambda_z, block, out);
}

void Cone::combined_term(ConstVectorRef ds_a, ConstVectorRef dz_a, double sigma_mu,
                         ConstVectorRef lambda_s, ConstVectorRef lambda_z,
                         const ConeScaling::Block& block, VectorRef out) const {
  term_through_scaled_vectors(*this, ZRows::with_h, ds_a, dz_a, sigma_mu, lambda_s, lambda_z, block,
                              out);
}

}  // namespace qshape::solver::detail
