#include "cone_inverse_scaling.hpp"

#include <stdexcept>
#include <string>

#include "cones/cone.hpp"
#include "cones/symmetric_congruence.hpp"

namespace qshape::solver::schur {
namespace {

std::string field(std::size_t k, const char* name) {
  return "scalings[" + std::to_string(k) + "]." + name;
}

void require_size(bool ok, std::size_t k, const char* name, const std::string& expected) {
  if (!ok) throw std::invalid_argument(field(k, name) + ": expected " + expected);
}

}  // namespace

void inverse_scalings_from(const ConeScaling& scaling, std::vector<ConeInverseScaling>& out) {
  out.resize(scaling.num_cones());
  for (std::size_t k = 0; k < scaling.num_cones(); ++k) {
    ConeInverseScaling& s = out[k];
    switch (scaling.cones()[k].kind) {
      case ConeKind::nonnegative:
        s.diagonal = scaling.nonnegative(k).w.array().square().inverse().matrix();
        break;
      case ConeKind::second_order: {
        const SecondOrderScaling& w = scaling.second_order(k);
        const double inv_eta2 = 1.0 / (w.eta * w.eta);
        s.diagonal.setConstant(w.w_bar.size(), inv_eta2);
        s.diagonal(0) = -inv_eta2;
        s.low_rank = w.w_bar;
        s.low_rank.bottomRows(w.w_bar.size() - 1) *= -1.0;
        s.core.setConstant(1, 1, 2.0 * inv_eta2);
        break;
      }
      case ConeKind::psd: {
        const PsdScaling& w = scaling.psd(k);
        if (w.direction == PsdDirection::hkm_dual) {
          s.congruence = w.Z;
          s.congruence_right = w.V_inv;
        } else {
          s.congruence = detail::inverse_gram_of_scaling(w);
          s.congruence_right.resize(0, 0);
        }
        break;
      }
    }
  }
}

void check_inverse_scalings(const std::vector<ConeSpec>& cones,
                            const std::vector<ConeInverseScaling>& scalings) {
  if (scalings.size() != cones.size())
    throw std::invalid_argument("scalings: has " + std::to_string(scalings.size()) +
                                " entries but there are " + std::to_string(cones.size()) +
                                " cones");
  for (std::size_t k = 0; k < cones.size(); ++k) {
    const Index n = cones[k].dim;
    const ConeInverseScaling& s = scalings[k];
    const std::string dim = std::to_string(n);
    switch (cones[k].kind) {
      case ConeKind::nonnegative:
        require_size(s.diagonal.size() == n, k, "diagonal", "length " + dim);
        break;
      case ConeKind::second_order:
        require_size(s.diagonal.size() == n, k, "diagonal", "length " + dim);
        require_size(s.low_rank.size() == 0 || s.low_rank.rows() == n, k, "low_rank",
                     dim + " rows");
        require_size(s.core.rows() == s.low_rank.cols() && s.core.cols() == s.low_rank.cols(), k,
                     "core", "a square matrix of the order of low_rank's column count");
        break;
      case ConeKind::psd:
        require_size(s.congruence.rows() == n && s.congruence.cols() == n, k, "congruence",
                     dim + " x " + dim);
        require_size(s.congruence_right.size() == 0 ||
                         (s.congruence_right.rows() == n && s.congruence_right.cols() == n),
                     k, "congruence_right", "empty or " + dim + " x " + dim);
        break;
    }
  }
}

void apply_inverse_scaling(const std::vector<ConeSpec>& cones,
                           const std::vector<ConeInverseScaling>& scalings,
                           const Eigen::Ref<const Vector>& in, Eigen::Ref<Vector> out) {
  Index offset = 0;
  for (std::size_t k = 0; k < cones.size(); ++k) {
    const Index size = cones[k].size();
    const auto x = in.segment(offset, size);
    auto y = out.segment(offset, size);
    const ConeInverseScaling& s = scalings[k];
    switch (cones[k].kind) {
      case ConeKind::nonnegative:
        y = s.diagonal.cwiseProduct(x);
        break;
      case ConeKind::second_order:
        y = s.diagonal.cwiseProduct(x);
        if (s.low_rank.cols() > 0)
          y.noalias() += s.low_rank * (s.core * (s.low_rank.transpose() * x));
        break;
      case ConeKind::psd: {
        const Eigen::MatrixXd& v = s.congruence;
        const Eigen::MatrixXd f = smat(x, cones[k].dim);
        if (s.congruence_right.size() == 0) {
          const Eigen::MatrixXd vfv = v * f * v;
          y = svec(vfv);
        } else {
          y = svec(detail::symmetric_two_sided_product(v, f, s.congruence_right));
        }
        break;
      }
    }
    offset += size;
  }
}

}  // namespace qshape::solver::schur
