// The scaling update without R^{-1} (InverseFactor::omitted, for KKT backends that apply W, W'
// and H only): the same R, V and lambda as the full update, bit for bit, R^{-1} left empty and
// the inverse operators refused instead of applied with an empty matrix. The full update's
// R^{-1} is checked against an LU inverse of R (a second route).
#include <random>
#include <stdexcept>

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include "cones/cone_set.hpp"
#include "qshape/solver/problem.hpp"
#include "solver_test_support.hpp"

namespace qs = qshape::solver;
namespace qd = qshape::solver::detail;

namespace {

// svec of a random symmetric positive definite matrix of order n (eigenvalues in [0.05, 3]).
qs::Vector random_psd_svec(qs::Index n, std::mt19937& rng) {
  return qs::svec(qs::testing::random_spectrum(n, 0.05, 3.0, rng));
}

}  // namespace

TEST_CASE("PSD scaling without R^{-1}: same W, inverse operators refused", "[cones]") {
  std::mt19937 rng(23);
  const qs::Index order = 17;
  const std::vector<qs::ConeSpec> cones{{qs::ConeKind::psd, order},
                                        {qs::ConeKind::second_order, 3}};
  const qd::ConeSet set(cones);
  qs::Vector s(set.num_rows()), z(set.num_rows());
  const qs::Index svec_rows = qs::svec_size(order);
  s.head(svec_rows) = random_psd_svec(order, rng);
  z.head(svec_rows) = random_psd_svec(order, rng);
  s.tail(3) << 2.0, 0.3, -0.4;
  z.tail(3) << 1.5, -0.2, 0.6;

  qs::ConeScaling full(cones), lean(cones);
  qs::Vector lambda_full(set.num_rows()), lambda_lean(set.num_rows());
  REQUIRE(set.update_scaling(s, z, full, lambda_full, qs::InverseFactor::formed));
  REQUIRE(set.update_scaling(s, z, lean, lambda_lean, qs::InverseFactor::omitted));

  const qs::PsdScaling& f = full.psd(0);
  const qs::PsdScaling& l = lean.psd(0);
  CHECK(f.R == l.R);
  CHECK(f.V == l.V);
  CHECK(lambda_full == lambda_lean);
  CHECK(l.R_inv.size() == 0);
  const Eigen::MatrixXd lu_inverse = f.R.partialPivLu().inverse();
  CHECK((f.R_inv - lu_inverse).norm() <= 1e-10 * lu_inverse.norm());

  // W and H agree; W^{-1}, W^{-T} and H^{-1} need R^{-1} and are refused.
  const qs::Vector v = qs::Vector::LinSpaced(set.num_rows(), -1.0, 2.0);
  qs::Vector out_full(v.size()), out_lean(v.size());
  for (const qs::ScalingOperator op :
       {qs::ScalingOperator::W, qs::ScalingOperator::W_transpose, qs::ScalingOperator::H}) {
    full.apply(op, v, out_full);
    lean.apply(op, v, out_lean);
    CHECK(out_full == out_lean);
  }
  for (const qs::ScalingOperator op :
       {qs::ScalingOperator::W_inverse, qs::ScalingOperator::W_inverse_transpose,
        qs::ScalingOperator::H_inverse})
    CHECK_THROWS_AS(lean.apply(op, v, out_lean), std::logic_error);
  // The second-order block forms its inverse regardless (it is O(dim)).
  full.apply_block(1, qs::ScalingOperator::W_inverse, v.tail(3), out_full.head(3));
  lean.apply_block(1, qs::ScalingOperator::W_inverse, v.tail(3), out_lean.head(3));
  CHECK(out_full.head(3) == out_lean.head(3));
}
