#pragma once
// Helpers of the KKT backend tests: random NT-like scalings, the dense K0 of kkt_backend.hpp built
// from the scaling's own dense blocks (the reference every backend's solve is checked against),
// and one factor-and-solve call.
#include <random>

#include "qshape/solver/cone_scaling.hpp"
#include "qshape/solver/kkt_backend.hpp"
#include "qshape/solver/problem.hpp"
#include "solver_test_support.hpp"

namespace qshape::solver::testing {

// An NT-like scaling with random, moderately conditioned blocks in the engine's convention.
ConeScaling random_scaling(const std::vector<ConeSpec>& cones, std::mt19937& rng);

// The scaling the engine would hand a backend at a random interior pair: random_scaling's NT-like
// blocks, or the HKM scaling of the PSD blocks (H = sym(S . Z^{-1})).
ConeScaling scaling_for_direction(const std::vector<ConeSpec>& cones, PsdDirection direction,
                                  std::mt19937& rng);

// K0 of kkt_backend.hpp with H from the scaling's dense blocks.
Eigen::MatrixXd dense_k0(const ConicProblem& problem, const ConeScaling& scaling);

// No static or dynamic regularisation: the backend must solve K0 itself.
Regularization no_regularization();

struct KktSolve {
  Vector dx, dy, dz;
  Vector stacked() const;
};

// analyze, factor (REQUIREd not to fail) and one solve of the stacked right side r.
KktSolve run_backend(KktBackend& backend, const ConicProblem& problem, const ConeScaling& scaling,
                     const Regularization& reg, const Vector& r);

}  // namespace qshape::solver::testing
