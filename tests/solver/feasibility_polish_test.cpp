// The final feasibility polish (solver/src/engine/feasibility_polish.hpp): on interior points
// near a planted optimum with visible residuals, the projected x satisfies A x = b tau and has
// h tau - G x strictly inside K, the projected (y, z) satisfies A'y + G'z + c tau = 0 with z
// inside K (all checked by the independent verifier's margins), the projection is the
// minimum-norm one in the metric of the scaling, an x whose slack cannot enter K is refused, and
// the engine never returns "optimal" with an x outside K beyond the feasibility tolerance, also at
// loose tolerances.
#include <cmath>
#include <random>

#include <Eigen/QR>
#include <catch2/catch.hpp>

#include "cones/cone_set.hpp"
#include "engine/feasibility_polish.hpp"
#include "qshape/solver/kkt_backend.hpp"
#include "qshape/solver/solve.hpp"
#include "solver_test_support.hpp"

using namespace qshape::solver;
using namespace qshape::solver::testing;
using qshape::solver::detail::ConeSet;
using qshape::solver::detail::Iterate;
using qshape::solver::detail::KktSolver;
using qshape::solver::detail::PolishedPoint;
using qshape::solver::detail::PolishOutcome;

namespace {

const std::vector<ConeMix>& polish_mixes() {
  static const std::vector<ConeMix> all = {
      {"lp", {{ConeKind::nonnegative, 10}}, 5, 2},
      {"socp", {{ConeKind::second_order, 4}, {ConeKind::second_order, 5}}, 5, 1},
      {"sdp", {{ConeKind::psd, 4}}, 6, 0},
      {"lp + socp + sdp",
       {{ConeKind::nonnegative, 4}, {ConeKind::second_order, 4}, {ConeKind::psd, 3}},
       7,
       2},
  };
  return all;
}

Vector gaussian(std::mt19937& rng, Index n, double sigma) {
  std::normal_distribution<double> normal(0.0, sigma);
  Vector v(n);
  for (Index i = 0; i < n; ++i) v(i) = normal(rng);
  return v;
}

// The planted problem moved so that (x, s) = (x*, s* + shift e) and (y, z) = (y*, z* + shift e)
// are strictly feasible: h += shift e, c -= shift G'e.
struct InteriorCase {
  ConicProblem problem;
  Iterate feasible;  // the strictly feasible pair above, tau = 1
};

InteriorCase interior_case(const GeneratedProblem& g, double shift) {
  InteriorCase out{g.problem, {}};
  Vector e(g.problem.num_cone_rows());
  ConeSet(g.problem.cones).unit_element(e);
  out.problem.h += shift * e;
  out.problem.c -= shift * (g.problem.G.transpose() * e);
  out.feasible.x = g.x;
  out.feasible.y = g.y;
  out.feasible.s = g.s + shift * e;
  out.feasible.z = g.z + shift * e;
  out.feasible.tau = 1.0;
  out.feasible.kappa = 1e-3;
  return out;
}

struct PolishRun {
  PolishedPoint polished;
  ConeScaling scaling;
};

PolishRun run_polish(const ConicProblem& P, const Iterate& point) {
  const Options options;
  std::unique_ptr<KktBackend> backend = make_dense_backend(options);
  backend->analyze(P);
  KktSolver kkt(P, *backend, options, PsdDirection::nesterov_todd);
  const ConeSet cones(P.cones);
  PolishRun run{{}, ConeScaling(P.cones)};
  Vector lambda(P.num_cone_rows());
  run.polished = detail::polish_feasibility(P, cones, kkt, run.scaling, lambda, point);
  return run;
}

double inf_norm(const Vector& v) {
  return v.size() > 0 ? v.lpNorm<Eigen::Infinity>() : 0.0;
}

}  // namespace

TEST_CASE("Polish: residuals in the ranges of the data are removed exactly", "[solve][polish]") {
  // x and y off by noise, s and z at the feasible pair: rz = G dx0 and rx = A'dy0 lie in the
  // ranges, so the minimum-norm corrections are -dx0 and -dy0 with ds = dz = 0.
  std::mt19937 rng(314);
  for (const ConeMix& mix : polish_mixes()) {
    for (int trial = 0; trial < 3; ++trial) {
      INFO(mix.name << " trial " << trial);
      const InteriorCase c = interior_case(generate_problem(mix.cones, mix.n, mix.p, rng), 1e-2);
      const ConicProblem& P = c.problem;
      Iterate point = c.feasible;
      point.x += gaussian(rng, point.x.size(), 1e-4);
      point.y += gaussian(rng, point.y.size(), 1e-4);
      const PolishRun run = run_polish(P, point);
      const PolishedPoint& out = run.polished;
      REQUIRE(out.primal == PolishOutcome::projected);
      REQUIRE(out.dual == PolishOutcome::projected);
      const double data = 1.0 + inf_norm(P.h) + inf_norm(P.b) + inf_norm(P.c);
      CHECK(inf_norm(out.x - c.feasible.x) < 1e-9 * data);
      CHECK(inf_norm(out.s - c.feasible.s) < 1e-9 * data);
      CHECK(inf_norm(out.s - (P.h - P.G * out.x)) < 1e-13 * data);
      CHECK(inf_norm(out.z - c.feasible.z) < 1e-9 * data);
      if (mix.p > 0) CHECK(inf_norm(out.y - c.feasible.y) < 1e-9 * data);
    }
  }
}

