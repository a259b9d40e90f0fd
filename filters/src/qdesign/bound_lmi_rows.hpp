#pragma once
// The LMIs of a spec's frequency bounds (the band kinds' Gram matrices), as both conic
// formulations add them (internal). Each formulation hands over its taps as affine expressions
// in its own variables (qfilter_problem.cpp: the free taps, the fixed ones constant;
// qfilter_reduced_problem.cpp: theta = M b in the border of X).
#include <vector>

#include "qshape/filters/qdesign/qfilter_spec.hpp"
#include "qshape/solver/builder.hpp"

namespace qshape::filters::detail {

// For every bounds[i] with LMIs: a vector block "bounds[i].gram" of its auxiliary variables and
// its LMIs, named "bounds[i]." + suffix. `theta` holds nk + 1 expressions.
void add_bound_lmis(const QFilterSpec& spec, const std::vector<solver::LinearExpression>& theta,
                    solver::ProblemBuilder& builder);

}  // namespace qshape::filters::detail
