// Identities of the Nesterov-Todd scaling and the cone operations, checked for each cone kind
// on random interior points: W W^{-1} = I, W z = W^{-T} s = lambda, H z = s, the dense blocks
// against the products, Jordan division inverting the product, and the step to the boundary
// landing on the boundary (independent eigenvalue check).
#include <cmath>
#include <limits>
#include <random>

#include <catch2/catch.hpp>

#include "qshape/solver/cone_algebra.hpp"
#include "solver_test_support.hpp"

using namespace qshape::solver;
using namespace qshape::solver::testing;

namespace {

const std::vector<ScalingOperator> kOperators = {
    ScalingOperator::W,           ScalingOperator::W_inverse,
    ScalingOperator::W_transpose, ScalingOperator::W_inverse_transpose,
    ScalingOperator::H,           ScalingOperator::H_inverse};

}  // namespace

TEST_CASE("NT scaling identities hold for every cone kind", "[cones]") {
  std::mt19937 rng(7);
  const std::vector<ConeSpec> kinds = {{ConeKind::nonnegative, 5},
                                       {ConeKind::second_order, 1},
                                       {ConeKind::second_order, 6},
                                       {ConeKind::psd, 1},
                                       {ConeKind::psd, 4}};
  for (const ConeSpec& cone : kinds) {
    for (int trial = 0; trial < 5; ++trial) {
      const std::vector<ConeSpec> cones{cone};
      const Vector s = random_interior(cone, rng), z = random_interior(cone, rng);
      Vector lambda;
      const ConeScaling W = nt_scaling(cones, s, z, lambda);
      const Index size = cone.size();
      INFO("cone kind " << static_cast<int>(cone.kind) << " dim " << cone.dim);
      auto apply = [&](ScalingOperator op, const Vector& v) {
        Vector out(size);
        W.apply(op, v, out);
        return out;
      };
      const double scale = 1.0 + s.norm() + z.norm();
      // W z = W^{-T} s = lambda and H z = s.
      CHECK((apply(ScalingOperator::W, z) - lambda).norm() < 1e-12 * scale);
      CHECK((apply(ScalingOperator::W_inverse_transpose, s) - lambda).norm() < 1e-12 * scale);
      CHECK((apply(ScalingOperator::H, z) - s).norm() < 1e-11 * scale);
      CHECK((apply(ScalingOperator::H_inverse, s) - z).norm() < 1e-11 * scale);
      // Inverses and transposes, through the dense blocks.
      const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(size, size);
      const Eigen::MatrixXd Wd = W.dense_block(0, ScalingOperator::W);
      const Eigen::MatrixXd Wi = W.dense_block(0, ScalingOperator::W_inverse);
      CHECK((Wd * Wi - I).norm() < 1e-11);
      CHECK((W.dense_block(0, ScalingOperator::W_transpose) - Wd.transpose()).norm() < 1e-11);
      CHECK((W.dense_block(0, ScalingOperator::W_inverse_transpose) - Wi.transpose()).norm() <
            1e-11);
      CHECK((W.dense_block(0, ScalingOperator::H) - Wd.transpose() * Wd).norm() < 1e-10);
      CHECK(
          (W.dense_block(0, ScalingOperator::H_inverse) * W.dense_block(0, ScalingOperator::H) - I)
              .norm() < 1e-10);
      // Every dense block equals the product it stands for.
      const Vector v = random_vector(size, rng);
      for (ScalingOperator op : kOperators)
        CHECK((W.dense_block(0, op) * v - apply(op, v)).norm() < 1e-11 * (1.0 + v.norm()));
      // The lambda of the NT point is interior, and Jordan division inverts the product.
      CHECK(independent_margin(cones, lambda) > 0.0);
      const Vector product = jordan_product(cones, lambda, v);
      CHECK((jordan_division(cones, lambda, product) - v).norm() < 1e-10 * (1.0 + v.norm()));
      // s'z = e'(lambda o lambda).
      CHECK(unit_element(cones).dot(jordan_product(cones, lambda, lambda)) ==
            Approx(s.dot(z)).epsilon(1e-12));
    }
  }
}

