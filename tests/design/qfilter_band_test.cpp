// Exact band bounds (q-band, sensitivity-band): the designed Q checked against the bound on a
// 2^18-point grid computed here from the taps, gamma against the relaxation that replaces each band
// by a grid of point bounds, the reduced form (diagonal-sum blocks) against the P form and against
// the same problem on a generic backend, and both against CSDP on the P form's SDPA export.
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <string>
#include <variant>
#include <vector>

#include <catch2/catch.hpp>

#include "qfilter_csdp_support.hpp"
#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "qshape/filters/qdesign/qfilter_problem.hpp"
#include "qshape/filters/qdesign/qfilter_reduced_problem.hpp"
#include "qshape/solver/diagonal_sum_structure.hpp"
#include "qshape/solver/solve.hpp"

using namespace qshape::filters;
using qshape::testing::CsdpOutcome;

namespace {

struct BandTestCase {
  std::string name;
  QFilterSpec spec;
};

QFilterSpec band_spec(double f0, double bw, int m, int nk, std::vector<FrequencyBound> bounds,
                      QFilterObjective objective = QFilterObjective::k_hinf) {
  QFilterSpec s = QFilterSpec::paper_notch_bandwidth(26400.0, f0, bw, m, nk);
  s.bounds = std::move(bounds);
  s.objective = objective;
  return s;
}

// Held-constant configurations: bands touching DC and Nyquist, an interior band, a sensitivity
// band, m 1 and 2. (Two bands at -40 and -45 dB, one of them from DC, at n_k 14 end almost_optimal
// with a failed check, and numerical_error on the P form, which CSDP does not solve either:
// papers/band-bounds/README.md.)
std::vector<BandTestCase> band_test_cases() {
  return {
      {"paper, |Q| band to Nyquist",
       band_spec(1000, 400, 2, 12, {QPointBound{0, -50}, QBandBound{11000, 13200, -50}})},
      {"m 1, |Q| band from DC",
       band_spec(2000, 600, 1, 10, {QBandBound{0, 400, -30}, QPointBound{13200, -50}})},
      {"interior |Q| band",
       band_spec(3000, 600, 1, 12,
                 {QPointBound{0, -50}, QBandBound{7000, 9000, -30}, QPointBound{13200, -50}})},
      {"sensitivity band", band_spec(1000, 400, 2, 12,
                                     {QPointBound{0, -50}, QPointBound{13200, -50},
                                      SensitivityBandBound{3000, 8000, 0.3}})},
  };
}

// The bounded magnitude at w from the taps alone: |E / A_nf| with E = A_nf - B_nf K (|Q|) or
// B_nf K (|1 - z^-m Q|), by Horner in z^-1 = e^{-jw}.
double band_bounded_magnitude(const QFilterSpec& spec, const Eigen::VectorXd& taps,
                              bool sensitivity, double w) {
  const std::complex<double> z = std::polar(1.0, -w);
  auto horner = [&](auto coefficient, int size) {
    std::complex<double> v = 0.0;
    for (int k = size - 1; k >= 0; --k) v = v * z + coefficient(k);
    return v;
  };
  const std::complex<double> a =
      horner([&](int k) { return spec.notch_denominator[std::size_t(k)]; },
             int(spec.notch_denominator.size()));
  const std::complex<double> b = horner([&](int k) { return spec.notch_numerator[std::size_t(k)]; },
                                        int(spec.notch_numerator.size()));
  const std::complex<double> k = horner([&](int j) { return taps(j); }, int(taps.size()));
  return std::abs((sensitivity ? b * k : a - b * k) / a);
}

// max over 2^18 + 1 equally spaced points of the band.
double band_grid_maximum(const QFilterSpec& spec, const Eigen::VectorXd& taps, bool sensitivity,
                         double low_hz, double high_hz) {
  constexpr int kPoints = 1 << 18;
  const double w1 = 2 * std::numbers::pi * low_hz / spec.sample_rate_hz;
  const double w2 = 2 * std::numbers::pi * high_hz / spec.sample_rate_hz;
  double peak = 0.0;
  for (int i = 0; i <= kPoints; ++i)
    peak = std::max(peak, band_bounded_magnitude(spec, taps, sensitivity,
                                                 w1 + (w2 - w1) * double(i) / kPoints));
  return peak;
}

// Every band bound of `spec` on the design's taps: the 2^18-point peak at most the bound times
// (1 + 1e-7).
// Each band's largest magnitude on 2^18 points is within the bound, and the band's Gram
// certificate (the verification's, from the solver's Y1 and Y2) proves a bound that is at least
// that peak (it holds at every frequency) and at most the bound.
void check_band_peaks(const QFilterSpec& spec, const QFilterDesign& d) {
  REQUIRE(d.verification.constraints.size() == spec.bounds.size());
  for (std::size_t j = 0; j < spec.bounds.size(); ++j) {
    const FrequencyBound& bound = spec.bounds[j];
    const auto* q = std::get_if<QBandBound>(&bound);
    const auto* s = std::get_if<SensitivityBandBound>(&bound);
    if (q == nullptr && s == nullptr) continue;
    const double low = q ? q->low_hz : s->low_hz, high = q ? q->high_hz : s->high_hz;
    const double limit = q ? q->limit() : s->limit();
    const double peak = band_grid_maximum(spec, d.taps, s != nullptr, low, high);
    const ConstraintCheck& check = d.verification.constraints[j];
    const double certified = std::pow(10.0, check.certified_db / 20.0);
    INFO(describe(bound));
    std::printf("    %s: 2^18-point peak %+.2e, certified %+.2e relative to the bound, %s\n",
                describe(bound).c_str(), peak / limit - 1.0, certified / limit - 1.0,
                std::string(to_string(d.formulation)).c_str());
    CHECK(peak <= limit * (1.0 + 1e-7));
    CHECK(check.certificate == CheckOutcome::passed);
    CHECK(certified >= peak * (1.0 - 1e-12));
    CHECK(certified <= limit * (1.0 + 1e-6));
  }
}

// The relaxation: each band replaced by 64 (L + 1) point bounds of its kind, L the degree of E.
QFilterSpec point_relaxation(const QFilterSpec& spec) {
  QFilterSpec out = spec;
  out.bounds.clear();
  const int points = 64 * int(spec.notch_numerator.size() + spec.fir_order);
  for (const FrequencyBound& bound : spec.bounds) {
    auto add_grid = [&](auto make, double low, double high) {
      for (int i = 0; i < points; ++i)
        out.bounds.push_back(make(low + (high - low) * i / (points - 1)));
    };
    if (const auto* q = std::get_if<QBandBound>(&bound))
      add_grid(
          [&](double hz) {
            return FrequencyBound(QPointBound{hz, q->limit_db});
          },
          q->low_hz, q->high_hz);
    else if (const auto* s = std::get_if<SensitivityBandBound>(&bound))
      add_grid(
          [&](double hz) {
            return FrequencyBound(SensitivityPointBound{hz, s->limit_db});
          },
          s->low_hz, s->high_hz);
    else
      out.bounds.push_back(bound);
  }
  return out;
}

QFilterSolveOptions options_for(QFilterFormulation f) {
  QFilterSolveOptions options;
  options.formulation = f;
  return options;
}

}  // namespace

