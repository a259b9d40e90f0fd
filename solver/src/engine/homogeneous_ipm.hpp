#pragma once
// The homogeneous self-dual interior-point method (internal); solve() is a thin wrapper.
#include <chrono>

#include "engine/prepared_problem.hpp"
#include "qshape/solver/settings.hpp"
#include "qshape/solver/solution.hpp"

namespace qshape::solver::detail {

// One solve of the prepared problem (prepared_problem.hpp). The prepared backend starts with
// factor(); a switch to the dense backend (BackendKind::automatic) lasts for this solve only.
SolveResult run_homogeneous_ipm(PreparedProblem& prepared, const Options& options,
                                std::chrono::steady_clock::time_point start);

}  // namespace qshape::solver::detail
