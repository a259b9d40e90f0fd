#pragma once
// Umbrella header of qshape::solver, the conic interior-point engine: problem data, options,
// solve(), results, the SDPA/CBF readers and writers, and the extension points (KKT backends).
#include "qshape/solver/allocator.hpp"
#include "qshape/solver/cone_algebra.hpp"
#include "qshape/solver/cone_scaling.hpp"
#include "qshape/solver/dense_kernels.hpp"
#include "qshape/solver/diagonal_sum_structure.hpp"
#include "qshape/solver/dimacs.hpp"
#include "qshape/solver/io/cbf_format.hpp"
#include "qshape/solver/io/problem_file.hpp"
#include "qshape/solver/io/sdpa_format.hpp"
#include "qshape/solver/kkt_backend.hpp"
#include "qshape/solver/problem.hpp"
#include "qshape/solver/settings.hpp"
#include "qshape/solver/solution.hpp"
#include "qshape/solver/solve.hpp"
#include "qshape/solver/status.hpp"
