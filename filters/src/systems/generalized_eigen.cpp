#include "systems/generalized_eigen.hpp"

#include <algorithm>
#include <vector>

#include <lapack.h>

namespace qshape::filters::detail {

std::optional<GeneralizedEigenvalues> generalized_eigenvalues(Eigen::MatrixXd a,
                                                              Eigen::MatrixXd b) {
  if (a.rows() != a.cols() || b.rows() != a.rows() || b.cols() != a.cols()) return std::nullopt;
  const lapack_int n = static_cast<lapack_int>(a.rows());
  GeneralizedEigenvalues result{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  if (n == 0) return result;
  // dggev gives no guarantee of terminating sensibly on NaN or infinite entries.
  if (!a.allFinite() || !b.allFinite()) return std::nullopt;
  const char no_vectors = 'N';
  const lapack_int unused_ld = 1;  // LDVL, LDVR >= 1 even when no vectors are computed
  double unused_vector = 0.0, work_query = 0.0;
  lapack_int info = 0, lwork = -1;
  // dggev overwrites A and B (hence the copies taken by value).
  const auto call = [&](double* work) {
    LAPACK_dggev(&no_vectors, &no_vectors, &n, a.data(), &n, b.data(), &n, result.alpha_real.data(),
                 result.alpha_imag.data(), result.beta.data(), &unused_vector, &unused_ld,
                 &unused_vector, &unused_ld, work, &lwork, &info);
  };
  call(&work_query);  // workspace query (lwork = -1)
  if (info != 0) return std::nullopt;
  // dggev's documented minimum is 8n; the query may ask for more (blocked QR of B).
  lwork = std::max<lapack_int>(static_cast<lapack_int>(work_query), 8 * n);
  std::vector<double> work(static_cast<std::size_t>(lwork));
  call(work.data());
  if (info != 0) return std::nullopt;
  return result;
}

}  // namespace qshape::filters::detail
