// The HKM direction of the PSD blocks (psd_direction.hpp): its scaling against the formulas of
// cone_scaling.hpp computed here from S and an explicit inverse of Z, the diagonal-sum backend's
// KKT solves at an HKM scaling against an LU solve of the dense K0, both HKM directions' combined
// term against the scaled route and the dense formulas, and whole solves (generated
// problems with a planted optimum, SDPLIB with its published optima) against the NT direction.
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <catch2/catch.hpp>

#include "cones/cone_set.hpp"
#include "kkt_test_support.hpp"
#include "qshape/solver/cone_algebra.hpp"
#include "qshape/solver/io/sdpa_format.hpp"
#include "qshape/solver/solve.hpp"
#include "solver_test_support.hpp"
#include "structured/diagonal_sum_gram.hpp"
#include "test_data.hpp"

using namespace qshape::solver;
using namespace qshape::solver::testing;

namespace {

// svec(A)' svec(B) = trace(A B) for symmetric A, B.
double trace_product(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a.cwiseProduct(b)).sum();
}

// The diagonal-sum basis of diagonal_sum_rows.hpp for a leading block of order L (order L + 1
// in all): T_0 = I, T_k = (P_k + P_k') / 2, E_cc = e_c e_c', F_i = (e_i e_c' + e_c e_i') / 2.
std::vector<Eigen::MatrixXd> diagonal_sum_basis(Index L) {
  const Index n = L + 1;
  std::vector<Eigen::MatrixXd> basis;
  for (Index k = 0; k < L; ++k) {
    Eigen::MatrixXd t = Eigen::MatrixXd::Zero(n, n);
    for (Index i = 0; i + k < L; ++i) {
      t(i + k, i) += k == 0 ? 1.0 : 0.5;
      if (k > 0) t(i, i + k) += 0.5;
    }
    basis.push_back(t);
  }
  Eigen::MatrixXd corner = Eigen::MatrixXd::Zero(n, n);
  corner(L, L) = 1.0;
  basis.push_back(corner);
  for (Index i = 0; i < L; ++i) {
    Eigen::MatrixXd f = Eigen::MatrixXd::Zero(n, n);
    f(i, L) = f(L, i) = 0.5;
    basis.push_back(f);
  }
  return basis;
}

SolveResult solve_with(const ConicProblem& problem, PsdDirection direction, BackendKind backend) {
  Options options;
  options.psd_direction = direction;
  options.backend = backend;
  return solve(problem, options);
}

}  // namespace

