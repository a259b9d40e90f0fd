// The diagonal-sum structured backend (BackendKind::diagonal_sum): its KKT solves against the
// dense K0 of the same scaling (residual and an LU solve), with and without a cone block
// (many cone rows included), structure detection, and whole solves of FIR bounded-real problems in
// the reduced form against an independent frequency-grid H-infinity norm and against the P form
// of the same LMI solved by the generic engine.
#include <cmath>
#include <complex>
#include <random>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <catch2/catch.hpp>

#include "kkt_test_support.hpp"
#include "qshape/solver/cone_algebra.hpp"
#include "qshape/solver/diagonal_sum_structure.hpp"
#include "qshape/solver/kkt_backend.hpp"
#include "qshape/solver/solve.hpp"
#include "solver_test_support.hpp"
#include "structured/diagonal_sum_backend.hpp"

using namespace qshape::solver;
using namespace qshape::solver::testing;

namespace {

using Triplet = Eigen::Triplet<double>;

struct RandomCase {
  Index leading;
  Index border_rows;
  std::vector<Index> second_order_dims;
  Index nonnegative_rows;
};

// A random problem with the structure of diagonal_sum_structure.hpp: G = [-diag(d); rows on the
// last row of X], A = diagonal-sum rows (with corner and border parts) and border rows.
ConicProblem random_structured_problem(std::mt19937& rng, const RandomCase& c) {
  std::uniform_real_distribution<double> uniform(0.5, 2.0);
  std::normal_distribution<double> normal;
  const Index L = c.leading, n = L + 1, size = svec_size(n);
  Vector d(size);
  for (Index q = 0; q < size; ++q) d(q) = uniform(rng);

  std::vector<Triplet> a;
  Index row = 0;
  for (Index k = 0; k < L; ++k, ++row) {
    const double tau = uniform(rng) * (k % 2 == 0 ? 1.0 : -1.0);
    for (Index t = 0; t + k < L; ++t) {
      const Index q = svec_index(n, t + k, t);
      a.emplace_back(row, q, tau * svec_factor(t + k, t) * d(q));
    }
    if (k % 2 == 0) a.emplace_back(row, svec_index(n, L, L), normal(rng) * d(svec_index(n, L, L)));
    if (k % 3 == 1) {
      const Index j = k % L;
      a.emplace_back(row, svec_index(n, L, j), normal(rng) * d(svec_index(n, L, j)));
    }
  }
  for (Index r = 0; r < c.border_rows; ++r, ++row)
    for (Index j = 0; j <= L; ++j) {
      const Index q = svec_index(n, L, j);
      a.emplace_back(row, q, normal(rng) * d(q));
    }

  ConicProblem p;
  p.cones.push_back({ConeKind::psd, n});
  for (Index dim : c.second_order_dims) p.cones.push_back({ConeKind::second_order, dim});
  if (c.nonnegative_rows > 0) p.cones.push_back({ConeKind::nonnegative, c.nonnegative_rows});
  std::vector<Triplet> g;
  for (Index q = 0; q < size; ++q) g.emplace_back(q, q, -d(q));
  Index cone_row = size;
  for (std::size_t k = 1; k < p.cones.size(); ++k)
    for (Index r = 0; r < p.cones[k].size(); ++r, ++cone_row)
      for (Index j = 0; j <= L; ++j) g.emplace_back(cone_row, svec_index(n, L, j), normal(rng));

  p.A.resize(row, size);
  p.A.setFromTriplets(a.begin(), a.end());
  p.G.resize(cone_row, size);
  p.G.setFromTriplets(g.begin(), g.end());
  p.b = random_vector(row, rng);
  p.c = random_vector(size, rng);
  p.h = random_vector(cone_row, rng);
  return p;
}

// |K(e^{jw})| for K = sum_j taps_j z^-j.
double fir_magnitude(const Vector& taps, double w) {
  std::complex<double> sum = 0.0;
  for (Index j = 0; j < taps.size(); ++j) sum += taps(j) * std::polar(1.0, -w * double(j));
  return std::abs(sum);
}

// ||K||_inf by a dense grid and golden-section refinement around the best grid point.
double fir_hinf_by_grid(const Vector& taps) {
  const int points = 20000;
  double best = 0.0, best_w = 0.0;
  for (int i = 0; i <= points; ++i) {
    const double w = M_PI * i / points;
    if (const double m = fir_magnitude(taps, w); m > best) best = m, best_w = w;
  }
  double lo = std::max(0.0, best_w - M_PI / points), hi = std::min(M_PI, best_w + M_PI / points);
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int it = 0; it < 100; ++it) {
    const double a = hi - ratio * (hi - lo), b = lo + ratio * (hi - lo);
    if (fir_magnitude(taps, a) > fir_magnitude(taps, b))
      hi = b;
    else
      lo = a;
  }
  return std::max(best, fir_magnitude(taps, 0.5 * (lo + hi)));
}

