#include "engine/kkt_solver.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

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

// A solution without its dx: (dy, dz) and the PrimalProducts of dx.
struct ImplicitSolution {
  KktVector d;  // d.x empty
  PrimalProducts products;
};

KktVector operator+(const KktVector& a, const KktVector& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}

ImplicitSolution operator+(const ImplicitSolution& a, const ImplicitSolution& b) {
  ImplicitSolution sum;
  sum.d.y = a.d.y + b.d.y;
  sum.d.z = a.d.z + b.d.z;
  sum.products.c_dx = a.products.c_dx + b.products.c_dx;
  sum.products.a_dx = a.products.a_dx + b.products.a_dx;
  sum.products.g_dx_rest = a.products.g_dx_rest + b.products.g_dx_rest;
  return sum;
}

// Iterative refinement: d <- d + B^{-1}(r - K0 d) while the residual falls by at least
// stop_ratio and is above target; a step that makes it worse is undone. solve_correction(e, c)
// applies B^{-1} (false: it cannot), residual_of(d, e) forms r - K0 d. Returns the steps taken;
// residual_norm is that of the returned d.
template <class Solution, class SolveCorrection, class ResidualOf>
int refine(const Options& options, double target, Solution& d, double& residual_norm,
           SolveCorrection&& solve_correction, ResidualOf&& residual_of) {
  KktVector e;
  residual_of(d, e);
  residual_norm = norm_inf(e);
  int steps = 0;
  while (steps < options.refinement_max_steps && residual_norm > target &&
         std::isfinite(residual_norm)) {
    Solution correction;
    if (!solve_correction(e, correction)) break;
    Solution candidate = d + correction;
    KktVector e_new;
    residual_of(candidate, e_new);
    const double new_residual = norm_inf(e_new);
    ++steps;
    if (!(new_residual < residual_norm)) break;
    const bool enough_progress = new_residual * options.refinement_stop_ratio <= residual_norm;
    d = std::move(candidate);
    e = std::move(e_new);
    residual_norm = new_residual;
    if (!enough_progress) break;
  }
  return steps;
}

}  // namespace

KktSolver::KktSolver(const ConicProblem& scaled_problem, KktBackend& backend,
                     const Options& options, PsdDirection direction)
    : problem_(scaled_problem),
      backend_(backend),
      options_(options),
      inverse_z_rows_(direction == PsdDirection::hkm_dual) {}

FactorStatus KktSolver::factor(const ConeScaling& scaling) {
  scaling_ = &scaling;
  return backend_.factor(scaling, regularization_from(options_, scaling));
}

// A block only partly inside the exact rows is checked.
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

int KktSolver::solve(const KktVector& r, KktVector& d) {
  if (inverse_z_rows_) {
    KktVector inverse_form{r.x, r.y, Vector(r.z.size())};
    scaling_->apply(ScalingOperator::H_inverse, r.z, inverse_form.z);
    return solve_inverse_z_rows(inverse_form, d);
  }
  backend_.solve(r.x, r.y, r.z, d.x, d.y, d.z);
  const double target = options_.refinement_rel_tol * (1.0 + norm_inf(r));
  const bool x_rows_exact = backend_.primal_recovery() == PrimalRecovery::from_exact_rows;
  double residual_norm = 0.0;
  const int steps = refine(
      options_, target, d, residual_norm,
      [&](const KktVector& e, KktVector& c) {
        // As in solve_without_x: a backend that recovers dx from its exact rows (G invertible
        // there) forms dz on them from the x rows, whose residual is then rounding; within
        // target they are left out of the correction, which saves the diagonal-sum blocks
        // backend its products H_b rx~_b (two GEMMs per block). Other backends' x rows are
        // corrected as they are: with them left out too, SDPLIB truss2 on the Schur backend
        // ended almost_optimal.
        if (x_rows_exact && e.x.lpNorm<Eigen::Infinity>() <= target)
          backend_.solve(Vector::Zero(e.x.size()), e.y, e.z, c.x, c.y, c.z);
        else
          backend_.solve(e.x, e.y, e.z, c.x, c.y, c.z);
        return true;
      },
      [&](const KktVector& candidate, KktVector& e) { residual(r, candidate, e); });
  last_residual_ = residual_norm / (1.0 + norm_inf(r));
  return steps;
}