TEST_CASE("Polish: projected points are feasible and inside K", "[solve][polish]") {
  // Residuals also outside the ranges (s and z moved by 1e-4 e), small against the margin 1e-2.
  std::mt19937 rng(2718);
  for (const ConeMix& mix : polish_mixes()) {
    for (int trial = 0; trial < 3; ++trial) {
      INFO(mix.name << " trial " << trial);
      const InteriorCase c = interior_case(generate_problem(mix.cones, mix.n, mix.p, rng), 1e-2);
      const ConicProblem& P = c.problem;
      Iterate point = c.feasible;
      Vector e(P.num_cone_rows());
      ConeSet(P.cones).unit_element(e);
      point.x += gaussian(rng, point.x.size(), 1e-4);
      point.y += gaussian(rng, point.y.size(), 1e-4);
      point.s += 1e-4 * e;
      point.z += 1e-4 * e;
      const PolishRun run = run_polish(P, point);
      const PolishedPoint& out = run.polished;
      REQUIRE(out.primal == PolishOutcome::projected);
      REQUIRE(out.dual == PolishOutcome::projected);
      const double data = 1.0 + inf_norm(P.h) + inf_norm(P.b) + inf_norm(P.c);
      CHECK(inf_norm(P.A * out.x - P.b) < 1e-11 * data);
      CHECK(independent_margin(P.cones, P.h - P.G * out.x) > 0.0);
      CHECK(inf_norm(P.A.transpose() * out.y + P.G.transpose() * out.z + P.c) < 1e-11 * data);
      CHECK(independent_margin(P.cones, out.z) > 0.0);
      // The slack of x moved by about the residual it removes, not more.
      CHECK(inf_norm(out.s - point.s) < 1e-2);
      CHECK(inf_norm(out.z - point.z) < 1e-2);

      // Optimality of min ||W^{-T} ds||^2 s.t. A dx = -ry, G dx + ds = -rz: the gradient
      // G' H^{-1} ds lies in the row space of A (is zero without equality rows).
      const Vector ds = out.s - point.s;
      Vector h_inv_ds(ds.size());
      run.scaling.apply(ScalingOperator::H_inverse, ds, h_inv_ds);
      const Vector gradient = P.G.transpose() * h_inv_ds;
      const double gradient_scale =
          1.0 + (Eigen::MatrixXd(P.G).cwiseAbs().transpose() * h_inv_ds.cwiseAbs()).norm();
      Vector in_row_space = Vector::Zero(gradient.size());
      if (mix.p > 0) {
        const Eigen::MatrixXd At = Eigen::MatrixXd(P.A).transpose();
        in_row_space = At * At.colPivHouseholderQr().solve(gradient);
      }
      CHECK((in_row_space - gradient).norm() < 1e-9 * gradient_scale);
    }
  }
}

TEST_CASE("Polish: an x whose slack cannot enter K is refused", "[solve][polish]") {
  // x >= 1 and x <= 0: h - G x = (x - 1, -x) is never in R^2_+, so no projection of x can be
  // kept; the dual side (z1 = z2 >= 0, c = 0) is feasible and is projected.
  ConicProblem P;
  P.c = Vector::Zero(1);
  P.A = SparseMatrix(0, 1);
  P.b = Vector(0);
  P.G = sparse((Eigen::MatrixXd(2, 1) << -1.0, 1.0).finished());
  P.h = (Vector(2) << -1.0, 0.0).finished();
  P.cones = {{ConeKind::nonnegative, 2}};
  Iterate point;
  point.x = (Vector(1) << 0.5).finished();
  point.y = Vector(0);
  point.s = (Vector(2) << 1.0, 1.0).finished();
  point.z = (Vector(2) << 1.0, 2.0).finished();
  const PolishRun run = run_polish(P, point);
  CHECK(run.polished.primal == PolishOutcome::left_cone);
  REQUIRE(run.polished.dual == PolishOutcome::projected);
  CHECK(std::abs(run.polished.z(0) - run.polished.z(1)) < 1e-12);
  CHECK(run.polished.z.minCoeff() > 0.0);
}

TEST_CASE("Optimal is never returned with x outside K, also at loose tolerances",
          "[solve][polish]") {
  std::mt19937 rng(577);
  for (const ConeMix& mix : polish_mixes()) {
    for (const double tolerance : {1e-3, 1e-8}) {
      const GeneratedProblem g = generate_problem(mix.cones, mix.n, mix.p, rng);
      const ConicProblem& P = g.problem;
      Options options;
      options.tolerances = {tolerance, tolerance, tolerance, 1e-8};
      const SolveResult r = solve(P, options);
      INFO(mix.name << " tolerance " << tolerance << ": " << r.full_report());
      REQUIRE(r.status == SolverStatus::optimal);
      const Verification v = verify_solution(P, r);
      // The cone violation of x, as a primal residual, within the feasibility tolerance.
      CHECK(std::max(0.0, -v.x_margin) / std::max(1.0, P.h.norm()) <= tolerance);
      const double scale = 1.0 + std::abs(g.optimal_value);
      CHECK(std::abs(r.objective_primal - g.optimal_value) <= 10 * tolerance * scale);
    }
  }
}