// |K(e^{jw_i})| <= eps_i as SOC(3) rows (eps, Re K, Im K) on the taps.
struct MagnitudeBound {
  double w;
  double eps;
};

// The FIR bounded-real problem  min gamma  s.t. ||K||_inf <= gamma, sum(taps) = 1 (free taps) or
// taps fixed, and magnitude bounds, in the REDUCED form: x = svec(X), X = [Y, -J taps; ., gamma],
// diagonal sums of Y = (gamma, 0, ..., 0).
ConicProblem reduced_fir_problem(Index taps_count, const Vector* fixed_taps,
                                 const std::vector<MagnitudeBound>& bounds) {
  const Index N = taps_count, L = N, n = L + 1, size = svec_size(n);
  // tap j sits at border entry X(L, N-1-j) with a minus sign: theta_j = -sqrt(2) x_q / ... below
  auto tap_column = [&](Index j) { return svec_index(n, L, N - 1 - j); };
  const double tap_of_x = -M_SQRT1_2;  // theta_j = tap_of_x * x_q (x_q = sqrt(2) X(L, .))
  std::vector<Triplet> a;
  std::vector<double> b;
  for (Index k = 0; k < L; ++k) {
    for (Index t = 0; t + k < L; ++t)
      a.emplace_back(k, svec_index(n, t + k, t), svec_factor(t + k, t));
    if (k == 0) a.emplace_back(0, svec_index(n, L, L), -1.0);
    b.push_back(0.0);
  }
  Index row = L;
  if (fixed_taps != nullptr) {
    for (Index j = 0; j < N; ++j, ++row) {
      a.emplace_back(row, tap_column(j), tap_of_x);
      b.push_back((*fixed_taps)(j));
    }
  } else {
    for (Index j = 0; j < N; ++j) a.emplace_back(row, tap_column(j), tap_of_x);
    b.push_back(1.0);
    ++row;
  }
  ConicProblem p;
  p.cones.push_back({ConeKind::psd, n});
  std::vector<Triplet> g;
  for (Index q = 0; q < size; ++q) g.emplace_back(q, q, -1.0);
  Vector h = Vector::Zero(size + 3 * Index(bounds.size()));
  for (std::size_t i = 0; i < bounds.size(); ++i) {
    p.cones.push_back({ConeKind::second_order, 3});
    const Index r = size + 3 * Index(i);
    h(r) = bounds[i].eps;
    for (Index j = 0; j < N; ++j) {
      // s = h - G x: Re K = sum theta_j cos(w j), Im K = -sum theta_j sin(w j).
      g.emplace_back(r + 1, tap_column(j), -tap_of_x * std::cos(bounds[i].w * double(j)));
      g.emplace_back(r + 2, tap_column(j), tap_of_x * std::sin(bounds[i].w * double(j)));
    }
  }
  p.A.resize(row, size);
  p.A.setFromTriplets(a.begin(), a.end());
  p.b = Eigen::Map<const Vector>(b.data(), Index(b.size()));
  p.G.resize(h.size(), size);
  p.G.setFromTriplets(g.begin(), g.end());
  p.h = h;
  p.c = Vector::Zero(size);
  p.c(svec_index(n, L, L)) = 1.0;
  return p;
}

