// Homogeneous self-dual embedding (Ye, Todd and Mizuno; the form of ECOS and CVXOPT conelp):
//
//     [ 0 ]   [  0   A'  G'  c ] [x]        A'y + G'z + c tau = 0
//     [ 0 ] = [ -A   0   0   b ] [y]        A x - b tau = 0
//     [ s ]   [ -G   0   0   h ] [z]        G x + s - h tau = 0
//     [ k ]   [ -c' -b' -h'  0 ] [tau]      kappa + c'x + b'y + h'z = 0
//
// with s, z in K and tau, kappa >= 0. Skew symmetry gives s'z + tau kappa = 0 at every solution:
// tau > 0 gives an optimal pair (x, y, z, s) / tau, kappa > 0 a certificate of infeasibility.
// Each iteration takes a Mehrotra predictor-corrector step with Nesterov-Todd scaling, or in the
// PSD blocks the HKM direction (psd_direction.hpp). With the scaled points ls = W^{-T} s and
// lz = W z (ls = lz = lambda for NT; lz = e, ls = Lz' S Lz for HKM) the complementarity row is
//     lz o (W^{-T} ds) + ls o (W dz) = ds_rhs,   ls o lz the scaled complementarity,
// so ds = W'(lz \ ds_rhs) - H dz with H = W'(lz \ (ls o (W .))): U -> V U V for NT and
// U -> (S U Z^{-1} + Z^{-1} U S) / 2 for HKM (cone_scaling.hpp). The hkm_dual direction has
// ls = e instead and forms H^{-1} only; there the same row reads dz = W^{-1}(ls \ ds_rhs) - H^{-1}
// ds, and the KKT solves take their z-rows multiplied by H^{-1} (KktSolver::solve_inverse_z_rows).
// Outside NT the scaled points are never formed: the predictor's step comes from the unscaled
// direction and W'(lz \ ds_rhs) (or W^{-1}(ls \ ds_rhs)) from the cones' closed forms.
#include "engine/homogeneous_ipm.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "engine/homogeneous_ipm_state.hpp"
#include "engine/phase_timer.hpp"

namespace qshape::solver::detail {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
// Halvings of a step whose end point fails the cone test (rounding at the boundary).
constexpr int kMaxBacktracks = 20;
// A solve that has not reduced its best merit max(pres, dres, gap_rel) by this factor for this
// many iterations is stalled.
constexpr double kProgressFactor = 0.5;
constexpr int kStallIterations = 10;
// Robust fallback of BackendKind::automatic: a refined KKT solve whose relative residual stays
// above kFallbackResidual moves a KKT system of order up to kFallbackMaxOrder to the dense backend.
constexpr double kFallbackResidual = 1e-7;
constexpr Index kFallbackMaxOrder = 1000;

}  // namespace

// CVXOPT's starting point: with H = I,
//   x, s:  minimise ||G x - h|| s.t. A x = b   <=>  K0 (x, y, z) = (0, b, h),  s = -z,
//   y, z:  minimise ||z|| s.t. A'y + G'z + c = 0 <=>  K0 (x, y, z) = (-c, 0, 0),
// then s and z are shifted into int K (ConeSet::shift_to_interior), tau = kappa = 1.
bool HomogeneousIpm::initial_point() {
  if (!factor()) return false;
  const Index n = scaled_.num_variables(), p = scaled_.num_equalities();
  const Index m = scaled_.num_cone_rows();
  KktVector rhs{Vector::Zero(n), scaled_.b, scaled_.h}, primal, dual;
  kkt_->solve(rhs, primal);
  rhs = {-scaled_.c, Vector::Zero(p), Vector::Zero(m)};
  kkt_->solve(rhs, dual);
  it_.x = primal.x;
  it_.s = -primal.z;
  it_.y = dual.y;
  it_.z = dual.z;
  cones_.shift_to_interior(it_.s);
  cones_.shift_to_interior(it_.z);
  it_.tau = 1.0;
  it_.kappa = 1.0;
  return it_.x.allFinite() && it_.y.allFinite() && it_.z.allFinite() && it_.s.allFinite();
}

void HomogeneousIpm::compute_residuals() {
  const ConicProblem& P = scaled_;
  res_.rx = P.A.transpose() * it_.y + P.G.transpose() * it_.z + it_.tau * P.c;
  res_.ry = P.A * it_.x - it_.tau * P.b;
  res_.rz = P.G * it_.x + it_.s - it_.tau * P.h;
  res_.rtau = it_.kappa + P.c.dot(it_.x) + P.b.dot(it_.y) + P.h.dot(it_.z);
}