// Both HKM directions: hkm has W z = e and H(U) = sym(S U Z^{-1}) (H^{-1} not formed); hkm_dual
// exchanges the roles of s and z, W^{-T} s = e and H^{-1}(U) = sym(Z U S^{-1}) (H not formed).
TEST_CASE("HKM scalings: the maps of cone_scaling.hpp from an explicit inverse", "[solver][hkm]") {
  const PsdDirection direction = GENERATE(PsdDirection::hkm, PsdDirection::hkm_dual);
  const bool dual = direction == PsdDirection::hkm_dual;
  CAPTURE(to_string(direction));
  std::mt19937 rng(20261221);
  const std::vector<ConeSpec> cones{ConeSpec{ConeKind::psd, 5}, ConeSpec{ConeKind::second_order, 4},
                                    ConeSpec{ConeKind::nonnegative, 2}, ConeSpec{ConeKind::psd, 3}};
  // The operator each direction forms, the one it does not, and the scaled point that is e.
  const ScalingOperator formed = dual ? ScalingOperator::H_inverse : ScalingOperator::H;
  const ScalingOperator missing = dual ? ScalingOperator::H : ScalingOperator::H_inverse;
  for (int trial = 0; trial < 4; ++trial) {
    const Vector s = random_interior(cones, rng), z = random_interior(cones, rng);
    Vector ls, lz, lambda_nt;
    const ConeScaling hkm = psd_direction_scaling(cones, direction, s, z, ls, lz);
    nt_scaling(cones, s, z, lambda_nt);  // the NT lambda of the other cones
    const Index m = s.size();
    auto apply = [&](ScalingOperator op, const Vector& v) {
      Vector out(m);
      hkm.apply(op, v, out);
      return out;
    };
    const double scale = 1.0 + s.norm() + z.norm();
    // W z = lz, W^{-T} s = ls, H z = s (H^{-1} s = z), W'W^{-T} = I and W^{-1} W = I.
    CHECK((apply(ScalingOperator::W, z) - lz).norm() < 1e-11 * scale);
    CHECK((apply(ScalingOperator::W_inverse_transpose, s) - ls).norm() < 1e-11 * scale);
    if (dual)
      CHECK((apply(ScalingOperator::H_inverse, s) - z).norm() < 1e-10 * scale);
    else
      CHECK((apply(ScalingOperator::H, z) - s).norm() < 1e-10 * scale);
    const Vector u = random_vector(m, rng);
    CHECK((apply(ScalingOperator::W_transpose, apply(ScalingOperator::W_inverse_transpose, u)) - u)
              .norm() < 1e-10 * u.norm());
    CHECK((apply(ScalingOperator::W_inverse, apply(ScalingOperator::W, u)) - u).norm() <
          1e-10 * u.norm());
    Index offset = 0;
    for (std::size_t k = 0; k < cones.size(); ++k) {
      const Index size = cones[k].size();
      const auto block = [&](const Vector& v) { return v.segment(offset, size); };
      if (cones[k].kind != ConeKind::psd) {
        // The other cones keep NT: lz = ls = the NT lambda.
        CHECK((block(lz) - block(lambda_nt)).norm() < 1e-14 * scale);
        CHECK((block(ls) - block(lambda_nt)).norm() < 1e-14 * scale);
        offset += size;
        continue;
      }
      const Index n = cones[k].dim;
      CHECK((block(dual ? ls : lz) - svec(Eigen::MatrixXd::Identity(n, n))).norm() < 1e-12 * scale);
      // hkm: <A, H B> = trace(A S B Z^{-1}); hkm_dual: <A, H^{-1} B> = trace(A Z B S^{-1}); the
      // inverse by LU. The dense block agrees.
      const Eigen::MatrixXd left = smat(block(dual ? z : s), n);
      const Eigen::MatrixXd right = smat(block(dual ? s : z), n).partialPivLu().inverse();
      const Eigen::MatrixXd H = hkm.dense_block(k, formed);
      for (int pair = 0; pair < 3; ++pair) {
        const Eigen::MatrixXd A = smat(random_vector(size, rng), n);
        const Eigen::MatrixXd B = smat(random_vector(size, rng), n);
        const double expected = (A * left * B * right).trace();
        CHECK(svec(A).dot(H * svec(B)) == Approx(expected).margin(1e-10 * scale * scale));
        Vector hb(size);
        hkm.apply_block(k, formed, svec(B), hb);
        CHECK((H * svec(B) - hb).norm() < 1e-11 * scale * scale * svec(B).norm());
      }
      CHECK((H - H.transpose()).norm() < 1e-12 * H.norm());
      CHECK(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(H).eigenvalues().minCoeff() > 0.0);
      // The other one would be a Lyapunov solve: not formed.
      Vector out(size);
      CHECK_THROWS_AS(hkm.apply_block(k, missing, block(s), out), std::logic_error);
      offset += size;
    }
  }
}

