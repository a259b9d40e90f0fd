// The engine's step length: the Lanczos estimate of lambda_min against Eigen's dense
// SelfAdjointEigenSolver (a second route), and the PSD cone's verified step
// (Cone::max_step_lower_bound) against the exact step of max_step and an independent eigenvalue
// check of the point it reaches.
#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include "cones/cone_set.hpp"
#include "dense/lanczos.hpp"
#include "solver_test_support.hpp"

namespace qs = qshape::solver;
namespace qd = qshape::solver::detail;

namespace {

using qs::testing::random_orthogonal;
using qs::testing::random_spectrum;

qd::SymmetricProduct product_with(const Eigen::MatrixXd& a) {
  return [&a](const Eigen::VectorXd& x, Eigen::VectorXd& y) { y.noalias() = a * x; };
}

}  // namespace

TEST_CASE("Lanczos brackets lambda_min as Eigen's dense eigensolver computes it", "[cones]") {
  std::mt19937 rng(17);
  for (const Eigen::Index n : {5, 60, 200}) {
    for (int trial = 0; trial < 4; ++trial) {
      CAPTURE(n, trial);
      // A spread spectrum with one clearly smallest eigenvalue, as step directions have.
      Eigen::MatrixXd a = random_spectrum(n, -1.0, 3.0, rng);
      const Eigen::MatrixXd q = random_orthogonal(n, rng);
      a += -4.0 * q.col(0) * q.col(0).transpose();
      const double exact = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues()(0);
      const qd::LanczosEstimate e =
          qd::lanczos_smallest_eigenvalue(product_with(a), n, 1e-6, static_cast<int>(n));
      REQUIRE(e.converged);
      CHECK(e.steps <= n);
      // Ritz values lie above lambda_min; some eigenvalue, here the smallest, within residual.
      CHECK(e.value >= exact - 1e-12 * a.norm());
      CHECK(e.value - exact <= e.residual + 1e-12 * a.norm());
      CHECK(e.residual <= 1e-6 * std::abs(e.value));
    }
  }
  // An operator of order n is exhausted in n steps: the estimate is then exact.
  const Eigen::MatrixXd small = random_spectrum(4, -2.0, 2.0, rng);
  const qd::LanczosEstimate e = qd::lanczos_smallest_eigenvalue(product_with(small), 4, 0.0, 50);
  CHECK(e.steps <= 4);
  CHECK(e.value == Approx(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(small).eigenvalues()(0))
                       .epsilon(1e-12));
  // A non-finite product gives an unconverged estimate, never a number to trust.
  const qd::LanczosEstimate bad = qd::lanczos_smallest_eigenvalue(
      [](const Eigen::VectorXd& x, Eigen::VectorXd& y) {
        y = x;
        y(0) = std::numeric_limits<double>::quiet_NaN();
      },
      6, 1e-3, 6);
  CHECK_FALSE(bad.converged);
}

