#include "structured/diagonal_sum_rows.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "qshape/solver/diagonal_sum_structure.hpp"

namespace qshape::solver::detail {
namespace {

// Row and column of X of every svec entry (the lower triangle, column by column).
struct SvecEntry {
  Index row = 0;
  Index col = 0;
};

std::vector<SvecEntry> svec_entries(Index n) {
  std::vector<SvecEntry> entries;
  entries.reserve(static_cast<std::size_t>(svec_size(n)));
  for (Index j = 0; j < n; ++j)
    for (Index i = j; i < n; ++i) entries.push_back({i, j});
  return entries;
}

// Accumulates one row's functional in basis coordinates and checks its diagonal part.
class RowCollector {
 public:
  explicit RowCollector(Index leading) : leading_(leading) {}

  void reset() {
    diagonal_ = -1;
    diagonal_entries_ = 0;
    tau_ = 0.0;
    tau_spread_ = 0.0;
    other_.clear();
    mixed_ = false;
  }

  // `coefficient` multiplies X_ij (i >= j) in the row's functional.
  void add(Index i, Index j, double coefficient) {
    if (i < leading_) {
      const Index k = i - j;
      if (diagonal_ < 0) {
        diagonal_ = k;
        tau_ = coefficient;
      } else if (k != diagonal_) {
        mixed_ = true;
      }
      tau_spread_ = std::max(tau_spread_, std::abs(coefficient - tau_));
      ++diagonal_entries_;
    } else {
      other_.push_back({j == leading_ ? leading_ : leading_ + 1 + j, coefficient});
    }
  }

  // Empty when the diagonal part is one complete diagonal with one coefficient.
  std::string diagonal_problem() const {
    if (diagonal_ < 0) return {};
    if (mixed_) return "its leading-block entries lie on more than one diagonal";
    if (diagonal_entries_ != leading_ - diagonal_)
      return fmt::format("it holds {} of the {} entries of diagonal {}", diagonal_entries_,
                         leading_ - diagonal_, diagonal_);
    if (tau_spread_ > 1e-10 * std::abs(tau_))
      return fmt::format("its coefficients on diagonal {} differ", diagonal_);
    return {};
  }
  bool has_diagonal() const { return diagonal_ >= 0; }
  Index diagonal() const { return diagonal_; }
  double tau() const { return tau_; }
  const std::vector<std::pair<Index, double>>& border_and_corner() const { return other_; }

