#include "kkt_test_support.hpp"

#include <cmath>

#include <Eigen/LU>

#include <catch2/catch.hpp>

#include "qshape/solver/cone_algebra.hpp"

namespace qshape::solver::testing {

ConeScaling random_scaling(const std::vector<ConeSpec>& cones, std::mt19937& rng) {
  ConeScaling scaling(cones);
  std::uniform_real_distribution<double> uniform(0.2, 2.0);
  for (std::size_t k = 0; k < cones.size(); ++k) {
    const Index n = cones[k].dim;
    switch (cones[k].kind) {
      case ConeKind::nonnegative: {
        NonnegativeScaling w;
        w.w = Vector::NullaryExpr(n, [&] { return uniform(rng); });
        scaling.block(k) = w;
        break;
      }
      case ConeKind::second_order: {
        SecondOrderScaling w;
        w.eta = uniform(rng);
        w.w_bar = Vector(n);
        w.w_bar.tail(n - 1) = 0.5 * random_vector(n - 1, rng);
        w.w_bar(0) = std::sqrt(1.0 + w.w_bar.tail(n - 1).squaredNorm());
        scaling.block(k) = w;
        break;
      }
      case ConeKind::psd: {
        PsdScaling w;
        w.R = Eigen::MatrixXd::Identity(n, n);
        for (Index j = 0; j < n; ++j) w.R.col(j) += 0.3 * random_vector(n, rng);
        w.R_inv = w.R.inverse();
        w.V_inv = w.R_inv.transpose() * w.R_inv;
        scaling.block(k) = w;
        break;
      }
    }
  }
  return scaling;
}

ConeScaling scaling_for_direction(const std::vector<ConeSpec>& cones, PsdDirection direction,
                                  std::mt19937& rng) {
  if (direction == PsdDirection::nesterov_todd) return random_scaling(cones, rng);
  Vector lambda_s, lambda_z;
  return psd_direction_scaling(cones, direction, random_interior(cones, rng),
                               random_interior(cones, rng), lambda_s, lambda_z);
}

Eigen::MatrixXd dense_k0(const ConicProblem& P, const ConeScaling& scaling) {
  const Index n = P.num_variables(), p = P.num_equalities(), m = P.num_cone_rows();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + p + m, n + p + m);
  const Eigen::MatrixXd A(P.A), G(P.G);
  if (p > 0) {
    K.block(n, 0, p, n) = A;
    K.block(0, n, n, p) = A.transpose();
  }
  K.block(n + p, 0, m, n) = G;
  K.block(0, n + p, n, m) = G.transpose();
  for (std::size_t k = 0; k < scaling.num_cones(); ++k) {
    const Index o = scaling.offset(k), size = P.cones[k].size();
    K.block(n + p + o, n + p + o, size, size) = -scaling.dense_block(k, ScalingOperator::H);
  }
  return K;
}

Regularization no_regularization() {
  Regularization reg;
  reg.primal = 0.0;
  reg.dual = 0.0;
  reg.dynamic = false;
  return reg;
}

Vector KktSolve::stacked() const {
  Vector d(dx.size() + dy.size() + dz.size());
  d << dx, dy, dz;
  return d;
}

KktSolve run_backend(KktBackend& backend, const ConicProblem& P, const ConeScaling& scaling,
                     const Regularization& reg, const Vector& r) {
  const Index n = P.num_variables(), p = P.num_equalities(), m = P.num_cone_rows();
  backend.analyze(P);
  REQUIRE(backend.factor(scaling, reg) != FactorStatus::failed);
  KktSolve out;
  backend.solve(r.head(n), r.segment(n, p), r.tail(m), out.dx, out.dy, out.dz);
  return out;
}

}  // namespace qshape::solver::testing
