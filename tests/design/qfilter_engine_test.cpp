// The optimal Q filter solved by qshape's conic engine in the P form of (18) (the reduced form,
// the default, has its own tests in qfilter_reduced_*_test.cpp): reference optima, agreement
// with CSDP on the SDPA export, equivalent formulations, the sensitivity objectives,
// infeasibility and the smallest feasible nk.
#include <cmath>
#include <cstdio>
#include <random>

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include "qfilter_csdp_support.hpp"
#include "qfilter_reference_support.hpp"
#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "test_data.hpp"

using namespace qshape::filters;
using qshape::testing::CsdpOutcome;

namespace {

QFilterSolveOptions p_form() {
  QFilterSolveOptions o;
  o.formulation = QFilterFormulation::p_form;
  return o;
}

void require_verified(const QFilterDesign& d) {
  const QFilterVerification& v = d.verification;
  INFO("hinf_k " << v.hinf_k << " gamma " << d.gamma << " lmi " << v.lmi_max_eigenvalue
                 << " causality " << v.causality_residual);
  CHECK(v.constraints_check == CheckOutcome::passed);
  CHECK(v.causality_check == CheckOutcome::passed);
  CHECK(v.lmi_check == CheckOutcome::passed);
  CHECK(v.overall() == CheckOutcome::passed);
}

}  // namespace

TEST_CASE("reference.csv rows with nk <= 32 by the engine", "[qfilter][engine][reference]") {
  QSHAPE_REQUIRE_SHARED(csv, "qfilter/reference.csv");
  int checked = 0;
  for (const auto& row : qshape::testing::read_qfilter_reference(csv)) {
    if (row.nk > 32) continue;
    INFO("reference.csv line " << row.line << ": f0 " << row.f0_hz << " m " << row.m << " nk "
                               << row.nk);
    const QFilterDesign d = design_optimal_qfilter(row.spec(), p_form());
    INFO(d.message);
    if (!row.feasible) {
      REQUIRE(d.status == QFilterStatus::infeasible);
      REQUIRE(d.message.find("bounds[1]") != std::string::npos);
      std::printf("qfilter engine line %2d (m=%d nk=%3d): infeasible, %d iterations, %.3f s\n",
                  row.line, row.m, row.nk, d.iterations, d.solve_time_s);
    } else {
      REQUIRE(d.status == QFilterStatus::optimal);
      const double rel = std::abs(d.gamma - row.gamma) / row.gamma;
      std::printf(
          "qfilter engine line %2d (m=%d nk=%3d): gamma %.10f ref %.8f rel %.2e, %d it, %.3f s\n",
          row.line, row.m, row.nk, d.gamma, row.gamma, rel, d.iterations, d.solve_time_s);
      CHECK(rel <= 1e-6);
      CHECK(d.verification.hinf_k_check == CheckOutcome::passed);
      require_verified(d);
    }
    ++checked;
  }
  REQUIRE(checked >= 10);
}

TEST_CASE("reference.csv rows with nk > 32 by the engine (minutes)",
          "[.slow][qfilter][engine][reference]") {
  QSHAPE_REQUIRE_SHARED(csv, "qfilter/reference.csv");
  for (const auto& row : qshape::testing::read_qfilter_reference(csv)) {
    if (row.nk <= 32) continue;
    const QFilterDesign d = design_optimal_qfilter(row.spec(), p_form());
    REQUIRE(d.status == QFilterStatus::optimal);
    const double rel = std::abs(d.gamma - row.gamma) / row.gamma;
    std::printf(
        "qfilter engine line %2d (m=%d nk=%3d): gamma %.10f ref %.8f rel %.2e, %d it, %.3f s\n",
        row.line, row.m, row.nk, d.gamma, row.gamma, rel, d.iterations, d.solve_time_s);
    CHECK(rel <= 1e-6);
    require_verified(d);
  }
}

TEST_CASE("5 random configurations: engine gamma agrees with CSDP on the SDPA export",
          "[qfilter][engine][csdp]") {
  if (!qshape::testing::require_csdp()) return;
  std::mt19937 rng(2012);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int compared = 0;
  for (int trial = 0; trial < 5; ++trial) {
    const double fs = 20000.0 + 10000.0 * u(rng);
    const double f0 = fs * (0.03 + 0.3 * u(rng));
    const double alpha = 0.9 + 0.08 * u(rng);
    const int m = static_cast<int>(3 * u(rng));  // 0..2
    const int nk = 4 + static_cast<int>(12 * u(rng));
    QFilterSpec spec = QFilterSpec::paper_notch(fs, f0, alpha, m, nk);
    spec.bounds.push_back(QPointBound{std::min(fs / 2, 1.8 * f0), -10.0 - 10.0 * u(rng)});
    if (trial % 2 == 1) spec.objective = QFilterObjective::sensitivity_hinf;
    INFO("trial " << trial << ": fs " << fs << " f0 " << f0 << " alpha " << alpha << " m " << m
                  << " nk " << nk);
    const QFilterDesign ours = design_optimal_qfilter(spec, p_form());
    const QFilterConicProblem exported = build_qfilter_sdpa_problem(spec);
    const auto r = qshape::testing::run_csdp(exported.problem);
    if (r.outcome == CsdpOutcome::infeasible) {
      REQUIRE(ours.status == QFilterStatus::infeasible);
      continue;
    }
    REQUIRE(r.outcome == CsdpOutcome::solved);
    REQUIRE(ours.status == QFilterStatus::optimal);
    const double gamma_csdp = exported.gamma(r.x);
    const double rel = std::abs(ours.gamma - gamma_csdp) / gamma_csdp;
    std::printf("qfilter random %d (m=%d nk=%2d %s): gamma engine %.10f csdp %.10f rel %.2e\n",
                trial, m, nk, trial % 2 ? "sens" : "k", ours.gamma, gamma_csdp, rel);
    CHECK(rel <= 1e-6);
    require_verified(ours);
    ++compared;
  }
  REQUIRE(compared >= 3);
}

