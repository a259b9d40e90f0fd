// 20 seeded random configurations of the paper's problem (k_hinf): the reduced form on its
// default backend against the external CSDP binary on the reduced form's SDPA export (its conic
// dual), gamma to the accuracy both solvers stop at and the same feasibility verdict; five of them
// carry 64 frequency constraints.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <catch2/catch.hpp>

#include "qfilter_csdp_support.hpp"
#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "qshape/filters/qdesign/qfilter_reduced_problem.hpp"

using namespace qshape::filters;

namespace {

struct RandomCase {
  QFilterSpec spec;
  double bw = 0.0;
  bool many_constraints = false;
};

RandomCase random_case(std::mt19937& rng, int trial) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RandomCase c;
  const double fs = 8000.0 + 40000.0 * u(rng);
  const double f0 = fs * (0.02 + 0.28 * u(rng));
  c.bw = fs * (0.005 + 0.035 * u(rng));
  const int m = static_cast<int>(3 * u(rng));  // 0, 1, 2
  c.many_constraints = trial % 4 == 3;
  const int nk = c.many_constraints ? 24 + static_cast<int>(17 * u(rng))  // 24..40
                                    : 8 + static_cast<int>(33 * u(rng));  // 8..40
  c.spec = QFilterSpec::paper_notch_bandwidth(fs, f0, c.bw, m, nk);
  if (c.many_constraints) {
    // 62 more bounds of -6 .. -12 dB on a grid outside the pass band |f - f0| < 3 bw of Q.
    int added = 0;
    for (int i = 1; added < 62 && i < 400; ++i) {
      const double f = 0.5 * fs * i / 400.0;
      if (std::abs(f - f0) < 3.0 * c.bw || i % 3 != 0) continue;
      c.spec.bounds.push_back(QPointBound{f, -6.0 - 6.0 * u(rng)});
      ++added;
    }
    while (static_cast<int>(c.spec.bounds.size()) < 64)
      c.spec.bounds.push_back(QPointBound{0.5 * fs * u(rng) * 0.01, -20.0});  // near DC, loose
  }
  return c;
}

}  // namespace

TEST_CASE("20 random configurations: the reduced form agrees with CSDP on its SDPA export",
          "[qfilter][reduced][random][csdp]") {
  if (!qshape::testing::require_csdp()) return;
  std::mt19937 rng(20120917);
  int optimal = 0, infeasible = 0, with_64 = 0;
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const RandomCase c = random_case(rng, trial);
    const QFilterSpec& spec = c.spec;
    INFO("trial " << trial << ": fs " << spec.sample_rate_hz << " bw " << c.bw << " m "
                  << spec.delay << " nk " << spec.fir_order << " constraints "
                  << spec.bounds.size());
    const QFilterDesign reduced = design_optimal_qfilter(spec);
    // CSDP solves the conic dual of the reduced form (optimal value -gamma); its own primal is
    // our reduced problem, so CSDP's "primal infeasible" (return code 1) is our infeasible spec.
    const QFilterReducedSdpaDual dual =
        build_qfilter_reduced_sdpa_dual(build_qfilter_reduced_problem(spec));
    const qshape::testing::CsdpResult csdp = qshape::testing::run_csdp(dual.problem);
    INFO(reduced.message << " / csdp return code " << csdp.return_code << "\n" << csdp.log);
    if (spec.bounds.size() == 64) ++with_64;
    if (csdp.return_code == 1) {
      CHECK(reduced.status == QFilterStatus::infeasible);
      ++infeasible;
      std::printf("qfilter random %2d (m=%d nk=%2d p=%2zu): both infeasible\n", trial, spec.delay,
                  spec.fir_order, spec.bounds.size());
      continue;
    }
    // Return code 0: CSDP's default tolerances met (relative gap and infeasibilities 1e-8).
    REQUIRE(csdp.return_code == 0);
    REQUIRE(csdp.outcome == qshape::testing::CsdpOutcome::solved);
    REQUIRE(reduced.status == QFilterStatus::optimal);
    const double gamma_csdp = dual.gamma(csdp.x);
    const double rel = std::abs(reduced.gamma - gamma_csdp) / gamma_csdp;
    worst = std::max(worst, rel);
    std::printf(
        "qfilter random %2d (m=%d nk=%2d p=%2zu): gamma qshape %.10f CSDP %.10f rel %.2e (%s)\n",
        trial, spec.delay, spec.fir_order, spec.bounds.size(), reduced.gamma, gamma_csdp, rel,
        reduced.solver_backend.c_str());
    // Both stop at a relative gap of 1e-8 (CSDP's objtol, qshape's gap_rel): each gamma is within
    // about 1e-8 (1 + 2 gamma) of the optimum, so the two agree to the sum of the two.
    CHECK(std::abs(reduced.gamma - gamma_csdp) <= 2e-8 * (1.0 + 2.0 * gamma_csdp));
    CHECK(reduced.solver_backend == "diagonal_sum");
    CHECK(reduced.verification.lmi_check == CheckOutcome::passed);
    CHECK(reduced.verification.overall() == CheckOutcome::passed);
    ++optimal;
  }
  std::printf(
      "qfilter random vs CSDP: %d optimal, %d infeasible, %d with 64 constraints, worst "
      "rel %.2e\n",
      optimal, infeasible, with_64, worst);
  CHECK(optimal >= 15);
  CHECK(with_64 == 5);
}