int KktSolver::solve_inverse_z_rows(const KktVector& r, KktVector& d) {
  if (!inverse_z_rows_)
    throw std::logic_error("KktSolver::solve_inverse_z_rows: not the hkm_dual direction");
  auto backend_solve = [&](const KktVector& rhs, KktVector& out) {
    if (!backend_.solve_inverse_z_rows(rhs.x, rhs.y, rhs.z, out.x, out.y, out.z))
      throw std::invalid_argument(
          "options.psd_direction: hkm-dual needs a backend that solves with H^{-1} alone "
          "(KktBackend::solve_inverse_z_rows); the " +
          std::string(backend_.name()) + " backend does not");
  };
  backend_solve(r, d);
  const double target = options_.refinement_rel_tol * (1.0 + norm_inf(r));
  double residual_norm = 0.0;
  const int steps = refine(
      options_, target, d, residual_norm,
      [&](const KktVector& e, KktVector& c) {
        backend_solve(e, c);
        return true;
      },
      [&](const KktVector& candidate, KktVector& e) {
        // The z-rows dz = H^{-1} G dx - qz hold by construction: the x and y rows only.
        e.x = r.x - (problem_.A.transpose() * candidate.y + problem_.G.transpose() * candidate.z);
        e.y = r.y - problem_.A * candidate.x;
        e.z = Vector::Zero(r.z.size());
      });
  last_residual_ = residual_norm / (1.0 + norm_inf(r));
  return steps;
}

// solve() with PrimalProducts in place of d.x: the residuals from them, the corrections by
// further solves without x, whose products add up as the solutions do.
int KktSolver::solve_without_x(const KktVector& r, const Vector& c, KktVector& d, double& c_dx) {
  ImplicitSolution solution;
  if (inverse_z_rows_) {
    const int steps = solve(r, d);
    c_dx = c.dot(d.x);
    return steps;
  }
  const bool exact_rows_are_cones = exact_cone_rows() == backend_.rows_satisfied_by_construction();
  if (!exact_rows_are_cones ||
      !backend_.solve_without_x(r.x, r.y, r.z, c, solution.products, solution.d.y, solution.d.z)) {
    const int steps = solve(r, d);
    c_dx = c.dot(d.x);
    return steps;
  }
  const double target = options_.refinement_rel_tol * (1.0 + norm_inf(r));
  double residual_norm = 0.0;
  const int steps = refine(
      options_, target, solution, residual_norm,
      [&](const KktVector& e, ImplicitSolution& correction) {
        // The x rows' residual of these backends is at rounding level (dz_X is formed from
        // them). Left out of the correction while within target (the inf norm keeps it there),
        // it costs nothing: the diagonal-sum backend's H_X rx~ of a zero rx~ takes no GEMM.
        if (e.x.lpNorm<Eigen::Infinity>() <= target)
          return backend_.solve_without_x(Vector::Zero(e.x.size()), e.y, e.z, c,
                                          correction.products, correction.d.y, correction.d.z);
        return backend_.solve_without_x(e.x, e.y, e.z, c, correction.products, correction.d.y,
                                        correction.d.z);
      },
      [&](const ImplicitSolution& candidate, KktVector& e) {
        residual(r, candidate.d, candidate.products, e);
      });
  last_residual_ = residual_norm / (1.0 + norm_inf(r));
  d.x.resize(0);
  d.y = std::move(solution.d.y);
  d.z = std::move(solution.d.z);
  c_dx = solution.products.c_dx;
  return steps;
}

}  // namespace qshape::solver::detail
