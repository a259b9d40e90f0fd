#include "engine/equilibration.hpp"

#include <algorithm>
#include <cmath>

namespace qshape::solver::detail {
namespace {

double clamp_norm(double norm, const Options& options) {
  if (norm == 0.0) return 1.0;
  return std::clamp(norm, options.equilibration_min_scale, options.equilibration_max_scale);
}

// Row factors of one cone block stay equal: the block's largest row norm decides.
void pool_cone_blocks(const std::vector<ConeSpec>& cones, Vector& row_norms) {
  const std::vector<Index> offsets = cone_offsets(cones);
  for (std::size_t k = 0; k < cones.size(); ++k) {
    if (cones[k].kind == ConeKind::nonnegative) continue;
    auto block = row_norms.segment(offsets[k], cones[k].size());
    block.setConstant(block.maxCoeff());
  }
}

void column_inf_norms(const SparseMatrix& M, Vector& norms) {
  for (int j = 0; j < M.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(M, j); it; ++it)
      norms(j) = std::max(norms(j), std::abs(it.value()));
}

void row_inf_norms(const SparseMatrix& M, Vector& norms) {
  norms.setZero();
  for (int j = 0; j < M.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(M, j); it; ++it)
      norms(it.row()) = std::max(norms(it.row()), std::abs(it.value()));
}

void scale(SparseMatrix& M, const Vector& rows, const Vector& cols) {
  for (int j = 0; j < M.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(M, j); it; ++it) it.valueRef() *= rows(it.row()) * cols(j);
}

}  // namespace

Equilibration Equilibration::identity(const ConicProblem& problem) {
  Equilibration e;
  e.D = Vector::Ones(problem.num_variables());
  e.Ea = Vector::Ones(problem.num_equalities());
  e.Eg = Vector::Ones(problem.num_cone_rows());
  return e;
}

void Equilibration::unscale_primal(const Vector& x_scaled, const Vector& s_scaled, Vector& x,
                                   Vector& s) const {
  x = D.cwiseProduct(x_scaled) / rhs_scale;
  s = s_scaled.cwiseQuotient(Eg) / rhs_scale;
}

void Equilibration::unscale_dual(const Vector& y_scaled, const Vector& z_scaled, Vector& y,
                                 Vector& z) const {
  y = Ea.cwiseProduct(y_scaled) / cost_scale;
  z = Eg.cwiseProduct(z_scaled) / cost_scale;
}

Equilibration equilibrate(const ConicProblem& problem, const Options& options) {
  Equilibration e = equilibrate_matrices(problem, options);
  equilibrate_vectors(problem, options, e);
  return e;
}

Equilibration equilibrate_matrices(const ConicProblem& problem, const Options& options) {
  Equilibration e = Equilibration::identity(problem);
  if (!options.equilibrate) return e;
  const Index n = problem.num_variables();
  SparseMatrix A = problem.A, G = problem.G;
  Vector col(n), row_a(A.rows()), row_g(G.rows());
  for (int iteration = 0; iteration < options.equilibration_iterations; ++iteration) {
    col.setZero();
    if (A.rows() > 0) column_inf_norms(A, col);
    if (G.rows() > 0) column_inf_norms(G, col);
    row_inf_norms(A, row_a);
    row_inf_norms(G, row_g);
    pool_cone_blocks(problem.cones, row_g);
    // Ruiz step: divide every row and column by the square root of its infinity norm.
    const Vector d =
        col.unaryExpr([&](double v) { return 1.0 / std::sqrt(clamp_norm(v, options)); });
    const Vector ea =
        row_a.unaryExpr([&](double v) { return 1.0 / std::sqrt(clamp_norm(v, options)); });
    const Vector eg =
        row_g.unaryExpr([&](double v) { return 1.0 / std::sqrt(clamp_norm(v, options)); });
    scale(A, ea, d);
    scale(G, eg, d);
    e.D = e.D.cwiseProduct(d);
    e.Ea = e.Ea.cwiseProduct(ea);
    e.Eg = e.Eg.cwiseProduct(eg);
  }
  const double lo = options.equilibration_min_scale, hi = options.equilibration_max_scale;
  auto clamp_all = [&](Vector& v) { v = v.cwiseMax(lo).cwiseMin(hi); };
  clamp_all(e.D);
  clamp_all(e.Ea);
  clamp_all(e.Eg);
  return e;
}

void equilibrate_vectors(const ConicProblem& problem, const Options& options, Equilibration& e) {
  e.cost_scale = 1.0;
  e.rhs_scale = 1.0;
  if (!options.equilibrate) return;
  const Index n = problem.num_variables();
  // Objective and right-hand side to unit infinity norm (clamped), as Clarabel scales its cost.
  const double c_norm = (e.D.cwiseProduct(problem.c)).lpNorm<Eigen::Infinity>();
  double rhs_norm = 0.0;
  if (problem.b.size() > 0)
    rhs_norm = std::max(rhs_norm, (e.Ea.cwiseProduct(problem.b)).lpNorm<Eigen::Infinity>());
  if (problem.h.size() > 0)
    rhs_norm = std::max(rhs_norm, (e.Eg.cwiseProduct(problem.h)).lpNorm<Eigen::Infinity>());
  e.cost_scale = 1.0 / clamp_norm(n > 0 ? c_norm : 0.0, options);
  e.rhs_scale = 1.0 / clamp_norm(rhs_norm, options);
}

ConicProblem apply_equilibration(const ConicProblem& problem, const Equilibration& e) {
  ConicProblem scaled = problem;
  scale(scaled.A, e.Ea, e.D);
  scale(scaled.G, e.Eg, e.D);
  apply_equilibration_to_vectors(problem, e, scaled);
  return scaled;
}

void apply_equilibration_to_vectors(const ConicProblem& problem, const Equilibration& e,
                                    ConicProblem& scaled) {
  scaled.c = e.cost_scale * e.D.cwiseProduct(problem.c);
  scaled.b = e.rhs_scale * e.Ea.cwiseProduct(problem.b);
  scaled.h = e.rhs_scale * e.Eg.cwiseProduct(problem.h);
  scaled.objective_offset = 0.0;
  scaled.name = problem.name;
}

}  // namespace qshape::solver::detail
