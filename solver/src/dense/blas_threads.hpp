// The engine's default for the BLAS's own threads: one per call, QSHAPE_BLAS_THREADS overriding.
// A threaded OpenBLAS splits its work by the number of cores, so the rounding (and on hard
// problems the iteration path) would depend on the machine; sweeps parallelise over points.
#pragma once

namespace qshape::solver::detail {

// Applied once per process: at load time of the library and again (a no-op then) by solve(),
// which keeps the setting when the library is linked statically without this file's
// initialiser. set_blas_threads() afterwards overrides it.
void apply_default_blas_threads();

}  // namespace qshape::solver::detail
