// The reduced Q-filter form on the structured backend with the HKM direction (psd_direction.hpp)
// against the NT direction of the same form, the reference optima of ../shared/qfilter and CSDP
// on the P-form SDPA export: gamma, the certificates, and the iteration counts.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include <catch2/catch.hpp>

#include "qfilter_csdp_support.hpp"
#include "qfilter_reference_support.hpp"
#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "test_data.hpp"

using namespace qshape::filters;
using qshape::solver::PsdDirection;
using qshape::testing::CsdpOutcome;

namespace {

QFilterSolveOptions reduced_with(QFilterDirection direction) {
  QFilterSolveOptions options;
  options.formulation = QFilterFormulation::reduced;
  options.direction = direction;
  return options;
}

// Iterations summed over the compared designs of one test.
struct IterationTally {
  int nt = 0;
  int hkm = 0;
};

// How closely two solvers agree on gamma. 1e-7 relative, except for the weighted objective,
// whose optimum here is degenerate (the same gamma for many notches): there NT, HKM and CSDP
// stop up to about 4e-7 apart at their default tolerances.
double gamma_agreement(const QFilterSpec& spec) {
  return spec.objective == QFilterObjective::weighted_sensitivity_hinf ? 5e-7 : 1e-7;
}

// Both directions on `spec`: the same status, gamma within gamma_agreement, every check passed.
// Returns the HKM design.
QFilterDesign compare_directions(const std::string& label, const QFilterSpec& spec,
                                 IterationTally& tally) {
  const QFilterDesign nt =
      design_optimal_qfilter(spec, reduced_with(QFilterDirection::nesterov_todd));
  const QFilterDesign hkm = design_optimal_qfilter(spec, reduced_with(QFilterDirection::hkm));
  INFO("nt: " << nt.message << "; hkm: " << hkm.message);
  CHECK(hkm.solver_backend == "diagonal_sum");
  CHECK(hkm.psd_direction == PsdDirection::hkm);
  REQUIRE(hkm.status == nt.status);
  if (!has_design(hkm.status)) return hkm;
  CHECK(hkm.status == QFilterStatus::optimal);
  CHECK(std::abs(hkm.gamma - nt.gamma) <= gamma_agreement(spec) * nt.gamma);
  const QFilterVerification& v = hkm.verification;
  INFO("lmi " << v.lmi_max_eigenvalue << " hinf_k " << v.hinf_k << " gamma " << hkm.gamma);
  CHECK(v.overall() == CheckOutcome::passed);
  CHECK(v.lmi_check == CheckOutcome::passed);
  tally.nt += nt.iterations;
  tally.hkm += hkm.iterations;
  std::printf("hkm %-34s gamma %.10f (nt %.10f), %2d iterations (nt %2d)\n", label.c_str(),
              hkm.gamma, nt.gamma, hkm.iterations, nt.iterations);
  return hkm;
}

// gamma of CSDP on the P form's SDPA export of `spec` (another formulation and another solver),
// printed beside the HKM design's.
double csdp_gamma(const QFilterSpec& spec, double hkm_gamma) {
  const QFilterConicProblem exported = build_qfilter_sdpa_problem(spec);
  const auto r = qshape::testing::run_csdp(exported.problem);
  REQUIRE(r.outcome == CsdpOutcome::solved);
  const double gamma_csdp = exported.gamma(r.x);
  std::printf("    csdp gamma %.10f, hkm - csdp %.2e relative\n", gamma_csdp,
              (hkm_gamma - gamma_csdp) / gamma_csdp);
  return gamma_csdp;
}

}  // namespace

TEST_CASE("HKM on reference.csv: NT's gamma, the reference optimum, at most 20 % more iterations",
          "[qfilter][hkm][reference]") {
  QSHAPE_REQUIRE_SHARED(csv, "qfilter/reference.csv");
  IterationTally tally;
  int checked = 0;
  for (const auto& row : qshape::testing::read_qfilter_reference(csv)) {
    INFO("reference.csv line " << row.line << ": f0 " << row.f0_hz << " m " << row.m << " nk "
                               << row.nk);
    const int nt_before = tally.nt;
    const int hkm_before = tally.hkm;
    const QFilterDesign d =
        compare_directions("reference line " + std::to_string(row.line), row.spec(), tally);
    // Row by row, not only in all: at most 20 % more iterations than NT.
    CHECK(tally.hkm - hkm_before <= 1.2 * (tally.nt - nt_before));
    if (!row.feasible) {
      CHECK(d.status == QFilterStatus::infeasible);
    } else {
      REQUIRE(has_design(d.status));
      CHECK(std::abs(d.gamma - row.gamma) <= 1e-6 * row.gamma);
    }
    ++checked;
  }
  REQUIRE(checked >= 10);
  std::printf("hkm reference rows: %d iterations in all (nt %d)\n", tally.hkm, tally.nt);
  CHECK(tally.hkm <= 1.2 * tally.nt);
}

