// The start of every qshape benchmark binary after its own options are parsed (CLI11 with
// allow_extras): Google Benchmark gets the remaining arguments, and the allocator and BLAS
// contexts are set up and recorded.
#pragma once

#include <string>
#include <vector>

namespace qshape::bench {

// Calls benchmark::Initialize with argv0 followed by `remaining` (which must outlive the run),
// then tune_allocator_and_add_context() and add_blas_context(). Returns false, after Google
// Benchmark has printed them, when arguments are left that neither parser knows: exit with 2.
bool start_benchmarks(char* argv0, std::vector<std::string>& remaining);

}  // namespace qshape::bench
