#include "dense/symmetric_eigen.hpp"

#include <algorithm>
#include <limits>
#include <vector>

#include <lapack.h>

namespace qshape::solver::detail {
namespace {

lapack_int lapack_order(Eigen::Index n) {
  return static_cast<lapack_int>(n);
}

}  // namespace

bool symmetric_eigen_decomposition(const Eigen::MatrixXd& a, Eigen::VectorXd& values,
                                   Eigen::MatrixXd& vectors) {
  const lapack_int n = lapack_order(a.rows());
  values.resize(n);
  vectors = a;  // dsyevd overwrites A with the eigenvectors
  if (n == 0) return true;
  if (!vectors.allFinite()) return false;
  const char jobz = 'V', uplo = 'L';
  lapack_int info = 0, lwork = -1, liwork = -1, iwork_query = 0;
  double work_query = 0.0;
  LAPACK_dsyevd(&jobz, &uplo, &n, vectors.data(), &n, values.data(), &work_query, &lwork,
                &iwork_query, &liwork, &info);
  if (info != 0) return false;
  lwork = std::max<lapack_int>(static_cast<lapack_int>(work_query), 1 + 6 * n + 2 * n * n);
  liwork = std::max<lapack_int>(iwork_query, 3 + 5 * n);
  std::vector<double> work(static_cast<std::size_t>(lwork));
  std::vector<lapack_int> iwork(static_cast<std::size_t>(liwork));
  LAPACK_dsyevd(&jobz, &uplo, &n, vectors.data(), &n, values.data(), work.data(), &lwork,
                iwork.data(), &liwork, &info);
  return info == 0;
}

double smallest_eigenvalue(const Eigen::MatrixXd& a, EigenvalueAccuracy accuracy) {
  const double failed = std::numeric_limits<double>::quiet_NaN();
  const lapack_int n = lapack_order(a.rows());
  if (n == 0) return std::numeric_limits<double>::infinity();
  Eigen::MatrixXd work_matrix = a;  // dsyevr destroys the lower triangle
  if (!work_matrix.allFinite()) return failed;
  const char jobz = 'N', range = 'I', uplo = 'L';
  const lapack_int first = 1, last = 1;
  const double unused_bound = 0.0;
  const double abstol =
      accuracy == EigenvalueAccuracy::relative ? 2.0 * std::numeric_limits<double>::min() : 0.0;
  lapack_int found = 0, info = 0, lwork = -1, liwork = -1, iwork_query = 0, unused_ldz = 1;
  double work_query = 0.0, unused_z = 0.0;
  std::vector<double> eigenvalues(static_cast<std::size_t>(n), failed);  // W(N): also workspace
  lapack_int unused_support[2] = {0, 0};
  LAPACK_dsyevr(&jobz, &range, &uplo, &n, work_matrix.data(), &n, &unused_bound, &unused_bound,
                &first, &last, &abstol, &found, eigenvalues.data(), &unused_z, &unused_ldz,
                unused_support, &work_query, &lwork, &iwork_query, &liwork, &info);
  if (info != 0) return failed;
  lwork = std::max<lapack_int>(static_cast<lapack_int>(work_query), 26 * n);
  liwork = std::max<lapack_int>(iwork_query, 10 * n);
  std::vector<double> work(static_cast<std::size_t>(lwork));
  std::vector<lapack_int> iwork(static_cast<std::size_t>(liwork));
  LAPACK_dsyevr(&jobz, &range, &uplo, &n, work_matrix.data(), &n, &unused_bound, &unused_bound,
                &first, &last, &abstol, &found, eigenvalues.data(), &unused_z, &unused_ldz,
                unused_support, work.data(), &lwork, iwork.data(), &liwork, &info);
  return info == 0 && found == 1 ? eigenvalues[0] : failed;
}

}  // namespace qshape::solver::detail
