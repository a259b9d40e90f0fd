#include "engine/feasibility_polish.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace qshape::solver::detail {
namespace {

double merit(const Metrics& m) {
  return std::max({m.primal_residual, m.dual_residual, m.gap_rel});
}

Vector x_slack(const ConicProblem& P, const Vector& x, double tau) {
  return tau * P.h - P.G * x;
}

// The stopping test the point meets, with the cone violation of x counted as a primal residual.
SolvedLevel solved_level(const Metrics& m, double x_violation, const Options& options) {
  Metrics with_cone = m;
  with_cone.primal_residual = std::max(m.primal_residual, x_violation);
  if (classify(with_cone, options.tolerances) == SolverStatus::optimal) return SolvedLevel::full;
  if (classify_reduced(with_cone, options.reduced_tolerances) == SolverStatus::almost_optimal)
    return SolvedLevel::reduced;
  return SolvedLevel::none;
}

// A projected point's gap, taken as the larger of the objectives' gap and s'z / tau^2 (the
// numerator of DIMACS error 6). On the iterates both agree up to the residuals, but the
// projections can leave the objectives within the tolerance while s'z is not (SDPLIB hinf1:
// objective gap 5e-9, s'z 1.6e-6); such a point is not optimal.
Metrics with_complementarity_gap(const Metrics& m, const UnscaledPoint& u, double tau) {
  Metrics out = m;
  const double complementarity = std::abs(u.s.dot(u.z)) / (tau * tau);
  out.gap_abs = std::max(m.gap_abs, complementarity);
  out.gap_rel =
      std::max(m.gap_rel, complementarity / std::max(1.0, std::min(std::abs(m.primal_objective),
                                                                   std::abs(m.dual_objective))));
  return out;
}

}  // namespace

PolishedPoint polish_feasibility(const ConicProblem& P, const ConeSet& cones, KktSolver& kkt,
                                 ConeScaling& scaling, Vector& lambda, const Iterate& point) {
  PolishedPoint out;
  if (!cones.update_scaling(point.s, point.z, scaling, lambda, kkt.inverse_factor())) return out;
  if (kkt.factor(scaling) == FactorStatus::failed) return out;
  const Index n = P.num_variables(), p = P.num_equalities(), m = P.num_cone_rows();
  const double tau = point.tau;

  // Primal: K0 (dx, ., .) = (0, -ry, -rz); the new slack is formed from x itself.
  const Vector rz = P.G * point.x + point.s - tau * P.h;
  KktVector rhs{Vector::Zero(n), -(P.A * point.x - tau * P.b), -rz}, d;
  kkt.solve(rhs, d);
  out.x = point.x + d.x;
  out.s = x_slack(P, out.x, tau);
  out.primal = out.x.allFinite() && cones.margin_if_outside(out.s) > 0.0 ? PolishOutcome::projected
                                                                         : PolishOutcome::left_cone;

  // Dual: K0 (., dy, dz) = (-rx, 0, 0).
  rhs.x = -(P.A.transpose() * point.y + P.G.transpose() * point.z + tau * P.c);
  rhs.y = Vector::Zero(p);
  rhs.z = Vector::Zero(m);
  kkt.solve(rhs, d);
  out.y = point.y + d.y;
  out.z = point.z + d.z;
  out.dual = out.y.allFinite() && out.z.allFinite() && cones.margin_if_outside(out.z) > 0.0
                 ? PolishOutcome::projected
                 : PolishOutcome::left_cone;
  return out;
}

XConeCheck check_x_in_cone(const PolishContext& context, const Iterate& point) {
  XConeCheck check;
  check.margin = context.cones.margin_if_outside(x_slack(context.scaled, point.x, point.tau));
  if (!(check.margin < 0.0)) return check;
  // The violation in the units of the primal residual (solve.hpp): the smallest eigenvalue of
  // h - G x of the unscaled problem over max(1, ||h||). Eg is constant on SOC and PSD blocks, so
  // the unscaled slack is blockwise a positive multiple of the scaled one.
  const UnscaledPoint u = unscale(context.equilibration, point);
  const ConicProblem& P = context.problem;
  const double unscaled_margin = context.cones.margin(P.h - P.G * (u.x / point.tau));
  const double h_scale = std::max(1.0, P.h.size() > 0 ? P.h.norm() : 0.0);
  check.violation = std::max(0.0, -unscaled_margin) / h_scale;
  return check;
}

PolishChoice choose_polished_point(const PolishContext& context, const Iterate& point,
                                   const Metrics& metrics, const PolishedPoint& polished) {
  const bool primal = polished.primal == PolishOutcome::projected;
  const bool dual = polished.dual == PolishOutcome::projected;
  const XConeCheck unpolished = check_x_in_cone(context, point);

  // Candidates from the most to the least polished; the point itself last.
  struct Variant {
    bool primal, dual;
    const char* what;
  };
  const Variant variants[] = {{true, true, "x and (y, z) projected"},
                              {true, false, "x projected"},
                              {false, true, "(y, z) projected"},
                              {false, false, ""}};
  // Level first; then an x strictly inside K (its objective is an upper bound of the optimum);
  // then the residuals and gap.
  auto key = [](const PolishChoice& c) {
    return std::make_tuple(static_cast<int>(c.level), c.x_margin > 0.0, -merit(c.metrics));
  };
  PolishChoice best;
  bool have_best = false;
  for (const Variant& v : variants) {
    if ((v.primal && !primal) || (v.dual && !dual)) continue;
    PolishChoice c;
    c.point = point;
    if (v.primal) {
      c.point.x = polished.x;
      c.point.s = polished.s;
    }
    if (v.dual) {
      c.point.y = polished.y;
      c.point.z = polished.z;
    }
    const bool changed = v.primal || v.dual;
    Metrics tested = metrics;
    if (changed) {
      const UnscaledPoint u = unscale(context.equilibration, c.point);
      c.metrics = evaluate(context.problem, u, c.point.tau);
      tested = with_complementarity_gap(c.metrics, u, c.point.tau);
    } else {
      c.metrics = metrics;
    }
    // A projected x has s+ = h tau - G x strictly inside K (polish_feasibility).
    const XConeCheck x_check =
        v.primal ? XConeCheck{context.cones.margin_if_outside(polished.s), 0.0} : unpolished;
    c.x_margin = x_check.margin;
    c.level = solved_level(tested, x_check.violation, context.options);
    c.what = v.what;
    if (!have_best || key(c) > key(best)) {
      best = std::move(c);
      have_best = true;
    }
  }
  return best;
}

}  // namespace qshape::solver::detail
