#include "support/blas_context.hpp"

#include <string>

#include <benchmark/benchmark.h>

#include "qshape/solver/dense_kernels.hpp"

namespace qshape::bench {

void add_blas_context() {
  qshape::solver::set_blas_threads_from_environment();
  const qshape::solver::BlasInfo blas = qshape::solver::blas_info();
  benchmark::AddCustomContext("blas", blas.name);
  benchmark::AddCustomContext("blas_threads_per_call", std::to_string(blas.threads_per_call));
}

}  // namespace qshape::bench
