#pragma once
// Problem data of the conic engine, in the standard form
//
//     minimise  c'x   subject to   A x = b,   s = h - G x,   s in K,
//
// with K = K_1 x ... x K_q a product of cones listed in `cones`, stacked in that order in s.
// Cone conventions (shared by every part of the engine, the readers and the writers):
//   - nonnegative(n): s_i >= 0 for the n entries.
//   - second_order(n): s = (t, u) with t >= ||u||_2, n >= 1 entries in total (t first).
//   - psd(n): an n x n symmetric matrix S >= 0, stored as svec(S) of length n(n+1)/2: the lower
//     triangle column by column, off-diagonal entries multiplied by sqrt(2), so that
//     svec(X)'svec(Y) = trace(XY).
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace qshape::solver {

using Index = Eigen::Index;
using Vector = Eigen::VectorXd;
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

enum class ConeKind : std::uint8_t { nonnegative, second_order, psd };

struct ConeSpec {
  ConeKind kind = ConeKind::nonnegative;
  // nonnegative and second_order: number of entries; psd: the matrix order n.
  Index dim = 0;

  // Number of entries this cone occupies in s (n(n+1)/2 for psd).
  Index size() const { return kind == ConeKind::psd ? dim * (dim + 1) / 2 : dim; }
  // Degree of the cone (its barrier parameter): n, 1 and n respectively.
  Index degree() const { return kind == ConeKind::second_order ? 1 : dim; }
};

struct ConicProblem {
  Vector c;                     // n
  SparseMatrix A;               // p x n  (may have zero rows)
  Vector b;                     // p
  SparseMatrix G;               // m x n, m = sum of cone sizes
  Vector h;                     // m
  std::vector<ConeSpec> cones;  // the cones of s, in order
  // Constant added to c'x when objectives are reported (readers use it for offsets).
  double objective_offset = 0.0;
  std::string name;  // for logs and reports

  Index num_variables() const { return c.size(); }
  Index num_equalities() const { return b.size(); }
  Index num_cone_rows() const { return h.size(); }
};

// Throws std::invalid_argument naming the field when a dimension disagrees, a cone is empty or
// a number is not finite.  Every solver entry point calls it before allocating anything.
void validate(const ConicProblem& problem);

// Offset of each cone in s, plus the total as the last element (size cones.size() + 1).
std::vector<Index> cone_offsets(const std::vector<ConeSpec>& cones);

// Helpers to move between symmetric matrices and svec vectors (see the convention above).
Index svec_size(Index n);
// Position of entry (i, j) = (j, i) of an order-n symmetric matrix in its svec (0-based; no range
// check): the lower triangle column by column, so column c starts after n + (n-1) + .. + (n-c+1).
inline Index svec_index(Index n, Index i, Index j) {
  const Index row = i > j ? i : j, col = i > j ? j : i;
  return col * n - col * (col - 1) / 2 + (row - col);
}
Vector svec(const Eigen::MatrixXd& symmetric);
Eigen::MatrixXd smat(const Eigen::Ref<const Vector>& packed, Index n);

}  // namespace qshape::solver
