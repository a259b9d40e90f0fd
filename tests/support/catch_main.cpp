// Catch2's main, with one change: a process in which every test case run was skipped
// (skip.hpp) and nothing failed exits with 77, ctest's SKIP_RETURN_CODE for these tests.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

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
  // Catch returns the number of failed assertions: 1 instead, so that 77 failures are no skip.
  const int failures = Catch::Session().run(argc, argv);
  if (failures != 0) return 1;
  if (test_cases_run > 0 && qshape::testing::skipped_test_case_count() == test_cases_run) return 77;
  return 0;
}
