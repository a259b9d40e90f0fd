#pragma once
// System norms of stable discrete-time models.
#include <Eigen/Core>

#include "qshape/filters/systems/state_space.hpp"
#include "qshape/filters/systems/transfer_function.hpp"

namespace qshape::filters {

struct HinfOptions {
  double relative_tolerance =
      1e-10;                      // certified: lower <= ||G||_inf <= upper, upper <= lower (1+tol)
  int max_iterations = 200;       // of the level-set iteration
  double stability_margin = 0.0;  // require spectral radius < 1 - margin
  void validate() const;          // throws std::invalid_argument naming the field
};

enum class NormStatus { converged, iteration_limit };

struct HinfResult {
  double value = 0.0;           // lower bound attained at peak_frequency (the reported norm)
  double upper_bound = 0.0;     // certified upper bound (infinity when status == iteration_limit)
  double peak_frequency = 0.0;  // rad/sample, in [0, pi]
  double peak_frequency_hz = 0.0;
  int iterations = 0;
  NormStatus status = NormStatus::converged;
};

// Largest singular value of G(e^{jw}) over w in [0, pi]. Level-set method of Boyd-Balakrishnan /
// Bruinsma-Steinbuch for discrete time: for a level gamma the unit-circle eigenvalues of the
// symplectic pencil give exactly the frequencies where sigma_max(G) = gamma, so the iteration
// certifies that no peak above the reported upper bound is missed. Throws std::invalid_argument
// ("sys": "unstable") for an unstable model.
HinfResult hinf_norm(const StateSpace& sys, const HinfOptions& options = {});
// The same iteration for SISO H = N/D, with the crossings as the real roots in x = cos w of the
// Chebyshev series |N|^2 - gamma^2 |D|^2 (an n x n colleague-matrix eigenproblem instead of the
// 2n x 2n QZ; ~20x faster for n ~ 32) and |H| evaluated directly from N and D. Falls back to the
// state-space route if that eigenproblem fails to converge.
HinfResult hinf_norm(const TransferFunction& h, const HinfOptions& options = {});

// sqrt(trace(C P C^T + D D^T)) with the discrete Lyapunov solution P = A P A^T + B B^T (solved by
// a Schur-based Bartels-Stewart method). Throws std::invalid_argument ("sys") when unstable.
// The H2 norm in per-sample units: ||G||_2^2 = (1/2pi) int_{-pi}^{pi} trace(G^* G) dw = sum_k
// ||g_k||_F^2 over the impulse response g_k (independent of the sample time).
double h2_norm(const StateSpace& sys);
double h2_norm(const TransferFunction& h);

// P solving P = A P A^T + Q (Stein equation) for A with spectral radius < 1: complex Schur form of
// A, then one triangular solve per column (O(n^3)). Throws std::invalid_argument naming "A" (not
// square, or an eigenvalue pair with lambda_i conj(lambda_j) = 1) or "Q" (shape).
Eigen::MatrixXd discrete_lyapunov(const Eigen::MatrixXd& a, const Eigen::MatrixXd& q);

}  // namespace qshape::filters
