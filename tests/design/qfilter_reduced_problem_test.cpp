// The reduced (P-free) form of the optimal Q-filter problem: its structure, the maps x -> taps,
// gamma, P, and agreement with the P form (an independent formulation solved by the generic
// engine) on small cases, for the paper's objective and the sensitivity objectives.
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "qshape/filters/qdesign/qfilter_reduced_problem.hpp"
#include "qshape/solver/diagonal_sum_structure.hpp"
#include "qshape/solver/kkt_backend.hpp"

using namespace qshape::filters;
using qshape::solver::BackendKind;

namespace {

QFilterSolveOptions reduced_dense() {
  QFilterSolveOptions o;
  o.formulation = QFilterFormulation::reduced;
  o.solver.backend = BackendKind::dense;
  return o;
}

QFilterSolveOptions p_form_options() {
  QFilterSolveOptions o;
  o.formulation = QFilterFormulation::p_form;
  return o;
}

double max_eigenvalue(const Eigen::MatrixXd& m) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m, Eigen::EigenvaluesOnly)
      .eigenvalues()
      .maxCoeff();
}

QFilterSpec paper_row(int m, int nk) {
  return QFilterSpec::paper_notch(26400.0, 1000.0, 0.952400111309246, m, nk);
}

// W = (1 - 0.5 z^-1) / (1 - 0.2 z^-1), a stable weight without zeros on the unit circle.
QFilterSpec weighted(QFilterSpec spec) {
  spec.objective = QFilterObjective::weighted_sensitivity_hinf;
  spec.weight = TransferFunction({1.0, -0.5}, {1.0, -0.2}, spec.sample_time());
  return spec;
}

}  // namespace

TEST_CASE("reduced problem has the diagonal-sum structure of the structured backend",
          "[qfilter][reduced]") {
  for (auto objective : {QFilterObjective::k_hinf, QFilterObjective::sensitivity_hinf,
                         QFilterObjective::weighted_sensitivity_hinf}) {
    QFilterSpec spec = paper_row(2, 7);
    spec.bounds.push_back(QPointBound{3000.0, -20.0});
    spec.objective = objective;
    if (objective == QFilterObjective::weighted_sensitivity_hinf) spec = weighted(spec);
    const QFilterReducedProblem r = build_qfilter_reduced_problem(spec);
    INFO("objective " << static_cast<int>(objective));
    const auto mismatch = qshape::solver::diagonal_sum_mismatch(r.problem);
    INFO((mismatch ? *mismatch : std::string("structure ok")));
    CHECK(!mismatch);
    // The sensitivity objectives' beta carries the equaliser of the notch's two poles (radius
    // 0.952): n = 24 taps each for |r|^(n+1) <= 0.3, capped at N = 8 (qfilter_reduced_problem.hpp).
    const int equaliser = objective == QFilterObjective::k_hinf ? 0 : 2 * 8;
    const int deg_beta = equaliser + (objective == QFilterObjective::k_hinf             ? 0
                                      : objective == QFilterObjective::sensitivity_hinf ? 2
                                                                                        : 3);
    CHECK(r.layout.fir_length == 8 + deg_beta);
    CHECK(r.layout.range_rows == deg_beta);
    CHECK(r.problem.num_variables() == qshape::solver::svec_size(r.layout.fir_length + 1));
    CHECK(r.problem.num_equalities() == r.layout.fir_length + deg_beta + 2);
    CHECK(r.problem.cones.size() == 4);
  }
}

// The equaliser D of the sensitivity objectives, evaluated on the unit circle from its
// definition: beta / a is still B_nf / A_nf, and |a| = |A_nf D| varies by at most
// ((1 + 0.3) / (1 - 0.3))^2 (each notch pole r contributes |1 - (r e^{-jw})^(n+1)|, within
// 1 -+ |r|^(n+1) <= 1 -+ 0.3), against |A_nf|'s factor of about 170 for the paper's notch.
TEST_CASE("the equaliser keeps g / a and flattens |a| on the unit circle", "[qfilter][reduced]") {
  QFilterSpec spec = paper_row(2, 63);
  spec.objective = QFilterObjective::sensitivity_hinf;
  const ReducedFirFactors f = reduced_fir_factors(spec);
  const int n = static_cast<int>(std::ceil(std::log(0.3) / std::log(0.952400111309246))) - 1;
  REQUIRE(n == 24);
  CHECK(f.equaliser.degree() == 2 * n);
  CHECK(f.denominator.degree() == 2 + 2 * n);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double a_min = kInf, a_max = 0.0, plain_min = kInf, plain_max = 0.0, ratio_error = 0.0;
  for (int i = 0; i <= 20000; ++i) {
    const double w = std::numbers::pi * i / 20000.0;
    const std::complex<double> ratio =
        f.numerator.evaluate_unit_circle(w) / f.denominator.evaluate_unit_circle(w);
    const std::complex<double> notch = spec.notch_numerator.evaluate_unit_circle(w) /
                                       spec.notch_denominator.evaluate_unit_circle(w);
    ratio_error = std::max(ratio_error, std::abs(ratio - notch));
    const double a = std::abs(f.denominator.evaluate_unit_circle(w));
    const double plain = std::abs(spec.notch_denominator.evaluate_unit_circle(w));
    a_min = std::min(a_min, a);
    a_max = std::max(a_max, a);
    plain_min = std::min(plain_min, plain);
    plain_max = std::max(plain_max, plain);
  }
  INFO("|a| from " << a_min << " to " << a_max << "; |A_nf| from " << plain_min << " to "
                   << plain_max);
  CHECK(ratio_error <= 1e-12);
  CHECK(a_max / a_min <= std::pow(1.3 / 0.7, 2) * (1.0 + 1e-9));
  CHECK(plain_max / plain_min >= 100.0);
  // The paper's objective has no denominator to equalise.
  spec.objective = QFilterObjective::k_hinf;
  CHECK(reduced_fir_factors(spec).equaliser.degree() == 0);
}