TEST_CASE("band bounds hold on a 2^18-point grid and both formulations agree", "[qfilter][band]") {
  for (const BandTestCase& c : band_test_cases()) {
    INFO(c.name);
    const QFilterDesign reduced =
        design_optimal_qfilter(c.spec, options_for(QFilterFormulation::reduced));
    const QFilterDesign p_form =
        design_optimal_qfilter(c.spec, options_for(QFilterFormulation::p_form));
    INFO(reduced.message);
    INFO(p_form.message);
    REQUIRE(reduced.status == QFilterStatus::optimal);
    REQUIRE(p_form.status == QFilterStatus::optimal);
    CHECK(reduced.verification.constraints_check == CheckOutcome::passed);
    CHECK(p_form.verification.constraints_check == CheckOutcome::passed);
    std::printf("%-40s gamma reduced %.10f, P form %.10f (%.1e relative)\n", c.name.c_str(),
                reduced.gamma, p_form.gamma, (reduced.gamma - p_form.gamma) / p_form.gamma);
    // 2e-7: the sensitivity band's two forms stop 1.2e-7 apart at the engine's 1e-8 tolerances.
    CHECK(std::abs(reduced.gamma - p_form.gamma) <= 2e-7 * p_form.gamma);
    for (const QFilterDesign* d : {&reduced, &p_form}) check_band_peaks(c.spec, *d);
  }
}