// mu = (s'z + tau kappa) / (nu + 1), nu = degree of K.
double HomogeneousIpm::complementarity() const {
  return (it_.s.dot(it_.z) + it_.tau * it_.kappa) / static_cast<double>(cones_.degree() + 1);
}

Metrics HomogeneousIpm::evaluate_unscaled() const {
  return evaluate(problem_, unscale(equilibration_, it_), it_.tau);
}

// lambda = W z = W^{-T} s of the NT cones: the HKM and hkm_dual PSD blocks' scaled points are
// not formed, as the unscaled route of predictor_corrector reads none of them.
bool HomogeneousIpm::update_scaling() {
  return cones_.update_scaling(it_.s, it_.z, scaling_, lambda_, kkt_->inverse_factor());
}

bool HomogeneousIpm::factor() {
  return kkt_->factor(scaling_) != FactorStatus::failed;
}

// Without its dx where the backend recovers dx from the exact rows (x_from_exact_rows): the
// combined direction's dx is then formed once, from its own dz (solve_direction).
void HomogeneousIpm::solve_constant_column() {
  const PhaseTimer timer(timings_.kkt_solve_s);
  const KktVector rhs{-scaled_.c, scaled_.b, scaled_.h};
  if (kkt_->inverse_z_rows()) {
    KktVector inverse_form{rhs.x, rhs.y, Vector(rhs.z.size())};
    scaling_.apply(ScalingOperator::H_inverse, scaled_.h, inverse_form.z);
    kkt_->solve_inverse_z_rows(inverse_form, constant_);
    constant_c_dx_ = scaled_.c.dot(constant_.x);
    return;
  }
  if (kkt_->primal_recovery() == PrimalRecovery::from_exact_rows) {
    kkt_->solve_without_x(rhs, scaled_.c, constant_, constant_c_dx_);
  } else {
    kkt_->solve(rhs, constant_);
    constant_c_dx_ = scaled_.c.dot(constant_.x);
  }
}

// H^{-1} rz at the current scaling: the residual part of both directions' right-hand sides when
// the z-rows are multiplied by H^{-1}.
void HomogeneousIpm::form_h_inverse_rz() {
  const PhaseTimer timer(timings_.kkt_solve_s);
  h_inverse_rz_.resize(res_.rz.size());
  scaling_.apply(ScalingOperator::H_inverse, res_.rz, h_inverse_rz_);
}

// W'(lz \ ds_rhs): the complementarity target as it enters the Newton equations. (With the
// z-rows multiplied by H^{-1} it is W^{-1}(ls \ ds_rhs), which Cone::inverse_combined_term
// forms from the unscaled affine direction.)
Vector HomogeneousIpm::complementarity_term(const Vector& ds_rhs) const {
  const Index m = scaled_.num_cone_rows();
  Vector lambda_div(m), w_lambda_div(m);
  cones_.jordan_division(lambda_, ds_rhs, lambda_div);
  scaling_.apply(ScalingOperator::W_transpose, lambda_div, w_lambda_div);
  return w_lambda_div;
}

