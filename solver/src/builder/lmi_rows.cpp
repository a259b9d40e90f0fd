// ProblemBuilder::add_lmi: F0 + sum_i x_i F_i >= 0 as s = svec(F(x)) = h - G x, that is
// h = svec(F0) and G(:, i) = -svec(F_i) (lower triangle column by column, off-diagonal entries
// of the symmetric part (F + F')/2 times sqrt(2), as svec() of problem.hpp).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

#include "qshape/solver/builder.hpp"

namespace qshape::solver {
namespace {

std::string shape(Index rows, Index cols) {
  return std::to_string(rows) + "x" + std::to_string(cols);
}

// Finite, square of order n (n = -1: any order >= 1), symmetric up to the relative tolerance.
template <typename Matrix>
void check_matrix(const Matrix& F, Index n, double tolerance, const std::string& where) {
  if (F.rows() != F.cols() || F.rows() < 1)
    throw std::invalid_argument(where + ": must be square and non-empty, is " +
                                shape(F.rows(), F.cols()));
  if (n >= 0 && F.rows() != n)
    throw std::invalid_argument(where + ": is " + shape(F.rows(), F.cols()) + " but F0 is " +
                                shape(n, n));
  Eigen::MatrixXd asymmetry;
  double scale = 0.0;
  if constexpr (std::is_same_v<Matrix, SparseMatrix>) {
    for (int k = 0; k < F.outerSize(); ++k)
      for (SparseMatrix::InnerIterator it(F, k); it; ++it) {
        if (!std::isfinite(it.value())) throw std::invalid_argument(where + ": NaN or Inf entry");
        scale = std::max(scale, std::abs(it.value()));
      }
    const SparseMatrix difference = F - SparseMatrix(F.transpose());
    double worst = 0.0;
    for (int k = 0; k < difference.outerSize(); ++k)
      for (SparseMatrix::InnerIterator it(difference, k); it; ++it)
        worst = std::max(worst, std::abs(it.value()));
    if (worst > tolerance * scale)
      throw std::invalid_argument(
          where + ": not symmetric (max |F_ij - F_ji| = " + std::to_string(worst) + ")");
  } else {
    if (!F.allFinite()) throw std::invalid_argument(where + ": NaN or Inf entry");
    scale = F.cwiseAbs().maxCoeff();
    const double worst = (F - F.transpose()).cwiseAbs().maxCoeff();
    if (worst > tolerance * scale)
      throw std::invalid_argument(
          where + ": not symmetric (max |F_ij - F_ji| = " + std::to_string(worst) + ")");
  }
}

// svec of the symmetric part of a sparse matrix, as (index, value) pairs.
std::vector<std::pair<Index, double>> sparse_svec(const SparseMatrix& F) {
  const Index n = F.rows();
  const SparseMatrix symmetric = 0.5 * (F + SparseMatrix(F.transpose()));
  std::vector<std::pair<Index, double>> out;
  for (int j = 0; j < symmetric.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(symmetric, j); it; ++it) {
      const Index i = it.row();
      if (i < j) continue;
      const Index k = j * n - Index{j} * (j - 1) / 2 + (i - j);
      out.emplace_back(k, i == j ? it.value() : M_SQRT2 * it.value());
    }
  return out;
}

std::vector<std::pair<Index, double>> dense_svec(const Eigen::MatrixXd& F) {
  const Vector packed = svec(F);
  std::vector<std::pair<Index, double>> out;
  for (Index k = 0; k < packed.size(); ++k)
    if (packed(k) != 0.0) out.emplace_back(k, packed(k));
  return out;
}

}  // namespace

ConstraintId ProblemBuilder::add_lmi(const Eigen::MatrixXd& F0,
                                     const std::vector<DenseLmiTerm>& terms,
                                     const std::string& name) {
  const std::string who = describe(static_cast<Index>(constraints_.size()), name);
  check_matrix(F0, -1, options_.symmetry_tolerance, who + ": F0");
  const Index n = F0.rows();
  StoredConstraint stored;
  stored.location.kind = ConstraintKind::lmi;
  stored.location.num_rows = svec_size(n);
  stored.location.matrix_order = n;
  stored.rhs = svec(F0);
  for (std::size_t t = 0; t < terms.size(); ++t) {
    const std::string field = who + ": terms[" + std::to_string(t) + "]";
    check_variable(terms[t].variable, field + ".variable");
    check_matrix(terms[t].matrix, n, options_.symmetry_tolerance, field + ".matrix");
    for (const auto& [row, value] : dense_svec(terms[t].matrix))
      stored.entries.emplace_back(row, terms[t].variable.index, -value);
  }
  return add_constraint(name, std::move(stored));
}

ConstraintId ProblemBuilder::add_lmi(const SparseMatrix& F0,
                                     const std::vector<SparseLmiTerm>& terms,
                                     const std::string& name) {
  const std::string who = describe(static_cast<Index>(constraints_.size()), name);
  check_matrix(F0, -1, options_.symmetry_tolerance, who + ": F0");
  const Index n = F0.rows();
  StoredConstraint stored;
  stored.location.kind = ConstraintKind::lmi;
  stored.location.num_rows = svec_size(n);
  stored.location.matrix_order = n;
  stored.rhs = Vector::Zero(svec_size(n));
  for (const auto& [row, value] : sparse_svec(F0)) stored.rhs(row) = value;
  for (std::size_t t = 0; t < terms.size(); ++t) {
    const std::string field = who + ": terms[" + std::to_string(t) + "]";
    check_variable(terms[t].variable, field + ".variable");
    check_matrix(terms[t].matrix, n, options_.symmetry_tolerance, field + ".matrix");
    for (const auto& [row, value] : sparse_svec(terms[t].matrix))
      stored.entries.emplace_back(row, terms[t].variable.index, -value);
  }
  return add_constraint(name, std::move(stored));
}

}  // namespace qshape::solver
