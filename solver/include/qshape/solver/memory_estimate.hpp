#pragma once
// The memory a solve needs, estimated from the problem's sizes before anything large is
// allocated, so that a problem that cannot fit is refused with a message (std::invalid_argument,
// exit code 2 on the command line) instead of ending in std::bad_alloc or in the kernel's OOM
// killer (Linux overcommits: a 20 GB matrix is "allocated" and the process dies when its pages
// are touched).
//
// The estimates count the large arrays only, in bytes (8 per double, 4 per int index):
//   engine (every backend): two copies of A and G (the caller's or an owned one, and the
//       equilibrated one), about 40 vectors of length n + p + m, and per PSD block of order d about
//       12 d^2 doubles of scaling (W, its inverse, eigenvectors, workspaces);
//   dense:      the KKT matrix of order N = n + p + m, its regularised copy and factor (4 N^2
//               doubles) and G as a dense m x n matrix;
//   sparse_ldl: the KKT pattern, where every PSD or second-order block is a dense square of its
//               svec size s (s^2 entries): about 38 bytes per entry (pattern, three value arrays,
//               block positions, and half of it again in the factor L);
//   schur:      the Schur matrix M of order n, its shifted copy and factor (3 n^2 doubles), the
//               dense A (p x n, twice), S (p x p, twice) and per PSD block about 12 d^2 doubles;
//   diagonal_sum: about 24 d^2 doubles for its FFT buffers and the dense system (the Q-filter
//               layer has its own, finer estimate, qshape/filters/qdesign/qfilter_memory.hpp);
//   custom:     not estimated (0).
// A sparse factor's fill-in beyond the KKT pattern is not counted (the ordering is not known
// yet): a refused problem cannot fit, an accepted one may still need more.
#include <string>

#include "qshape/solver/problem.hpp"
#include "qshape/solver/settings.hpp"

namespace qshape::solver {

struct MemoryEstimate {
  double engine_bytes = 0.0;   // problem copies, iterates and cone scalings
  double backend_bytes = 0.0;  // the KKT backend's matrices and factors
  double total_bytes() const { return engine_bytes + backend_bytes; }
};

// The estimate of a solve of `problem` on a backend of this kind (not automatic: resolve it
// with select_backend() first; automatic is treated as sparse_ldl).
MemoryEstimate estimate_solve_memory(const ConicProblem& problem, BackendKind kind);

// The smaller of the machine's physical memory and the cgroup v2 limit of this process's group
// (/sys/fs/cgroup/memory.max), whichever is known; 0 when neither is. Read once per process.
double machine_memory_bytes();

// The limit solve() enforces: options.memory_limit_bytes, or machine_memory_bytes() when that is
// 0 (0 again when the machine's memory is unknown: no check).
double memory_limit_bytes(const Options& options);

// "512 MiB", "3.4 GiB", "1.2 TiB".
std::string format_bytes(double bytes);

// Throws std::invalid_argument starting "problem: " (the estimate, the backend and the limit)
// when the estimate of `kind` exceeds memory_limit_bytes(options). solve() and the Solver object
// call it before building the backend.
void check_solve_memory(const ConicProblem& problem, BackendKind kind, const Options& options);

}  // namespace qshape::solver