TEST_CASE("P form with and without the explicit P >= 0 block, rows and substitution: same gamma",
          "[qfilter][engine]") {
  for (auto objective : {QFilterObjective::k_hinf, QFilterObjective::sensitivity_hinf}) {
    QFilterSpec spec = QFilterSpec::paper_notch(26400.0, 3000.0, 0.928600166963868, 1, 8);
    spec.objective = objective;
    const QFilterDesign plain = design_optimal_qfilter(spec, p_form());
    spec.lmi_form = LmiForm::p_form_with_positivity;
    const QFilterDesign positive = design_optimal_qfilter(spec, p_form());
    spec.causality = CausalityForm::substituted;
    const QFilterDesign substituted = design_optimal_qfilter(spec, p_form());
    REQUIRE(plain.status == QFilterStatus::optimal);
    REQUIRE(positive.status == QFilterStatus::optimal);
    REQUIRE(substituted.status == QFilterStatus::optimal);
    CHECK(positive.gamma == Approx(plain.gamma).epsilon(1e-7));
    CHECK(substituted.gamma == Approx(plain.gamma).epsilon(1e-7));
    // P of the plain form is positive semidefinite although not constrained to be.
    const double min_eig =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(plain.p).eigenvalues().minCoeff();
    CHECK(min_eig >= -1e-7 * plain.gamma);
  }
  // nk = 1 reference row (m = 1, f0 = 3000) is infeasible in every form.
  QFilterSpec bad = QFilterSpec::paper_notch(26400.0, 3000.0, 0.928600166963868, 1, 1);
  bad.lmi_form = LmiForm::p_form_with_positivity;
  REQUIRE(design_optimal_qfilter(bad, p_form()).status == QFilterStatus::infeasible);
}

TEST_CASE("sensitivity objectives: gamma is ||W (1 - z^-m Q)||_inf", "[qfilter][engine]") {
  QFilterSpec spec = QFilterSpec::paper_notch(26400.0, 1000.0, 0.952400111309246, 2, 16);
  const QFilterDesign k_design = design_optimal_qfilter(spec, p_form());
  spec.objective = QFilterObjective::sensitivity_hinf;
  const QFilterDesign s_design = design_optimal_qfilter(spec, p_form());
  REQUIRE(k_design.status == QFilterStatus::optimal);
  REQUIRE(s_design.status == QFilterStatus::optimal);
  CHECK(s_design.verification.objective_check == CheckOutcome::passed);
  require_verified(s_design);
  // The exact objective can only do better on the sensitivity peak than the paper's proxy.
  CHECK(s_design.gamma <= k_design.verification.hinf_sensitivity_factor * (1 + 1e-7));
  // Weighted: W = 0.5 (1 + z^-1)/(1 - 0.2 z^-1), a stable low-pass weight.
  spec.objective = QFilterObjective::weighted_sensitivity_hinf;
  spec.weight = TransferFunction({0.5, 0.5}, {1.0, -0.2}, spec.sample_time());
  const QFilterDesign w_design = design_optimal_qfilter(spec, p_form());
  REQUIRE(w_design.status == QFilterStatus::optimal);
  CHECK(w_design.verification.objective_check == CheckOutcome::passed);
  require_verified(w_design);
}

TEST_CASE("smallest feasible nk", "[qfilter][engine]") {
  QFilterSpec a = QFilterSpec::paper_notch(26400.0, 1000.0, 0.952400111309246, 2, 2);
  const FirOrderSearch sa = find_smallest_feasible_fir_order(a, 64);
  CHECK(sa.fir_order == 3);  // reference.csv: nk = 2 infeasible, nk = 3 optimal
  QFilterSpec b = QFilterSpec::paper_notch(26400.0, 3000.0, 0.928600166963868, 1, 1);
  const FirOrderSearch sb = find_smallest_feasible_fir_order(b, 64);
  CHECK(sb.fir_order == 2);  // nk = 1 infeasible, nk = 2 optimal
  // Unreachable bounds: -60 dB at four frequencies with at most 2 taps.
  QFilterSpec c = b;
  c.bounds = {QPointBound{0, -60}, QPointBound{2000, -60}, QPointBound{6000, -60},
              QPointBound{13200, -60}};
  const FirOrderSearch sc = find_smallest_feasible_fir_order(c, 2);
  CHECK(sc.fir_order == -1);
}