TEST_CASE("diagonal recursion inverts P -> E'PE - Phi'PPhi", "[qfilter][reduced]") {
  std::mt19937 rng(5);
  std::normal_distribution<double> n01;
  for (int order : {1, 2, 5, 17}) {
    Eigen::MatrixXd a(order, order);
    for (int i = 0; i < order; ++i)
      for (int j = 0; j < order; ++j) a(i, j) = n01(rng);
    const Eigen::MatrixXd p = a + a.transpose();
    Eigen::MatrixXd z = Eigen::MatrixXd::Zero(order + 1, order + 1);
    z.topLeftCorner(order, order) += p;      // E'PE
    z.bottomRightCorner(order, order) -= p;  // -Phi'PPhi
    // Every diagonal sum of Z vanishes (the range characterisation).
    for (int k = 0; k <= order; ++k) CHECK(std::abs(z.diagonal(-k).sum()) <= 1e-12);
    CHECK((p_from_diagonal_sums(z) - p).cwiseAbs().maxCoeff() <= 1e-12);
  }
}

TEST_CASE("reduced certificate LMI of k_hinf is the LMI (18)", "[qfilter][reduced]") {
  const QFilterSpec spec = paper_row(2, 6);
  std::mt19937 rng(9);
  std::normal_distribution<double> n01;
  Eigen::VectorXd taps(7);
  for (int i = 0; i < 7; ++i) taps(i) = n01(rng);
  Eigen::MatrixXd a(6, 6);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) a(i, j) = n01(rng);
  const Eigen::MatrixXd p = a * a.transpose();
  const Eigen::MatrixXd ours = reduced_certificate_lmi(spec, taps, 1.7, p);
  const Eigen::MatrixXd brl = brl_lmi(fir_realisation(6, spec.sample_time()), taps, 1.7, p);
  REQUIRE(ours.rows() == brl.rows());
  CHECK((ours - brl).cwiseAbs().maxCoeff() <= 1e-14);
}

TEST_CASE("P-form solution maps into the reduced problem and back", "[qfilter][reduced]") {
  for (auto objective : {QFilterObjective::k_hinf, QFilterObjective::sensitivity_hinf}) {
    QFilterSpec spec = paper_row(2, 8);
    spec.objective = objective;
    const QFilterDesign d = design_optimal_qfilter(spec, p_form_options());
    REQUIRE(d.status == QFilterStatus::optimal);
    const QFilterReducedProblem r = build_qfilter_reduced_problem(spec);
    // For the sensitivity objective the P of (18) lives in another realisation; build the
    // reduced certificate's P from the reduced solve instead and compare the point round trip.
    Eigen::MatrixXd p = d.p;
    if (objective != QFilterObjective::k_hinf) {
      const QFilterDesign dr = design_optimal_qfilter(spec, reduced_dense());
      REQUIRE(dr.status == QFilterStatus::optimal);
      p = dr.p;
    }
    const Eigen::VectorXd x = r.point(d.taps, d.gamma, p);
    const Eigen::VectorXd residual = r.problem.A * x - r.problem.b;
    INFO("objective " << static_cast<int>(objective));
    CHECK(residual.cwiseAbs().maxCoeff() <= 1e-9);
    CHECK(r.gamma(x) == Approx(d.gamma).epsilon(1e-15));
    CHECK((r.taps(x) - d.taps).cwiseAbs().maxCoeff() <= 1e-9);
    CHECK((r.p(x) - p).cwiseAbs().maxCoeff() <= 1e-9 * (1.0 + p.cwiseAbs().maxCoeff()));
  }
}

