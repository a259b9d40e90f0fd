#include "dense/lanczos.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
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

// The smallest eigenpair of the k x k tridiagonal T (diagonal a, subdiagonal b) by bisection
// (dstebz) and inverse iteration (dstein): O(k) each, where a dense eigensolver of T would cost
// O(k^2) to O(k^3) and dominate the small operators' Lanczos.
RitzPair smallest_ritz_pair(const Eigen::VectorXd& a, const Eigen::VectorXd& b, lapack_int k) {
  RitzPair out;
  const char range = 'I', order = 'B';
  const lapack_int first = 1, last = 1;
  const double unused_bound = 0.0, abstol = 0.0;  // eps ||T||
  lapack_int found = 0, blocks = 0, info = 0;
  Eigen::VectorXd values(k), work(5 * k);
  std::vector<lapack_int> block_of(k), split(k), iwork(3 * k);
  Eigen::VectorXd sub(std::max<lapack_int>(k, 1));
  sub.head(k - 1) = b.head(k - 1);
  LAPACK_dstebz(&range, &order, &k, &unused_bound, &unused_bound, &first, &last, &abstol, a.data(),
                sub.data(), &found, &blocks, values.data(), block_of.data(), split.data(),
                work.data(), iwork.data(), &info);
  if (info != 0 || found != 1) return out;
  Eigen::VectorXd vector(k);
  lapack_int failed = 0;
  const lapack_int one = 1;
  LAPACK_dstein(&k, a.data(), sub.data(), &one, values.data(), block_of.data(), split.data(),
                vector.data(), &k, work.data(), iwork.data(), &failed, &info);
  if (info != 0) return out;
  out.value = values(0);
  out.last_component = vector(k - 1);
  out.ok = true;
  return out;
}

}  // namespace

LanczosEstimate lanczos_smallest_eigenvalue(const SymmetricProduct& apply, Eigen::Index order,
                                            double relative_tolerance, int max_steps) {
  LanczosEstimate out;
  const Eigen::Index steps_cap = std::min<Eigen::Index>(std::max(max_steps, 1), order);
  if (order == 0) return out;
  Eigen::MatrixXd basis(order, steps_cap);
  Eigen::VectorXd alpha(steps_cap), beta(steps_cap), q = start_vector(order), w(order), h;
  basis.col(0) = q;
  double scale = 0.0;
  for (Eigen::Index j = 0; j < steps_cap; ++j) {
    apply(q, w);
    if (!w.allFinite()) return out;
    // Two Gram-Schmidt passes against the whole basis: the first yields alpha_j = q_j'A q_j
    // (and removes beta_{j-1} q_{j-1}), the second the rounding the first left.
    const auto done = basis.leftCols(j + 1);
    h.noalias() = done.transpose() * w;
    w.noalias() -= done * h;
    alpha(j) = h(j);
    h.noalias() = done.transpose() * w;
    w.noalias() -= done * h;
    alpha(j) += h(j);
    beta(j) = w.norm();
    scale = std::max(scale, std::abs(alpha(j)) + beta(j));
    const bool invariant = !(beta(j) > 1e-13 * scale);
    const bool last = j + 1 == steps_cap || invariant;
    // Ritz pairs from the fourth step on, every third step (a test is worth ~one product).
    if (last || (j >= 3 && j % 3 == 0)) {
      const RitzPair ritz = smallest_ritz_pair(alpha, beta, static_cast<lapack_int>(j + 1));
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
