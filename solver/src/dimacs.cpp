#include "qshape/solver/dimacs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cones/cone_set.hpp"

namespace qshape::solver {

double cone_margin(const std::vector<ConeSpec>& cones, const Vector& v) {
  return detail::ConeSet(cones).margin(v);
}

std::array<double, 6> dimacs_errors(const ConicProblem& problem, const Vector& x, const Vector& y,
                                    const Vector& z, const Vector& s) {
  const double bh_1 = problem.b.lpNorm<1>() + problem.h.lpNorm<1>();
  const double c_1 = problem.c.lpNorm<1>();
  const double primal_residual = std::sqrt((problem.A * x - problem.b).squaredNorm() +
                                           (problem.G * x + s - problem.h).squaredNorm());
  const double dual_residual =
      (problem.c + problem.A.transpose() * y + problem.G.transpose() * z).norm();
  const double cx = problem.c.dot(x);
  const double by_hz = problem.b.dot(y) + problem.h.dot(z);
  const double objective_scale = 1.0 + std::abs(cx) + std::abs(by_hz);
  const detail::ConeSet cones(problem.cones);
  // Only a violation enters the errors: no eigenvalue for a point inside K.
  const double s_margin = problem.cones.empty() ? 0.0 : cones.margin_if_outside(s);
  const double z_margin = problem.cones.empty() ? 0.0 : cones.margin_if_outside(z);
  std::array<double, 6> err{};
  err[0] = primal_residual / (1.0 + bh_1);
  err[1] = std::max(0.0, -s_margin) / (1.0 + bh_1);
  err[2] = dual_residual / (1.0 + c_1);
  err[3] = std::max(0.0, -z_margin) / (1.0 + c_1);
  err[4] = (cx + by_hz) / objective_scale;  // c'x - (-b'y - h'z), signed
  err[5] = s.dot(z) / objective_scale;
  return err;
}

}  // namespace qshape::solver