// Random notches, delays and orders with each objective and 0, 64 or 256 point bounds on |Q|;
// CSDP solves the P form of the same specification (its SDPA export) as the third route.
TEST_CASE("HKM on 20 random configurations: NT's gamma and CSDP's", "[qfilter][hkm][csdp]") {
  const bool with_csdp = qshape::testing::require_csdp();
  std::mt19937 rng(20261221);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  IterationTally tally;
  int compared = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const double fs = 20000.0 + 10000.0 * u(rng);
    const double f0 = fs * (0.03 + 0.2 * u(rng));
    const double alpha = 0.9 + 0.08 * u(rng);
    const int m = static_cast<int>(3 * u(rng));  // 0..2
    const int nk = 6 + static_cast<int>(26 * u(rng));
    QFilterSpec spec = QFilterSpec::paper_notch(fs, f0, alpha, m, nk);
    switch (trial % 3) {
      case 0:
        break;
      case 1:
        spec.objective = QFilterObjective::sensitivity_hinf;
        break;
      default:
        spec.objective = QFilterObjective::weighted_sensitivity_hinf;
        spec.weight = TransferFunction({0.5, 0.5}, {1.0, -0.2}, spec.sample_time());
    }
    const int bound_count = trial % 4 == 1 ? 64 : trial % 4 == 3 ? 256 : 0;
    // Above the notch, up to 0.45 fs, at a level the order can meet.
    for (int i = 0; i < bound_count; ++i) {
      const double low = std::min(2.2 * f0, 0.35 * fs);
      const double hz = low + (0.45 * fs - low) * (i + 0.5) / bound_count;
      spec.bounds.push_back(QPointBound{hz, -6.0});
    }
    INFO("trial " << trial << ": fs " << fs << " f0 " << f0 << " alpha " << alpha << " m " << m
                  << " nk " << nk << ", " << bound_count << " bounds");
    const QFilterDesign hkm =
        compare_directions("random " + std::to_string(trial) + " nk " + std::to_string(nk) +
                               " bounds " + std::to_string(bound_count),
                           spec, tally);
    if (!has_design(hkm.status) || !with_csdp) continue;
    const double gamma_csdp = csdp_gamma(spec, hkm.gamma);
    CHECK(std::abs(hkm.gamma - gamma_csdp) <= gamma_agreement(spec) * gamma_csdp);
    ++compared;
  }
  std::printf("hkm random configurations: %d iterations in all (nt %d), %d compared with CSDP\n",
              tally.hkm, tally.nt, compared);
  CHECK(tally.hkm <= 1.2 * tally.nt);
  if (with_csdp) CHECK(compared >= 12);
}

// The sensitivity objective with the paper's notch and p point bounds of -40 dB over 6-13.2 kHz:
// before the reduced form equalised the notch's denominator (qfilter_reduced_problem.hpp), these
// designs stopped almost_optimal with gamma 0.997-1.001 and failed verification (the optima are
// 1.03-1.11). Both directions, the verification, and CSDP on the P form's SDPA export.
TEST_CASE("sensitivity objective with many bounds: verified designs at CSDP's gamma",
          "[qfilter][hkm][csdp]") {
  const bool with_csdp = qshape::testing::require_csdp();
  struct Case {
    int m, nk, bounds;
  };
  IterationTally tally;
  for (const Case c : {Case{2, 32, 64}, Case{1, 32, 64}, Case{2, 32, 16}, Case{2, 64, 16}}) {
    QFilterSpec spec = QFilterSpec::paper_notch_bandwidth(26400.0, 1000.0, 400.0, c.m, c.nk);
    spec.objective = QFilterObjective::sensitivity_hinf;
    for (int i = 0; i < c.bounds; ++i)
      spec.bounds.push_back(QPointBound{6000.0 + 7200.0 * (i + 0.5) / c.bounds, -40.0});
    INFO("m " << c.m << " nk " << c.nk << ", " << c.bounds << " bounds");
    const QFilterDesign hkm = compare_directions(
        "sensitivity nk " + std::to_string(c.nk) + " bounds " + std::to_string(c.bounds), spec,
        tally);
    REQUIRE(hkm.status == QFilterStatus::optimal);
    CHECK(std::abs(hkm.verification.hinf_sensitivity_factor - hkm.gamma) <= 1e-6 * hkm.gamma);
    if (!with_csdp) continue;
    const double gamma_csdp = csdp_gamma(spec, hkm.gamma);
    CHECK(std::abs(hkm.gamma - gamma_csdp) <= 1e-7 * gamma_csdp);
  }
}

TEST_CASE("QFilterDirection::automatic: HKM for the reduced form, NT for the P form",
          "[qfilter][hkm]") {
  QFilterSolveOptions options;
  CHECK(options.direction == QFilterDirection::automatic);
  CHECK(engine_options(options).psd_direction == PsdDirection::hkm);
  options.formulation = QFilterFormulation::p_form;
  CHECK(engine_options(options).psd_direction == PsdDirection::nesterov_todd);
  options.direction = QFilterDirection::hkm;
  CHECK(engine_options(options).psd_direction == PsdDirection::hkm);
  // The default design call takes HKM on the structured backend.
  const QFilterDesign d =
      design_optimal_qfilter(QFilterSpec::paper_notch(26400.0, 1000.0, 0.952400111309246, 2, 16));
  CHECK(d.psd_direction == PsdDirection::hkm);
  CHECK(d.solver_backend == "diagonal_sum");
  CHECK(d.status == QFilterStatus::optimal);
}