 private:
  Index leading_;
  Index diagonal_ = -1;
  Index diagonal_entries_ = 0;
  double tau_ = 0.0;
  double tau_spread_ = 0.0;
  std::vector<std::pair<Index, double>> other_;  // (basis coordinate, coefficient)
  bool mixed_ = false;
};

DiagonalSumAnalysis mismatch(std::string why) {
  return {std::nullopt, std::move(why)};
}

}  // namespace

DiagonalSumAnalysis analyze_diagonal_sum_rows(const ConicProblem& problem) {
  if (problem.cones.empty() || problem.cones[0].kind != ConeKind::psd)
    return mismatch("cones[0] is not a PSD cone");
  const Index n = problem.cones[0].dim;
  const Index svec_n = svec_size(n);
  if (n < 2) return mismatch("cones[0] has order < 2 (no border)");
  if (problem.num_variables() != svec_n)
    return mismatch(
        fmt::format("the variables are not exactly svec(X) ({} variables, svec of "
                    "order {} is {})",
                    problem.num_variables(), n, svec_n));
  const Index L = n - 1;
  const std::vector<SvecEntry> entries = svec_entries(n);

  DiagonalSumRows rows;
  rows.order = n;
  rows.leading = L;
  rows.other_cones.assign(problem.cones.begin() + 1, problem.cones.end());
  rows.column_scale = Vector::Zero(svec_n);

  // G: the PSD block must be -diag(d); the other rows may touch the last row of X only.
  const Index other_rows = problem.num_cone_rows() - svec_n;
  rows.cone_rows = Eigen::MatrixXd::Zero(other_rows, L + 1);
  std::vector<std::pair<Index, double>> pending;  // (G row, coefficient) per column
  for (Index q = 0; q < svec_n; ++q) {
    pending.clear();
    for (SparseMatrix::InnerIterator it(problem.G, q); it; ++it) {
      if (it.value() == 0.0) continue;
      if (it.row() < svec_n) {
        if (it.row() != q || !(it.value() < 0.0))
          return mismatch(
              fmt::format("G row {} of the PSD block is not -d at its own column", it.row()));
        rows.column_scale(q) = -it.value();
      } else {
        pending.emplace_back(it.row() - svec_n, it.value());
      }
    }
    if (!(rows.column_scale(q) > 0.0))
      return mismatch(fmt::format("G has no PSD-block entry in column {}", q));
    if (pending.empty()) continue;
    const SvecEntry e = entries[static_cast<std::size_t>(q)];
    if (e.row != L)
      return mismatch(fmt::format(
          "G row {} (cone rows after the PSD block) touches X({},{}), not the last row of X",
          pending.front().first + svec_n, e.row, e.col));
    const double entry_scale = e.col == L ? 1.0 : M_SQRT2;  // svec value -> X entry
    const Index coordinate = e.col == L ? 0 : 1 + e.col;
    for (const auto& [r, value] : pending)
      rows.cone_rows(r, coordinate) = value * entry_scale / rows.column_scale(q);
  }

  // A: one complete diagonal of the leading block (one coefficient), the corner and the border.
  const Eigen::SparseMatrix<double, Eigen::RowMajor, int> a_rows(problem.A);
  std::vector<Eigen::Triplet<double, int>> triplets;
  RowCollector collector(L);
  for (Index r = 0; r < a_rows.rows(); ++r) {
    collector.reset();
    for (decltype(a_rows)::InnerIterator it(a_rows, r); it; ++it) {
      if (it.value() == 0.0) continue;
      const SvecEntry e = entries[static_cast<std::size_t>(it.col())];
      const double entry_scale = e.row == e.col ? 1.0 : M_SQRT2;
      collector.add(e.row, e.col, it.value() * entry_scale / rows.column_scale(it.col()));
    }
    if (const std::string why = collector.diagonal_problem(); !why.empty())
      return mismatch(fmt::format("equality row {}: {}", r, why));
    if (collector.has_diagonal())
      triplets.emplace_back(static_cast<int>(r), static_cast<int>(collector.diagonal()),
                            collector.tau());
    for (const auto& [coordinate, value] : collector.border_and_corner())
      triplets.emplace_back(static_cast<int>(r), static_cast<int>(coordinate), value);
    if (!collector.has_diagonal() && collector.border_and_corner().empty())
      return mismatch(fmt::format("equality row {} is zero", r));
  }
  rows.equality.resize(a_rows.rows(), rows.basis_size());
  rows.equality.setFromTriplets(triplets.begin(), triplets.end());
  return {std::move(rows), {}};
}

Vector basis_coordinates(const Eigen::MatrixXd& x) {
  const Index L = x.rows() - 1;
  Vector c(2 * L + 1);
  for (Index k = 0; k < L; ++k) c(k) = x.block(k, 0, L - k, L - k).diagonal().sum();
  c(L) = x(L, L);
  c.tail(L) = x.row(L).head(L).transpose();
  return c;
}

Eigen::MatrixXd basis_combination(const Eigen::Ref<const Vector>& coefficients, Index leading) {
  const Index L = leading;
  Eigen::MatrixXd m(L + 1, L + 1);
  for (Index j = 0; j < L; ++j)
    for (Index i = j; i < L; ++i) {
      const double value = i == j ? coefficients(0) : 0.5 * coefficients(i - j);
      m(i, j) = value;
      m(j, i) = value;
    }
  m(L, L) = coefficients(L);
  for (Index j = 0; j < L; ++j) {
    m(L, j) = 0.5 * coefficients(L + 1 + j);
    m(j, L) = m(L, j);
  }
  return m;
}

}  // namespace qshape::solver::detail

namespace qshape::solver {

std::optional<std::string> diagonal_sum_mismatch(const ConicProblem& problem) {
  detail::DiagonalSumAnalysis analysis = detail::analyze_diagonal_sum_rows(problem);
  if (analysis.rows) return std::nullopt;
  return analysis.mismatch;
}

}  // namespace qshape::solver