TEST_CASE("a band bound costs at most 1e-4 of gamma over its 64 (L + 1)-point relaxation",
          "[qfilter][band][csdp]") {
  // The relaxation by CSDP on the P form's SDPA export: our engine ends the sensitivity band's
  // point list almost_optimal (its endgame), and CSDP is an independent route besides.
  if (!qshape::testing::require_csdp()) return;
  for (const BandTestCase& c : band_test_cases()) {
    INFO(c.name);
    const QFilterDesign band = design_optimal_qfilter(c.spec, QFilterSolveOptions{});
    REQUIRE(band.status == QFilterStatus::optimal);
    const QFilterSpec relaxed = point_relaxation(c.spec);
    const QFilterConicProblem exported = build_qfilter_sdpa_problem(relaxed);
    const auto r = qshape::testing::run_csdp(exported.problem);
    REQUIRE(r.outcome == CsdpOutcome::solved);
    const double grid_gamma = r.x(exported.layout.gamma_index);
    std::printf("%-40s gamma band %.10f, %zu points (CSDP) %.10f (%+.1e)\n", c.name.c_str(),
                band.gamma, relaxed.bounds.size(), grid_gamma,
                (band.gamma - grid_gamma) / grid_gamma);
    CHECK(band.gamma >= grid_gamma * (1.0 - 1e-7));
    CHECK(band.gamma <= grid_gamma * (1.0 + 1e-4));
  }
}

TEST_CASE("band designs agree with CSDP on the P form's SDPA export", "[qfilter][band][csdp]") {
  if (!qshape::testing::require_csdp()) return;
  for (const BandTestCase& c : band_test_cases()) {
    INFO(c.name);
    const QFilterConicProblem exported = build_qfilter_sdpa_problem(c.spec);
    const auto r = qshape::testing::run_csdp(exported.problem);
    INFO(r.log);
    REQUIRE(r.outcome == CsdpOutcome::solved);
    const double gamma_csdp = r.x(exported.layout.gamma_index);
    const QFilterDesign ours = design_optimal_qfilter(c.spec, QFilterSolveOptions{});
    REQUIRE(ours.status == QFilterStatus::optimal);
    std::printf("%-40s gamma %.10f, CSDP %.10f (%.1e relative)\n", c.name.c_str(), ours.gamma,
                gamma_csdp, (ours.gamma - gamma_csdp) / gamma_csdp);
    CHECK(std::abs(ours.gamma - gamma_csdp) <= 1e-7 * gamma_csdp);
  }
}

// Larger held-constant configurations for the structured route (several diagonal-sum blocks):
// two bands, m 1 and 2, bounds on |Q| and on the sensitivity factor, n_k 16 to 128.
std::vector<BandTestCase> structured_band_cases() {
  return {
      {"m 1, bands from DC and to Nyquist, n_k 16",
       band_spec(2000, 600, 1, 16, {QBandBound{0, 400, -30}, QBandBound{12000, 13200, -50}})},
      {"paper, two |Q| bands, n_k 32", band_spec(1000, 400, 2, 32,
                                                 {QPointBound{0, -50}, QBandBound{6000, 8000, -30},
                                                  QBandBound{11000, 13200, -50}})},
      {"sensitivity band, n_k 48", band_spec(1000, 400, 2, 48,
                                             {QPointBound{0, -50}, QPointBound{13200, -50},
                                              SensitivityBandBound{3000, 8000, 0.3}})},
      {"paper, two |Q| bands, n_k 64",
       band_spec(1000, 400, 2, 64, {QBandBound{6000, 8000, -30}, QBandBound{11000, 13200, -50}})},
      {"paper, |Q| band to Nyquist, n_k 128",
       band_spec(1000, 400, 2, 128, {QPointBound{0, -50}, QBandBound{11000, 13200, -50}})},
      {"m 1, |Q| band to Nyquist, n_k 96",
       band_spec(2000, 600, 1, 96, {QPointBound{0, -50}, QBandBound{10000, 13200, -45}})},
  };
}

