#include "structured/diagonal_sum_blocks_backend.hpp"

#include <stdexcept>

#include "backends/kkt_assembly.hpp"
#include "structured/diagonal_sum_rows.hpp"

namespace qshape::solver {

std::unique_ptr<KktBackend> make_diagonal_sum_blocks_backend(const Options& options) {
  options.validate();
  return std::make_unique<detail::DiagonalSumBlocksBackend>();
}

}  // namespace qshape::solver

namespace qshape::solver::detail {

void DiagonalSumBlocksBackend::analyze(const ConicProblem& scaled_problem) {
  DiagonalSumBlocksAnalysis analysis = analyze_diagonal_sum_blocks(scaled_problem);
  if (!analysis.rows)
    throw std::invalid_argument("diagonal_sum backend: the problem lacks the structure: " +
                                analysis.mismatch);
  std::vector<std::unique_ptr<DiagonalSumGram>> grams;
  const std::vector<DiagonalSumBlock>& blocks = analysis.rows->blocks;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const bool same =
        rows_ && b < rows_->blocks.size() && rows_->blocks[b].order == blocks[b].order;
    if (same)
      grams.push_back(std::move(grams_[b]));
    else
      grams.push_back(std::make_unique<DiagonalSumGram>(blocks[b].leading()));
  }
  grams_ = std::move(grams);
  rows_ = std::move(analysis.rows);
  products_.assign(rows_->blocks.size(), PsdBlockProducts{});
  block_rows_.clear();
  block_rows_transposed_.clear();
  for (const DiagonalSumBlock& block : rows_->blocks) {
    block_rows_.push_back(rows_->rows.middleCols(block.basis_offset, block.basis_size()));
    block_rows_transposed_.push_back(block_rows_.back().transpose());
  }
  cone_offsets_.clear();
  Index offset = 0;
  for (const ConeSpec& cone : rows_->other_cones) {
    cone_offsets_.push_back(offset);
    offset += cone.size();
  }
}

FactorStatus DiagonalSumBlocksBackend::factor(const ConeScaling& scaling,
                                              const Regularization& reg) {
  if (!rows_) throw std::logic_error("diagonal_sum backend: factor() before analyze()");
  for (std::size_t b = 0; b < products_.size(); ++b) {
    products_[b].set(scaling.psd(b));
    if (products_[b].hkm())
      grams_[b]->compute(products_[b].s(), products_[b].v());
    else
      grams_[b]->compute(products_[b].v());
  }
  // Positive definite without regularisation while the rows are independent.
  return factor_exact_then_regularized(reg, used_, [&](double dd, double pivot_threshold) {
    return factor_with(scaling, dd, pivot_threshold);
  });
}

bool DiagonalSumBlocksBackend::factor_with(const ConeScaling& scaling, double dd,
                                           double pivot_threshold) {
  const DiagonalSumBlocksRows& rows = *rows_;
  const Index size = rows.rows.rows();
  // C Gamma C' = sum_b C_b Gamma_b C_b' (C_b: the block's columns of C). The buffers stay from
  // one factorisation to the next: fresh ones of this size are pages the kernel must zero.
  Eigen::MatrixXd& s = schur_matrix_;
  s.setZero(size, size);
  for (std::size_t b = 0; b < rows.blocks.size(); ++b) {
    gamma_c_.noalias() = grams_[b]->matrix() * block_rows_transposed_[b];
    s.noalias() += block_rows_[b] * gamma_c_;
  }
  for (std::size_t k = 0; k < rows.other_cones.size(); ++k) {
    const Eigen::MatrixXd h = scaling.dense_block(rows.blocks.size() + k, ScalingOperator::H);
    const Index o = rows.equality_rows + cone_offsets_[k];
    s.block(o, o, h.rows(), h.rows()) += h;
  }
  s.diagonal().array() += dd;  // dd I on the y rows, H_E + dd I on the E rows
  schur_factor_.compute(s);
  return schur_factor_.info() == Eigen::Success && smallest_pivot(schur_factor_) >= pivot_threshold;
}

void DiagonalSumBlocksBackend::solve(const Vector& rx, const Vector& ry, const Vector& rz,
                                     Vector& dx, Vector& dy, Vector& dz) {
  const DiagonalSumBlocksRows& rows = *rows_;
  const Index psd_rows = rows.psd_rows();
  const Index cone_rows = rows.cone_rows();
  const Vector rx_scaled = rx.cwiseQuotient(rows.column_scale);

  // Right side C coords(H_X rx~ - rz_X) - (ry, rz_E).
  Vector coordinates(rows.basis_size);
  std::vector<Eigen::MatrixXd> rx_matrices(rows.blocks.size());
  for (std::size_t b = 0; b < rows.blocks.size(); ++b) {
    const DiagonalSumBlock& block = rows.blocks[b];
    const Vector rx_b = rx_scaled.segment(block.variable_offset, block.svec_length());
    rx_matrices[b] = smat(rx_b, block.order);
    Eigen::MatrixXd u = -smat(rz.segment(block.variable_offset, block.svec_length()), block.order);
    if (!rx_b.isZero(0.0)) u += products_[b].rx_congruence(rx_b, rx_matrices[b]);
    coordinates.segment(block.basis_offset, block.basis_size()) = basis_coordinates(u);
  }
  Vector rhs = rows.rows * coordinates;
  rhs.head(rows.equality_rows) -= ry;
  if (cone_rows > 0) rhs.tail(cone_rows) -= rz.tail(cone_rows);
  const Vector w = schur_factor_.solve(rhs);
  dy = w.head(rows.equality_rows);

  // dz_b = basis_combination((C'w)_b) - rx~_b; dz_E = w_E; then dx from the blocks' rows.
  const Vector dual = rows.rows.transpose() * w;
  dz.resize(psd_rows + cone_rows);
  for (std::size_t b = 0; b < rows.blocks.size(); ++b) {
    const DiagonalSumBlock& block = rows.blocks[b];
    const Eigen::MatrixXd dz_b =
        basis_combination(dual.segment(block.basis_offset, block.basis_size()), block.leading()) -
        rx_matrices[b];
    dz.segment(block.variable_offset, block.svec_length()) = svec(dz_b);
  }
  if (cone_rows > 0) dz.tail(cone_rows) = w.tail(cone_rows);
  dx = x_of_psd_rows(rz, dz);
}

Vector DiagonalSumBlocksBackend::x_of_psd_rows(const Vector& rz, const Vector& dz) const {
  const DiagonalSumBlocksRows& rows = *rows_;
  Vector dx(rows.psd_rows());
  for (std::size_t b = 0; b < rows.blocks.size(); ++b) {
    const DiagonalSumBlock& block = rows.blocks[b];
    const Index o = block.variable_offset, length = block.svec_length();
    const Eigen::MatrixXd u = -(smat(rz.segment(o, length), block.order) +
                                products_[b].apply(smat(dz.segment(o, length), block.order)));
    dx.segment(o, length) = svec(u).cwiseQuotient(rows.column_scale.segment(o, length));
  }
  return dx;
}

bool DiagonalSumBlocksBackend::x_from_exact_rows(const Vector& rz, const Vector& dz,
                                                 Vector& dx) const {
  const Index psd_rows = rows_->psd_rows();
  if (rz.size() < psd_rows || dz.size() < psd_rows) return false;
  dx = x_of_psd_rows(rz, dz);
  return true;
}

}  // namespace qshape::solver::detail
