#include "solver_test_support.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

namespace qshape::solver::testing {
namespace {

// Unpacks a svec block: lower triangle column by column, off-diagonals scaled by sqrt(2).
Eigen::MatrixXd unpack(const Vector& v, Index offset, Index n) {
  Eigen::MatrixXd M(n, n);
  Index k = offset;
  for (Index j = 0; j < n; ++j)
    for (Index i = j; i < n; ++i) {
      const double value = i == j ? v(k) : v(k) / std::sqrt(2.0);
      M(i, j) = value;
      M(j, i) = value;
      ++k;
    }
  return M;
}

Vector pack(const Eigen::MatrixXd& M) {
  const Index n = M.rows();
  Vector v(n * (n + 1) / 2);
  Index k = 0;
  for (Index j = 0; j < n; ++j)
    for (Index i = j; i < n; ++i) v(k++) = i == j ? M(i, j) : std::sqrt(2.0) * M(i, j);
  return v;
}

double inf_norm(const Vector& v) {
  return v.size() > 0 ? v.lpNorm<Eigen::Infinity>() : 0.0;
}

}  // namespace

Vector random_vector(Index n, std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Vector v(n);
  for (Index i = 0; i < n; ++i) v(i) = normal(rng);
  return v;
}

Eigen::MatrixXd random_orthogonal(Index n, std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd g(n, n);
  for (Index j = 0; j < n; ++j)
    for (Index i = 0; i < n; ++i) g(i, j) = normal(rng);
  return Eigen::HouseholderQR<Eigen::MatrixXd>(g).householderQ();
}

Eigen::MatrixXd random_spectrum(Index n, double lo, double hi, std::mt19937& rng) {
  std::uniform_real_distribution<double> uniform(lo, hi);
  Eigen::VectorXd d(n);
  for (Index i = 0; i < n; ++i) d(i) = uniform(rng);
  const Eigen::MatrixXd q = random_orthogonal(n, rng);
  return q * d.asDiagonal() * q.transpose();
}

Vector random_interior(const ConeSpec& cone, std::mt19937& rng) {
  std::uniform_real_distribution<double> uniform(0.2, 2.0);
  switch (cone.kind) {
    case ConeKind::nonnegative: {
      Vector v(cone.dim);
      for (Index i = 0; i < cone.dim; ++i) v(i) = uniform(rng);
      return v;
    }
    case ConeKind::second_order: {
      Vector v = random_vector(cone.dim, rng);
      v(0) = v.tail(cone.dim - 1).norm() + uniform(rng);
      return v;
    }
    case ConeKind::psd: {
      const Eigen::MatrixXd B = Eigen::MatrixXd::NullaryExpr(
          cone.dim, cone.dim, [&]() { return std::normal_distribution<double>()(rng); });
      return svec(B * B.transpose() + 0.1 * Eigen::MatrixXd::Identity(cone.dim, cone.dim));
    }
  }
  return Vector();
}

Vector random_interior(const std::vector<ConeSpec>& cones, std::mt19937& rng) {
  Vector v(cone_offsets(cones).back());
  Index offset = 0;
  for (const ConeSpec& cone : cones) {
    v.segment(offset, cone.size()) = random_interior(cone, rng);
    offset += cone.size();
  }
  return v;
}

SparseMatrix sparse(const Eigen::MatrixXd& dense) {
  return dense.sparseView();
}

double independent_margin(const std::vector<ConeSpec>& cones, const Vector& v) {
  double margin = std::numeric_limits<double>::infinity();
  Index offset = 0;
  for (const ConeSpec& cone : cones) {
    switch (cone.kind) {
      case ConeKind::nonnegative:
        margin = std::min(margin, v.segment(offset, cone.dim).minCoeff());
        offset += cone.dim;
        break;
      case ConeKind::second_order:
        margin = std::min(margin, v(offset) - v.segment(offset + 1, cone.dim - 1).norm());
        offset += cone.dim;
        break;
      case ConeKind::psd: {
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(unpack(v, offset, cone.dim));
        margin = std::min(margin, eig.eigenvalues().minCoeff());
        offset += cone.dim * (cone.dim + 1) / 2;
        break;
      }
    }
  }
  return margin;
}

Verification verify_solution(const ConicProblem& P, const SolveResult& r) {
  Verification v;
  const Vector ra = P.A * r.x - P.b;
  const Vector rg = P.G * r.x + r.s - P.h;
  v.primal_residual = std::max(inf_norm(ra), inf_norm(rg));
  v.dual_residual = inf_norm(P.A.transpose() * r.y + P.G.transpose() * r.z + P.c);
  v.s_margin = independent_margin(P.cones, r.s);
  v.x_margin = independent_margin(P.cones, P.h - P.G * r.x);
  v.z_margin = independent_margin(P.cones, r.z);
  v.gap = P.c.dot(r.x) + P.b.dot(r.y) + P.h.dot(r.z);
  v.complementarity = r.s.dot(r.z);
  return v;
}

CertificateCheck check_primal_infeasibility(const ConicProblem& P, const SolveResult& r) {
  CertificateCheck c;
  c.residual = inf_norm(P.A.transpose() * r.y + P.G.transpose() * r.z);
  c.margin = independent_margin(P.cones, r.z);
  c.normalisation = P.b.dot(r.y) + P.h.dot(r.z);
  return c;
}

CertificateCheck check_dual_infeasibility(const ConicProblem& P, const SolveResult& r) {
  CertificateCheck c;
  const Vector minus_Gx = -(P.G * r.x);
  c.residual = inf_norm(P.A * r.x);
  c.margin = independent_margin(P.cones, minus_Gx);
  c.normalisation = P.c.dot(r.x);
  return c;
}

GeneratedProblem planted_cone_pair(const std::vector<ConeSpec>& cones, std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  auto random_vector = [&](Index size) {
    Vector v(size);
    for (Index i = 0; i < size; ++i) v(i) = normal(rng);
    return v;
  };
  Index m = 0;
  for (const ConeSpec& cone : cones) m += cone.size();
  GeneratedProblem g;
  g.s = Vector::Zero(m);
  g.z = Vector::Zero(m);
  Index offset = 0;
  for (const ConeSpec& cone : cones) {
    switch (cone.kind) {
      case ConeKind::nonnegative:
        for (Index i = 0; i < cone.dim; ++i) {
          const double value = 0.5 + uniform(rng);
          if (uniform(rng) < 0.5)
            g.s(offset + i) = value;
          else
            g.z(offset + i) = value;
        }
        break;
      case ConeKind::second_order: {
        if (cone.dim == 1) {
          g.s(offset) = 1.0 + uniform(rng);
          break;
        }
        Vector u = random_vector(cone.dim - 1);
        u /= u.norm();
        const double a = 0.5 + uniform(rng), b = 0.5 + uniform(rng);
        g.s(offset) = a;
        g.s.segment(offset + 1, cone.dim - 1) = a * u;
        g.z(offset) = b;
        g.z.segment(offset + 1, cone.dim - 1) = -b * u;
        break;
      }
      case ConeKind::psd: {
        const Index k = cone.dim;
        Eigen::HouseholderQR<Eigen::MatrixXd> qr(
            Eigen::MatrixXd::NullaryExpr(k, k, [&]() { return normal(rng); }));
        const Eigen::MatrixXd Q = qr.householderQ();
        const Index rank_s = std::max<Index>(1, k / 2);
        Vector ds = Vector::Zero(k), dz = Vector::Zero(k);
        for (Index i = 0; i < k; ++i) (i < rank_s ? ds : dz)(i) = 0.5 + uniform(rng);
        g.s.segment(offset, cone.size()) = pack(Q * ds.asDiagonal() * Q.transpose());
        g.z.segment(offset, cone.size()) = pack(Q * dz.asDiagonal() * Q.transpose());
        break;
      }
    }
    offset += cone.size();
  }
  g.problem.cones = cones;
  return g;
}

void plant_optimum(GeneratedProblem& g, const SparseMatrix& A, const SparseMatrix& G,
                   std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  g.x = Vector::NullaryExpr(A.cols(), [&]() { return normal(rng); });
  g.y = Vector::NullaryExpr(A.rows(), [&]() { return normal(rng); });
  ConicProblem& P = g.problem;
  P.A = A;
  P.G = G;
  P.b = A * g.x;
  P.h = g.s + G * g.x;
  P.c = -(A.transpose() * g.y) - G.transpose() * g.z;
  P.name = "generated";
  g.optimal_value = P.c.dot(g.x);
}

GeneratedProblem generate_problem(const std::vector<ConeSpec>& cones, Index n, Index p,
                                  std::mt19937& rng, double density) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  GeneratedProblem g = planted_cone_pair(cones, rng);
  const Index m = g.s.size();
  auto random_sparse = [&](Index rows, Index cols) {
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(rows, cols);
    for (Index i = 0; i < rows; ++i)
      for (Index j = 0; j < cols; ++j)
        if (uniform(rng) < density) M(i, j) = normal(rng);
    // Every row and column gets an entry so that no constraint or variable is void.
    for (Index i = 0; i < rows; ++i) M(i, i % cols) += 1.0 + uniform(rng);
    for (Index j = 0; j < cols && rows > 0; ++j) M(j % rows, j) += 1.0 + uniform(rng);
    return M;
  };
  const Eigen::MatrixXd A = random_sparse(p, n);
  const Eigen::MatrixXd G = random_sparse(m, n);
  plant_optimum(g, sparse(A), sparse(G), rng);
  return g;
}

}  // namespace qshape::solver::testing
