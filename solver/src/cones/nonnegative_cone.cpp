// The nonnegative orthant R^n_+: everything is elementwise.
#include <cmath>
#include <limits>

#include "cones/cone.hpp"

namespace qshape::solver::detail {
namespace {

class NonnegativeCone final : public Cone {
 public:
  explicit NonnegativeCone(Index dim) : dim_(dim) {}
  ConeKind kind() const override { return ConeKind::nonnegative; }
  Index size() const override { return dim_; }
  Index degree() const override { return dim_; }

  void unit_element(VectorRef e) const override { e.setOnes(); }
  double margin(ConstVectorRef v) const override { return v.minCoeff(); }

  // W = diag(sqrt(s ./ z)), lambda = W z = sqrt(s .* z).
  bool update_scaling(ConstVectorRef s, ConstVectorRef z, ConeScaling::Block& block,
                      VectorRef lambda_s, VectorRef lambda_z,
                      InverseFactor /*inverse: always cheap here*/) const override {
    if (!(s.minCoeff() > 0.0) || !(z.minCoeff() > 0.0)) return false;
    NonnegativeScaling w;
    w.w = (s.array() / z.array()).sqrt().matrix();
    lambda_s = (s.array() * z.array()).sqrt().matrix();
    if (lambda_z.size() > 0) lambda_z = lambda_s;
    block = std::move(w);
    return true;
  }

  void jordan_product(ConstVectorRef u, ConstVectorRef v, VectorRef out) const override {
    out = u.cwiseProduct(v);
  }
  void jordan_division(ConstVectorRef lambda, ConstVectorRef v, VectorRef out) const override {
    out = v.cwiseQuotient(lambda);
  }
  double max_step(ConstVectorRef v, ConstVectorRef dv) const override {
    double alpha = std::numeric_limits<double>::infinity();
    for (Index i = 0; i < dim_; ++i)
      if (dv(i) < 0.0) alpha = std::min(alpha, -v(i) / dv(i));
    return alpha;
  }

 private:
  Index dim_;
};

}  // namespace

std::unique_ptr<Cone> make_nonnegative_cone(Index dim) {
  return std::make_unique<NonnegativeCone>(dim);
}

void apply_scaling(const NonnegativeScaling& w, ScalingOperator op, ConstVectorRef in,
                   VectorRef out) {
  switch (op) {
    case ScalingOperator::W:
    case ScalingOperator::W_transpose:
      out = w.w.cwiseProduct(in);
      break;
    case ScalingOperator::W_inverse:
    case ScalingOperator::W_inverse_transpose:
      out = in.cwiseQuotient(w.w);
      break;
    case ScalingOperator::H:
      out = w.w.cwiseProduct(w.w).cwiseProduct(in);
      break;
    case ScalingOperator::H_inverse:
      out = in.cwiseQuotient(w.w.cwiseProduct(w.w));
      break;
  }
}

Eigen::MatrixXd dense_scaling(const NonnegativeScaling& w, ScalingOperator op) {
  Vector d(w.w.size());
  apply_scaling(w, op, Vector::Ones(w.w.size()), d);
  return d.asDiagonal();
}

}  // namespace qshape::solver::detail
