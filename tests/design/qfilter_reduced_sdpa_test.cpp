// The SDPA export of the reduced form (its conic dual, optimal value -gamma): solved by qshape's
// engine and by the external CSDP binary, against the reduced primal and the P form.
#include <cmath>
#include <cstdio>
#include <random>

#include <catch2/catch.hpp>

#include "qfilter_csdp_support.hpp"
#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "qshape/filters/qdesign/qfilter_reduced_problem.hpp"
#include "qshape/solver/io/sdpa_format.hpp"
#include "qshape/solver/solve.hpp"

using namespace qshape::filters;
using qshape::testing::CsdpOutcome;

namespace {

QFilterSpec random_spec(std::mt19937& rng, int trial) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double fs = 20000.0 + 10000.0 * u(rng);
  const double f0 = fs * (0.03 + 0.25 * u(rng));
  const double alpha = 0.9 + 0.08 * u(rng);
  const int m = static_cast<int>(3 * u(rng));
  const int nk = 4 + static_cast<int>(12 * u(rng));
  QFilterSpec spec = QFilterSpec::paper_notch(fs, f0, alpha, m, nk);
  spec.bounds.push_back(QPointBound{std::min(fs / 2, 1.8 * f0), -10.0 - 10.0 * u(rng)});
  if (trial % 2 == 1) spec.objective = QFilterObjective::sensitivity_hinf;
  return spec;
}

}  // namespace

TEST_CASE("reduced SDPA dual: shape, header sign and qshape's engine give -gamma",
          "[qfilter][reduced][sdpa]") {
  for (auto objective : {QFilterObjective::k_hinf, QFilterObjective::sensitivity_hinf}) {
    QFilterSpec spec = QFilterSpec::paper_notch(26400.0, 1000.0, 0.952400111309246, 2, 8);
    spec.objective = objective;
    const QFilterReducedProblem reduced = build_qfilter_reduced_problem(spec);
    const QFilterReducedSdpaDual dual = build_qfilter_reduced_sdpa_dual(reduced);
    CHECK(dual.problem.num_equalities() == 0);
    CHECK(dual.problem.cones.size() == 1 + spec.bounds.size());
    CHECK(dual.equality_multipliers == reduced.problem.num_equalities());
    CHECK(dual.problem.num_variables() ==
          reduced.problem.num_equalities() + 3 * static_cast<int>(spec.bounds.size()));
    const std::string text = qshape::solver::io::write_sdpa_string(dual.problem);
    CHECK(text.find("optimal value = -gamma") != std::string::npos);
    // The same optimum from the primal (reduced) and from the dual, both by qshape's engine.
    const qshape::solver::SolveResult r = qshape::solver::solve(dual.problem);
    REQUIRE(r.status == qshape::solver::SolverStatus::optimal);
    const QFilterDesign primal = design_optimal_qfilter(spec);
    REQUIRE(primal.status == QFilterStatus::optimal);
    INFO("objective " << static_cast<int>(objective));
    CHECK(dual.gamma(r.x) == Approx(primal.gamma).epsilon(1e-7));
    CHECK(-r.objective_primal == Approx(primal.gamma).epsilon(1e-7));
  }
}

TEST_CASE("5 random configurations: CSDP on the reduced SDPA dual gives -gamma",
          "[qfilter][reduced][sdpa][csdp]") {
  if (!qshape::testing::require_csdp()) return;
  std::mt19937 rng(1905);
  int compared = 0;
  for (int trial = 0; trial < 5; ++trial) {
    const QFilterSpec spec = random_spec(rng, trial);
    INFO("trial " << trial << ": fs " << spec.sample_rate_hz << " m " << spec.delay << " nk "
                  << spec.fir_order);
    const QFilterReducedSdpaDual dual =
        build_qfilter_reduced_sdpa_dual(build_qfilter_reduced_problem(spec));
    const auto on_dual = qshape::testing::run_csdp(dual.problem);
    const auto on_p_form = qshape::testing::run_csdp(build_qfilter_sdpa_problem(spec).problem);
    INFO("csdp return codes " << on_dual.return_code << " / " << on_p_form.return_code);
    if (on_p_form.outcome == CsdpOutcome::infeasible) {
      // CSDP's own primal is the reduced primal: "primal infeasible" is return code 1.
      CHECK(on_dual.return_code == 1);
      continue;
    }
    REQUIRE(on_dual.outcome == CsdpOutcome::solved);
    REQUIRE(on_p_form.outcome == CsdpOutcome::solved);
    const double gamma_dual = dual.gamma(on_dual.x);
    const double gamma_p = build_qfilter_sdpa_problem(spec).gamma(on_p_form.x);
    const QFilterDesign ours = design_optimal_qfilter(spec);
    const double rel = std::abs(gamma_dual - gamma_p) / gamma_p;
    std::printf(
        "qfilter reduced SDPA %d (m=%d nk=%2d %s): csdp reduced dual %.10f, csdp P form %.10f "
        "(rel %.2e), qshape %.10f\n",
        trial, spec.delay, spec.fir_order, trial % 2 ? "sens" : "k", gamma_dual, gamma_p, rel,
        ours.gamma);
    CHECK(rel <= 1e-6);
    if (has_design(ours.status)) CHECK(std::abs(ours.gamma - gamma_dual) <= 1e-6 * gamma_dual);
    ++compared;
  }
  CHECK(compared >= 3);
  // An infeasible specification: CSDP reports its primal (our reduced problem) infeasible.
  const QFilterSpec bad = QFilterSpec::paper_notch(26400.0, 1000.0, 0.952400111309246, 2, 2);
  const auto r = qshape::testing::run_csdp(
      build_qfilter_reduced_sdpa_dual(build_qfilter_reduced_problem(bad)).problem);
  CHECK(r.return_code == 1);
}
