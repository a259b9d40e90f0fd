#pragma once
// Helpers of the solver tests: problem builders, an independent verifier of solutions and
// certificates (its own residuals and cone checks by eigenvalues, no engine code), and an
// SCS-style generator of random problems with a known optimal primal-dual pair.
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "qshape/solver/problem.hpp"
#include "qshape/solver/solution.hpp"

namespace qshape::solver::testing {

SparseMatrix sparse(const Eigen::MatrixXd& dense);

// The factor from svec entry (i, j) to the matrix entry X_ij: 1 on the diagonal, 1/sqrt(2) off it.
inline double svec_factor(Index i, Index j) {
  return i == j ? 1.0 : 1.0 / std::numbers::sqrt2;
}

// n independent standard normal entries.
Vector random_vector(Index n, std::mt19937& rng);

// A random orthogonal n x n matrix (Householder QR of a Gaussian one).
Eigen::MatrixXd random_orthogonal(Index n, std::mt19937& rng);
// Q diag(d) Q' with Q random_orthogonal and d uniform in [lo, hi].
Eigen::MatrixXd random_spectrum(Index n, double lo, double hi, std::mt19937& rng);

// A random point strictly inside one cone, or inside their product (stacked).
Vector random_interior(const ConeSpec& cone, std::mt19937& rng);
Vector random_interior(const std::vector<ConeSpec>& cones, std::mt19937& rng);

// Smallest eigenvalue of v over the cones, computed here independently of the engine:
// min v_i, t - ||u|| (the smaller spectral value t -+ ||u||), lambda_min of the unpacked matrix.
double independent_margin(const std::vector<ConeSpec>& cones, const Vector& v);

struct Verification {
  double primal_residual = 0.0;  // ||(Ax - b, Gx + s - h)||_inf
  double dual_residual = 0.0;    // ||A'y + G'z + c||_inf
  double slack_mismatch = 0.0;   // (only for certificates) unused otherwise
  double s_margin = 0.0;         // independent_margin(s)
  double x_margin = 0.0;         // independent_margin(h - G x): the slack of x itself
  double z_margin = 0.0;         // independent_margin(z)
  double gap = 0.0;              // c'x + b'y + h'z (duality gap, no offset)
  double complementarity = 0.0;  // s'z
};
Verification verify_solution(const ConicProblem& problem, const SolveResult& result);

struct CertificateCheck {
  double residual = 0.0;       // ||A'y + G'z||_inf (primal) or ||(Ax, Gx + s)||_inf (dual)
  double margin = 0.0;         // independent_margin of z (primal) or of -G x (dual)
  double normalisation = 0.0;  // b'y + h'z (primal) or c'x (dual); should be -1
};
CertificateCheck check_primal_infeasibility(const ConicProblem& problem, const SolveResult& r);
CertificateCheck check_dual_infeasibility(const ConicProblem& problem, const SolveResult& r);

// Random problem (SCS's construction): s, z in K with s'z = 0 (complementary supports for the
// orthant, opposite boundary rays for the SOC, complementary eigenspaces for PSD), random x, y,
// sparse A (p x n) and G (m x n), then b = A x, h = s + G x, c = -A'y - G'z; the optimal value
// is c'x = -b'y - h'z.
// A cone mix for generated problems: its cones, n variables and p equality rows.
struct ConeMix {
  const char* name;
  std::vector<ConeSpec> cones;
  Index n, p;
};

struct GeneratedProblem {
  ConicProblem problem;
  Vector x, y, z, s;
  double optimal_value = 0.0;
};
GeneratedProblem generate_problem(const std::vector<ConeSpec>& cones, Index n, Index p,
                                  std::mt19937& rng, double density = 0.5);

// The two halves of generate_problem, for problems of a given structure: the complementary pair
// (s, z) in the cones (problem.cones set, nothing else), then, with the caller's A and G, random
// x and y and b = A x, h = s + G x, c = -A'y - G'z (optimal_value = c'x).
GeneratedProblem planted_cone_pair(const std::vector<ConeSpec>& cones, std::mt19937& rng);
void plant_optimum(GeneratedProblem& g, const SparseMatrix& A, const SparseMatrix& G,
                   std::mt19937& rng);

}  // namespace qshape::solver::testing
