#pragma once
// The conic interior-point engine.
//
//     minimise c'x  subject to  A x = b,  s = h - G x,  s in K
//
// solved by a homogeneous self-dual embedding with Nesterov-Todd scaling and a Mehrotra
// predictor-corrector (in the style of CVXOPT conelp, ECOS and Clarabel). Stopping tests, on the
// UNSCALED problem at (x, y, z, s) = iterate / tau:
//   primal residual  max(||A x - b|| / max(1, ||b||), ||G x + s - h|| / max(1, ||h||))
//   dual residual    ||A'y + G'z + c|| / max(1, ||c||)
//   gap              |pobj - dobj| <= gap_abs  or  <= gap_rel * max(1, min(|pobj|, |dobj|))
//   primal infeasible  b'y + h'z < 0 and ||A'y + G'z|| / max(1, ||c||) <= tol * -(b'y + h'z)
//   dual infeasible    c'x < 0 and max(||A x|| / max(1, ||b||), ||G x + s|| / max(1, ||h||))
//                      <= tol * -c'x
// A point that meets the full tolerances is accepted only when the cone violation of x itself,
// -lambda_min(h - G x) / max(1, ||h||), is within the feasibility tolerance too.
// The returned point is polished: x and (y, z) are projected onto A x = b, h - G x = s and
// A'y + G'z + c = 0 in the metric of the last NT scaling
// (solver/src/engine/feasibility_polish.hpp), each projection kept when it stays in the cone and
// does not fail a stopping test the point met. With BackendKind::automatic, a backend whose refined
// KKT solves lose accuracy (relative residual > 1e-7, typical of the reduced Schur complement near
// the end) hands a KKT system of order <= 1000 to the dense backend; SolveResult::message says so.
#include "qshape/solver/problem.hpp"
#include "qshape/solver/settings.hpp"
#include "qshape/solver/solution.hpp"

namespace qshape::solver {

// Validates the problem and the options (std::invalid_argument naming the field) before
// anything is allocated, then solves. Infeasibility, limits and numerical trouble are statuses,
// never exceptions. Thread safe: nothing is shared between calls.
SolveResult solve(const ConicProblem& problem, const Options& options = {});

}  // namespace qshape::solver