// Each case is solved in the reduced form twice, on the generic dense backend and on the default
// (structured diagonal_sum) backend, and both are compared with the P form.
TEST_CASE("reduced form (dense and default backends) and P form agree to 1e-7 on small cases",
          "[qfilter][reduced]") {
  struct Case {
    int m, nk;
    QFilterObjective objective;
    bool extra_constraint;
  };
  const Case cases[] = {
      {2, 3, QFilterObjective::k_hinf, false},
      {2, 8, QFilterObjective::k_hinf, true},
      {0, 12, QFilterObjective::k_hinf, true},
      {1, 5, QFilterObjective::sensitivity_hinf, false},
      {2, 10, QFilterObjective::sensitivity_hinf, true},
      {0, 6, QFilterObjective::sensitivity_hinf, false},
      {2, 9, QFilterObjective::weighted_sensitivity_hinf, false},
      {1, 12, QFilterObjective::weighted_sensitivity_hinf, true},
  };
  double worst = 0.0;
  for (const Case& c : cases) {
    QFilterSpec spec = paper_row(c.m, c.nk);
    spec.objective = c.objective;
    if (c.objective == QFilterObjective::weighted_sensitivity_hinf) spec = weighted(spec);
    if (c.extra_constraint) spec.bounds.push_back(QPointBound{2500.0, -15.0});
    INFO("m " << c.m << " nk " << c.nk << " objective " << static_cast<int>(c.objective));
    const QFilterDesign full = design_optimal_qfilter(spec, p_form_options());
    REQUIRE(full.status == QFilterStatus::optimal);
    for (const QFilterSolveOptions& options : {reduced_dense(), QFilterSolveOptions{}}) {
      const QFilterDesign reduced = design_optimal_qfilter(spec, options);
      INFO(reduced.solver_backend << ": " << reduced.message << " / " << full.message);
      CHECK(reduced.status == QFilterStatus::optimal);
      if (!has_design(reduced.status)) continue;
      CHECK(reduced.formulation == QFilterFormulation::reduced);
      const double rel = std::abs(reduced.gamma - full.gamma) / full.gamma;
      worst = std::max(worst, rel);
      std::printf(
          "qfilter reduced (%s) vs P form (m=%d nk=%2d obj=%d): %.10f vs %.10f rel %.2e, "
          "%d/%d it, %.3f/%.3f s\n",
          reduced.solver_backend.c_str(), c.m, c.nk, static_cast<int>(c.objective), reduced.gamma,
          full.gamma, rel, reduced.iterations, full.iterations, reduced.solve_time_s,
          full.solve_time_s);
      // The sensitivity objectives go through g / a (qfilter_reduced_problem.hpp), whose notch
      // poles near the unit circle amplify the engine's 1e-8 feasibility residuals in gamma
      // (about 1e-7 seen at m 2, nk 10); their bound is the verification's 1e-6 of (17).
      CHECK(rel <= (c.objective == QFilterObjective::k_hinf ? 1e-7 : 1e-6));
      const QFilterVerification& v = reduced.verification;
      INFO("lmi " << v.lmi_max_eigenvalue << " causality " << v.causality_residual);
      CHECK(v.lmi_certificate == (c.objective == QFilterObjective::k_hinf
                                      ? LmiCertificate::bounded_real_18
                                      : LmiCertificate::reduced_fir_kyp));
      CHECK(v.lmi_check == CheckOutcome::passed);
      CHECK(v.lmi_max_eigenvalue <= 1e-7 * reduced.gamma);
      CHECK(v.constraints_check == CheckOutcome::passed);
      CHECK(v.causality_check == CheckOutcome::passed);
      CHECK(v.overall() == CheckOutcome::passed);
      if (c.objective == QFilterObjective::k_hinf) {
        CHECK(v.hinf_k_check == CheckOutcome::passed);
        // The reduced P is a P of (18) itself: check it independently of verify_qfilter.
        const Eigen::MatrixXd m = brl_lmi(fir_realisation(c.nk, spec.sample_time()), reduced.taps,
                                          reduced.gamma, reduced.p);
        CHECK(max_eigenvalue(m) <= 1e-7 * reduced.gamma);
      } else {
        CHECK(v.objective_check == CheckOutcome::passed);
      }
    }
  }
  std::printf("qfilter reduced vs P form: worst relative gamma difference %.2e\n", worst);
}

