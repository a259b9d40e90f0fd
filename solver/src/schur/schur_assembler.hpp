#pragma once
// The reduced Schur complement of the KKT system, SDPA/CSDP style:
//     M = G' (W'W)^{-1} G = sum over cones k of G_k' H_k G_k,
// with M_ij = <F_i, V F_j V> on a PSD block (F_j = smat of column j's rows in the block), or
// <F_i, V F_j R> for a two-sided inverse scaling (cone_inverse_scaling.hpp).
// The structure of G is analysed once; assemble() forms M for new scalings each iteration,
// touching only block/constraint pairs that have entries and only the lower triangle.
#include <vector>

#include "block_structure.hpp"
#include "cone_inverse_scaling.hpp"
#include "formula_choice.hpp"
#include "psd_block_kernels.hpp"

namespace qshape::solver::schur {

// Counts of the formulas chosen over all PSD blocks (for logs and tests).
struct FormulaCounts {
  Index full_product = 0;
  Index entry_product = 0;
  Index direct = 0;
};

class SchurAssembler {
 public:
  // Analyses G (m x n, rows stacked by `cones`). Throws std::invalid_argument on a size mismatch
  // or an invalid cost model.
  SchurAssembler(const SparseMatrix& G, std::vector<ConeSpec> cones,
                 const FormulaCostModel& model = {});

  // m := the lower triangle of G'(W'W)^{-1}G (n x n; the strict upper triangle is set to zero).
  // Throws std::invalid_argument when the scalings do not fit the cones.
  // New values of G with the pattern and cones of the construction: the blocks' matrices F_j
  // (which carry the values) and the formula choice (which reads only their patterns, so it
  // comes out the same) are derived again; the workspaces are kept.
  void update_values(const SparseMatrix& G);
  void assemble(const std::vector<ConeInverseScaling>& scalings, Eigen::MatrixXd& m);

  Index num_columns() const { return structure_.num_columns; }
  const std::vector<ConeSpec>& cones() const { return cones_; }
  const BlockStructure& structure() const { return structure_; }
  FormulaCounts formula_counts() const;

 private:
  std::vector<ConeSpec> cones_;
  BlockStructure structure_;
  FormulaCostModel model_;
  PsdWorkspace workspace_;
  Eigen::MatrixXd symmetric_v_;
  Eigen::MatrixXd symmetric_right_;
};

}  // namespace qshape::solver::schur
