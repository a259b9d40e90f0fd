#pragma once
// A 3-dimensional second-order cone as a 2x2 LMI, for the SDPA forms of the Q-filter problems
// (SDPA files hold PSD blocks only):  t >= ||(u1, u2)||  iff  [t + u1, u2; u2, t - u1] >= 0
// (trace 2t >= 0 and determinant t^2 - u1^2 - u2^2 >= 0).
#include <string>

#include "qshape/solver/builder.hpp"

namespace qshape::filters::detail {

// Adds [t + u1, u2; u2, t - u1] >= 0 for affine expressions of `builder`'s variables.
solver::ConstraintId add_soc3_as_lmi(const solver::LinearExpression& t,
                                     const solver::LinearExpression& u1,
                                     const solver::LinearExpression& u2, const std::string& name,
                                     solver::ProblemBuilder& builder);

}  // namespace qshape::filters::detail
