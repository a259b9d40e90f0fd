#include "psd_block_kernels.hpp"

namespace qshape::solver::schur {
namespace {

void add_lower(Eigen::MatrixXd& m, Index i, Index j, double value) {
  if (i >= j)
    m(i, j) += value;
  else
    m(j, i) += value;
}

// w.v_times_f(:, s) = (V F)(:, support[s]) and w.v_rows = R(support, :). Column b of V F is
// sum_a V(:, a) F(a, b); every stored entry (a, b) also stands for its mirror (b, a).
void form_v_times_f(const SparseSymmetric& f, const Eigen::MatrixXd& v,
                    const Eigen::MatrixXd& right, PsdWorkspace& w) {
  const Index n = v.rows();
  const Index r = static_cast<Index>(f.support.size());
  if (static_cast<Index>(w.position.size()) != n)
    w.position.assign(static_cast<std::size_t>(n), -1);
  for (Index s = 0; s < r; ++s)
    w.position[static_cast<std::size_t>(f.support[s])] = static_cast<int>(s);
  w.v_times_f.setZero(n, r);
  for (std::size_t e = 0; e < f.value.size(); ++e) {
    const int a = f.row[e];
    const int b = f.col[e];
    w.v_times_f.col(w.position[static_cast<std::size_t>(b)]) += f.value[e] * v.col(a);
    if (a != b) w.v_times_f.col(w.position[static_cast<std::size_t>(a)]) += f.value[e] * v.col(b);
  }
  w.v_rows.resize(r, n);
  for (Index s = 0; s < r; ++s) w.v_rows.row(s) = right.row(f.support[static_cast<std::size_t>(s)]);
  for (int s : f.support) w.position[static_cast<std::size_t>(s)] = -1;
}

// F1: V F_i R = (V F_i)(:, S) R(S, :) as one dense product (S = support of F_i), then
// <F_j, V F_i R> = sum over F_j's entries of trace_weight * (V F_i R)(c, d), read symmetrised
// when R != V (F_j is symmetric, so only the symmetric part of V F_i R counts).
void row_full_product(const PsdBlockPlan& block, std::size_t p, const Eigen::MatrixXd& v,
                      const Eigen::MatrixXd* right, PsdWorkspace& w, Eigen::MatrixXd& m) {
  form_v_times_f(block.matrices[p], v, right ? *right : v, w);
  w.full.noalias() = w.v_times_f * w.v_rows;
  const Index i = block.constraints[p];
  for (std::size_t q = p; q < block.constraints.size(); ++q) {
    const SparseSymmetric& fj = block.matrices[q];
    double sum = 0.0;
    if (right == nullptr) {
      for (std::size_t e = 0; e < fj.value.size(); ++e)
        sum += fj.trace_weight[e] * w.full(fj.row[e], fj.col[e]);
    } else {
      for (std::size_t e = 0; e < fj.value.size(); ++e)
        sum += fj.trace_weight[e] * 0.5 *
               (w.full(fj.row[e], fj.col[e]) + w.full(fj.col[e], fj.row[e]));
    }
    add_lower(m, i, block.constraints[q], sum);
  }
}

// F2: (V F_i R)(c, d) = (V F_i)(c, S) . R(S, d), evaluated only where F_j has an entry (and at
// the mirror entry (d, c) when R != V).
void row_entry_product(const PsdBlockPlan& block, std::size_t p, const Eigen::MatrixXd& v,
                       const Eigen::MatrixXd* right, PsdWorkspace& w, Eigen::MatrixXd& m) {
  form_v_times_f(block.matrices[p], v, right ? *right : v, w);
  w.v_f_rows = w.v_times_f.transpose();
  const Index i = block.constraints[p];
  for (std::size_t q = p; q < block.constraints.size(); ++q) {
    const SparseSymmetric& fj = block.matrices[q];
    double sum = 0.0;
    for (std::size_t e = 0; e < fj.value.size(); ++e) {
      const int c = fj.row[e], d = fj.col[e];
      double entry = w.v_f_rows.col(c).dot(w.v_rows.col(d));
      if (right != nullptr) entry = 0.5 * (entry + w.v_f_rows.col(d).dot(w.v_rows.col(c)));
      sum += fj.trace_weight[e] * entry;
    }
    add_lower(m, i, block.constraints[q], sum);
  }
}

// F3: trace(F_i V F_j R) summed over pairs of stored entries. For F_i(a,b) and F_j(c,d) with
// their mirrors, the four products are V(a,c)R(b,d) + R(a,c)V(b,d) + V(a,d)R(b,c) +
// R(a,d)V(b,c); for R = V that is 2 (V(a,c)V(b,d) + V(a,d)V(b,c)). Half of it is weighted by
// 2, 1 or 1/2 (both, one or neither entry off the diagonal): direct_weight carries sqrt(2) or
// 1/sqrt(2).
void row_direct(const PsdBlockPlan& block, std::size_t p, const Eigen::MatrixXd& v,
                const Eigen::MatrixXd* right, Eigen::MatrixXd& m) {
  const SparseSymmetric& fi = block.matrices[p];
  const Index i = block.constraints[p];
  for (std::size_t q = p; q < block.constraints.size(); ++q) {
    const SparseSymmetric& fj = block.matrices[q];
    double sum = 0.0;
    for (std::size_t k = 0; k < fi.value.size(); ++k) {
      const double* va = v.col(fi.row[k]).data();  // V symmetric: V(a, c) = V(c, a)
      const double* vb = v.col(fi.col[k]).data();
      double inner = 0.0;
      if (right == nullptr) {
        for (std::size_t l = 0; l < fj.value.size(); ++l) {
          const int c = fj.row[l];
          const int d = fj.col[l];
          inner += fj.direct_weight[l] * (va[c] * vb[d] + va[d] * vb[c]);
        }
      } else {
        const double* ra = right->col(fi.row[k]).data();
        const double* rb = right->col(fi.col[k]).data();
        for (std::size_t l = 0; l < fj.value.size(); ++l) {
          const int c = fj.row[l];
          const int d = fj.col[l];
          inner += fj.direct_weight[l] * 0.5 *
                   (va[c] * rb[d] + ra[c] * vb[d] + va[d] * rb[c] + ra[d] * vb[c]);
        }
      }
      sum += fi.direct_weight[k] * inner;
    }
    add_lower(m, i, block.constraints[q], sum);
  }
}

}  // namespace

void accumulate_psd_block(const PsdBlockPlan& block, const Eigen::MatrixXd& v,
                          const Eigen::MatrixXd* right, PsdWorkspace& workspace,
                          Eigen::MatrixXd& m) {
  for (std::size_t p = 0; p < block.constraints.size(); ++p) {
    switch (block.formulas[p]) {
      case SchurFormula::full_product:
        row_full_product(block, p, v, right, workspace, m);
        break;
      case SchurFormula::entry_product:
        row_entry_product(block, p, v, right, workspace, m);
        break;
      case SchurFormula::direct:
        row_direct(block, p, v, right, m);
        break;
    }
  }
}

}  // namespace qshape::solver::schur
