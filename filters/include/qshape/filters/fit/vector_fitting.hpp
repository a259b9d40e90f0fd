#pragma once
// Vector fitting with pole relocation (Gustavsen and Semlyen), z-domain variant: a second
// initial point of the Ceres fit (model_fit.hpp), independent of the Levy/SK start.
//
// With the current poles p_1..p_n (in z) and D_old(q) = prod (1 - p_i q), q = z^-1, pass t solves
// the linear least-squares problem
//   min sum_k | c_k (q_k^m N(q_k) / D_old(q_k) - sigma(q_k) H_k) |^2,
//   sigma(z) = 1 + sum_i r_i / (z - p_i)   (= D_new / D_old, and q/(1 - p q) = 1/(z - p)),
// over the numerator N (degree nb) and the residues r_i (real, or conjugate pairs written with
// real unknowns). The zeros of sigma, the eigenvalues of A - b r^T for a real realisation
// (A, b, r^T) of sigma - 1, are the new poles; poles outside max_pole_radius are reflected
// (p -> 1/conj p) and clipped, so every iterate is stable. The start is n lightly damped poles
// spread log-uniformly in angle over the band (and one real pole for an odd n).
#include <complex>
#include <vector>

#include <Eigen/Core>

#include "qshape/filters/systems/polynomial.hpp"

namespace qshape::filters::fit {

struct VectorFittingResult {
  std::vector<std::complex<double>> poles;  // in z, conjugate pairs adjacent; |p| < max radius
  Polynomial denominator;                   // prod (1 - p_i z^-1), denominator[0] = 1
  int iterations = 0;
  bool converged = false;  // the denominator change fell below the tolerance
};

// w: rad/sample in (0, pi] (size K); h: data; weights: c_k >= 0. Requires 2K >= nb + 1 + na real
// unknowns and max_pole_radius in (0, 1]. Throws std::invalid_argument naming the argument.
VectorFittingResult vector_fitting(const Eigen::VectorXd& w, const Eigen::VectorXcd& h,
                                   const Eigen::VectorXd& weights, int numerator_degree,
                                   int denominator_degree, int delay, int iterations,
                                   double tolerance, double max_pole_radius);

}  // namespace qshape::filters::fit
