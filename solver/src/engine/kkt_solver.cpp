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

void KktSolver::residual(const KktVector& r, const KktVector& d, KktVector& e) const {
  e.x = r.x - (problem_.A.transpose() * d.y + problem_.G.transpose() * d.z);
  e.y = r.y - problem_.A * d.x;
  // The leading cones inside the backend's exact rows (a block only partly inside is checked).
  const Index exact = backend_.rows_satisfied_by_construction();
  Index skipped = 0;
  Vector Hz = Vector::Zero(d.z.size());
  for (std::size_t k = 0; k < scaling_->num_cones(); ++k) {
    const Index first = scaling_->offset(k), size = scaling_->cones()[k].size();
    if (first == skipped && first + size <= exact) {
      skipped = first + size;
      continue;
    }
    scaling_->apply_block(k, ScalingOperator::H, d.z.segment(first, size), Hz.segment(first, size));
  }
  e.z = r.z - (problem_.G * d.x - Hz);
  e.z.head(skipped).setZero();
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

}  // namespace qshape::solver::detail
