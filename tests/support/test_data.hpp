#pragma once
// Paths to test data, and the rule for data that may be absent: a test that needs ../shared calls
// require_shared(); when that returns nothing the check was skipped (skip.hpp: a failure under
// CI=true, recorded and reported otherwise) and the test returns without asserting.
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "skip.hpp"

namespace qshape::testing {

inline std::filesystem::path source_dir() {
  return QSHAPE_SOURCE_DIR;
}
inline std::filesystem::path reference_dir() {
  return QSHAPE_REFERENCE_DIR;
}

// The shared data directory, overridable by the QSHAPE_SHARED_DIR environment variable.
inline std::filesystem::path shared_root() {
  const char* env = std::getenv("QSHAPE_SHARED_DIR");
  return env != nullptr ? std::filesystem::path(env) : std::filesystem::path(QSHAPE_SHARED_DIR);
}

// The path of `relative` under the shared data directory, or nothing when it does not exist.
inline std::optional<std::filesystem::path> shared_path(const std::string& relative) {
  std::filesystem::path p = shared_root() / relative;
  if (!std::filesystem::exists(p)) return std::nullopt;
  return p;
}

// shared_path(relative), or skip_check naming the missing file (which FAILs under CI=true).
inline std::optional<std::filesystem::path> require_shared(const std::string& relative) {
  auto p = shared_path(relative);
  if (!p)
    skip_check((shared_root() / relative).string() +
               " not found (the ../shared test data; set QSHAPE_SHARED_DIR)");
  return p;
}

}  // namespace qshape::testing

// Declares `const std::filesystem::path var` = require_shared(relative), or returns from the
// test case (skipped) when the file is missing.
#define QSHAPE_REQUIRE_SHARED(var, relative)                          \
  const auto var##_opt = ::qshape::testing::require_shared(relative); \
  if (!var##_opt) return;                                             \
  const std::filesystem::path var = *var##_opt