// Newton equations of the embedding for the targets (eta, ds_rhs, dkappa_rhs):
//   A'dy + G'dz + c dtau = -eta rx,   A dx - b dtau = -eta ry,   G dx + ds - h dtau = -eta rz,
//   dkappa + c'dx + b'dy + h'dz = -eta rtau,
//   lambda o (W dz + W^{-T} ds) = ds_rhs,   kappa dtau + tau dkappa = dkappa_rhs.
// The caller passes w_lambda_div = W'(lambda \ ds_rhs) (complementarity_term).
// Eliminating ds = W'(lambda \ ds_rhs) - H dz and dkappa leaves K0 d + dtau (c, -b, -h) = r, so
// d = d2 + dtau d1 with K0 d1 = (-c, b, h) (solve_constant_column) and K0 d2 = r; then
//   dtau = (-eta rtau - dkappa_rhs/tau - c'x2 - b'y2 - h'z2) / (c'x1 + b'y1 + h'z1 - kappa/tau),
// whose denominator is -(||W z1||^2 + kappa/tau) < 0.
void HomogeneousIpm::solve_direction(double eta, const Vector& w_lambda_div, double dkappa_rhs,
                                     DirectionParts parts, Direction& d) {
  const ConicProblem& P = scaled_;
  const bool inverse_rows = kkt_->inverse_z_rows();
  const KktVector rhs{-eta * res_.rx, -eta * res_.ry,
                      -eta * (inverse_rows ? h_inverse_rz_ : res_.rz) - w_lambda_div};
  KktVector d2;
  double c_dx2 = 0.0;
  const bool x_from_rows = kkt_->primal_recovery() == PrimalRecovery::from_exact_rows;
  {
    const PhaseTimer timer(timings_.kkt_solve_s);
    if (inverse_rows) {
      last_refinement_steps_ = kkt_->solve_inverse_z_rows(rhs, d2);
      c_dx2 = P.c.dot(d2.x);
    } else if (parts == DirectionParts::without_x || x_from_rows) {
      const int steps = kkt_->solve_without_x(rhs, P.c, d2, c_dx2);
      if (parts == DirectionParts::all) last_refinement_steps_ = steps;
    } else {
      last_refinement_steps_ = kkt_->solve(rhs, d2);
      c_dx2 = P.c.dot(d2.x);
    }
  }

  const double numerator =
      -eta * res_.rtau - dkappa_rhs / it_.tau - c_dx2 - P.b.dot(d2.y) - P.h.dot(d2.z);
  const double denominator =
      constant_c_dx_ + P.b.dot(constant_.y) + P.h.dot(constant_.z) - it_.kappa / it_.tau;
  d.dtau = numerator / denominator;
  d.dy = d2.y + d.dtau * constant_.y;
  d.dz = d2.z + d.dtau * constant_.z;
  d.dkappa = (dkappa_rhs - it_.kappa * d.dtau) / it_.tau;
  if (parts == DirectionParts::without_x) {
    d.dx.resize(0);
    d.ds.resize(0);
    return;
  }
  if (d2.x.size() > 0 && constant_.x.size() > 0) {
    d.dx = d2.x + d.dtau * constant_.x;
  } else {
    // dx is linear in the exact rows' (rz, dz) (KktBackend::x_from_exact_rows), so that of
    // d2 + dtau d1 comes from rz2 + dtau h and d.dz at the price of one solve's dx.
    const PhaseTimer timer(timings_.kkt_solve_s);
    if (!kkt_->x_from_exact_rows(rhs.z + d.dtau * P.h, d.dz, d.dx))
      d.dx = Vector::Constant(P.num_variables(), kNan);  // "non-finite search direction"
  }
  // ds from the linearised feasibility row G dx + ds - h dtau = -eta rz rather than from
  // W'(lambda \ ds_rhs) - H dz (equal in exact arithmetic): the products with H lose
  // eps ||H|| ||dz|| near the solution, which would stall the primal residual.
  d.ds = -eta * res_.rz - P.G * d.dx + d.dtau * P.h;
}

// W dz and W^{-T} ds of the NT predictor (its step length and Mehrotra's second-order term).
// Its complementarity row lambda o (W^{-T} ds + W dz) = -lambda o lambda gives W^{-T} ds =
// -lambda - W dz (Jordan division by lambda is unique), which saves one product with the scaling
// per iteration; the two differ by the KKT solve's residual only, which these heuristics do not
// feel. The other directions take the unscaled route (predictor_corrector).
void HomogeneousIpm::scale_direction(Direction& d) const {
  const Index m = scaled_.num_cone_rows();
  d.dz_scaled.resize(m);
  scaling_.apply(ScalingOperator::W, d.dz, d.dz_scaled);
  d.ds_scaled = -lambda_ - d.dz_scaled;
}

// The step to the boundary of s, z in K and tau, kappa >= 0: per cone a verified lower bound at
// most ~1e-3 short of it (Cone::max_step_lower_bound), which the step fraction dwarfs.
double HomogeneousIpm::max_step(const Direction& d) const {
  // scaling_ was computed at (it_.s, it_.z): the PSD cones reuse its Cholesky factors.
  return limit_by_tau_kappa(
      d, std::min(cones_.max_step_lower_bound(it_.s, d.ds, scaling_, ScalingSide::s),
                  cones_.max_step_lower_bound(it_.z, d.dz, scaling_, ScalingSide::z)));
}

// The same from the scaled directions (scale_direction): s + alpha ds in K <=> lambda + alpha
// W^{-T} ds in K, as W^{-T} maps K onto K (and z likewise with W); the NT lambda is diagonal in
// the PSD blocks, so no Cholesky factor is needed there. Used for the NT predictor, whose step
// only sets sigma.
double HomogeneousIpm::max_step_scaled(const Direction& d) const {
  return limit_by_tau_kappa(d, std::min(cones_.max_step_lower_bound(lambda_, d.ds_scaled),
                                        cones_.max_step_lower_bound(lambda_, d.dz_scaled)));
}