TEST_CASE("band bounds on the structured route, n_k 16 to 128: the grid, the relaxation, CSDP",
          "[qfilter][band][csdp]") {
  const bool csdp = qshape::testing::require_csdp();  // the rest runs without it
  for (const BandTestCase& c : structured_band_cases()) {
    INFO(c.name);
    const QFilterDesign band = design_optimal_qfilter(c.spec, QFilterSolveOptions{});
    INFO(band.message);
    REQUIRE(band.status == QFilterStatus::optimal);
    CHECK(band.solver_backend == "diagonal_sum");
    CHECK(band.verification.constraints_check == CheckOutcome::passed);
    check_band_peaks(c.spec, band);
    // The relaxation on the one-block route (its point bounds are cones beside X).
    const QFilterSpec relaxed = point_relaxation(c.spec);
    // With thousands of point cones the engine ends almost_optimal (its reduced tolerances, 1e-6
    // relative), which the margins measured here (1.1e-7 to 1.2e-5 above) leave room for.
    const QFilterDesign grid = design_optimal_qfilter(relaxed, QFilterSolveOptions{});
    INFO(grid.message);
    REQUIRE(has_design(grid.status));
    std::printf("%-44s gamma %.10f in %d iterations (%.3f s), %zu points %.10f (%+.1e)\n",
                c.name.c_str(), band.gamma, band.iterations, band.solve_time_s,
                relaxed.bounds.size(), grid.gamma, (band.gamma - grid.gamma) / grid.gamma);
    CHECK(band.gamma >= grid.gamma * (1.0 - 1e-7));
    CHECK(band.gamma <= grid.gamma * (1.0 + 1e-4));
    // The same problem by the generic backend, and the P form by CSDP, where they are cheap.
    if (c.spec.fir_order <= 16) {
      QFilterSolveOptions generic;
      generic.solver.backend = qshape::solver::BackendKind::sparse_ldl;
      const QFilterDesign sparse = design_optimal_qfilter(c.spec, generic);
      REQUIRE(sparse.status == QFilterStatus::optimal);
      std::printf("    sparse_ldl %.10f (%.1e relative)\n", sparse.gamma,
                  (band.gamma - sparse.gamma) / sparse.gamma);
      CHECK(std::abs(band.gamma - sparse.gamma) <= 1e-7 * sparse.gamma);
    }
    if (csdp && c.spec.fir_order <= 32) {
      const QFilterConicProblem exported = build_qfilter_sdpa_problem(c.spec);
      const auto r = qshape::testing::run_csdp(exported.problem);
      REQUIRE(r.outcome == CsdpOutcome::solved);
      const double gamma_csdp = r.x(exported.layout.gamma_index);
      std::printf("    CSDP on the P form %.10f (%.1e relative)\n", gamma_csdp,
                  (band.gamma - gamma_csdp) / gamma_csdp);
      CHECK(std::abs(band.gamma - gamma_csdp) <= 1e-7 * gamma_csdp);
    }
    if (c.spec.fir_order > 32) {
      // Above n_k 32 the P form is too large (O(L^2) free variables per band); the reduced form's
      // SDPA dual (one LMI per Gram block) is solved instead, by the generic engine (its Schur
      // backend, CSDP's direction) and by CSDP. At n_k 128 CSDP 6.2 stops "stuck at edge of primal
      // feasibility" on it (and SDPA 7.3 with pFEAS).
      const QFilterReducedSdpaDual dual =
          build_qfilter_reduced_sdpa_dual(build_qfilter_reduced_problem(c.spec));
      qshape::solver::Options generic;
      generic.backend = qshape::solver::BackendKind::schur;
      generic.psd_direction = qshape::solver::PsdDirection::hkm_dual;
      const qshape::solver::SolveResult g = qshape::solver::solve(dual.problem, generic);
      INFO(g.message);
      REQUIRE(g.status == qshape::solver::SolverStatus::optimal);
      const double gamma_generic = dual.gamma(g.x);
      std::printf("    generic engine on the reduced form's dual %.10f (%.1e relative)\n",
                  gamma_generic, (band.gamma - gamma_generic) / gamma_generic);
      CHECK(std::abs(band.gamma - gamma_generic) <= 1e-7 * gamma_generic);
      if (csdp && c.spec.fir_order <= 96) {
        const auto r = qshape::testing::run_csdp(dual.problem);
        INFO("CSDP return code " << r.return_code);
        REQUIRE(r.outcome == CsdpOutcome::solved);
        const double gamma_csdp = dual.gamma(r.x);
        std::printf("    CSDP on the reduced form's dual %.10f (%.1e relative)\n", gamma_csdp,
                    (band.gamma - gamma_csdp) / gamma_csdp);
        CHECK(std::abs(band.gamma - gamma_csdp) <= 1e-7 * gamma_csdp);
      }
    }
  }
}

