// Frequency bounds of a Q filter (frequency_bound.hpp): the sensitivity point bound designs a
// filter whose |1 - z^-m Q|, evaluated here by Horner from the returned Q, sits on the bound when
// active; the P form, the reduced form and CSDP on the SDPA export agree; the text parser.
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <variant>

#include <catch2/catch.hpp>

#include "qfilter_csdp_support.hpp"
#include "qshape/filters/qdesign/frequency_bound.hpp"
#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "qshape/filters/qdesign/qfilter_reduced_problem.hpp"

using namespace qshape::filters;
using qshape::testing::CsdpOutcome;

namespace {

constexpr double kFs = 26400.0;
constexpr double kBoundHz = 3000.0;

// sum_i c_i zinv^i by Horner, c in ascending powers of z^-1 (independent of Polynomial::evaluate).
std::complex<double> horner(const std::vector<double>& c, std::complex<double> zinv) {
  std::complex<double> acc = 0.0;
  for (auto it = c.rbegin(); it != c.rend(); ++it) acc = acc * zinv + *it;
  return acc;
}

// |1 - z^-m Q(z)| on the unit circle from Q's numerator and denominator.
double sensitivity_magnitude(const QFilterDesign& d, int delay, double hz) {
  const std::complex<double> zinv = std::polar(1.0, -2.0 * std::numbers::pi * hz / kFs);
  const std::complex<double> q =
      horner(d.q.numerator().coefficients(), zinv) / horner(d.q.denominator().coefficients(), zinv);
  return std::abs(1.0 - std::pow(zinv, delay) * q);
}

QFilterSpec base_spec() {
  return QFilterSpec::paper_notch(kFs, 1000.0, 0.952400111309246, 2, 12);
}

// The base spec with |1 - z^-m Q| at kBoundHz bounded 3 dB below its value in the unbounded
// design, so the bound is active.
QFilterSpec bounded_spec(double& unbounded_gamma, double& limit_db) {
  const QFilterSpec spec = base_spec();
  const QFilterDesign free_design = design_optimal_qfilter(spec);
  REQUIRE(free_design.status == QFilterStatus::optimal);
  unbounded_gamma = free_design.gamma;
  limit_db = 20.0 * std::log10(sensitivity_magnitude(free_design, spec.delay, kBoundHz)) - 3.0;
  QFilterSpec bounded = spec;
  bounded.bounds.push_back(SensitivityPointBound{kBoundHz, limit_db});
  return bounded;
}

}  // namespace

TEST_CASE("sensitivity point bound: active bound met exactly, both forms agree",
          "[qfilter][frequency_bound]") {
  double unbounded_gamma = 0.0, limit_db = 0.0;
  const QFilterSpec spec = bounded_spec(unbounded_gamma, limit_db);
  QFilterSolveOptions reduced_options;
  reduced_options.formulation = QFilterFormulation::reduced;
  QFilterSolveOptions p_options;
  p_options.formulation = QFilterFormulation::p_form;
  const QFilterDesign reduced = design_optimal_qfilter(spec, reduced_options);
  const QFilterDesign p_form = design_optimal_qfilter(spec, p_options);
  REQUIRE(reduced.status == QFilterStatus::optimal);
  REQUIRE(p_form.status == QFilterStatus::optimal);
  const double limit = std::pow(10.0, limit_db / 20.0);
  const double s_reduced = sensitivity_magnitude(reduced, spec.delay, kBoundHz);
  const double s_p = sensitivity_magnitude(p_form, spec.delay, kBoundHz);
  std::printf(
      "sensitivity bound %.6f dB at %g Hz: gamma unbounded %.10f, reduced %.10f, "
      "P form %.10f; |1 - z^-m Q| / bound - 1 = %.2e (reduced), %.2e (P form)\n",
      limit_db, kBoundHz, unbounded_gamma, reduced.gamma, p_form.gamma, s_reduced / limit - 1.0,
      s_p / limit - 1.0);
  CHECK(reduced.gamma > unbounded_gamma * (1.0 + 1e-6));  // the bound costs something: active
  CHECK(std::abs(s_reduced / limit - 1.0) <= 1e-6);
  CHECK(std::abs(s_p / limit - 1.0) <= 1e-6);
  CHECK(std::abs(reduced.gamma - p_form.gamma) <= 1e-6 * p_form.gamma);

  // The verification reports the bound by kind, with the value recomputed above.
  for (const QFilterDesign* d : {&reduced, &p_form}) {
    const auto& checks = d->verification.constraints;
    REQUIRE(checks.size() == 3);
    CHECK(checks[0].kind == "q");
    CHECK(checks[2].kind == "sensitivity");
    CHECK(checks[2].hz == kBoundHz);
    CHECK(checks[2].limit_db == limit_db);
    CHECK(checks[2].achieved_db ==
          Approx(20.0 * std::log10(sensitivity_magnitude(*d, spec.delay, kBoundHz))).margin(1e-9));
    CHECK(checks[2].outcome == CheckOutcome::passed);
    CHECK(d->verification.overall() == CheckOutcome::passed);
  }
}

TEST_CASE("sensitivity point bound: a violated bound fails the check",
          "[qfilter][frequency_bound]") {
  const QFilterSpec spec = base_spec();
  const QFilterDesign d = design_optimal_qfilter(spec);
  REQUIRE(d.status == QFilterStatus::optimal);
  const double s_db = 20.0 * std::log10(sensitivity_magnitude(d, spec.delay, kBoundHz));
  const ConstraintCheck below = check_bound(SensitivityPointBound{kBoundHz, s_db - 0.1}, spec, d.q);
  const ConstraintCheck above = check_bound(SensitivityPointBound{kBoundHz, s_db + 0.1}, spec, d.q);
  CHECK(below.outcome == CheckOutcome::failed);
  CHECK(above.outcome == CheckOutcome::passed);
  CHECK(below.achieved_db == Approx(s_db).margin(1e-9));
}