TEST_CASE("Documented forms of the SOC and PSD scalings", "[cones]") {
  std::mt19937 rng(11);
  {
    const ConeSpec cone{ConeKind::second_order, 5};
    const Vector s = random_interior(cone, rng), z = random_interior(cone, rng);
    Vector lambda;
    const ConeScaling W = nt_scaling({cone}, s, z, lambda);
    const SecondOrderScaling& q = W.second_order(0);
    Eigen::MatrixXd J = Eigen::MatrixXd::Identity(5, 5);
    J.diagonal().tail(4) *= -1.0;
    CHECK(q.w_bar.dot(J * q.w_bar) == Approx(1.0).epsilon(1e-12));
    const Eigen::MatrixXd H = q.eta * q.eta * (2.0 * q.w_bar * q.w_bar.transpose() - J);
    CHECK((H * z - s).norm() < 1e-11 * s.norm());
    const Vector jw = J * q.w_bar;
    const Eigen::MatrixXd H_inv = (2.0 * jw * jw.transpose() - J) / (q.eta * q.eta);
    CHECK((H_inv * s - z).norm() < 1e-11 * z.norm());
    CHECK_THROWS_AS(W.psd(0), std::logic_error);
  }
  {
    const ConeSpec cone{ConeKind::psd, 4};
    const Vector s = random_interior(cone, rng), z = random_interior(cone, rng);
    Vector lambda;
    const ConeScaling W = nt_scaling({cone}, s, z, lambda);
    const PsdScaling& p = W.psd(0);
    const Eigen::MatrixXd S = smat(s, 4), Z = smat(z, 4);
    const Eigen::MatrixXd RtZR = p.R.transpose() * Z * p.R;
    const Eigen::MatrixXd RiSRit = p.R_inv * S * p.R_inv.transpose();
    CHECK((RtZR - RiSRit).norm() < 1e-10 * S.norm());
    CHECK((RtZR - Eigen::MatrixXd(RtZR.diagonal().asDiagonal())).norm() < 1e-10 * S.norm());
    CHECK((p.R * p.R_inv - Eigen::MatrixXd::Identity(4, 4)).norm() < 1e-12);
    const Eigen::MatrixXd V = p.R * p.R.transpose();
    CHECK((V * Z * V - S).norm() < 1e-10 * S.norm());  // V is the NT scaling point
    // V_inv is formed on demand (only H^{-1} needs it): H^{-1} s = z through the public apply.
    CHECK(p.V_inv.size() == 0);
    Vector z_back(s.size());
    W.apply(ScalingOperator::H_inverse, s, z_back);
    CHECK((z_back - z).norm() < 1e-10 * z.norm());
  }
}

TEST_CASE("Step to the boundary lands exactly on the boundary", "[cones]") {
  std::mt19937 rng(3);
  const std::vector<ConeSpec> kinds = {
      {ConeKind::nonnegative, 6}, {ConeKind::second_order, 5}, {ConeKind::psd, 4}};
  for (const ConeSpec& cone : kinds) {
    const std::vector<ConeSpec> cones{cone};
    for (int trial = 0; trial < 10; ++trial) {
      const Vector v = random_interior(cone, rng);
      const Vector dv = random_vector(cone.size(), rng);
      const double alpha = max_step_to_boundary(cones, v, dv);
      INFO("cone kind " << static_cast<int>(cone.kind) << " trial " << trial);
      if (!std::isfinite(alpha)) {
        // The ray stays inside: check far along it.
        CHECK(independent_margin(cones, v + 1e6 * dv) >= -1e-9 * 1e6 * dv.norm());
        continue;
      }
      const double at = independent_margin(cones, v + alpha * dv);
      CHECK(std::abs(at) < 1e-10 * (1.0 + v.norm() + alpha * dv.norm()));
      CHECK(independent_margin(cones, v + 0.999 * alpha * dv) > 0.0);
      CHECK(independent_margin(cones, v + 1.001 * alpha * dv) < 0.0);
    }
    // A direction inside the cone never reaches the boundary.
    CHECK(std::isinf(
        max_step_to_boundary(cones, random_interior(cone, rng), random_interior(cone, rng))));
  }
}

TEST_CASE("Cone operations reject bad arguments", "[cones]") {
  const std::vector<ConeSpec> cones{{ConeKind::second_order, 3}};
  Vector lambda;
  const Vector inside = (Vector(3) << 2, 1, 0).finished();
  const Vector outside = (Vector(3) << 1, 1, 1).finished();
  CHECK_THROWS_WITH(nt_scaling(cones, outside, inside, lambda), Catch::StartsWith("s:"));
  CHECK_THROWS_WITH(nt_scaling(cones, inside, outside, lambda), Catch::StartsWith("z:"));
  CHECK_THROWS_WITH(nt_scaling(cones, Vector::Ones(2), inside, lambda), Catch::StartsWith("s:"));
  CHECK_THROWS_WITH(max_step_to_boundary(cones, inside, Vector::Ones(4)), Catch::StartsWith("dv:"));
}
