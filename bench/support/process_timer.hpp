#pragma once
// CPU timing of a solve for the benchmarks: the calling thread's CPU time for in-process solves,
// and the rusage (user + system CPU) of a child process for external solvers such as CSDP and
// SDPA. CPU time rather than wall clock, because the benchmark machines are shared.
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace qshape::bench {

// CPU seconds consumed by the calling thread so far (CLOCK_THREAD_CPUTIME_ID).
double thread_cpu_seconds();

enum class ProcessOutcome {
  exited,        // the child exited; ProcessRun::exit_code is its status
  signalled,     // the child was killed by a signal it did not expect
  timed_out,     // the wall-clock limit was reached and the child was killed (SIGKILL)
  spawn_failed,  // posix_spawn failed (e.g. the binary is missing)
};
std::string_view to_string(ProcessOutcome outcome);

struct ProcessOptions {
  // Where the child's stdout goes; empty means /dev/null. stderr always goes to /dev/null.
  std::filesystem::path stdout_path;
  // Wall-clock limit in seconds, > 0 (default: none).
  double timeout_s = std::numeric_limits<double>::infinity();
  // Throws std::invalid_argument naming the field.
  void validate() const;
};

struct ProcessRun {
  ProcessOutcome outcome = ProcessOutcome::spawn_failed;
  int exit_code = -1;  // meaningful for ProcessOutcome::exited only
  // User + system CPU of the child (includes its start-up and file reading); 0 when it timed out
  // under the launcher (which dies with it before it can report).
  double cpu_s = 0.0;
  double wall_s = 0.0;
  // Peak resident set size of the child alone (its rusage ru_maxrss, KiB on Linux, times 1024),
  // through the launcher (rusage_launcher.cpp): a child spawned directly would count this
  // process's resident set too. 0 when the child did not run or timed out; -1 when the launcher
  // is missing (the child is then spawned directly and its memory is not reported).
  std::int64_t max_rss_bytes = 0;
};

// Runs argv (argv[0] an absolute path; no PATH search), through qshape_rusage_launcher when it
// was built, single-threaded: the environment is
// exactly OMP_NUM_THREADS=1, OPENBLAS_NUM_THREADS=1, MKL_NUM_THREADS=1, GOTO_NUM_THREADS=1 and
// PATH=/usr/bin:/bin (solvers that take a thread-count flag must also be given it, e.g.
// sdpa -numThreads 1). Throws std::invalid_argument for an empty argv or bad options.
ProcessRun run_process(const std::vector<std::string>& argv, const ProcessOptions& options = {});

}  // namespace qshape::bench
