#include "engine/kkt_solver.hpp"

#include <cmath>

#include "backends/kkt_assembly.hpp"

namespace qshape::solver::detail {
namespace {

double norm_inf(const KktVector& v) {
  double r = 0.0;
  if (v.x.size() > 0) r = std::max(r, v.x.lpNorm<Eigen::Infinity>());
  if (v.y.size() > 0) r = std::max(r, v.y.lpNorm<Eigen::Infinity>());
  if (v.z.size() > 0) r = std::max(r, v.z.lpNorm<Eigen::Infinity>());
  return r;
}

}  // namespace

KktSolver::KktSolver(const ConicProblem& scaled_problem, KktBackend& backend,
                     const Options& options)
    : problem_(scaled_problem), backend_(backend), options_(options) {}

FactorStatus KktSolver::factor(const ConeScaling& scaling) {
  scaling_ = &scaling;
  return backend_.factor(scaling, regularization_from(options_, scaling));
}

// The leading cones inside the backend's exact rows (a block only partly inside is checked).
Index KktSolver::exact_cone_rows() const {
  const Index exact = backend_.rows_satisfied_by_construction();
  Index skipped = 0;
  for (std::size_t k = 0; k < scaling_->num_cones(); ++k) {
    const Index first = scaling_->offset(k), size = scaling_->cones()[k].size();
    if (first != skipped || first + size > exact) break;
    skipped = first + size;
  }
  return skipped;
}

Vector KktSolver::h_dz_outside_exact_rows(const Vector& dz, Index exact_rows) const {
  Vector Hz = Vector::Zero(dz.size());
  for (std::size_t k = 0; k < scaling_->num_cones(); ++k) {
    const Index first = scaling_->offset(k), size = scaling_->cones()[k].size();
    if (first < exact_rows) continue;
    scaling_->apply_block(k, ScalingOperator::H, dz.segment(first, size), Hz.segment(first, size));
  }
  return Hz;
}

void KktSolver::residual(const KktVector& r, const KktVector& d, KktVector& e) const {
  e.x = r.x - (problem_.A.transpose() * d.y + problem_.G.transpose() * d.z);
  e.y = r.y - problem_.A * d.x;
  const Index skipped = exact_cone_rows();
  e.z = r.z - (problem_.G * d.x - h_dz_outside_exact_rows(d.z, skipped));
  e.z.head(skipped).setZero();
}

void KktSolver::residual(const KktVector& r, const KktVector& d, const PrimalProducts& products,
                         KktVector& e) const {
  e.x = r.x - (problem_.A.transpose() * d.y + problem_.G.transpose() * d.z);
  e.y = r.y - products.a_dx;
  const Index skipped = exact_cone_rows();  // == rows_satisfied_by_construction() here
  const Index rest = r.z.size() - skipped;
  e.z.resize(r.z.size());
  e.z.head(skipped).setZero();
  e.z.tail(rest) =
      r.z.tail(rest) - (products.g_dx_rest - h_dz_outside_exact_rows(d.z, skipped).tail(rest));
}

// Refinement: d <- d + B^{-1}(r - K0 d) while the residual falls by at least stop_ratio and is
// above rel_tol (1 + ||r||); a step that makes it worse is undone.
int KktSolver::solve(const KktVector& r, KktVector& d) {
  backend_.solve(r.x, r.y, r.z, d.x, d.y, d.z);
  const double target = options_.refinement_rel_tol * (1.0 + norm_inf(r));
  KktVector e, correction, candidate;
  residual(r, d, e);
  double residual_norm = norm_inf(e);
  int steps = 0;
  while (steps < options_.refinement_max_steps && residual_norm > target &&
         std::isfinite(residual_norm)) {
    backend_.solve(e.x, e.y, e.z, correction.x, correction.y, correction.z);
    candidate.x = d.x + correction.x;
    candidate.y = d.y + correction.y;
    candidate.z = d.z + correction.z;
    KktVector e_new;
    residual(r, candidate, e_new);
    const double new_residual = norm_inf(e_new);
    ++steps;
    if (!(new_residual < residual_norm)) break;
    const bool enough_progress = new_residual * options_.refinement_stop_ratio <= residual_norm;
    d = std::move(candidate);
    e = std::move(e_new);
    residual_norm = new_residual;
    if (!enough_progress) break;
  }
  last_residual_ = residual_norm / (1.0 + norm_inf(r));
  return steps;
}

// solve() with PrimalProducts in place of d.x: the residual from them, the corrections by
// further solves without x, whose products add up as the solutions do.
int KktSolver::solve_without_x(const KktVector& r, const Vector& c, KktVector& d, double& c_dx) {
  PrimalProducts products;
  const bool exact_rows_are_cones = exact_cone_rows() == backend_.rows_satisfied_by_construction();
  if (!exact_rows_are_cones || !backend_.solve_without_x(r.x, r.y, r.z, c, products, d.y, d.z)) {
    const int steps = solve(r, d);
    c_dx = c.dot(d.x);
    return steps;
  }
  d.x.resize(0);
  const double target = options_.refinement_rel_tol * (1.0 + norm_inf(r));
  KktVector e, correction, candidate;
  PrimalProducts correction_products, candidate_products;
  residual(r, d, products, e);
  double residual_norm = norm_inf(e);
  int steps = 0;
  while (steps < options_.refinement_max_steps && residual_norm > target &&
         std::isfinite(residual_norm)) {
    if (!backend_.solve_without_x(e.x, e.y, e.z, c, correction_products, correction.y,
                                  correction.z))
      break;
    candidate.y = d.y + correction.y;
    candidate.z = d.z + correction.z;
    candidate_products.c_dx = products.c_dx + correction_products.c_dx;
    candidate_products.a_dx = products.a_dx + correction_products.a_dx;
    candidate_products.g_dx_rest = products.g_dx_rest + correction_products.g_dx_rest;
    KktVector e_new;
    residual(r, candidate, candidate_products, e_new);
    const double new_residual = norm_inf(e_new);
    ++steps;
    if (!(new_residual < residual_norm)) break;
    const bool enough_progress = new_residual * options_.refinement_stop_ratio <= residual_norm;
    d.y = std::move(candidate.y);
    d.z = std::move(candidate.z);
    products = candidate_products;
    e = std::move(e_new);
    residual_norm = new_residual;
    if (!enough_progress) break;
  }
  last_residual_ = residual_norm / (1.0 + norm_inf(r));
  c_dx = products.c_dx;
  return steps;
}

}  // namespace qshape::solver::detail