TEST_CASE("a band's Gram certificate proves no more than holds", "[qfilter][band]") {
  // The band proven by the solver's Y1, Y2 for other taps, or with broken Gram matrices: every
  // certified bound stays at or above the true peak (2^18 points), and none passes a violated band.
  const QFilterSpec spec =
      band_spec(1000, 400, 2, 12, {QPointBound{0, -50}, QBandBound{11000, 13200, -50}});
  const QFilterDesign design = design_optimal_qfilter(spec, QFilterSolveOptions{});
  REQUIRE(design.status == QFilterStatus::optimal);
  REQUIRE(design.band_certificates.size() == 1);
  CHECK(design.band_certificates[0].bound == 1);
  const double limit = std::get<QBandBound>(spec.bounds[1]).limit();
  auto reverify = [&](QFilterDesign d) {
    d.q = q_from_taps(spec.notch_numerator, spec.notch_denominator, spec.delay, d.taps,
                      spec.sample_time());
    verify_qfilter(spec, d, VerificationLevel::full);
    const ConstraintCheck& c = d.verification.constraints[1];
    const double peak = band_grid_maximum(spec, d.taps, false, 11000, 13200);
    const double certified = std::pow(10.0, c.certified_db / 20.0);
    std::printf("    peak %+.3e, certified %+.3e relative to the bound\n", peak / limit - 1.0,
                certified / limit - 1.0);
    CHECK(certified >= peak * (1.0 - 1e-12));
    return std::pair{c.certificate, peak};
  };
  SECTION("the design itself") {
    CHECK(reverify(design).first == CheckOutcome::passed);
  }
  SECTION("the taps of the design without the band") {
    QFilterSpec points = spec;
    points.bounds.pop_back();
    QFilterDesign d = design;
    d.taps = design_optimal_qfilter(points, QFilterSolveOptions{}).taps;
    const auto [outcome, peak] = reverify(d);
    CHECK(peak > limit * 1.01);
    CHECK(outcome == CheckOutcome::failed);
  }
  SECTION("taps moved by 1e-4 of their norm") {
    QFilterDesign d = design;
    d.taps += 1e-4 * d.taps.norm() * Eigen::VectorXd::Ones(d.taps.size()).normalized();
    CHECK(reverify(d).first == CheckOutcome::failed);
  }
  SECTION("Y2 zeroed: the coefficient identity no longer holds") {
    QFilterDesign d = design;
    d.band_certificates[0].y2.setZero();
    CHECK(reverify(d).first == CheckOutcome::failed);
  }
  SECTION("Y1 shifted out of the cone") {
    QFilterDesign d = design;
    Eigen::MatrixXd& y1 = d.band_certificates[0].y1;
    y1.diagonal().array() -= 1e-3 * y1.diagonal().maxCoeff();
    CHECK(reverify(d).first == CheckOutcome::failed);
  }
  SECTION("matrices of the wrong order prove nothing") {
    QFilterDesign d = design;
    d.band_certificates[0].y2 = Eigen::MatrixXd::Identity(3, 3);
    d.q = q_from_taps(spec.notch_numerator, spec.notch_denominator, spec.delay, d.taps,
                      spec.sample_time());
    verify_qfilter(spec, d, VerificationLevel::full);
    CHECK(d.verification.constraints[1].certificate == CheckOutcome::failed);
    CHECK(std::isinf(d.verification.constraints[1].certified_db));
    CHECK(d.verification.constraints_check == CheckOutcome::failed);
  }
}