// min(alpha, the largest step keeping tau, kappa >= 0).
double HomogeneousIpm::limit_by_tau_kappa(const Direction& d, double alpha) const {
  if (d.dtau < 0.0) alpha = std::min(alpha, -it_.tau / d.dtau);
  if (d.dkappa < 0.0) alpha = std::min(alpha, -it_.kappa / d.dkappa);
  return alpha;
}

void HomogeneousIpm::take_step(const Direction& d, double alpha) {
  it_.x += alpha * d.dx;
  it_.y += alpha * d.dy;
  it_.z += alpha * d.dz;
  it_.s += alpha * d.ds;
  it_.tau += alpha * d.dtau;
  it_.kappa += alpha * d.dkappa;
}

// Steps 2 to 5 of an iteration at the current scaling: factorisation, the constant column, the
// affine (predictor) direction, sigma, and the combined direction. False when the factorisation
// fails.
bool HomogeneousIpm::predictor_corrector(double mu, Direction& combined, double& sigma,
                                         double& alpha_affine) {
  // 2. Factorisation of the KKT matrix at the NT scaling of (s, z) (updated after each step).
  {
    const PhaseTimer timer(timings_.factor_s);
    if (!factor()) return false;
  }
  if (kkt_->inverse_z_rows()) form_h_inverse_rz();
  solve_constant_column();

  // 3. Predictor (affine scaling) direction: targets ls o lz -> 0, tau kappa -> 0.
  // Its complementarity term W'(lz \ (-ls o lz)) = -W'ls is -s (W'W^{-T} s = s), so no
  // product with W' is needed; with the z-rows multiplied by H^{-1}, W^{-1}(ls \ (-ls o lz)) =
  // -W^{-1} lz = -z.
  const Index m = scaled_.num_cone_rows();
  // Outside NT (HKM or hkm_dual blocks) nothing below needs the scaled direction: the step
  // length comes from the unscaled one (from the scaling's Cholesky factors) and the combined
  // term from Cone::combined_term or Cone::inverse_combined_term, which for those PSD blocks
  // cost two products instead of W, W^{-T} and W' of the scaled route.
  const bool inverse_rows = kkt_->inverse_z_rows();
  const bool unscaled_affine = inverse_rows || !cones_.nesterov_todd_only();
  Direction affine;
  if (inverse_rows) {
    solve_direction(1.0, -it_.z, -it_.tau * it_.kappa, DirectionParts::all, affine);
  } else if (unscaled_affine) {
    // ds = -s - H dz from the complementarity row, as the scaled route had it (the two products
    // with H that dx would cost too). ds from dx and the feasibility row stalled the endgame of a
    // Q filter with the sensitivity objective (n_k 16): almost_optimal after 38 iterations, where
    // this route reaches optimal in 28.
    solve_direction(1.0, -it_.s, -it_.tau * it_.kappa, DirectionParts::without_x, affine);
    affine.ds.resize(m);
    scaling_.apply(ScalingOperator::H, affine.dz, affine.ds);
    affine.ds = -it_.s - affine.ds;
  } else {
    solve_direction(1.0, -it_.s, -it_.tau * it_.kappa, DirectionParts::without_x, affine);
    scale_direction(affine);
  }
  {
    const PhaseTimer timer(timings_.step_length_s);
    alpha_affine = std::min(1.0, unscaled_affine ? max_step(affine) : max_step_scaled(affine));
  }

  // 4. Centring sigma = (1 - alpha_aff)^3 (Mehrotra's heuristic).
  sigma = std::pow(1.0 - alpha_affine, 3);

  // 5. Combined direction: centring plus the second-order term (W^{-T}ds_a) o (W dz_a).
  const double dkappa_rhs = -it_.tau * it_.kappa - affine.dtau * affine.dkappa + sigma * mu;
  if (unscaled_affine) {
    Vector term(m);
    // lambda_z = lambda_s = lambda in the NT cones; the PSD terms of the other directions do
    // not read it.
    if (inverse_rows) {
      cones_.inverse_combined_term(affine.ds, affine.dz, sigma * mu, lambda_, lambda_, scaling_,
                                   term);
    } else {
      cones_.combined_term(affine.ds, affine.dz, sigma * mu, lambda_, lambda_, scaling_, term);
    }
    solve_direction(1.0 - sigma, term, dkappa_rhs, DirectionParts::all, combined);
    return true;
  }
  Vector lambda_sq(m), correction(m), e(m);
  cones_.jordan_product(lambda_, lambda_, lambda_sq);
  cones_.jordan_product(affine.ds_scaled, affine.dz_scaled, correction);
  cones_.unit_element(e);
  const Vector ds_rhs = -lambda_sq - correction + sigma * mu * e;
  solve_direction(1.0 - sigma, complementarity_term(ds_rhs), dkappa_rhs, DirectionParts::all,
                  combined);
  return true;
}

