// Catch2's main, with two additions: the BLAS runs one thread per call, as in `qshape` (the
// library leaves that process-wide setting to programs, dense_kernels.hpp), so that results do
// not depend on the core count; and a process in which every test case run was skipped
// (skip.hpp) and nothing failed exits with 77, ctest's SKIP_RETURN_CODE for these tests.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "qshape/solver/dense_kernels.hpp"
#include "skip.hpp"

namespace {

std::size_t test_cases_run = 0;

struct CountTestCases : Catch::TestEventListenerBase {
  using TestEventListenerBase::TestEventListenerBase;
  void testCaseStarting(Catch::TestCaseInfo const& info) override {
    ++test_cases_run;
    TestEventListenerBase::testCaseStarting(info);
  }
};

}  // namespace

CATCH_REGISTER_LISTENER(CountTestCases)

int main(int argc, char* argv[]) {
  qshape::solver::set_blas_threads_from_environment();
  // Catch returns the number of failed assertions: 1 instead, so that 77 failures are no skip.
  const int failures = Catch::Session().run(argc, argv);
  if (failures != 0) return 1;
  if (test_cases_run > 0 && qshape::testing::skipped_test_case_count() == test_cases_run) return 77;
  return 0;
}
