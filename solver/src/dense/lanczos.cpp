#include "dense/lanczos.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <lapack.h>

namespace qshape::solver::detail {
namespace {

// Entries uniform in (-1/2, 1/2) from a fixed-seed mt19937, whose output sequence the standard
// fixes: the same start vector on every platform, and almost surely not orthogonal to any
// eigenvector (a structured start, such as all ones, can be: Toeplitz-like operators have
// antisymmetric eigenvectors).
Eigen::VectorXd start_vector(Eigen::Index n) {
  std::mt19937 rng(20261217u);
  Eigen::VectorXd q(n);
  for (Eigen::Index i = 0; i < n; ++i)
    q(i) = (static_cast<double>(rng()) + 0.5) / 4294967296.0 - 0.5;
  q.normalize();
  return q;
}

struct RitzPair {
  double value = 0.0;
  double last_component = 0.0;  // of the unit eigenvector
  bool ok = false;
};

// The smallest eigenpair of the k x k leading part of the tridiagonal (diagonal a, subdiagonal
// b) by bisection (dstebz) and inverse iteration (dstein): O(k) each, where a dense eigensolver
// of T would cost O(k^2) to O(k^3) and dominate the Lanczos of small operators. The workspace is
// sized once for the largest k.
class RitzSolver {
 public:
  explicit RitzSolver(Eigen::Index max_order)
      : values_(max_order),
        vector_(max_order),
        work_(5 * max_order),
        block_of_(max_order),
        split_(max_order),
        iwork_(3 * max_order) {}

  RitzPair smallest(const Eigen::VectorXd& a, const Eigen::VectorXd& b, lapack_int k) {
    RitzPair out;
    const char range = 'I', order = 'B';
    const lapack_int first = 1, last = 1, one = 1;
    const double unused_bound = 0.0, abstol = 0.0;  // eps ||T||
    lapack_int found = 0, blocks = 0, failed = 0, info = 0;
    LAPACK_dstebz(&range, &order, &k, &unused_bound, &unused_bound, &first, &last, &abstol,
                  a.data(), b.data(), &found, &blocks, values_.data(), block_of_.data(),
                  split_.data(), work_.data(), iwork_.data(), &info);
    if (info != 0 || found != 1) return out;
    LAPACK_dstein(&k, a.data(), b.data(), &one, values_.data(), block_of_.data(), split_.data(),
                  vector_.data(), &k, work_.data(), iwork_.data(), &failed, &info);
    if (info != 0) return out;
    out.value = values_(0);
    out.last_component = vector_(k - 1);
    out.ok = true;
    return out;
  }

 private:
  Eigen::VectorXd values_, vector_, work_;
  std::vector<lapack_int> block_of_, split_, iwork_;
};

}  // namespace

LanczosEstimate lanczos_smallest_eigenvalue(const SymmetricProduct& apply, Eigen::Index order,
                                            double relative_tolerance, int max_steps) {
  LanczosEstimate out;
  const Eigen::Index steps_cap = std::min<Eigen::Index>(std::max(max_steps, 1), order);
  if (order == 0) return out;
  Eigen::MatrixXd basis(order, steps_cap);
  Eigen::VectorXd alpha(steps_cap), beta(steps_cap), q = start_vector(order), w(order),
                                                     h(steps_cap);
  RitzSolver ritz_solver(steps_cap);
  basis.col(0) = q;
  double scale = 0.0;
  for (Eigen::Index j = 0; j < steps_cap; ++j) {
    apply(q, w);
    if (!w.allFinite()) return out;
    // Two Gram-Schmidt passes against the whole basis: the first yields alpha_j = q_j'A q_j
    // (and removes beta_{j-1} q_{j-1}), the second the rounding the first left.
    const auto done = basis.leftCols(j + 1);
    auto coefficients = h.head(j + 1);
    coefficients.noalias() = done.transpose() * w;
    w.noalias() -= done * coefficients;
    alpha(j) = coefficients(j);
    coefficients.noalias() = done.transpose() * w;
    w.noalias() -= done * coefficients;
    alpha(j) += coefficients(j);
    beta(j) = w.norm();
    scale = std::max(scale, std::abs(alpha(j)) + beta(j));
    const bool invariant = !(beta(j) > 1e-13 * scale);
    const bool last = j + 1 == steps_cap || invariant;
    // Ritz pairs from the fourth step on, every third step (a test is worth ~one product).
    if (last || (j >= 3 && j % 3 == 0)) {
      const RitzPair ritz = ritz_solver.smallest(alpha, beta, static_cast<lapack_int>(j + 1));
      if (!ritz.ok) return out;
      out.value = ritz.value;
      // A y - theta y = beta_j (e_j'y) q_{j+1} for the Ritz pair (theta, y) of T_j.
      out.residual = beta(j) * std::abs(ritz.last_component);
      out.steps = static_cast<int>(j + 1);
      out.converged = invariant || out.residual <= relative_tolerance * std::abs(out.value);
      if (out.converged || last) return out;
    }
    q = w / beta(j);
    basis.col(j + 1) = q;
  }
  return out;
}

}  // namespace qshape::solver::detail
