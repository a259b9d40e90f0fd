// The reduced Schur complement backend: its KKT solves against the dense K0 built from the
// scaling's own dense blocks (residual and an LU solve; the dense backend is compared on whole
// solves, since its K_reg solve is only a preconditioner for the engine's refinement), its dynamic
// regularisation, full solves against the dense backend and planted optima, and max-cut relaxations
// against CSDP (tests/reference/solver).
#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>

#include <Eigen/LU>

#include <catch2/catch.hpp>

#include "kkt_test_support.hpp"
#include "qshape/solver/io/sdpa_format.hpp"
#include "qshape/solver/kkt_backend.hpp"
#include "qshape/solver/solve.hpp"
#include "solver_test_support.hpp"
#include "test_data.hpp"

using namespace qshape::solver;
using namespace qshape::solver::testing;

namespace {

using Mix = ConeMix;

const std::vector<Mix>& mixes() {
  static const std::vector<Mix> all = {
      {"sdp", {{ConeKind::psd, 5}}, 7, 0},
      {"sdp with equalities", {{ConeKind::psd, 4}}, 6, 2},
      {"two sdp blocks and an orthant",
       {{ConeKind::psd, 3}, {ConeKind::psd, 5}, {ConeKind::nonnegative, 4}},
       9,
       0},
      {"lp + socp + sdp",
       {{ConeKind::nonnegative, 6},
        {ConeKind::second_order, 4},
        {ConeKind::psd, 3},
        {ConeKind::second_order, 1}},
       8,
       2},
      {"socp", {{ConeKind::second_order, 4}, {ConeKind::second_order, 6}}, 5, 1},
  };
  return all;
}

}  // namespace

TEST_CASE("Schur backend solves K0 for random scalings", "[schur]") {
  std::mt19937 rng(7);
  for (const Mix& mix : mixes()) {
    for (int trial = 0; trial < 2; ++trial) {
      const GeneratedProblem g = generate_problem(mix.cones, mix.n, mix.p, rng);
      const ConicProblem& P = g.problem;
      const ConeScaling scaling = random_scaling(P.cones, rng);
      const Eigen::MatrixXd K = dense_k0(P, scaling);
      const Vector r = random_vector(K.rows(), rng);
      const auto schur = make_schur_backend(Options{});
      REQUIRE(schur->name() == "schur");
      const KktSolve d = run_backend(*schur, P, scaling, no_regularization(), r);
      INFO(mix.name << " trial " << trial);
      REQUIRE(d.dx.size() == P.num_variables());
      REQUIRE(d.dy.size() == P.num_equalities());
      REQUIRE(d.dz.size() == P.num_cone_rows());
      // Independent route 1: the residual of the dense K0.
      const Vector solution = d.stacked();
      CHECK((K * solution - r).lpNorm<Eigen::Infinity>() <
            1e-10 * (1.0 + r.lpNorm<Eigen::Infinity>()) *
                (1.0 + solution.lpNorm<Eigen::Infinity>()));
      // Independent route 2: a dense LU solve of K0.
      const Vector lu = K.fullPivLu().solve(r);
      CHECK((solution - lu).norm() < 1e-9 * (1.0 + lu.norm()));
    }
  }
}

TEST_CASE("Schur backend enlarges the regularisation when M is singular", "[schur]") {
  // Variable 2 appears in no cone row: M = G' H^{-1} G has a zero row and column.
  std::mt19937 rng(5);
  GeneratedProblem g = generate_problem({{ConeKind::psd, 3}}, 3, 0, rng);
  ConicProblem P = g.problem;
  Vector keep(3);
  keep << 1.0, 1.0, 0.0;
  P.G = P.G * keep.asDiagonal();
  const ConeScaling scaling = random_scaling(P.cones, rng);
  auto schur = make_schur_backend(Options{});
  schur->analyze(P);
  CHECK(schur->factor(scaling, no_regularization()) == FactorStatus::failed);
  Regularization dynamic = no_regularization();
  dynamic.dynamic = true;
  CHECK(schur->factor(scaling, dynamic) == FactorStatus::regularized);
  CHECK(schur->used_regularization().primal >= dynamic.threshold);
  // With the enlarged dp the solve is that of K_reg: check the (x, x) rows of the first block.
  const Vector rx = random_vector(3, rng), rz = random_vector(6, rng);
  Vector dx, dy, dz;
  schur->solve(rx, Vector(), rz, dx, dy, dz);
  const Eigen::MatrixXd K = dense_k0(P, scaling);
  Vector d(9), r(9);
  d << dx, dz;
  r << rx, rz;
  Vector residual = K * d - r;
  residual.head(3) += schur->used_regularization().primal * dx;
  CHECK(residual.lpNorm<Eigen::Infinity>() < 1e-8 * (1.0 + d.lpNorm<Eigen::Infinity>()));
}

