#include "support/process_timer.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <stdexcept>
#include <thread>

namespace qshape::bench {
namespace {

double rusage_cpu_seconds(const rusage& usage) {
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// Waits for pid, polling so that a wall-clock limit can be enforced; the poll interval costs
// the child nothing (its CPU time comes from its own rusage).
bool wait_with_timeout(pid_t pid, double timeout_s, std::chrono::steady_clock::time_point start,
                       int& status, rusage& usage) {
  if (!std::isfinite(timeout_s)) return wait4(pid, &status, 0, &usage) == pid;
  for (;;) {
    const pid_t done = wait4(pid, &status, WNOHANG, &usage);
    if (done == pid) return true;
    if (done < 0) return false;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (elapsed > timeout_s) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

}  // namespace

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::string_view to_string(ProcessOutcome outcome) {
  switch (outcome) {
    case ProcessOutcome::exited:
      return "exited";
    case ProcessOutcome::signalled:
      return "signalled";
    case ProcessOutcome::timed_out:
      return "timed_out";
    case ProcessOutcome::spawn_failed:
      return "spawn_failed";
  }
  return "unknown";
}

void ProcessOptions::validate() const {
  if (!(timeout_s > 0.0)) throw std::invalid_argument("options.timeout_s: must be > 0");
}

ProcessRun run_process(const std::vector<std::string>& argv, const ProcessOptions& options) {
  if (argv.empty()) throw std::invalid_argument("argv: must name the program");
  options.validate();
  std::vector<std::string> env_strings{"OMP_NUM_THREADS=1", "OPENBLAS_NUM_THREADS=1",
                                       "MKL_NUM_THREADS=1", "GOTO_NUM_THREADS=1",
                                       "PATH=/usr/bin:/bin"};
  std::vector<char*> args, env;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  for (auto& e : env_strings) env.push_back(e.data());
  env.push_back(nullptr);
  const std::string stdout_path =
      options.stdout_path.empty() ? std::string("/dev/null") : options.stdout_path.string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  ProcessRun run;
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int spawn_error = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), env.data());
  posix_spawn_file_actions_destroy(&actions);
  if (spawn_error != 0) return run;
  int status = 0;
  rusage usage{};
  bool timed_out = false;
  if (!wait_with_timeout(pid, options.timeout_s, start, status, usage)) {
    kill(pid, SIGKILL);  // our own child, by its pid
    wait4(pid, &status, 0, &usage);
    timed_out = true;
  }
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.cpu_s = rusage_cpu_seconds(usage);
  if (timed_out) {
    run.outcome = ProcessOutcome::timed_out;
  } else if (WIFEXITED(status)) {
    run.outcome = ProcessOutcome::exited;
    run.exit_code = WEXITSTATUS(status);
  } else {
    run.outcome = ProcessOutcome::signalled;
  }
  return run;
}

}  // namespace qshape::bench
