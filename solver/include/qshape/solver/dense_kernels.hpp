// The BLAS and LAPACK behind the engine's dense kernels. qshape compiles Eigen with
// EIGEN_USE_BLAS (matrix products, triangular solves) and calls LAPACK's symmetric eigensolvers
// for the PSD cone, so their implementation sets both the speed and the thread safety of
// concurrent solves. Debian picks it through alternatives (libblas.so.3, liblapack.so.3).
#pragma once

#include <string>

namespace qshape::solver {

struct BlasInfo {
  // OpenBLAS's build configuration ("OpenBLAS 0.3.21 DYNAMIC_ARCH ... Haswell"), or
  // "BLAS (not OpenBLAS)".
  std::string name;
  // Threads one BLAS call may use (OpenBLAS's setting; 1 for other implementations).
  int threads_per_call = 1;
  // False for a serial OpenBLAS (Debian's libopenblas0-serial is built without USE_LOCKING:
  // concurrent calls from two threads share its buffers and return wrong products). The
  // pthread and OpenMP builds lock; the reference BLAS keeps no state.
  bool concurrent_calls_safe = true;
};

// What the process's BLAS is, read through OpenBLAS's own query functions when it is OpenBLAS.
BlasInfo blas_info();

// Sets the threads per BLAS call (OpenBLAS only); false when the BLAS has no such setting. It is
// process-wide, as the BLAS's own setting is, so the library never calls it by itself: loading
// or calling qshape leaves the BLAS as the program configured it. Programs that want
// machine-independent results call it with 1 (as `qshape`, the benchmarks and the tests do):
// with a threaded OpenBLAS the rounding, and on hard problems the iteration path, depend on the
// number of threads; sweeps parallelise over points instead. More threads can pay off for one
// large solve (n_k in the thousands).
bool set_blas_threads(int threads);

// set_blas_threads(QSHAPE_BLAS_THREADS), 1 when the variable is unset; a malformed value is
// reported on stderr and 1 used. Returns the count set, 0 when the BLAS has no such setting.
int set_blas_threads_from_environment();

}  // namespace qshape::solver
