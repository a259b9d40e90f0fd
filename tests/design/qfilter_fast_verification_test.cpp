// The fast verification route (FFT-grid lower bounds, one Cholesky test of the certificate)
// against the full one (level-set H-infinity norms, LMI eigenvalues) as the independent route:
// the grid peak of random FIR filters, real optimal designs of the paper's configuration, and
// designs perturbed off their certificate.
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <vector>

#include <catch2/catch.hpp>

#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "qshape/filters/systems/norms.hpp"
#include "systems/grid_peak.hpp"

using namespace qshape::filters;

namespace {

// The paper's configuration (qshape qfilter --fs 26400 --f0 1000 --bw 400 --m 2).
QFilterSpec fastverify_paper_spec(int nk, QFilterObjective objective) {
  QFilterSpec spec = QFilterSpec::paper_notch_bandwidth(26400.0, 1000.0, 400.0, 2, nk);
  spec.objective = objective;
  return spec;
}

QFilterDesign fastverify_design(const QFilterSpec& spec) {
  QFilterSolveOptions options;
  options.verification = VerificationLevel::full;
  return design_optimal_qfilter(spec, options);
}

// Every check of `a` and `b` has the same outcome.
void fastverify_same_outcomes(const QFilterVerification& a, const QFilterVerification& b) {
  CHECK(a.hinf_k_check == b.hinf_k_check);
  CHECK(a.objective_check == b.objective_check);
  CHECK(a.constraints_check == b.constraints_check);
  CHECK(a.causality_check == b.causality_check);
  CHECK(a.lmi_check == b.lmi_check);
  CHECK(a.lmi_certificate == b.lmi_certificate);
  REQUIRE(a.constraints.size() == b.constraints.size());
  for (std::size_t i = 0; i < a.constraints.size(); ++i)
    CHECK(a.constraints[i].outcome == b.constraints[i].outcome);
  CHECK(a.overall() == b.overall());
}

}  // namespace

TEST_CASE("FFT-grid peak of random FIR filters: below the level-set norm and within 1e-9",
          "[qfilter][verification]") {
  std::mt19937 rng(20261221);
  std::normal_distribution<double> normal;
  for (int taps : {8, 33, 100, 257}) {
    for (int trial = 0; trial < 2; ++trial) {
      std::vector<double> c(static_cast<std::size_t>(taps));
      for (double& x : c) x = normal(rng);
      const TransferFunction k(Polynomial(c), Polynomial{1.0}, 1.0);
      const HinfResult reference = hinf_norm(k);
      const detail::GridPeak peak = detail::grid_peak(k);
      INFO("taps " << taps << " trial " << trial << ": grid " << peak.value << " level set "
                   << reference.value << " .. " << reference.upper_bound);
      CHECK(peak.grid_points >= 16 * taps);
      CHECK(peak.value <= reference.upper_bound * (1.0 + 1e-14));
      CHECK(std::abs(peak.value - reference.value) <= 1e-9 * reference.value);
    }
  }
}

TEST_CASE("FFT-grid peak of a rational sensitivity factor: within 1e-9 of the level-set norm",
          "[qfilter][verification]") {
  // 1 - z^-m Q for random taps: numerator A_nf - z^-m N_Q, the notch's poles near the circle.
  const QFilterSpec spec = fastverify_paper_spec(40, QFilterObjective::k_hinf);
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::VectorXd taps(spec.fir_order + 1);
    for (Eigen::Index i = 0; i < taps.size(); ++i) taps(i) = normal(rng) / (1.0 + i);
    const TransferFunction q = q_from_taps(spec.notch_numerator, spec.notch_denominator, spec.delay,
                                           taps, spec.sample_time());
    const TransferFunction s(q.denominator() - Polynomial::delay(spec.delay) * q.numerator(),
                             q.denominator(), spec.sample_time());
    const HinfResult reference = hinf_norm(s);
    const detail::GridPeak peak = detail::grid_peak(s);
    INFO("trial " << trial << ": grid " << peak.value << " level set " << reference.value);
    CHECK(peak.value <= reference.upper_bound * (1.0 + 1e-14));
    CHECK(std::abs(peak.value - reference.value) <= 1e-9 * reference.value);
  }
}

