#pragma once
// Scratch directories, whole-file reads and a whole-sweep run shared by the sweep tests.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <vector>

#include <unistd.h>

#include "sweep/point_evaluator.hpp"
#include "sweep/sweep_output.hpp"
#include "sweep/sweep_runner.hpp"
#include "sweep/sweep_spec.hpp"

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

// Runs every point of `spec` into `out` with `jobs` threads and reads the rows back.
inline std::vector<experiments::SweepRow> run_and_read_rows(const experiments::SweepSpec& spec,
                                                            const std::filesystem::path& out,
                                                            int jobs) {
  const auto evaluator = experiments::make_point_evaluator(spec);
  experiments::SweepRunOptions options;
  options.jobs = jobs;
  experiments::run_sweep(spec, *evaluator, out, options);
  return experiments::read_result_rows(out);
}

}  // namespace qshape::sweep_test
