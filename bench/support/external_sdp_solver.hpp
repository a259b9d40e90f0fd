#pragma once
// CSDP and SDPA run as single-threaded child processes on an SDPA sparse file (.dat-s), timed by
// their rusage (process_timer.hpp), with the result read back from their standard output.
//
// Objective convention: the SDPA file describes "minimise c'x s.t. sum_i F_i x_i - F_0 >= 0"
// (see qshape/solver/io/sdpa_format.hpp). `objective` is that minimum in both cases: SDPA's
// objValPrimal, and CSDP's "Dual objective value" (CSDP reads the file as its dual problem).
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "support/process_timer.hpp"

namespace qshape::bench {

enum class ExternalSdpSolver { csdp, sdpa };
std::string_view to_string(ExternalSdpSolver solver);
// /usr/bin/csdp or /usr/bin/sdpa.
std::filesystem::path binary_path(ExternalSdpSolver solver);
bool is_installed(ExternalSdpSolver solver);
// The command line for `problem_file`, single-threaded (sdpa: -ds FILE -o /dev/null
// -numThreads 1; csdp: FILE).
std::vector<std::string> command_line(ExternalSdpSolver solver,
                                      const std::filesystem::path& problem_file);

struct ExternalSdpReport {
  // CSDP: "success", "partial_success", "primal_infeasible", ... from its exit code (CSDP user's
  // guide); SDPA: its phase.value ("pdOPT", "pdFEAS", "pINF", ...). "no_output" when nothing
  // could be read.
  std::string status = "no_output";
  // A solution within solved_relative_gap: CSDP exit code 0 (or 3, "partial success"), SDPA
  // pdOPT (or pdFEAS, which it reports when it stops a little short of its epsilonStar = 1e-7).
  bool solved = false;
  int iterations = -1;     // CSDP: the last "Iter:" number; SDPA: "Iteration ="
  double objective = 0.0;  // see the convention above; NaN when not printed
  // CSDP: "Real Relative Gap"; SDPA: "relative gap"; NaN when not printed.
  double relative_gap = 0.0;
};

// The largest relative gap that counts as solved when the solver itself reports reduced
// accuracy (CSDP exit code 3, SDPA pdFEAS); the engine's reduced tolerance is 5e-5.
inline constexpr double solved_relative_gap = 1e-6;

// Parses the standard output of one run (the text, not a path).
ExternalSdpReport parse_csdp_output(std::string_view text, int exit_code);
ExternalSdpReport parse_sdpa_output(std::string_view text);

struct ExternalSdpRun {
  ProcessRun process;
  ExternalSdpReport report;
};

// Runs `solver` on `problem_file`, its stdout captured in `stdout_file`, then parses it.
ExternalSdpRun run_external_sdp_solver(ExternalSdpSolver solver,
                                       const std::filesystem::path& problem_file,
                                       const std::filesystem::path& stdout_file, double timeout_s);

}  // namespace qshape::bench