// Once per solve, only for BackendKind::automatic, only from a backend other than dense and for a
// KKT system of order <= kFallbackMaxOrder.
bool HomogeneousIpm::switch_to_dense_backend(int iteration) {
  const Index order = scaled_.num_variables() + scaled_.num_equalities() + scaled_.num_cone_rows();
  // The dense backend applies W^{-T}, which the HKM direction does not have (settings.hpp).
  if (options_.backend != BackendKind::automatic || !backend_switch_.empty() ||
      backend_->name() == "dense" || order > kFallbackMaxOrder || !cones_.nesterov_todd_only())
    return false;
  std::unique_ptr<KktBackend> dense = make_dense_backend(options_);
  dense->analyze(scaled_);
  // The dense backend applies W^{-T}: the scaling of this iterate again, now with R^{-1} (into
  // copies, so that a failure leaves the current backend its own scaling).
  if (kkt_->inverse_factor() != dense->inverse_factor()) {
    ConeScaling scaling = scaling_;
    Vector lambda = lambda_;
    if (!cones_.update_scaling(it_.s, it_.z, scaling, lambda, dense->inverse_factor()))
      return false;
    scaling_ = std::move(scaling);
    lambda_ = std::move(lambda);
  }
  backend_switch_ = fmt::format(
      "KKT solves switched from {} to dense at iteration {} (refined "
      "residual {:.1e})",
      backend_->name(), iteration, kkt_->last_residual());
  fallback_ = std::move(dense);
  backend_ = fallback_.get();
  kkt_.emplace(scaled_, *backend_, options_, direction_);
  return true;
}

std::optional<SolverStatus> HomogeneousIpm::stop_request(int iteration,
                                                         std::string& message) const {
  if (options_.interrupt && options_.interrupt()) {
    message = "interrupted by the callback";
    return SolverStatus::interrupted;
  }
  if (seconds_since(start_) > options_.time_limit_s) {
    message = "time limit reached";
    return SolverStatus::max_iterations;
  }
  if (iteration >= options_.max_iterations) {
    message = "iteration limit reached";
    return SolverStatus::max_iterations;
  }
  return std::nullopt;
}

void HomogeneousIpm::record(int iteration, const Metrics& m, double mu) {
  IterationRecord r;
  r.iteration = iteration;
  r.primal_objective = m.primal_objective + problem_.objective_offset;
  r.dual_objective = m.dual_objective + problem_.objective_offset;
  r.gap = m.primal_objective - m.dual_objective;
  r.primal_residual = m.primal_residual;
  r.dual_residual = m.dual_residual;
  r.tau = it_.tau;
  r.kappa = it_.kappa;
  r.kappa_over_tau = it_.kappa / it_.tau;
  r.mu = mu;
  history_.push_back(r);
}

double HomogeneousIpm::step_fraction(double alpha_affine) const {
  const bool adaptive =
      options_.step_fraction_rule == StepFractionRule::predictor_adaptive ||
      (options_.step_fraction_rule == StepFractionRule::automatic && !cones_.nesterov_todd_only());
  if (!adaptive) return options_.max_step_fraction;
  return std::min(options_.max_step_fraction, 0.9 + 0.09 * std::clamp(alpha_affine, 0.0, 1.0));
}

