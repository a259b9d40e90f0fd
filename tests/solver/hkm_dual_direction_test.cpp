// The hkm_dual direction of the PSD blocks (psd_direction.hpp; its scaling is checked with HKM's
// in hkm_direction_test.cpp): the Schur backend's solves in the form with H^{-1}-multiplied
// z-rows against the dense K0 built from that H^{-1}, SDPLIB problems against their published
// optima and the NT direction (the generated problems are with HKM's), and the automatic choice
// of the direction. (The combined direction's z-rows term is checked with HKM's, in
// hkm_direction_test.cpp.)
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <vector>

#include <Eigen/LU>

#include <catch2/catch.hpp>

#include "qshape/solver/cone_algebra.hpp"
#include "qshape/solver/io/sdpa_format.hpp"
#include "qshape/solver/kkt_backend.hpp"
#include "qshape/solver/solve.hpp"
#include "solver_test_support.hpp"
#include "test_data.hpp"

using namespace qshape::solver;
using namespace qshape::solver::testing;

// K0 = [0 A' G'; A 0 0; G 0 -H] with H = (H^{-1})^{-1} from the dense blocks: the solution of
// solve_inverse_z_rows(rx, ry, qz) must solve K0 d = (rx, ry, H qz).
TEST_CASE("Schur backend: the z-rows multiplied by H^-1 against a dense K0 solve",
          "[solver][hkm][schur]") {
  std::mt19937 rng(20261225);
  const std::vector<ConeSpec> cones{ConeSpec{ConeKind::psd, 4}, ConeSpec{ConeKind::nonnegative, 3},
                                    ConeSpec{ConeKind::psd, 3}};
  const GeneratedProblem g = generate_problem(cones, 9, 2, rng);
  const ConicProblem& P = g.problem;
  const Vector s = random_interior(cones, rng), z = random_interior(cones, rng);
  Vector ls, lz;
  const ConeScaling scaling = psd_direction_scaling(cones, PsdDirection::hkm_dual, s, z, ls, lz);
  const Index n = P.num_variables(), p = P.num_equalities(), m = P.num_cone_rows();
  Eigen::MatrixXd H_inv = Eigen::MatrixXd::Zero(m, m);
  for (std::size_t k = 0; k < cones.size(); ++k)
    H_inv.block(scaling.offset(k), scaling.offset(k), cones[k].size(), cones[k].size()) =
        scaling.dense_block(k, ScalingOperator::H_inverse);
  const Eigen::MatrixXd H = H_inv.inverse();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + p + m, n + p + m);
  const Eigen::MatrixXd A(P.A), G(P.G);
  K.block(0, n, n, p) = A.transpose();
  K.block(0, n + p, n, m) = G.transpose();
  K.block(n, 0, p, n) = A;
  K.block(n + p, 0, m, n) = G;
  K.block(n + p, n + p, m, m) = -H;

  Options options;
  options.backend = BackendKind::schur;
  options.psd_direction = PsdDirection::hkm_dual;
  std::unique_ptr<KktBackend> backend = make_schur_backend(options);
  backend->analyze(P);
  Regularization reg;
  reg.primal = reg.dual = 0.0;
  REQUIRE(backend->factor(scaling, reg) != FactorStatus::failed);
  const Vector rx = random_vector(n, rng), ry = random_vector(p, rng), qz = random_vector(m, rng);
  Vector dx, dy, dz;
  REQUIRE(backend->solve_inverse_z_rows(rx, ry, qz, dx, dy, dz));
  Vector rhs(n + p + m);
  rhs << rx, ry, H * qz;
  const Vector reference = K.partialPivLu().solve(rhs);
  Vector d(n + p + m);
  d << dx, dy, dz;
  CHECK((d - reference).norm() <= 1e-8 * (1.0 + reference.norm()));
  // A backend that does not offer the form says so.
  std::unique_ptr<KktBackend> ldl = make_sparse_ldl_backend(Options{});
  ldl->analyze(P);
  CHECK_FALSE(ldl->solve_inverse_z_rows(rx, ry, qz, dx, dy, dz));
}

TEST_CASE("hkm_dual needs a backend that solves with H^-1 alone", "[solver][hkm]") {
  Options options;
  options.psd_direction = PsdDirection::hkm_dual;
  for (BackendKind kind :
       {BackendKind::dense, BackendKind::sparse_ldl, BackendKind::diagonal_sum}) {
    options.backend = kind;
    CHECK_THROWS_WITH(options.validate(), Catch::StartsWith("options.psd_direction"));
  }
  for (BackendKind kind : {BackendKind::schur, BackendKind::automatic}) {
    options.backend = kind;
    CHECK_NOTHROW(options.validate());
  }
  CHECK(to_string(PsdDirection::hkm_dual) == "hkm-dual");
  CHECK(to_string(PsdDirection::automatic) == "auto");
  // automatic takes schur for it, whatever the problem.
  std::mt19937 rng(20261227);
  const GeneratedProblem g = generate_problem({ConeSpec{ConeKind::nonnegative, 6}}, 3, 1, rng);
  CHECK(select_backend(g.problem, nullptr, PsdDirection::hkm_dual) == BackendKind::schur);
  // A custom backend without solve_inverse_z_rows is refused at its first solve.
  options.backend = BackendKind::custom;
  options.custom_backend = [](const ConicProblem&) { return make_sparse_ldl_backend(Options{}); };
  CHECK_THROWS_WITH(solve(g.problem, options), Catch::Contains("solve_inverse_z_rows"));
}

