// The LAPACK eigensolvers of the PSD cone against Eigen's own (a second implementation), and the
// BLAS's thread safety that parallel sweeps rely on, checked by concurrent products.
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <thread>
#include <utility>
#include <vector>

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include "dense/cholesky_inverse.hpp"
#include "dense/householder_qr.hpp"
#include "dense/positive_definite.hpp"
#include "dense/symmetric_eigen.hpp"
#include "qshape/solver/dense_kernels.hpp"
#include "skip.hpp"

namespace qs = qshape::solver;
namespace qd = qshape::solver::detail;

namespace {

// Symmetric with eigenvalues spread over [-scale, scale] and a cluster at the bottom.
Eigen::MatrixXd random_symmetric(Eigen::Index n, unsigned seed, double scale) {
  std::srand(seed);
  const Eigen::MatrixXd q =
      Eigen::HouseholderQR<Eigen::MatrixXd>(Eigen::MatrixXd::Random(n, n)).householderQ();
  Eigen::VectorXd d = scale * Eigen::VectorXd::Random(n);
  if (n > 2) d(1) = d(0) = -1.5 * scale;  // a double smallest eigenvalue
  return q * d.asDiagonal() * q.transpose();
}

}  // namespace

TEST_CASE("LAPACK eigenvalues and vectors equal Eigen's SelfAdjointEigenSolver") {
  for (const Eigen::Index n : {1, 2, 7, 35, 130}) {
    for (const double scale : {1e-6, 1.0, 1e6}) {
      CAPTURE(n, scale);
      const Eigen::MatrixXd a = random_symmetric(n, static_cast<unsigned>(n) + 11U, scale);
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> reference(a);
      const double tolerance = 1e-12 * static_cast<double>(n) * a.norm();
      Eigen::VectorXd values;
      Eigen::MatrixXd vectors;
      REQUIRE(qd::symmetric_eigen_decomposition(a, values, vectors));
      CHECK((values - reference.eigenvalues()).cwiseAbs().maxCoeff() <= tolerance);
      CHECK((a * vectors - vectors * values.asDiagonal()).norm() <= tolerance);
      CHECK((vectors.transpose() * vectors - Eigen::MatrixXd::Identity(n, n)).norm() <=
            1e-12 * static_cast<double>(n));
      for (const auto accuracy :
           {qd::EigenvalueAccuracy::absolute, qd::EigenvalueAccuracy::relative})
        CHECK(std::abs(qd::smallest_eigenvalue(a, accuracy) - reference.eigenvalues()(0)) <=
              tolerance);
    }
  }
}

TEST_CASE("The eigensolvers read the lower triangle and report non-finite input") {
  const Eigen::MatrixXd a = random_symmetric(9, 3U, 1.0);
  Eigen::MatrixXd lower_only = a;
  lower_only.triangularView<Eigen::StrictlyUpper>().setConstant(1e300);
  CHECK(qd::smallest_eigenvalue(lower_only, qd::EigenvalueAccuracy::absolute) ==
        Approx(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues()(0)).epsilon(1e-12));
  Eigen::MatrixXd bad = a;
  bad(4, 2) = std::numeric_limits<double>::quiet_NaN();
  CHECK(std::isnan(qd::smallest_eigenvalue(bad, qd::EigenvalueAccuracy::relative)));
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
  CHECK_FALSE(qd::symmetric_eigen_decomposition(bad, values, vectors));
}

TEST_CASE("BLAS products from concurrent threads equal the single-threaded ones") {
  const qs::BlasInfo info = qs::blas_info();
  INFO(info.name);
  if (!info.concurrent_calls_safe)
    return qshape::testing::skip_check(
        info.name + " is not safe for concurrent calls (sweeps run 1 job)",
        qshape::testing::SkipKind::not_applicable);
  // Orders around OpenBLAS's small-matrix path and its blocked one.
  const std::vector<Eigen::Index> orders{35, 130};
  for (const Eigen::Index n : orders) {
    CAPTURE(n);
    constexpr int kThreads = 4, kRepeats = 300;
    std::vector<Eigen::MatrixXd> a(kThreads), b(kThreads), expected(kThreads);
    for (int t = 0; t < kThreads; ++t) {
      a[t] = random_symmetric(n, 100U + static_cast<unsigned>(t), 1.0);
      b[t] = random_symmetric(n, 200U + static_cast<unsigned>(t), 1.0);
      expected[t] = a[t] * b[t];
    }
    std::vector<int> mismatches(kThreads, 0);
    {
      std::vector<std::jthread> pool;
      for (int t = 0; t < kThreads; ++t)
        pool.emplace_back([&, t] {
          Eigen::MatrixXd c(n, n);
          for (int r = 0; r < kRepeats; ++r) {
            c.noalias() = a[t] * b[t];
            if (c != expected[t]) ++mismatches[t];
          }
        });
    }
    for (int t = 0; t < kThreads; ++t) CHECK(mismatches[t] == 0);
  }
}

