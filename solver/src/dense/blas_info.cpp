#include <dlfcn.h>

#include <charconv>
#include <cstdlib>
#include <cstring>
#include <iostream>

#include "qshape/solver/dense_kernels.hpp"

namespace qshape::solver {
namespace {

// OpenBLAS's extensions, looked up at run time: the BLAS is whatever libblas.so.3 is.
template <class Function>
Function* openblas_function(const char* name) {
  return reinterpret_cast<Function*>(dlsym(RTLD_DEFAULT, name));
}

// QSHAPE_BLAS_THREADS as a positive count, 1 when unset; a malformed value is reported and 1 used.
int threads_from_environment() {
  const char* text = std::getenv("QSHAPE_BLAS_THREADS");
  if (text == nullptr) return 1;
  int threads = 0;
  const char* end = text + std::strlen(text);
  const auto [last, error] = std::from_chars(text, end, threads);
  if (error != std::errc() || last != end || threads < 1) {
    std::cerr << "qshape: QSHAPE_BLAS_THREADS='" << text
              << "' is not a positive integer; using 1 BLAS thread per call\n";
    return 1;
  }
  return threads;
}

}  // namespace

BlasInfo blas_info() {
  BlasInfo info;
  const auto get_config = openblas_function<char*()>("openblas_get_config");
  const auto get_parallel = openblas_function<int()>("openblas_get_parallel");
  const auto get_threads = openblas_function<int()>("openblas_get_num_threads");
  if (get_config == nullptr || get_parallel == nullptr) {
    info.name = "BLAS (not OpenBLAS)";
    return info;
  }
  info.name = get_config();  // "OpenBLAS 0.3.21 DYNAMIC_ARCH ... Haswell MAX_THREADS=64"
  info.threads_per_call = get_threads != nullptr ? get_threads() : 1;
  info.concurrent_calls_safe = get_parallel() != 0;  // 0: built with USE_THREAD=0
  return info;
}

bool set_blas_threads(int threads) {
  const auto set_threads = openblas_function<void(int)>("openblas_set_num_threads");
  if (set_threads == nullptr || threads < 1) return false;
  set_threads(threads);
  return true;
}

int set_blas_threads_from_environment() {
  const int threads = threads_from_environment();
  return set_blas_threads(threads) ? threads : 0;
}

}  // namespace qshape::solver