// SDPLIB in the SDPA convention puts X in z, so hkm_dual is CSDP's direction here, on the Schur
// backend, against the published optima (optimal.csv's tolerance), with the full tolerances met.
TEST_CASE("hkm_dual solves SDPLIB problems to their published optima", "[solver][hkm]") {
  struct Row {
    const char* file;
    double optimum;  // SDPLIB's published value (primal objective, SDPA convention)
  };
  const std::vector<Row> rows = {
      {"sdplib/arch0.dat-s", 5.66517e-01},   {"sdplib/control1.dat-s", 1.778463e+01},
      {"sdplib/mcp100.dat-s", 2.261574e+02}, {"sdplib/qap5.dat-s", -4.360000e+02},
      {"sdplib/theta1.dat-s", 2.300000e+01}, {"sdplib/truss2.dat-s", -1.233804e+02}};
  for (const Row& row : rows) {
    QSHAPE_REQUIRE_SHARED(path, row.file);
    const io::ProblemFile file = io::read_sdpa_file(path);
    Options options;
    options.psd_direction = PsdDirection::hkm_dual;
    const SolveResult dual = solve(file.problem, options);
    Options nt_options;
    nt_options.backend = BackendKind::schur;
    const SolveResult nt = solve(file.problem, nt_options);
    CAPTURE(row.file);
    INFO(dual.full_report());
    CHECK(dual.backend == "schur");
    CHECK(dual.status == SolverStatus::optimal);
    CHECK(dual.objective_primal == Approx(row.optimum).epsilon(2e-6));
    CHECK(dual.objective_primal == Approx(nt.objective_primal).epsilon(2e-6));
    std::printf("hkm_dual %-22s %3d iterations (nt on schur %3d), objective %.9g\n", row.file,
                dual.iterations, nt.iterations, dual.objective_primal);
  }
}

TEST_CASE("automatic direction: hkm_dual on the Schur backend from the threshold order",
          "[solver][hkm]") {
  auto one_block = [](Index order) {
    ConicProblem p;
    p.c = Vector::Zero(1);
    p.cones = {ConeSpec{ConeKind::nonnegative, 2}, ConeSpec{ConeKind::psd, order}};
    p.h = Vector::Zero(2 + svec_size(order));
    p.G.resize(p.h.size(), 1);
    return p;
  };
  const ConicProblem small = one_block(kHkmDualMinOrder - 1), large = one_block(kHkmDualMinOrder);
  CHECK(resolve_psd_direction(large, BackendKind::schur, PsdDirection::automatic) ==
        PsdDirection::hkm_dual);
  CHECK(resolve_psd_direction(small, BackendKind::schur, PsdDirection::automatic) ==
        PsdDirection::nesterov_todd);
  CHECK(resolve_psd_direction(large, BackendKind::sparse_ldl, PsdDirection::automatic) ==
        PsdDirection::nesterov_todd);
  for (PsdDirection d : {PsdDirection::nesterov_todd, PsdDirection::hkm, PsdDirection::hkm_dual})
    CHECK(resolve_psd_direction(large, BackendKind::schur, d) == d);
  CHECK(Options{}.psd_direction == PsdDirection::automatic);

  // A solve reports the direction it took: max tr(J X) s.t. tr(X) = 1, X >= 0 of order 150
  // has the optimum lambda_max(J) = 150 (J the all-ones matrix), the SDPA dual form here:
  // min t s.t. t I - J >= 0.
  const Index n = kHkmDualMinOrder;
  ConicProblem p;
  p.c = Vector::Ones(1);
  p.cones = {ConeSpec{ConeKind::psd, n}};
  p.h = -svec(Eigen::MatrixXd::Ones(n, n));
  p.G = (-svec(Eigen::MatrixXd::Identity(n, n))).sparseView();
  const SolveResult result = solve(p, Options{});
  INFO(result.full_report());
  CHECK(result.backend == "schur");
  CHECK(result.psd_direction == PsdDirection::hkm_dual);
  CHECK(result.status == SolverStatus::optimal);
  CHECK(result.objective_primal == Approx(static_cast<double>(n)).epsilon(1e-7));
}