SolveResult HomogeneousIpm::run() {
  Metrics metrics;
  const bool started = initial_point();
  const bool scaled = started && update_scaling();
  timings_.setup_s = seconds_since(start_);
  if (!started)
    return finish(SolverStatus::numerical_error, "initial factorisation failed", 0, metrics);
  if (!scaled)
    return finish(SolverStatus::numerical_error, "initial point outside the cone", 0, metrics);
  int small_steps = 0;
  int last_progress = 0;  // iteration at which best_merit_ last fell by kProgressFactor
  double progress_reference = kInfinity;
  for (int iteration = 0;; ++iteration) {
    // 1. Residuals and stopping tests on the unscaled problem.
    double mu = 0.0;
    {
      const PhaseTimer timer(timings_.residuals_s);
      compute_residuals();
      mu = complementarity();
      metrics = evaluate_unscaled();
    }
    record(iteration, metrics, mu);
    const double merit =
        std::max({metrics.primal_residual, metrics.dual_residual, metrics.gap_rel});
    if (merit < best_merit_) {
      best_merit_ = merit;
      best_ = it_;
      best_metrics_ = metrics;
    }
    if (best_merit_ <= kProgressFactor * progress_reference) {
      progress_reference = best_merit_;
      last_progress = iteration;
    }
    if (const auto status = classify(metrics, options_.tolerances)) {
      if (*status != SolverStatus::optimal || confirm_optimal(metrics)) {
        if (logging()) log_iteration(history_.back());
        return finish(*status, "tolerances met", iteration, metrics);
      }
    }
    std::string message;
    if (const auto status = stop_request(iteration, message)) {
      if (logging()) log_iteration(history_.back());
      return finish(*status, message, iteration, metrics);
    }

    // Stall: the best merit has not fallen by kProgressFactor for kStallIterations iterations.
    // Further iterations only drift in the rounding noise; finish() returns the best iterate.
    // Only once the best iterate meets the reduced tolerances: early plateaus are normal.
    if (iteration - last_progress >= kStallIterations &&
        classify_reduced(best_metrics_, options_.reduced_tolerances))
      return finish(SolverStatus::numerical_error,
                    fmt::format("no progress in {} iterations", kStallIterations), iteration,
                    metrics);

    // 2.-5. Factorisation and the predictor-corrector directions. When the automatically chosen
    // backend's refined solves lose accuracy (the reduced Schur complement squares the
    // conditioning of the KKT system near the end), small problems go on with the dense one.
    Direction combined;
    double sigma = 0.0;
    double alpha_affine = 1.0;
    if (!predictor_corrector(mu, combined, sigma, alpha_affine) ||
        (kkt_->last_residual() > kFallbackResidual && switch_to_dense_backend(iteration) &&
         !predictor_corrector(mu, combined, sigma, alpha_affine)))
      return finish(SolverStatus::numerical_error, "KKT factorisation failed", iteration, metrics);

    // 6. Step: a fraction of the way to the boundary, at most a full step.
    double alpha = 0.0;
    {
      const PhaseTimer timer(timings_.step_length_s);
      alpha = std::min(1.0, step_fraction(alpha_affine) * max_step(combined));
    }
    IterationRecord& r = history_.back();
    r.sigma = sigma;
    r.step = alpha;
    r.regularization = kkt_->regularization();
    r.refinement_steps = last_refinement_steps_;
    r.kkt_residual = kkt_->last_residual();
    if (!std::isfinite(alpha) || !combined.dx.allFinite() || !combined.dz.allFinite())
      return finish(SolverStatus::numerical_error, "non-finite search direction", iteration,
                    metrics);
    // 7. Take the step and update the NT scaling at the new point. Near the end the exact
    // boundary step can be off by rounding (a Cholesky factor of s or z then fails): back off
    // by halving instead of giving up, as the iterate before the step is still interior.
    const Iterate previous = it_;
    polished_.reset();
    double taken = alpha;
    bool inside = false;
    {
      const PhaseTimer timer(timings_.scaling_s);
      for (int attempt = 0; attempt <= kMaxBacktracks; ++attempt, taken *= 0.5) {
        take_step(combined, taken);
        inside = update_scaling();
        if (inside) break;
        it_ = previous;
      }
    }
    if (!inside)
      return finish(SolverStatus::numerical_error, "iterate left the cone", iteration + 1, metrics);
    r.step = taken;
    if (logging()) log_iteration(r);

    // 8. Stagnation: several steps in a row too short to make progress.
    small_steps = taken < 1e-8 ? small_steps + 1 : 0;
    if (small_steps >= 3)
      return finish(SolverStatus::numerical_error, "no progress (step lengths below 1e-8)",
                    iteration + 1, metrics);
  }
}

SolveResult run_homogeneous_ipm(PreparedProblem& prepared, const Options& options,
                                std::chrono::steady_clock::time_point start) {
  HomogeneousIpm ipm(prepared, options, start);
  return ipm.run();
}

}  // namespace qshape::solver::detail
