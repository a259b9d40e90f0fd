#pragma once
// Extended-precision constants of the svec packing (problem.hpp) for the file readers; the index
// arithmetic is svec_index() of problem.hpp.
#include "qshape/solver/problem.hpp"

namespace qshape::solver::io::detail {

// sqrt(2) to long double precision: readers scale off-diagonal entries in extended precision so
// that the SDPA writer can invert the scaling exactly.
inline constexpr long double sqrt2_long = 1.41421356237309504880168872420969808L;

}  // namespace qshape::solver::io::detail