TEST_CASE("sensitivity point bound: CSDP on the SDPA exports gives the same gamma",
          "[qfilter][frequency_bound][csdp]") {
  if (!qshape::testing::require_csdp()) return;
  double unbounded_gamma = 0.0, limit_db = 0.0;
  const QFilterSpec spec = bounded_spec(unbounded_gamma, limit_db);
  const QFilterDesign ours = design_optimal_qfilter(spec);
  REQUIRE(ours.status == QFilterStatus::optimal);
  const QFilterConicProblem p_sdpa = build_qfilter_sdpa_problem(spec);
  const QFilterReducedSdpaDual dual =
      build_qfilter_reduced_sdpa_dual(build_qfilter_reduced_problem(spec));
  const auto on_p = qshape::testing::run_csdp(p_sdpa.problem);
  const auto on_dual = qshape::testing::run_csdp(dual.problem);
  REQUIRE(on_p.outcome == CsdpOutcome::solved);
  REQUIRE(on_dual.outcome == CsdpOutcome::solved);
  const double gamma_p = p_sdpa.gamma(on_p.x);
  const double gamma_dual = dual.gamma(on_dual.x);
  std::printf(
      "sensitivity bound vs CSDP: qshape %.10f, csdp P form %.10f, csdp reduced dual "
      "%.10f\n",
      ours.gamma, gamma_p, gamma_dual);
  CHECK(std::abs(ours.gamma - gamma_p) <= 1e-6 * gamma_p);
  CHECK(std::abs(ours.gamma - gamma_dual) <= 1e-6 * gamma_dual);
}

TEST_CASE("frequency bound text: parse, print, round trip", "[qfilter][frequency_bound]") {
  const FrequencyBound bare = parse_frequency_bound("3000:-20");
  REQUIRE(std::holds_alternative<QPointBound>(bare));
  CHECK(std::get<QPointBound>(bare).hz == 3000.0);
  CHECK(std::get<QPointBound>(bare).limit_db == -20.0);
  const FrequencyBound q = parse_frequency_bound("q:0:-50");
  REQUIRE(std::holds_alternative<QPointBound>(q));
  CHECK(std::get<QPointBound>(q).limit() == Approx(std::pow(10.0, -2.5)).epsilon(1e-15));
  const FrequencyBound s = parse_frequency_bound(" Sensitivity : 3000 : 6 ");
  REQUIRE(std::holds_alternative<SensitivityPointBound>(s));
  CHECK(std::get<SensitivityPointBound>(s).hz == 3000.0);
  CHECK(std::get<SensitivityPointBound>(s).limit_db == 6.0);
  CHECK(kind_of(s) == "sensitivity");
  CHECK(to_string(s) == "sensitivity:3000:6");
  CHECK(to_string(bare) == "q:3000:-20");
  const FrequencyBound odd = SensitivityPointBound{1234.5678901234567, -0.1};
  const FrequencyBound back = parse_frequency_bound(to_string(odd));
  REQUIRE(std::holds_alternative<SensitivityPointBound>(back));
  CHECK(std::get<SensitivityPointBound>(back).hz == 1234.5678901234567);
  CHECK(std::get<SensitivityPointBound>(back).limit_db == -0.1);
  CHECK(frequency_bound_kinds() == "q, sensitivity, q-band, sensitivity-band");
}

TEST_CASE("frequency bound text: bad input names what is wrong", "[qfilter][frequency_bound]") {
  using Catch::Contains;
  CHECK_THROWS_WITH(parse_frequency_bound("band:1:2"),
                    Contains("unknown bound kind 'band'") && Contains("q, sensitivity"));
  CHECK_THROWS_WITH(parse_frequency_bound("sensitivity:3000"),
                    Contains("expected sensitivity:HZ:DB"));
  CHECK_THROWS_WITH(parse_frequency_bound("1:2:3"), Contains("expected [q:]HZ:DB"));
  CHECK_THROWS_WITH(parse_frequency_bound(""), Contains("expected [q:]HZ:DB"));
  CHECK_THROWS_WITH(parse_frequency_bound("q:abc:1"), Contains("hz: 'abc' is not a number"));
  CHECK_THROWS_WITH(parse_frequency_bound("sensitivity:1:inf"),
                    Contains("db: 'inf' is not a finite number"));
  CHECK_THROWS_WITH(parse_frequency_bound("q:1x:2"), Contains("hz: '1x' is not a number"));
  CHECK_THROWS_WITH(parse_frequency_bound("nan:2"), Contains("hz: 'nan' is not a finite number"));
}

TEST_CASE("frequency bound validation names the field", "[qfilter][frequency_bound]") {
  QFilterSpec spec = base_spec();
  spec.bounds.push_back(SensitivityPointBound{20000.0, 0.0});
  CHECK_THROWS_WITH(spec.validate(), Catch::Contains("QFilterSpec.bounds[2].hz"));
  spec.bounds[2] = SensitivityPointBound{3000.0, std::nan("")};
  CHECK_THROWS_WITH(spec.validate(), Catch::Contains("QFilterSpec.bounds[2].limit_db: NaN"));
  spec.bounds[2] = SensitivityPointBound{3000.0, 6.0};
  CHECK_NOTHROW(spec.validate());
}
