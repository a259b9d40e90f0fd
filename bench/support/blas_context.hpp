// The BLAS behind the run, recorded in Google Benchmark's context (and so in its JSON output).
#pragma once

namespace qshape::bench {

// Adds "blas" (the implementation, OpenBLAS's build configuration when it is OpenBLAS) and
// "blas_threads_per_call" (1 unless QSHAPE_BLAS_THREADS says otherwise). Call it after
// benchmark::Initialize.
void add_blas_context();

}  // namespace qshape::bench
