#include "schur_assembler.hpp"

#include "row_block_kernels.hpp"

namespace qshape::solver::schur {

SchurAssembler::SchurAssembler(const SparseMatrix& G, std::vector<ConeSpec> cones,
                               const FormulaCostModel& model)
    : cones_(std::move(cones)), model_(model) {
  model_.validate();
  update_values(G);
}

void SchurAssembler::update_values(const SparseMatrix& G) {
  structure_ = analyse_blocks(G, cones_);
  for (PsdBlockPlan& block : structure_.psd) choose_formulas(block, model_);
}

void SchurAssembler::assemble(const std::vector<ConeInverseScaling>& scalings, Eigen::MatrixXd& m) {
  check_inverse_scalings(cones_, scalings);
  const Index n = structure_.num_columns;
  m.setZero(n, n);
  for (const RowBlockPlan& block : structure_.nonnegative)
    accumulate_diagonal_rows(block, scalings[static_cast<std::size_t>(block.cone)].diagonal, m);
  for (const RowBlockPlan& block : structure_.second_order) {
    const ConeInverseScaling& s = scalings[static_cast<std::size_t>(block.cone)];
    accumulate_diagonal_rows(block, s.diagonal, m);
    accumulate_low_rank_rows(block, s.low_rank, s.core, m);
  }
  for (const PsdBlockPlan& block : structure_.psd) {
    if (block.constraints.empty()) continue;
    // The kernels read V from either triangle; symmetrise once so that they agree exactly.
    const ConeInverseScaling& s = scalings[static_cast<std::size_t>(block.cone)];
    symmetric_v_ = 0.5 * (s.congruence + s.congruence.transpose());
    const bool two_sided = s.congruence_right.size() > 0;
    if (two_sided) symmetric_right_ = 0.5 * (s.congruence_right + s.congruence_right.transpose());
    accumulate_psd_block(block, symmetric_v_, two_sided ? &symmetric_right_ : nullptr, workspace_,
                         m);
  }
}

FormulaCounts SchurAssembler::formula_counts() const {
  FormulaCounts counts;
  for (const PsdBlockPlan& block : structure_.psd) {
    for (SchurFormula f : block.formulas) {
      switch (f) {
        case SchurFormula::full_product:
          ++counts.full_product;
          break;
        case SchurFormula::entry_product:
          ++counts.entry_product;
          break;
        case SchurFormula::direct:
          ++counts.direct;
          break;
      }
    }
  }
  return counts;
}

}  // namespace qshape::solver::schur
