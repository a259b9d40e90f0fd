#pragma once
// Checks that cannot run, and what that does to the run. A test that lacks what it compares
// against (../shared data, csdp, GNU parallel, ...) calls skip_check(reason) and returns:
//   - with CI=true in the environment the call FAILs the test case (a missing reference must not
//     pass unseen on the machine that gates merges) and does not return;
//   - otherwise it WARNs, appends "<test case><TAB><reason>" to the file named by QSHAPE_SKIP_LOG
//     (ctest sets it for every test; scripts/run-tests.sh prints the summary after ctest), and the
//     process exits with 77 (ctest SKIP_RETURN_CODE) when every test case it ran was skipped and
//     nothing failed (catch_main.cpp), so ctest lists the test as "Skipped".
// SkipKind::not_applicable is for a check that does not apply to this machine (e.g. a BLAS that
// is not thread safe): recorded the same way, but never a failure under CI.
#include <cstddef>
#include <string>

namespace qshape::testing {

enum class SkipKind { missing_reference, not_applicable };

// True when the environment variable CI is "true" (as CI services and .ci/run set it).
bool running_in_ci();

void skip_check(const std::string& reason, SkipKind kind = SkipKind::missing_reference);

// Distinct test cases that called skip_check in this process (for catch_main.cpp).
std::size_t skipped_test_case_count();

}  // namespace qshape::testing
