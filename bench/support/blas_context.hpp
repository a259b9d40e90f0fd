// The BLAS behind the run, set up as the qshape command line sets it up and recorded in Google
// Benchmark's context (and so in its JSON output).
#pragma once

namespace qshape::bench {

// Sets the BLAS threads per call (solver::set_blas_threads_from_environment: 1 unless
// QSHAPE_BLAS_THREADS says otherwise), then adds "blas" (the implementation, OpenBLAS's build
// configuration when it is OpenBLAS) and "blas_threads_per_call". Call it after
// benchmark::Initialize and before the first benchmark.
void add_blas_context();

}  // namespace qshape::bench
