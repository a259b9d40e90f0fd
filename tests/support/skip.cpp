#include "skip.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>
#include <set>
#include <string_view>

#include <catch2/catch.hpp>

namespace qshape::testing {
namespace {

std::set<std::string>& skipped_names() {
  static std::set<std::string> names;
  return names;
}

// One write(2) with O_APPEND per line, so that tests run in parallel by ctest -j do not
// interleave their lines.
void append_to_log(const std::string& line) {
  const char* log = std::getenv("QSHAPE_SKIP_LOG");
  if (log == nullptr || *log == '\0') return;
  const int fd = ::open(log, O_WRONLY | O_APPEND | O_CREAT, 0644);
  if (fd < 0) return;
  const ssize_t written = ::write(fd, line.data(), line.size());
  (void)written;
  ::close(fd);
}

}  // namespace

bool running_in_ci() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string_view(ci) == "true";
}

void skip_check(const std::string& reason, SkipKind kind) {
  if (kind == SkipKind::missing_reference && running_in_ci())
    FAIL("missing reference: " << reason << " (CI=true: a check that cannot run fails the run)");
  WARN("skipped: " << reason);
  const std::string name = Catch::getResultCapture().getCurrentTestName();
  skipped_names().insert(name);
  append_to_log(name + "\t" + reason + "\n");
}

std::size_t skipped_test_case_count() {
  return skipped_names().size();
}

}  // namespace qshape::testing