TEST_CASE("fast and full verification agree on optimal designs", "[qfilter][verification]") {
  struct Case {
    int nk;
    QFilterObjective objective;
  };
  for (const Case& c :
       {Case{32, QFilterObjective::k_hinf}, Case{32, QFilterObjective::sensitivity_hinf},
        Case{200, QFilterObjective::k_hinf}}) {
    const QFilterSpec spec = fastverify_paper_spec(c.nk, c.objective);
    const QFilterDesign full = fastverify_design(spec);
    INFO("nk " << c.nk << " objective " << static_cast<int>(c.objective) << ": " << full.message);
    REQUIRE(full.status == QFilterStatus::optimal);
    QFilterDesign fast = full;
    verify_qfilter(spec, fast, VerificationLevel::fast);
    QFilterDesign automatic = full;
    verify_qfilter(spec, automatic);
    const QFilterVerification& f = full.verification;
    const QFilterVerification& v = fast.verification;
    CHECK(f.level == VerificationLevel::full);
    CHECK(v.level == VerificationLevel::fast);
    CHECK(automatic.verification.level ==
          (c.nk >= kFastVerificationFirOrder ? VerificationLevel::fast : VerificationLevel::full));
    std::printf(
        "fast verification nk %3d obj %d: ||K|| grid %.12f level set %.12f .. %.12f, "
        "||S|| grid %.12f level set %.12f, gamma %.12f\n",
        c.nk, static_cast<int>(c.objective), v.hinf_k, f.hinf_k, f.hinf_k_upper,
        v.hinf_sensitivity_factor, f.hinf_sensitivity_factor, full.gamma);
    fastverify_same_outcomes(f, v);
    CHECK(v.overall() == CheckOutcome::passed);
    CHECK(std::isnan(v.lmi_max_eigenvalue));
    // The brackets hold the level-set norms, and the lower ends agree with them.
    CHECK(v.hinf_k <= f.hinf_k_upper * (1.0 + 1e-14));
    CHECK(f.hinf_k <= v.hinf_k_upper);
    CHECK(std::abs(v.hinf_k - f.hinf_k) <= 1e-9 * f.hinf_k);
    CHECK(v.hinf_sensitivity_factor <= f.hinf_sensitivity_factor_upper * (1.0 + 1e-14));
    CHECK(f.hinf_sensitivity_factor <= v.hinf_sensitivity_factor_upper);
    CHECK(std::abs(v.hinf_sensitivity_factor - f.hinf_sensitivity_factor) <=
          1e-9 * f.hinf_sensitivity_factor);
    // The fast route's upper ends: for k_hinf the bound of (18) with max eigenvalue <= 1e-7 gamma
    // for K's shift realisation (nk states), ||K||^2 <= gamma^2 (1 + 1e-7 (1 + nk)) / (1 - 1e-7);
    // the sensitivity factor gets none.
    CHECK(std::isinf(v.hinf_sensitivity_factor_upper));
    if (c.objective == QFilterObjective::k_hinf) {
      CHECK(v.hinf_k_upper ==
            Approx(full.gamma * std::sqrt((1.0 + 1e-7 * (1.0 + c.nk)) / (1.0 - 1e-7)))
                .epsilon(1e-14));
    } else {
      CHECK(std::isinf(v.hinf_k_upper));
    }
  }
}

TEST_CASE("perturbed designs fail the fast checks as they fail the full ones",
          "[qfilter][verification]") {
  for (int nk : {32, 200}) {
    const QFilterSpec spec = fastverify_paper_spec(nk, QFilterObjective::k_hinf);
    const QFilterDesign design = fastverify_design(spec);
    REQUIRE(design.status == QFilterStatus::optimal);
    // gamma below the achieved norm: neither the norm nor the certificate can hold.
    QFilterDesign low_full = design;
    low_full.gamma *= 1.0 - 1e-4;
    QFilterDesign low_fast = low_full;
    verify_qfilter(spec, low_full, VerificationLevel::full);
    verify_qfilter(spec, low_fast, VerificationLevel::fast);
    INFO("nk " << nk << ": lowered gamma");
    CHECK(low_full.verification.hinf_k_check == CheckOutcome::failed);
    CHECK(low_full.verification.lmi_check == CheckOutcome::failed);
    fastverify_same_outcomes(low_full.verification, low_fast.verification);
    // The free taps moved (P and gamma kept): ||K|| leaves gamma and P no longer certifies it.
    QFilterDesign moved_full = design;
    std::mt19937 rng(static_cast<unsigned>(nk));
    std::normal_distribution<double> normal;
    for (Eigen::Index i = spec.delay; i < moved_full.taps.size(); ++i)
      moved_full.taps(i) += 1e-3 * normal(rng);
    moved_full.q = q_from_taps(spec.notch_numerator, spec.notch_denominator, spec.delay,
                               moved_full.taps, spec.sample_time());
    QFilterDesign moved_fast = moved_full;
    verify_qfilter(spec, moved_full, VerificationLevel::full);
    verify_qfilter(spec, moved_fast, VerificationLevel::fast);
    INFO("nk " << nk << ": moved taps, ||K|| " << moved_full.verification.hinf_k);
    CHECK(moved_full.verification.overall() == CheckOutcome::failed);
    CHECK(moved_full.verification.lmi_check == CheckOutcome::failed);
    fastverify_same_outcomes(moved_full.verification, moved_fast.verification);
  }
}

TEST_CASE("QFilterSolveOptions::validate names a bad verification level",
          "[qfilter][verification]") {
  QFilterSolveOptions options;
  options.verification = static_cast<VerificationLevel>(17);
  CHECK_THROWS_WITH(options.validate(), Catch::Contains("options.verification"));
  CHECK(resolved_verification_level(
            VerificationLevel::automatic,
            fastverify_paper_spec(kFastVerificationFirOrder - 1, QFilterObjective::k_hinf)) ==
        VerificationLevel::full);
  CHECK(resolved_verification_level(
            VerificationLevel::automatic,
            fastverify_paper_spec(kFastVerificationFirOrder, QFilterObjective::k_hinf)) ==
        VerificationLevel::fast);
}