TEST_CASE("Schur backend gives the dense backend's answers on generated problems",
          "[schur][solve]") {
  std::mt19937 rng(2025);
  for (const Mix& mix : mixes()) {
    for (int trial = 0; trial < 2; ++trial) {
      const GeneratedProblem g = generate_problem(mix.cones, mix.n, mix.p, rng);
      const ConicProblem& P = g.problem;
      Options dense_options, schur_options;
      dense_options.backend = BackendKind::dense;
      schur_options.backend = BackendKind::schur;
      const SolveResult dense = solve(P, dense_options);
      const SolveResult schur = solve(P, schur_options);
      INFO(mix.name << " trial " << trial << "\n"
                    << dense.full_report() << "\n"
                    << schur.full_report());
      REQUIRE(schur.backend == "schur");
      REQUIRE(dense.status == SolverStatus::optimal);
      REQUIRE(schur.status == SolverStatus::optimal);
      const double scale = 1.0 + std::abs(g.optimal_value);
      CHECK(std::abs(schur.objective_primal - g.optimal_value) < 1e-7 * scale);
      CHECK(std::abs(schur.objective_dual - g.optimal_value) < 1e-7 * scale);
      CHECK(std::abs(schur.objective_primal - dense.objective_primal) < 1e-7 * scale);
      const Verification v = verify_solution(P, schur);
      CHECK(v.primal_residual < 1e-7 * (1.0 + P.h.lpNorm<Eigen::Infinity>()));
      CHECK(v.dual_residual < 1e-7 * (1.0 + P.c.lpNorm<Eigen::Infinity>()));
      CHECK(v.s_margin > -1e-8);
      CHECK(v.z_margin > -1e-8);
      // Same path up to rounding: the iteration counts differ by at most a couple.
      CHECK(std::abs(schur.iterations - dense.iterations) <= 3);
    }
  }
}

TEST_CASE("Schur backend solves max-cut relaxations to CSDP's optimum", "[schur][solve]") {
  // tests/reference/solver/schur_maxcut5_generate.py wrote the files and ran CSDP.
  const auto dir = qshape::testing::reference_dir() / "solver";
  std::map<std::string, double> optima;
  std::ifstream in(dir / "schur_maxcut5_optima.txt");
  REQUIRE(in.good());
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string name;
    double value = 0.0;
    fields >> name >> value;
    optima[name] = value;
  }
  REQUIRE(optima.size() == 2);
  for (const auto& [name, csdp_value] : optima) {
    const io::ProblemFile file = io::read_sdpa_file(dir / name);
    Options options;
    options.backend = BackendKind::schur;
    const SolveResult r = solve(file.problem, options);
    INFO(name << ": " << r.full_report());
    REQUIRE(r.status == SolverStatus::optimal);
    // CSDP stops at about 1e-8 relative accuracy.
    CHECK(r.objective_primal == Approx(csdp_value).epsilon(1e-7));
    CHECK(r.objective_dual == Approx(csdp_value).epsilon(1e-7));
    for (double e : r.dimacs_errors) CHECK(std::abs(e) < 1e-7);
  }
  // The 5-cycle also has a closed form, (25 + 5 sqrt 5) / 8 (Goemans and Williamson).
  const io::ProblemFile cycle = io::read_sdpa_file(dir / "schur_maxcut5_cycle.dat-s");
  Options options;
  options.backend = BackendKind::schur;
  CHECK(solve(cycle.problem, options).objective_primal ==
        Approx((25.0 + 5.0 * std::sqrt(5.0)) / 8.0).epsilon(1e-8));
}

TEST_CASE("The factory builds the schur backend and picks it for SDPA-form problems", "[schur]") {
  const auto dir = qshape::testing::reference_dir() / "solver";
  const io::ProblemFile file = io::read_sdpa_file(dir / "schur_maxcut5_weighted.dat-s");
  const auto backend = make_kkt_backend(BackendKind::schur, file.problem, Options{});
  CHECK(backend->name() == "schur");
  QSHAPE_REQUIRE_SHARED(theta1, "sdplib/theta1.dat-s");
  const io::ProblemFile theta = io::read_sdpa_file(theta1);
  CHECK(select_backend(theta.problem) == BackendKind::schur);
  const SolveResult r = solve(theta.problem, Options{});
  INFO(r.full_report());
  CHECK(r.backend == "schur");
  REQUIRE(r.status == SolverStatus::optimal);
  CHECK(r.objective_primal == Approx(23.0).epsilon(2e-6));  // SDPLIB's published optimum
}
