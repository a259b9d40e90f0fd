// 20 seeded random configurations of the paper's problem (k_hinf): the reduced form on its
// default backend against the P form of (18) on the generic engine, gamma to 1e-7 relative and
// the same feasibility verdict; five of them carry 64 frequency constraints.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include <catch2/catch.hpp>

#include "qshape/filters/qdesign/qfilter_design.hpp"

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
      c.spec.constraints.push_back({f, -6.0 - 6.0 * u(rng)});
      ++added;
    }
    while (static_cast<int>(c.spec.constraints.size()) < 64)
      c.spec.constraints.push_back({0.5 * fs * u(rng) * 0.01, -20.0});  // near DC, loose
  }
  return c;
}

}  // namespace

TEST_CASE("20 random configurations: reduced form and P form agree to 1e-7",
          "[qfilter][reduced][random]") {
  std::mt19937 rng(20120917);
  QFilterSolveOptions generic;
  generic.formulation = QFilterFormulation::p_form;  // generic engine (select_backend)
  int optimal = 0, infeasible = 0, with_64 = 0;
  double worst = 0.0, time_reduced = 0.0, time_p = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const RandomCase c = random_case(rng, trial);
    const QFilterSpec& spec = c.spec;
    INFO("trial " << trial << ": fs " << spec.sample_rate_hz << " bw " << c.bw << " m "
                  << spec.delay << " nk " << spec.fir_order << " constraints "
                  << spec.constraints.size());
    const QFilterDesign reduced = design_optimal_qfilter(spec);
    const QFilterDesign full = design_optimal_qfilter(spec, generic);
    INFO(reduced.message << " / " << full.message);
    time_reduced += reduced.solve_time_s;
    time_p += full.solve_time_s;
    if (spec.constraints.size() == 64) ++with_64;
    if (full.status == QFilterStatus::infeasible) {
      CHECK(reduced.status == QFilterStatus::infeasible);
      ++infeasible;
      std::printf("qfilter random %2d (m=%d nk=%2d p=%2zu): both infeasible\n", trial, spec.delay,
                  spec.fir_order, spec.constraints.size());
      continue;
    }
    CHECK(full.status == QFilterStatus::optimal);
    CHECK(reduced.status == QFilterStatus::optimal);
    if (!has_design(full.status)) {
      std::printf("qfilter random %2d (m=%d nk=%2d p=%2zu): P form status %s, reduced %s\n", trial,
                  spec.delay, spec.fir_order, spec.constraints.size(),
                  std::string(to_string(full.status)).c_str(),
                  std::string(to_string(reduced.status)).c_str());
      continue;
    }
    if (!has_design(reduced.status)) {
      std::printf("qfilter random %2d (m=%d nk=%2d p=%2zu): reduced status %s (%s)\n", trial,
                  spec.delay, spec.fir_order, spec.constraints.size(),
                  std::string(to_string(reduced.status)).c_str(), reduced.solver_backend.c_str());
      continue;
    }
    const double rel = std::abs(reduced.gamma - full.gamma) / full.gamma;
    worst = std::max(worst, rel);
    std::printf(
        "qfilter random %2d (m=%d nk=%2d p=%2zu): gamma reduced %.10f P %.10f rel %.2e, "
        "%.3f s (%s) vs %.3f s (%s)\n",
        trial, spec.delay, spec.fir_order, spec.constraints.size(), reduced.gamma, full.gamma, rel,
        reduced.solve_time_s, reduced.solver_backend.c_str(), full.solve_time_s,
        full.solver_backend.c_str());
    CHECK(rel <= 1e-7);
    CHECK(reduced.solver_backend == "diagonal_sum");
    CHECK(reduced.verification.lmi_check == CheckOutcome::passed);
    CHECK(reduced.verification.overall() == CheckOutcome::passed);
    ++optimal;
  }
  std::printf(
      "qfilter random: %d optimal, %d infeasible, %d with 64 constraints, worst rel %.2e, "
      "solve time reduced %.2f s, P form %.2f s\n",
      optimal, infeasible, with_64, worst, time_reduced, time_p);
  CHECK(optimal >= 15);
  CHECK(with_64 == 5);
}
