#pragma once
// Scratch directories and whole-file reads shared by the sweep tests.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <unistd.h>

namespace qshape::sweep_test {

// An empty directory <tmp>/qshape-<prefix>-<pid>-<name>, removed first if it exists.
inline std::filesystem::path fresh_scratch_dir(const std::string& prefix, const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() /
             ("qshape-" + prefix + "-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace qshape::sweep_test