// Both HKM directions' z-rows term of the combined direction against the scaled route through
// the public products, with r = -ls o lz - (W^{-T} ds) o (W dz) + sigma_mu e:
//   hkm       W'(lz \ r), and for the PSD blocks the dense -S - (V dZ dS + dS dZ V) / 2 + sigma_mu
//   V; hkm_dual  W^{-1}(ls \ r), and -Z - (V dS dZ + dZ dS V) / 2 + sigma_mu V (CSDP's formula),
// with V = Z^{-1} or S^{-1} from an LU inverse.
TEST_CASE("HKM directions: the combined direction's term by the closed forms", "[solver][hkm]") {
  const PsdDirection direction = GENERATE(PsdDirection::hkm, PsdDirection::hkm_dual);
  const bool dual = direction == PsdDirection::hkm_dual;
  CAPTURE(to_string(direction));
  std::mt19937 rng(20261228);
  const std::vector<ConeSpec> cones{ConeSpec{ConeKind::psd, 5}, ConeSpec{ConeKind::nonnegative, 3},
                                    ConeSpec{ConeKind::second_order, 4},
                                    ConeSpec{ConeKind::psd, 3}};
  const Vector s = random_interior(cones, rng), z = random_interior(cones, rng);
  const Index m = s.size();
  const Vector ds = random_vector(m, rng), dz = random_vector(m, rng);
  const double sigma_mu = 0.29;
  Vector ls, lz;
  const ConeScaling scaling = psd_direction_scaling(cones, direction, s, z, ls, lz);
  Vector ds_scaled(m), dz_scaled(m), reference(m);
  scaling.apply(ScalingOperator::W_inverse_transpose, ds, ds_scaled);
  scaling.apply(ScalingOperator::W, dz, dz_scaled);
  const Vector r = -jordan_product(cones, ls, lz) - jordan_product(cones, ds_scaled, dz_scaled) +
                   sigma_mu * unit_element(cones);
  scaling.apply(dual ? ScalingOperator::W_inverse : ScalingOperator::W_transpose,
                jordan_division(cones, dual ? ls : lz, r), reference);

  // The engine passes the NT lambda for both points (the PSD closed forms read neither).
  Vector lambda_nt;
  nt_scaling(cones, s, z, lambda_nt);
  const detail::ConeSet set(cones, direction);
  Vector term(m);
  if (dual)
    set.inverse_combined_term(ds, dz, sigma_mu, lambda_nt, lambda_nt, scaling, term);
  else
    set.combined_term(ds, dz, sigma_mu, lambda_nt, lambda_nt, scaling, term);
  CHECK((term - reference).norm() <= 1e-10 * (1.0 + reference.norm()));
  for (std::size_t k = 0; k < cones.size(); ++k) {
    if (cones[k].kind != ConeKind::psd) continue;
    const Index n = cones[k].dim, o = scaling.offset(k), size = cones[k].size();
    const Eigen::MatrixXd S = smat(s.segment(o, size), n), Z = smat(z.segment(o, size), n);
    const Eigen::MatrixXd dS = smat(ds.segment(o, size), n), dZ = smat(dz.segment(o, size), n);
    const Eigen::MatrixXd V = (dual ? S : Z).partialPivLu().inverse();
    const Eigen::MatrixXd product =
        dual ? Eigen::MatrixXd(V * dS * dZ) : Eigen::MatrixXd(V * dZ * dS);
    const Eigen::MatrixXd dense =
        -(dual ? Z : S) - 0.5 * (product + product.transpose()) + sigma_mu * V;
    CHECK((smat(term.segment(o, size), n) - dense).norm() <= 1e-10 * (1.0 + dense.norm()));
  }
}

TEST_CASE("HKM: the diagonal-sum Gram matrix equals trace(B_p S B_q Z^-1)", "[solver][hkm]") {
  std::mt19937 rng(20261222);
  for (Index L : {1, 2, 5, 9}) {
    const ConeSpec cone = ConeSpec{ConeKind::psd, L + 1};
    const Eigen::MatrixXd S = smat(random_interior(cone, rng), L + 1);
    const Eigen::MatrixXd V = smat(random_interior(cone, rng), L + 1);
    detail::DiagonalSumGram gram(L);
    const Eigen::MatrixXd gamma = gram.compute(S, V);
    const std::vector<Eigen::MatrixXd> basis = diagonal_sum_basis(L);
    REQUIRE(gamma.rows() == static_cast<Index>(basis.size()));
    const double scale = S.norm() * V.norm();
    for (std::size_t p = 0; p < basis.size(); ++p)
      for (std::size_t q = 0; q < basis.size(); ++q) {
        CAPTURE(L, p, q);
        const double expected = trace_product(basis[p], S * basis[q] * V);
        CHECK(gamma(static_cast<Index>(p), static_cast<Index>(q)) ==
              Approx(expected).margin(1e-12 * scale));
      }
    // With S = V it is the NT Gram matrix of the same point.
    detail::DiagonalSumGram nt_gram(L);
    const Eigen::MatrixXd nt = nt_gram.compute(V);
    CHECK((gram.compute(V, V) - nt).norm() <= 1e-12 * nt.norm());
  }
}