TEST_CASE("The PSD cone's verified step is inside the cone and at most 0.3 % short", "[cones]") {
  std::mt19937 rng(29);
  for (const Eigen::Index n : {50, 140}) {
    const std::vector<qs::ConeSpec> cones{{qs::ConeKind::psd, n}};
    const qd::ConeSet set(cones);
    for (const bool diagonal_point : {true, false}) {
      int below_exact = 0;  // steps from the Lanczos route (the exact fallback equals max_step)
      for (int trial = 0; trial < 6; ++trial) {
        CAPTURE(n, diagonal_point, trial);
        // v: the scaled point lambda (diagonal) or a general interior point, spread over 4
        // decades as near the end of a solve; dv: a random symmetric direction.
        Eigen::MatrixXd v;
        if (diagonal_point) {
          Eigen::VectorXd d(n);
          for (Eigen::Index i = 0; i < n; ++i)
            d(i) = std::pow(10.0, -4.0 * static_cast<double>(i) / static_cast<double>(n));
          v = d.asDiagonal();
        } else {
          v = random_spectrum(n, 1e-4, 1.0, rng);
        }
        const Eigen::MatrixXd dv = random_spectrum(n, -1.0, 0.5, rng);
        const qs::Vector sv = qs::svec(v), sdv = qs::svec(dv);
        const double exact = set.max_step(sv, sdv);
        const double verified = set.max_step_lower_bound(sv, sdv);
        REQUIRE(std::isfinite(exact));
        CHECK(verified <= exact * (1.0 + 1e-12));
        CHECK(verified >= exact * (1.0 - 3e-3));
        CHECK(qs::testing::independent_margin(cones, sv + verified * sdv) > 0.0);
        below_exact += verified < exact ? 1 : 0;
      }
      CHECK(below_exact >= 4);
      // A direction into the cone: the ray never leaves it (no negative eigenvalue to find).
      const qs::Vector sv = qs::svec(Eigen::MatrixXd(random_spectrum(n, 0.1, 1.0, rng)));
      const qs::Vector inward = qs::svec(Eigen::MatrixXd(random_spectrum(n, 0.1, 1.0, rng)));
      CHECK(std::isinf(set.max_step_lower_bound(sv, inward)));
    }
  }
}

// The engine's steps from the point its scaling was computed at reuse that scaling's Cholesky
// factors (ConeSet::max_step_lower_bound with a ConeScaling): the same numbers as factoring
// again, bit for bit, for orders on both sides of the Lanczos threshold, and a factor kept for
// another point is not used.
TEST_CASE("Steps with the scaling's kept Cholesky factors equal those without", "[cones]") {
  std::mt19937 rng(31);
  for (const Eigen::Index n : {10, 30, 90}) {
    CAPTURE(n);
    const std::vector<qs::ConeSpec> cones{{qs::ConeKind::psd, n}, {qs::ConeKind::second_order, 4}};
    const qd::ConeSet set(cones);
    const qs::Index rows = set.num_rows(), svec_rows = qs::svec_size(n);
    qs::Vector s(rows), z(rows), ds(rows), dz(rows);
    s.head(svec_rows) = qs::svec(Eigen::MatrixXd(random_spectrum(n, 1e-3, 1.0, rng)));
    z.head(svec_rows) = qs::svec(Eigen::MatrixXd(random_spectrum(n, 1e-3, 2.0, rng)));
    ds.head(svec_rows) = qs::svec(Eigen::MatrixXd(random_spectrum(n, -1.0, 0.5, rng)));
    dz.head(svec_rows) = qs::svec(Eigen::MatrixXd(random_spectrum(n, -0.7, 0.5, rng)));
    s.tail(4) << 3.0, 0.5, -1.0, 0.2;
    z.tail(4) << 2.0, -0.3, 0.4, 1.1;
    ds.tail(4) << -1.0, 0.2, 0.3, -0.1;
    dz.tail(4) << 0.5, -2.0, 0.1, 0.4;
    qs::ConeScaling scaling(cones);
    qs::Vector lambda(rows);
    REQUIRE(set.update_scaling(s, z, scaling, lambda));
    REQUIRE(scaling.psd(0).Ls.rows() == n);
    const double step_s = set.max_step_lower_bound(s, ds);
    const double step_z = set.max_step_lower_bound(z, dz);
    CHECK(set.max_step_lower_bound(s, ds, scaling, qd::ScalingSide::s) == step_s);
    CHECK(set.max_step_lower_bound(z, dz, scaling, qd::ScalingSide::z) == step_z);
    CHECK(std::isfinite(step_s));
    CHECK(std::isfinite(step_z));
    // The s-side factor offered for z (a stale factor): rejected, the step is still z's own.
    CHECK(set.max_step_lower_bound(z, dz, scaling, qd::ScalingSide::s) == step_z);
    // And the independent check of the point the step reaches.
    CHECK(qs::testing::independent_margin(cones, s + step_s * ds) > 0.0);
  }
}