TEST_CASE("the reduced form with band bounds has diagonal-sum blocks, one per Gram matrix",
          "[qfilter][band]") {
  using namespace qshape::solver;
  const QFilterSpec spec = band_spec(
      1000, 400, 2, 20,
      {QPointBound{0, -50}, QBandBound{6000, 8000, -30}, SensitivityBandBound{3000, 5000, 0.3}});
  const QFilterReducedProblem r = build_qfilter_reduced_problem(spec);
  REQUIRE(r.structure != nullptr);
  CHECK(r.structure->kind() == kDiagonalSumBlocksKind);
  CHECK_FALSE(diagonal_sum_blocks_mismatch(r.problem).has_value());
  CHECK(diagonal_sum_mismatch(r.problem).has_value());  // not the one-block structure
  // X of order L + 1, then per band Y1 of order L_b + 3 and Y2 of order L_b, L_b = nk + 2 here
  // (E = A_nf - B_nf K or B_nf K has degree nk + deg B_nf), then the point bound's SOC.
  const Index L = r.layout.fir_length, band = spec.fir_order + 2;
  const std::vector<Index> orders = {L + 1, band + 3, band, band + 3, band};
  REQUIRE(r.problem.cones.size() == orders.size() + 1);
  for (std::size_t k = 0; k < orders.size(); ++k) {
    CHECK(r.problem.cones[k].kind == ConeKind::psd);
    CHECK(r.problem.cones[k].dim == orders[k]);
  }
  CHECK(r.problem.cones.back().kind == ConeKind::second_order);
  // The generic P form of the same spec has neither structure.
  const QFilterConicProblem p_form = build_qfilter_problem(spec);
  CHECK(diagonal_sum_blocks_mismatch(p_form.problem).has_value());

  // A point inside a band of its quantity at no lower level adds no cone, and two overlapping
  // bands of one level are one pair of blocks (their union); the design still checks all three.
  const QFilterSpec redundant = band_spec(
      1000, 400, 2, 20,
      {QPointBound{13200, -50}, QBandBound{11000, 13200, -50}, QBandBound{10000, 11500, -50}});
  const QFilterReducedProblem merged = build_qfilter_reduced_problem(redundant);
  REQUIRE(merged.problem.cones.size() == 3);  // X, Y1, Y2
  CHECK(merged.problem.cones[1].dim == band + 3);
  QFilterSpec union_band = redundant;
  union_band.bounds = {QBandBound{10000, 13200, -50}};
  const QFilterDesign d = design_optimal_qfilter(redundant, QFilterSolveOptions{});
  const QFilterDesign u = design_optimal_qfilter(union_band, QFilterSolveOptions{});
  REQUIRE(d.status == QFilterStatus::optimal);
  REQUIRE(u.status == QFilterStatus::optimal);
  CHECK(d.verification.constraints.size() == 3);
  CHECK(d.verification.constraints_check == CheckOutcome::passed);
  CHECK(d.gamma == Approx(u.gamma).epsilon(1e-12));

  // Without a notch at n_k 1, E has degree 1 and Y2 order 1: no blocks' structure, and the
  // design goes to a generic backend.
  QFilterSpec plain;
  plain.sample_rate_hz = 26400.0;
  plain.fir_order = 1;
  plain.bounds = {QBandBound{11000, 13200, -20}};
  const QFilterReducedProblem small = build_qfilter_reduced_problem(plain);
  CHECK(small.structure == nullptr);
  const QFilterDesign s = design_optimal_qfilter(plain, QFilterSolveOptions{});
  INFO(s.message);
  CHECK(has_design(s.status));
  CHECK(s.solver_backend != "diagonal_sum");
}

TEST_CASE("a band that five taps cannot meet is infeasible, with a certificate",
          "[qfilter][band]") {
  // -80 dB from 8 kHz to Nyquist with nk 4 and m 2 (three free taps); with nk 12 the same band is
  // met (checked), so the certificate is about the taps, not the band.
  QFilterSpec spec = band_spec(1000, 400, 2, 4, {QBandBound{8000, 13200, -80}});
  QFilterSpec wider = spec;
  wider.fir_order = 12;
  CHECK(has_design(design_optimal_qfilter(wider, QFilterSolveOptions{}).status));
  for (QFilterFormulation f : {QFilterFormulation::reduced, QFilterFormulation::p_form}) {
    const QFilterDesign d = design_optimal_qfilter(spec, options_for(f));
    INFO(d.message);
    CHECK((d.status == QFilterStatus::infeasible || d.status == QFilterStatus::almost_infeasible));
    CHECK_THAT(d.message, Catch::Matchers::Contains("|Q| <= -80 dB on 8000-13200 Hz"));
  }
}