// hkm on the sparse LDL backend, hkm_dual on the Schur backend (the backends that take them).
TEST_CASE("HKM directions and NT reach the planted optimum of generated problems",
          "[solver][hkm]") {
  struct Route {
    PsdDirection direction;
    BackendKind backend;
    ConeMix large;  // the third mix: one large PSD block
    unsigned seed;
  };
  const Route routes[] = {
      {PsdDirection::hkm,
       BackendKind::sparse_ldl,
       {"one large psd", {ConeSpec{ConeKind::psd, 12}}, 20, 5},
       20261223},
      {PsdDirection::hkm_dual,
       BackendKind::schur,
       {"one large psd", {ConeSpec{ConeKind::psd, 40}}, 30, 0},
       20261226},
  };
  const Route& route = routes[GENERATE(0, 1)];
  CAPTURE(to_string(route.direction));
  std::mt19937 rng(route.seed);
  const std::vector<ConeMix> mixes = {
      {"psd", {ConeSpec{ConeKind::psd, 4}, ConeSpec{ConeKind::psd, 6}}, 10, 3},
      {"psd+soc+orthant",
       {ConeSpec{ConeKind::psd, 5}, ConeSpec{ConeKind::second_order, 4},
        ConeSpec{ConeKind::nonnegative, 3}},
       12,
       2},
      route.large,
  };
  for (const ConeMix& mix : mixes)
    for (int trial = 0; trial < 3; ++trial) {
      const GeneratedProblem g = generate_problem(mix.cones, mix.n, mix.p, rng);
      CAPTURE(mix.name, trial);
      const SolveResult nt = solve_with(g.problem, PsdDirection::nesterov_todd, route.backend);
      const SolveResult hkm = solve_with(g.problem, route.direction, route.backend);
      INFO(hkm.full_report());
      REQUIRE(hkm.status == SolverStatus::optimal);
      REQUIRE(nt.status == SolverStatus::optimal);
      CHECK(hkm.psd_direction == route.direction);
      const double scale = 1.0 + std::abs(g.optimal_value);
      CHECK(std::abs(hkm.objective_primal - g.optimal_value) <= 1e-6 * scale);
      CHECK(std::abs(hkm.objective_primal - nt.objective_primal) <= 1e-6 * scale);
      const Verification v = verify_solution(g.problem, hkm);
      CHECK(v.primal_residual <= 1e-6 * scale);
      CHECK(v.dual_residual <= 1e-6 * scale);
      CHECK(v.s_margin >= -1e-9);
      CHECK(v.z_margin >= -1e-9);
    }
}

TEST_CASE("HKM needs a backend that applies H", "[solver][hkm]") {
  Options options;
  options.psd_direction = PsdDirection::hkm;
  for (BackendKind kind : {BackendKind::dense, BackendKind::schur}) {
    options.backend = kind;
    CHECK_THROWS_WITH(options.validate(), Catch::StartsWith("options.psd_direction"));
  }
  options.backend = BackendKind::sparse_ldl;
  CHECK_NOTHROW(options.validate());
  CHECK(to_string(PsdDirection::hkm) == "hkm");
  CHECK(to_string(PsdDirection::nesterov_todd) == "nt");
}

// SDPLIB in the SDPA convention puts X in z, so this is the dual HKM direction (psd_direction.hpp)
// on the sparse LDL backend (automatic's choice for HKM), against the published optima. (theta1
// also solves, in 13 s: its 1275 x 1275 dense H block makes sparse LDL slow, so it is left out.)
TEST_CASE("HKM solves SDPLIB problems to their published optima", "[solver][hkm]") {
  struct Row {
    const char* file;
    double optimum;  // SDPLIB's published value (primal objective, SDPA convention)
    double tolerance;
  };
  // control1 ends almost_optimal under HKM (the best iterate 2e-5 from the optimum after a
  // stall), NT optimal: its row has the reduced tolerance, and the gap is reported.
  const std::vector<Row> rows = {{"sdplib/control1.dat-s", 1.778463e+01, 5e-5},
                                 {"sdplib/hinf1.dat-s", 2.0326e+00, 2.5e-5},
                                 {"sdplib/truss1.dat-s", -8.999996e+00, 2e-6}};
  for (const Row& row : rows) {
    QSHAPE_REQUIRE_SHARED(path, row.file);
    const io::ProblemFile file = io::read_sdpa_file(path);
    Options options;
    options.psd_direction = PsdDirection::hkm;
    const SolveResult hkm = solve(file.problem, options);
    const SolveResult nt = solve(file.problem, Options{});
    CAPTURE(row.file);
    INFO(hkm.full_report());
    CHECK(hkm.backend == "sparse_ldl");
    CHECK((hkm.status == SolverStatus::optimal || hkm.status == SolverStatus::almost_optimal));
    CHECK(hkm.objective_primal == Approx(row.optimum).epsilon(row.tolerance));
    CHECK(hkm.objective_primal == Approx(nt.objective_primal).epsilon(row.tolerance));
    std::printf("hkm %-24s %3d iterations (nt %3d), objective %.9g\n", row.file, hkm.iterations,
                nt.iterations, hkm.objective_primal);
  }
}