// At m = 0 the sensitivity objective's notch poles amplify the engine's cone violation ~1e4 times
// in the achieved ||1 - z^-m Q||_inf (qfilter_optimal.cpp), so that some designs solved to the
// default 1e-8 missed gamma by more than 1e-6 and are solved again with tighter tolerances. Every
// design must meet the check against the level-set norm of its own Q, and its gamma must agree
// with the P form (the independent route).
TEST_CASE("sensitivity objective at m = 0: the achieved norm is gamma to 1e-6 for every nk",
          "[qfilter][reduced]") {
  int solved_again = 0;
  for (int nk = 4; nk <= 12; ++nk) {
    QFilterSpec spec = paper_row(0, nk);
    spec.objective = QFilterObjective::sensitivity_hinf;
    const QFilterDesign full = design_optimal_qfilter(spec, p_form_options());
    const QFilterDesign reduced = design_optimal_qfilter(spec);
    INFO("nk " << nk << ": " << reduced.message << " / " << full.message);
    REQUIRE(full.status == QFilterStatus::optimal);
    CHECK(reduced.status == QFilterStatus::optimal);
    const QFilterVerification& v = reduced.verification;
    const double achieved = std::abs(v.hinf_sensitivity_factor - reduced.gamma) / reduced.gamma;
    INFO("achieved " << v.hinf_sensitivity_factor << " gamma " << reduced.gamma << " rel "
                     << achieved << ", P form " << full.gamma);
    CHECK(v.objective_check == CheckOutcome::passed);
    CHECK(achieved <= 1e-6);
    CHECK(std::abs(reduced.gamma - full.gamma) <= 1e-6 * full.gamma);
    if (reduced.message.find("solved again") != std::string::npos) ++solved_again;
  }
  std::printf("sensitivity objective at m = 0: %d of 9 designs solved again\n", solved_again);
}

// W = 0.5 (1 + z^-1) / (1 - 0.2 z^-1) vanishes at Nyquist, where |Q| is also bounded. (The generic
// dense backend stalls on this reduced problem at almost_optimal; the structured one solves it.)
TEST_CASE("reduced form with a weight vanishing at Nyquist agrees with the P form",
          "[qfilter][reduced]") {
  QFilterSpec spec = paper_row(2, 9);
  spec.objective = QFilterObjective::weighted_sensitivity_hinf;
  spec.weight = TransferFunction({0.5, 0.5}, {1.0, -0.2}, spec.sample_time());
  const QFilterDesign full = design_optimal_qfilter(spec, p_form_options());
  const QFilterDesign reduced = design_optimal_qfilter(spec);
  INFO(reduced.message << " / " << full.message);
  REQUIRE(full.status == QFilterStatus::optimal);
  REQUIRE(reduced.status == QFilterStatus::optimal);
  const double rel = std::abs(reduced.gamma - full.gamma) / full.gamma;
  std::printf("qfilter reduced (%s) vs P form, W(-1) = 0: %.10f vs %.10f rel %.2e\n",
              reduced.solver_backend.c_str(), reduced.gamma, full.gamma, rel);
  CHECK(rel <= 1e-7);
  CHECK(reduced.verification.overall() == CheckOutcome::passed);
}

TEST_CASE("reduced form: infeasible specification is a status naming the constraints",
          "[qfilter][reduced]") {
  for (auto objective : {QFilterObjective::k_hinf, QFilterObjective::sensitivity_hinf}) {
    QFilterSpec spec = QFilterSpec::paper_notch(26400.0, 3000.0, 0.928600166963868, 1, 1);
    spec.objective = objective;
    const QFilterDesign d = design_optimal_qfilter(spec, reduced_dense());
    INFO(d.message);
    CHECK(d.status == QFilterStatus::infeasible);
    CHECK(d.message.find("bounds[0]") != std::string::npos);
    CHECK(d.message.find("bounds[1]") != std::string::npos);
    CHECK(d.formulation == QFilterFormulation::reduced);
  }
}

TEST_CASE("solve options: formulation and backend validation", "[qfilter][reduced]") {
  QFilterSolveOptions o = p_form_options();
  o.solver.backend = BackendKind::diagonal_sum;
  CHECK_THROWS_WITH(o.validate(), Catch::Contains("options.solver.backend"));
  CHECK_THROWS_WITH(design_optimal_qfilter(paper_row(2, 4), o),
                    Catch::Contains("options.solver.backend"));
  QFilterSolveOptions defaults;
  CHECK(defaults.formulation == QFilterFormulation::reduced);
  CHECK(default_reduced_backend() == BackendKind::diagonal_sum);
  // The automatic selection finds the structure in the built problem by itself.
  CHECK(qshape::solver::select_backend(build_qfilter_reduced_problem(paper_row(2, 16)).problem) ==
        default_reduced_backend());
  CHECK(design_optimal_qfilter(paper_row(2, 16)).solver_backend == "diagonal_sum");
  CHECK_NOTHROW(defaults.validate());
  // Bad spec fields are still named.
  QFilterSpec bad = paper_row(7, 4);
  CHECK_THROWS_WITH(build_qfilter_reduced_problem(bad), Catch::Contains("delay"));
}