// dpotrf's yes/no against the sign of the smallest eigenvalue from Eigen's own eigensolver, for
// matrices shifted to lambda_min = +-margin, and the inputs it must refuse.
TEST_CASE("is_positive_definite agrees with the sign of lambda_min", "[dense]") {
  for (const Eigen::Index n : {1, 7, 34, 130}) {
    const Eigen::MatrixXd a = random_symmetric(n, 300U + static_cast<unsigned>(n), 2.0);
    const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues()(0);
    for (const double margin : {1e-6, 1e-2, 1.0}) {
      CAPTURE(n, margin);
      Eigen::MatrixXd inside = a;
      inside.diagonal().array() += margin - smallest;
      Eigen::MatrixXd outside = a;
      outside.diagonal().array() -= margin + smallest;
      CHECK(qd::is_positive_definite(inside));
      CHECK_FALSE(qd::is_positive_definite(outside));
    }
  }
  Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(5, 5);
  CHECK(qd::is_positive_definite(identity));
  CHECK(qd::is_positive_definite(Eigen::MatrixXd(0, 0)));
  identity(3, 1) = std::numeric_limits<double>::quiet_NaN();  // lower triangle: read
  CHECK_FALSE(qd::is_positive_definite(identity));
  identity(3, 1) = 0.0;
  identity(1, 3) = std::numeric_limits<double>::quiet_NaN();  // upper triangle: not read
  CHECK(qd::is_positive_definite(identity));
  CHECK_FALSE(qd::is_positive_definite(Eigen::MatrixXd::Identity(3, 4)));
}

TEST_CASE("cholesky_inverse: L^-1 and A^-1 against Eigen's LU inverses", "[dense]") {
  for (const Eigen::Index n : {1, 7, 90}) {
    const Eigen::MatrixXd b = Eigen::MatrixXd::Random(n, n);
    const Eigen::MatrixXd a = b * b.transpose() + Eigen::MatrixXd::Identity(n, n);
    const Eigen::MatrixXd l = a.llt().matrixL();
    Eigen::MatrixXd l_inv, a_inv;
    REQUIRE(qd::cholesky_inverse(l, l_inv, a_inv));
    const Eigen::MatrixXd l_ref = l.inverse(), a_ref = a.inverse();
    CHECK((l_inv - l_ref).norm() <= 1e-12 * l_ref.norm());
    CHECK((a_inv - a_ref).norm() <= 1e-11 * a_ref.norm());
    CHECK(l_inv.triangularView<Eigen::StrictlyUpper>().toDenseMatrix().isZero(0.0));
  }
  Eigen::MatrixXd singular = Eigen::MatrixXd::Identity(3, 3), l_inv, a_inv;
  singular(1, 1) = 0.0;
  CHECK_FALSE(qd::cholesky_inverse(singular, l_inv, a_inv));
}

// Q R reproduces A, Q is orthogonal and R upper triangular; R' R = A' A (the Gram matrix, an
// independent route to R up to the signs of its rows).
TEST_CASE("HouseholderQr: Q R = A by LAPACK's dgeqrf", "[dense]") {
  for (const auto& [rows, cols] : std::initializer_list<std::pair<Eigen::Index, Eigen::Index>>{
           {1, 1}, {9, 4}, {774, 130}, {5, 5}, {3, 6}}) {
    CAPTURE(rows, cols);
    const Eigen::MatrixXd a = Eigen::MatrixXd::Random(rows, cols);
    qd::HouseholderQr qr;
    REQUIRE(qr.compute(a));
    const Eigen::Index k = std::min(rows, cols);
    const Eigen::MatrixXd r = qr.r();
    REQUIRE(r.rows() == k);
    CHECK(r.triangularView<Eigen::StrictlyLower>().toDenseMatrix().isZero(0.0));
    Eigen::MatrixXd padded = Eigen::MatrixXd::Zero(rows, cols);
    padded.topRows(k) = r;
    const Eigen::MatrixXd q = qr.householder_q() * Eigen::MatrixXd::Identity(rows, rows);
    CHECK((q * padded - a).norm() <= 1e-13 * (1.0 + a.norm()));
    CHECK((q.transpose() * q - Eigen::MatrixXd::Identity(rows, rows)).norm() <= 1e-13 * rows);
    if (rows >= cols)
      CHECK((r.transpose() * r - a.transpose() * a).norm() <= 1e-12 * (1.0 + a.squaredNorm()));
  }
  qd::HouseholderQr empty;
  CHECK(empty.compute(Eigen::MatrixXd(0, 3)));
  CHECK(empty.r().rows() == 0);
}
