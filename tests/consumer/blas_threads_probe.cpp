// Prints OpenBLAS's threads per call as a program sees it on entering main(), or "not-openblas".
// Built twice (tests/consumer/CMakeLists.txt): linked with qshape::solver, which it references but
// never calls, and without it. Both must print the same: loading qshape changes nothing.
#include <dlfcn.h>

#include <cstdio>

#ifdef QSHAPE_PROBE_LINKS_SOLVER
#include "qshape/solver/problem.hpp"
// Referenced so that the linker keeps libqshape_solver (and with it the BLAS) as a dependency;
// never called.
void (*volatile keep_solver_linked)(const qshape::solver::ConicProblem&) =
    &qshape::solver::validate;
#else
// Referenced so that the linker keeps the BLAS itself as a dependency; never called.
extern "C" int dgemm_(...);
int (*volatile keep_blas_linked)(...) = &dgemm_;
#endif

int main() {
  const auto get_threads =
      reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  if (get_threads == nullptr) {
    std::puts("not-openblas");
    return 0;
  }
  std::printf("%d\n", get_threads());
  return 0;
}