// The same problem in the P form of the LMI: x = [theta (N), gamma, svec(P) (order N-1)],
// -L(P, theta, gamma) = [E'PE - Phi'P Phi + gamma e e', -J theta; ., gamma] >= 0.
ConicProblem p_form_fir_problem(Index taps_count, const std::vector<MagnitudeBound>& bounds) {
  const Index N = taps_count, n = N + 1, size = svec_size(n), np = N - 1;
  const Index vars = N + 1 + svec_size(np);
  // Columns -svec(S_i) of the basis matrices S_i of s = sum_i x_i S_i.
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(size + 3 * Index(bounds.size()), vars);
  auto put = [&](Index col, const Eigen::MatrixXd& s) { G.col(col).head(size) = -svec(s); };
  for (Index j = 0; j < N; ++j) {  // theta_j at border entry (L, N-1-j) with a minus sign
    Eigen::MatrixXd s = Eigen::MatrixXd::Zero(n, n);
    s(N, N - 1 - j) = s(N - 1 - j, N) = -1.0;
    put(j, s);
  }
  {
    Eigen::MatrixXd s = Eigen::MatrixXd::Zero(n, n);
    s(N - 1, N - 1) = 1.0;
    s(N, N) = 1.0;
    put(N, s);
  }
  Index col = N + 1;
  for (Index jb = 0; jb < np; ++jb)
    for (Index ib = jb; ib < np; ++ib, ++col) {
      // P = sum x E_sym(ib, jb) (svec coordinates of P): E'PE - Phi'P Phi.
      Eigen::MatrixXd e = Eigen::MatrixXd::Zero(np, np);
      e(ib, jb) = e(jb, ib) = (ib == jb ? 1.0 : M_SQRT1_2);
      Eigen::MatrixXd s = Eigen::MatrixXd::Zero(n, n);
      s.topLeftCorner(np, np) += e;
      s.block(1, 1, np, np) -= e;
      put(col, s);
    }
  Vector h = Vector::Zero(G.rows());
  ConicProblem p;
  p.cones.push_back({ConeKind::psd, n});
  for (std::size_t i = 0; i < bounds.size(); ++i) {
    p.cones.push_back({ConeKind::second_order, 3});
    const Index r = size + 3 * Index(i);
    h(r) = bounds[i].eps;
    for (Index j = 0; j < N; ++j) {
      G(r + 1, j) = -std::cos(bounds[i].w * double(j));
      G(r + 2, j) = std::sin(bounds[i].w * double(j));
    }
  }
  p.G = sparse(G);
  p.h = h;
  p.A.resize(1, vars);
  std::vector<Triplet> a;
  for (Index j = 0; j < N; ++j) a.emplace_back(0, j, 1.0);
  p.A.setFromTriplets(a.begin(), a.end());
  p.b = Vector::Ones(1);
  p.c = Vector::Zero(vars);
  p.c(N) = 1.0;
  return p;
}

Options with_backend(BackendKind kind) {
  Options options;
  options.backend = kind;
  return options;
}

}  // namespace

TEST_CASE("diagonal_sum backend: KKT solves equal the dense K0 solve", "[solver][diagonal_sum]") {
  using Method = detail::DiagonalSumBackend::ConeBlockMethod;
  struct Case {
    RandomCase problem;
    Method method;
  };
  const std::vector<Case> cases = {
      {{1, 0, {}, 0}, Method::none},
      {{4, 1, {}, 0}, Method::none},
      {{6, 2, {3, 3}, 0}, Method::direct},
      {{12, 1, {3}, 2}, Method::direct},
      {{4, 1, {3, 3, 3, 3}, 3}, Method::low_rank},
      {{5, 0, {4, 3, 3}, 4}, Method::low_rank},
      {{9, 3, {3, 3, 3, 3}, 0}, Method::low_rank},
      // Many cone rows against a small leading block: Z by the QR of Ld^{-1} A_E.
      {{3, 1, std::vector<Index>(12, 3), 1}, Method::low_rank},
      {{5, 2, {4, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3}, 2}, Method::low_rank},
  };
  std::mt19937 rng(20261213);
  for (const PsdDirection direction : {PsdDirection::nesterov_todd, PsdDirection::hkm})
    for (const Case& c : cases) {
      const ConicProblem p = random_structured_problem(rng, c.problem);
      CAPTURE(to_string(direction), c.problem.leading, c.problem.border_rows,
              c.problem.second_order_dims.size());
      REQUIRE_FALSE(diagonal_sum_mismatch(p).has_value());
      const ConeScaling scaling = scaling_for_direction(p.cones, direction, rng);
      const Eigen::MatrixXd K = dense_k0(p, scaling);
      detail::DiagonalSumBackend backend;
      for (int rhs = 0; rhs < 3; ++rhs) {
        const Vector r = random_vector(K.rows(), rng);
        const KktSolve d = run_backend(backend, p, scaling, no_regularization(), r);
        CHECK(backend.cone_block_method() == c.method);
        const Vector residual = K * d.stacked() - r;
        CHECK(residual.norm() <= 1e-9 * r.norm());
        const Vector reference = K.partialPivLu().solve(r);
        CHECK((d.stacked() - reference).norm() <= 1e-8 * reference.norm());
      }
    }
}

