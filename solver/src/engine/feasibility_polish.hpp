#pragma once
// Final feasibility polish of the returned iterate (internal).
//
// The homogeneous embedding reduces its residuals at the same rate as the complementarity, so the
// last iterate keeps residuals of the order of mu. For x this is a cone violation in disguise:
// the slack of x itself is h tau - G x = s - rz, and when the smallest eigenvalue of s is below
// ||rz|| (ill-posed problems such as SDPLIB's hinf family, whose optimal z is large), x is
// infeasible and c'x can fall below the optimum. The polish removes the residuals by one
// projection per side in the metric of the NT scaling H = W'W at the point (tau fixed):
//
//   primal:  min ||W^{-T} ds||^2  s.t.  A dx = -ry,  G dx + ds = -rz
//            <=>  K0 (dx, dy', dz') = (0, -ry, -rz),  then s+ = h tau - G (x + dx)
//   dual:    min ||W dz||^2       s.t.  A'dy + G'dz = -rx
//            <=>  K0 (dx', dy, dz) = (-rx, 0, 0)
//
// (ry = A x - b tau, rz = G x + s - h tau, rx = A'y + G'z + c tau; primed parts are discarded).
// ||W^{-T} ds|| and ||W dz|| are the distances that the scaled point lambda = W z = W^{-T} s can
// move, so each correction is the one most likely to stay in the cone; it is kept only when the
// corrected s+ (z+) is strictly inside K. Both use one factorisation of K0 at the point.
//
// Of the point with x projected, (y, z) projected, both or neither, choose_polished_point() keeps
// the one that meets the strongest stopping test, with the cone violation of x counted as a
// primal residual (so "optimal" is never claimed for an x outside K beyond the feasibility
// tolerance), and prefers an x strictly inside K.
#include <cstdint>
#include <string>

#include "cones/cone_set.hpp"
#include "engine/convergence.hpp"
#include "engine/kkt_solver.hpp"

namespace qshape::solver::detail {

enum class PolishOutcome : std::uint8_t {
  projected,  // the corrected s+ (z+) is strictly inside the cone
  left_cone,  // it is not: the part is unchanged
  failed,     // no interior scaling at the point or the factorisation failed
};

struct PolishedPoint {
  PolishOutcome primal = PolishOutcome::failed;
  Vector x, s;  // x + dx and s+ = h tau - G (x + dx), when primal == projected
  PolishOutcome dual = PolishOutcome::failed;
  Vector y, z;  // y + dy and z + dz, when dual == projected
};

// Projects the point of the scaled problem as described above. scaling and lambda are
// workspaces (overwritten with the NT scaling of the point); kkt is refactored there.
PolishedPoint polish_feasibility(const ConicProblem& scaled, const ConeSet& cones, KktSolver& kkt,
                                 ConeScaling& scaling, Vector& lambda, const Iterate& point);

// Strongest stopping test a point meets.
enum class SolvedLevel : std::uint8_t { none, reduced, full };

// What the choice needs to evaluate a point on the unscaled problem.
struct PolishContext {
  const ConicProblem& problem;  // unscaled
  const Equilibration& equilibration;
  const ConicProblem& scaled;
  const ConeSet& cones;
  const Options& options;
};

struct PolishChoice {
  Iterate point;
  Metrics metrics;
  SolvedLevel level = SolvedLevel::none;  // with the cone violation of x as a primal residual
  double x_margin = 0.0;  // ConeSet::margin_if_outside(h tau - G x) (scaled problem)
  std::string what;       // "x projected", ...; empty for the unchanged point
};

// Cone membership of x: ConeSet::margin_if_outside(h tau - G x) (scaled problem: +inf inside
// K, else the smallest eigenvalue) and, when it is negative, the violation in the units of the
// primal residual of solve.hpp (unscaled problem: -lambda_min(h - G x) / max(1, ||h||)); 0
// otherwise.
struct XConeCheck {
  double margin = 0.0;
  double violation = 0.0;
};
XConeCheck check_x_in_cone(const PolishContext& context, const Iterate& point);

// Among the point itself (with its metrics) and the polished variants, the one with the highest
// level, then with h tau - G x strictly inside K, then with the smallest max(primal residual,
// dual residual, gap_rel); ties go to the more polished point.
PolishChoice choose_polished_point(const PolishContext& context, const Iterate& point,
                                   const Metrics& metrics, const PolishedPoint& polished);

}  // namespace qshape::solver::detail