TEST_CASE("a |Q| band over the notch centre is infeasible at every nk, without a solve",
          "[qfilter][band]") {
  // 1 - z^-m Q = F_nf K vanishes at f0 = 1 kHz, so |Q(f0)| = 1 for every K (checked below on the
  // design without the band); CSDP certifies the nk 12 problem infeasible as well.
  QFilterSpec spec = band_spec(1000, 400, 2, 12, {QPointBound{0, -50}});
  const QFilterDesign free = design_optimal_qfilter(spec, QFilterSolveOptions{});
  REQUIRE(free.status == QFilterStatus::optimal);
  CHECK(std::abs(std::abs(free.q.evaluate(2 * std::numbers::pi * 1000 / 26400.0)) - 1.0) <= 1e-9);
  spec.bounds.push_back(QBandBound{800, 1200, -20});
  for (QFilterFormulation f : {QFilterFormulation::reduced, QFilterFormulation::p_form}) {
    const QFilterDesign d = design_optimal_qfilter(spec, options_for(f));
    CHECK(d.status == QFilterStatus::infeasible);
    CHECK(d.iterations == 0);
    CHECK_THAT(d.message, Catch::Matchers::Contains("bounds[1] (|Q| <= -20 dB on 800-1200 Hz)") &&
                              Catch::Matchers::Contains("contains 1000 Hz"));
  }
  const FirOrderSearch search = find_smallest_feasible_fir_order(spec, 64, QFilterSolveOptions{});
  CHECK(search.fir_order == -1);
  CHECK(search.tried.empty());
  // A band below the notch centre is not affected.
  spec.bounds.back() = QBandBound{0, 200, -20};
  CHECK(has_design(design_optimal_qfilter(spec, QFilterSolveOptions{}).status));
}

TEST_CASE("band bounds: validation names the field, text forms round-trip", "[qfilter][band]") {
  using Catch::Matchers::Contains;
  QFilterSpec spec = band_spec(1000, 400, 2, 8, {QBandBound{2000, 1000, -40}});
  CHECK_THROWS_WITH(spec.validate(), Contains("bounds[0]") && Contains("is empty"));
  spec.bounds = {QBandBound{1000, 1000, -40}};
  CHECK_THROWS_WITH(spec.validate(), Contains("bounds[0]") && Contains("is empty"));
  spec.bounds = {QBandBound{1000, 14000, -40}};
  CHECK_THROWS_WITH(spec.validate(), Contains("bounds[0].high_hz") && Contains("outside"));
  spec.bounds = {SensitivityBandBound{-1, 100, 3}};
  CHECK_THROWS_WITH(spec.validate(), Contains("bounds[0].low_hz"));
  spec.bounds = {QBandBound{0, 100, std::nan("")}};
  CHECK_THROWS_WITH(spec.validate(), Contains("bounds[0].limit_db: NaN"));

  const FrequencyBound b = parse_frequency_bound("q-band:1.1e4-13200:-50");
  REQUIRE(std::holds_alternative<QBandBound>(b));
  CHECK(std::get<QBandBound>(b).low_hz == 11000.0);
  CHECK(std::get<QBandBound>(b).high_hz == 13200.0);
  CHECK(std::get<QBandBound>(b).limit_db == -50.0);
  CHECK(to_string(b) == "q-band:11000-13200:-50");
  CHECK(to_string(parse_frequency_bound("Sensitivity-Band: 2e3-9e3 : 3")) ==
        "sensitivity-band:2000-9000:3");
  CHECK(describe(b) == "|Q| <= -50 dB on 11000-13200 Hz");
  CHECK_THROWS_WITH(parse_frequency_bound("q-band:11000:-50"), Contains("is not F1-F2"));
  CHECK_THROWS_WITH(parse_frequency_bound("q-band:1-2-3:-50"),
                    Contains("band high edge: '2-3' is not a number"));
  CHECK_THROWS_WITH(parse_frequency_bound("sensitivity-band:1-2"),
                    Contains("expected sensitivity-band:F1-F2:DB"));
}