// A magnitude bound far from active has an NT scaling H = W'W with eigenvalues eta^2 (w0 +-
// ||w1||)^2 some 1e17 apart (||w1|| = 1e4), beyond what Cholesky of the rounded H resolves; its
// block of the low-rank form is then factored as W' itself. The solve is checked by its backward
// error (an LU reference is no more accurate than that at this conditioning).
TEST_CASE("diagonal_sum backend: the low-rank form with an SOC scaling beyond 1 / eps",
          "[solver][diagonal_sum]") {
  using Method = detail::DiagonalSumBackend::ConeBlockMethod;
  std::mt19937 rng(20261229);
  const ConicProblem p = random_structured_problem(rng, {3, 1, std::vector<Index>(12, 3), 1});
  REQUIRE_FALSE(diagonal_sum_mismatch(p).has_value());
  ConeScaling scaling = random_scaling(p.cones, rng);
  SecondOrderScaling stiff;
  stiff.eta = 0.7;
  stiff.w_bar = Vector(3);
  stiff.w_bar << 0.0, 6e3, -8e3;
  stiff.w_bar(0) = std::sqrt(1.0 + stiff.w_bar.tail(2).squaredNorm());
  scaling.block(4) = stiff;
  const Eigen::MatrixXd H = scaling.dense_block(4, ScalingOperator::H);
  INFO("the stiff block's H: smallest / largest eigenvalue "
       << Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(H).eigenvalues().minCoeff() /
              Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(H).eigenvalues().maxCoeff());
  REQUIRE(Eigen::LLT<Eigen::MatrixXd>(H).info() != Eigen::Success);
  const Eigen::MatrixXd K = dense_k0(p, scaling);
  detail::DiagonalSumBackend backend;
  for (int rhs = 0; rhs < 3; ++rhs) {
    const Vector r = random_vector(K.rows(), rng);
    const KktSolve d = run_backend(backend, p, scaling, no_regularization(), r);
    CHECK(backend.cone_block_method() == Method::low_rank);
    const double backward =
        (K * d.stacked() - r).norm() / (K.norm() * d.stacked().norm() + r.norm());
    CHECK(backward <= 1e-13);
  }
}

