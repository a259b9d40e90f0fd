#pragma once
// The memory an optimal Q-filter design needs, estimated from the spec before anything is built,
// so that an n_k too large for the machine is an error naming n_k, not std::bad_alloc halfway
// through or the kernel's OOM killer ending the process (Linux overcommits: a 20 GB matrix is
// "allocated" and the process dies when its pages are touched).
//
// Estimates (bytes, doubles of 8 bytes; n = L + 1 the order of the reduced form's PSD block, L the
// FIR length of qfilter_reduced_problem.hpp, p the number of magnitude constraints):
//   reduced form, diagonal-sum backend (solver.backend automatic or diagonal_sum):
//       8 (64 n^2 + 36 p n + 9 min(p, n)^2): the Gram matrix (2L+1)^2, the FFT buffers about
//       6 L^2 and some 30 dense matrices of order n in the engine; measured peak 54 n^2 doubles
//       at n_k 512. The magnitude bounds' 3p cone rows cost O(p n) in the low-rank elimination
//       (measured 25-32 p n doubles at n_k 32-128 with p = 1024 and 2048) and (3p)^2 in the
//       direct one, which the backend takes only while 3p is below about 1.2 n
//       (DiagonalSumBackend::choose_cone_block_method);
//   with band bounds on the same backend (several diagonal-sum blocks): 8 ((76 or 64) sum_b n_b^2
//       + 3 r^2), each band adding blocks of orders L + 5 and L + 2 and r the rows of the dense
//       Schur system, n + 3 p + (2 L + 9) per band;
//   any other route (the P form, or the reduced form on a generic backend):
//       8 (5 v^2 + 64 n^2) with v the number of variables (P form: L (L - 1) / 2 + L + 1; reduced:
//       n (n + 1) / 2; plus (L + 3)^2 for each band bound's Gram matrices): the dense Schur
//       complement or KKT matrix of order v and its factor;
//       the peak RSS growth of qshape qfilter --backend generic is about 4.2 v^2 doubles at n_k 24
//       and 40 (tests/design/qfilter_memory_test.cpp).
#include <cstddef>

#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "qshape/filters/qdesign/qfilter_spec.hpp"

namespace qshape::filters {

// Estimated peak bytes of design_optimal_qfilter(spec, options). Calls spec.validate().
double estimated_design_bytes(const QFilterSpec& spec, const QFilterSolveOptions& options);

// The limit design_optimal_qfilter enforces: options.memory_limit_bytes, or when that is 0 the
// smaller of the machine's physical memory and the cgroup v2 limit in /sys/fs/cgroup/memory.max
// (a container's own group), when there is one; read once per process.
double design_memory_limit_bytes(const QFilterSolveOptions& options);

// Throws std::invalid_argument starting "QFilterSpec.fir_order: " (with n_k, the estimate and the
// limit) when estimated_design_bytes exceeds design_memory_limit_bytes.
void check_design_memory(const QFilterSpec& spec, const QFilterSolveOptions& options);

}  // namespace qshape::filters
