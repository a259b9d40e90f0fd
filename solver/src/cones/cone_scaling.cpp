#include "qshape/solver/cone_scaling.hpp"

#include <stdexcept>
#include <string>

#include "cones/cone.hpp"

namespace qshape::solver {
namespace {

ConeScaling::Block identity_block(const ConeSpec& spec) {
  switch (spec.kind) {
    case ConeKind::nonnegative:
      return NonnegativeScaling{Vector::Ones(spec.dim)};
    case ConeKind::second_order: {
      SecondOrderScaling w;
      w.eta = 1.0;
      w.w_bar = Vector::Zero(spec.dim);
      w.w_bar(0) = 1.0;
      return w;
    }
    case ConeKind::psd: {
      // Not computed at a point: no Cholesky factors (Ls, Lz) to keep.
      const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(spec.dim, spec.dim);
      PsdScaling w;
      w.R = I;
      w.R_inv = I;
      w.V = I;
      w.V_inv = I;
      return w;
    }
  }
  return NonnegativeScaling{};
}

template <class T>
const T& typed(const ConeScaling::Block& block, std::size_t k, const char* kind) {
  const T* p = std::get_if<T>(&block);
  if (p == nullptr)
    throw std::logic_error("ConeScaling: cone " + std::to_string(k) + " is not " + kind);
  return *p;
}

}  // namespace

ConeScaling::ConeScaling(const std::vector<ConeSpec>& cones)
    : cones_(cones), offsets_(cone_offsets(cones)) {
  blocks_.reserve(cones.size());
  for (const ConeSpec& spec : cones) blocks_.push_back(identity_block(spec));
}

const NonnegativeScaling& ConeScaling::nonnegative(std::size_t k) const {
  return typed<NonnegativeScaling>(blocks_[k], k, "nonnegative");
}
const SecondOrderScaling& ConeScaling::second_order(std::size_t k) const {
  return typed<SecondOrderScaling>(blocks_[k], k, "second_order");
}
const PsdScaling& ConeScaling::psd(std::size_t k) const {
  return typed<PsdScaling>(blocks_[k], k, "psd");
}

void ConeScaling::apply_block(std::size_t k, ScalingOperator op, const Eigen::Ref<const Vector>& in,
                              Eigen::Ref<Vector> out) const {
  std::visit([&](const auto& w) { detail::apply_scaling(w, op, in, out); }, blocks_[k]);
}

void ConeScaling::apply(ScalingOperator op, const Eigen::Ref<const Vector>& in,
                        Eigen::Ref<Vector> out) const {
  for (std::size_t k = 0; k < cones_.size(); ++k) {
    const Index size = cones_[k].size();
    apply_block(k, op, in.segment(offsets_[k], size), out.segment(offsets_[k], size));
  }
}

Eigen::MatrixXd ConeScaling::dense_block(std::size_t k, ScalingOperator op) const {
  return std::visit([&](const auto& w) { return detail::dense_scaling(w, op); }, blocks_[k]);
}

}  // namespace qshape::solver