// The right sides the engine sends (a sparse rx such as -c, with an off-diagonal entry, a dense
// one, then a multiple of it, which reuses the product H_X R), at NT and HKM scalings, and the
// predictor's solve without dx, against LU solves of the dense K0: each route is checked on its
// own.
TEST_CASE("diagonal_sum backend: engine-shaped right sides equal the dense K0 solve",
          "[solver][diagonal_sum]") {
  std::mt19937 rng(20261217);
  for (const PsdDirection direction : {PsdDirection::nesterov_todd, PsdDirection::hkm})
    for (const RandomCase& c :
         std::vector<RandomCase>{{6, 1, {}, 0}, {9, 2, {3, 3}, 1}, {4, 1, {3, 3, 3, 3, 3, 3}, 2}}) {
      const ConicProblem p = random_structured_problem(rng, c);
      CAPTURE(to_string(direction), c.leading, c.second_order_dims.size());
      const ConeScaling scaling = scaling_for_direction(p.cones, direction, rng);
      const Eigen::MatrixXd K = dense_k0(p, scaling);
      const Eigen::PartialPivLU<Eigen::MatrixXd> lu(K);
      const Index nx = p.num_variables(), ny = p.num_equalities(), nz = p.num_cone_rows();
      detail::DiagonalSumBackend backend;
      backend.analyze(p);
      REQUIRE(backend.factor(scaling, no_regularization()) != FactorStatus::failed);
      auto check_solve = [&](const Vector& rx, const char* what) {
        const Vector ry = random_vector(ny, rng), rz = random_vector(nz, rng);
        Vector r(nx + ny + nz);
        r << rx, ry, rz;
        KktSolve d;
        backend.solve(rx, ry, rz, d.dx, d.dy, d.dz);
        const Vector reference = lu.solve(r);
        CAPTURE(what);
        CHECK((d.stacked() - reference).norm() <= 1e-8 * reference.norm());
      };
      Vector sparse_rx = Vector::Zero(nx);
      sparse_rx(nx - 1) = 1.5;  // the corner X(L, L), where the Q-filter problem's c sits
      sparse_rx(2) = -0.5;
      check_solve(sparse_rx, "sparse rx");
      const Vector dense_rx = random_vector(nx, rng);
      check_solve(dense_rx, "dense rx");
      check_solve(0.37 * dense_rx, "a multiple of the last dense rx");
      check_solve(random_vector(nx, rng), "another dense rx");

      // solve_without_x: (dy, dz) and, for the dx it does not form, c'dx, A dx and the rows of
      // G dx after the PSD block.
      const Vector rx = random_vector(nx, rng), ry = random_vector(ny, rng);
      const Vector rz = random_vector(nz, rng);
      Vector r(nx + ny + nz);
      r << rx, ry, rz;
      const Vector reference = lu.solve(r);
      const Vector dx_reference = reference.head(nx);
      Vector objective = Vector::Zero(nx);
      objective(nx - 1) = 1.0;
      objective(1) = -2.0;
      PrimalProducts products;
      Vector dy, dz;
      REQUIRE(backend.solve_without_x(rx, ry, rz, objective, products, dy, dz));
      const double scale = reference.norm();
      CHECK((dy - reference.segment(nx, ny)).norm() <= 1e-8 * scale);
      CHECK((dz - reference.tail(nz)).norm() <= 1e-8 * scale);
      CHECK(std::abs(products.c_dx - objective.dot(dx_reference)) <= 1e-8 * scale);
      CHECK((products.a_dx - p.A * dx_reference).norm() <= 1e-8 * scale);
      const Index rest = nz - backend.rows_satisfied_by_construction();
      const Vector g_dx = p.G * dx_reference;
      REQUIRE(products.g_dx_rest.size() == rest);
      CHECK((products.g_dx_rest - g_dx.tail(rest)).norm() <= 1e-8 * scale);
      // An objective on every entry: not offered (forming dx is no dearer).
      CHECK_FALSE(backend.solve_without_x(rx, ry, rz, Vector::Ones(nx), products, dy, dz));

      // x_from_exact_rows: the dx of the solve above from its rz and dz, and, as the engine
      // forms its combined direction, the dx of d2 + t d1 from rz2 + t rz1 and dz2 + t dz1,
      // both against the LU solve of K0 for the combined right side.
      REQUIRE(backend.primal_recovery() == PrimalRecovery::from_exact_rows);
      Vector dx;
      REQUIRE(backend.x_from_exact_rows(rz, dz, dx));
      CHECK((dx - dx_reference).norm() <= 1e-8 * scale);
      const Vector rx1 = random_vector(nx, rng), ry1 = random_vector(ny, rng);
      const Vector rz1 = random_vector(nz, rng);
      Vector dy1, dz1;
      REQUIRE(backend.solve_without_x(rx1, ry1, rz1, objective, products, dy1, dz1));
      const double t = -0.83;
      Vector r_combined(nx + ny + nz);
      r_combined << rx + t * rx1, ry + t * ry1, rz + t * rz1;
      const Vector combined_reference = lu.solve(r_combined);
      REQUIRE(backend.x_from_exact_rows(rz + t * rz1, dz + t * dz1, dx));
      CHECK((dx - combined_reference.head(nx)).norm() <= 1e-8 * combined_reference.norm());
      CHECK_FALSE(backend.x_from_exact_rows(rz.head(nx - 1), dz, dx));  // too short
    }
}

TEST_CASE("diagonal_sum backend: structure detection and automatic choice",
          "[solver][diagonal_sum]") {
  std::mt19937 rng(7);
  const ConicProblem structured = random_structured_problem(rng, {5, 1, {3}, 1});
  CHECK(select_backend(structured) == BackendKind::diagonal_sum);

  const ConicProblem p_form = p_form_fir_problem(4, {});
  const auto why = diagonal_sum_mismatch(p_form);
  REQUIRE(why.has_value());
  CHECK_THAT(*why, Catch::Contains("svec(X)"));
  CHECK(select_backend(p_form) != BackendKind::diagonal_sum);
  auto backend = make_diagonal_sum_backend(Options{});
  CHECK_THROWS_WITH(backend->analyze(p_form), Catch::Contains("lacks the structure"));

  // A row with two diagonals, an incomplete diagonal, a cone row inside the leading block.
  ConicProblem two_diagonals = structured;
  two_diagonals.A.coeffRef(0, svec_index(6, 1, 0)) = 1.0;
  CHECK_THAT(*diagonal_sum_mismatch(two_diagonals), Catch::Contains("more than one diagonal"));
  ConicProblem incomplete = structured;
  incomplete.A.coeffRef(1, svec_index(6, 1, 0)) = 0.0;
  incomplete.A.prune(0.0);
  CHECK_THAT(*diagonal_sum_mismatch(incomplete), Catch::Contains("entries of diagonal 1"));
  ConicProblem leading_cone_row = structured;
  leading_cone_row.G.coeffRef(svec_size(6), svec_index(6, 2, 1)) = 1.0;
  CHECK_THAT(*diagonal_sum_mismatch(leading_cone_row), Catch::Contains("not the last row"));
}

TEST_CASE("diagonal_sum backend: ||K||_inf of fixed taps equals a frequency-grid maximum",
          "[solver][diagonal_sum]") {
  std::mt19937 rng(42);
  for (Index taps : {1, 2, 3, 8, 21, 40}) {
    const Vector theta = random_vector(taps, rng);
    const ConicProblem p = reduced_fir_problem(taps, &theta, {});
    const double reference = fir_hinf_by_grid(theta);
    const SolveResult r = solve(p, with_backend(BackendKind::automatic));
    CAPTURE(taps, reference, r.objective_primal);
    CHECK(r.backend == "diagonal_sum");
    REQUIRE(r.status == SolverStatus::optimal);
    CHECK(std::abs(r.objective_primal - reference) <= 1e-7 * reference);
    if (taps <= 8) {
      const SolveResult dense = solve(p, with_backend(BackendKind::dense));
      REQUIRE(dense.status == SolverStatus::optimal);
      CHECK(std::abs(dense.objective_primal - r.objective_primal) <= 1e-7 * reference);
    }
  }
}

TEST_CASE("diagonal_sum backend: reduced form equals the P form with magnitude cones",
          "[solver][diagonal_sum]") {
  // Low-pass FIR: K(1) = 1, |K| <= eps at stop-band frequencies (SOC rows on the border).
  for (Index taps : {6, 12, 20}) {
    std::vector<MagnitudeBound> bounds;
    const int count = taps == 12 ? 40 : 4;  // 40 bounds: 120 cone rows > L + 1
    for (int i = 0; i < count; ++i) bounds.push_back({2.0 + 1.1 * i / count, 0.05});
    const SolveResult reduced = solve(reduced_fir_problem(taps, nullptr, bounds), Options{});
    const SolveResult p_form = solve(p_form_fir_problem(taps, bounds), Options{});
    CAPTURE(taps, reduced.objective_primal, p_form.objective_primal, p_form.backend);
    CHECK(reduced.backend == "diagonal_sum");
    REQUIRE(reduced.status == SolverStatus::optimal);
    REQUIRE(p_form.status == SolverStatus::optimal);
    CHECK(std::abs(reduced.objective_primal - p_form.objective_primal) <=
          1e-7 * std::abs(p_form.objective_primal));
  }
}

TEST_CASE("diagonal_sum backend: contradictory bounds are certified infeasible",
          "[solver][diagonal_sum]") {
  // K(1) = 1 but |K(e^{j0})| <= 0.5.
  const SolveResult r = solve(reduced_fir_problem(8, nullptr, {{0.0, 0.5}}), Options{});
  CHECK(r.backend == "diagonal_sum");
  CHECK(r.status == SolverStatus::primal_infeasible);
}
