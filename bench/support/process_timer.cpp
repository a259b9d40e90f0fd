#include "support/process_timer.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <ctime>
#include <sstream>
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

constexpr double kLauncherGrace_s = 1.0;  // from SIGTERM to SIGKILL of the launcher

// The launcher that reports a child's own rusage (rusage_launcher.cpp), built with the
// benchmarks; empty when it is not there (e.g. the build tree moved).
std::string launcher_path() {
#ifdef QSHAPE_RUSAGE_LAUNCHER
  if (access(QSHAPE_RUSAGE_LAUNCHER, X_OK) == 0) return QSHAPE_RUSAGE_LAUNCHER;
#endif
  return {};
}

struct LauncherReport {
  bool valid = false;
  bool exited = false;
  int code = -1;  // exit code, or the signal
  long long user_us = 0, system_us = 0;
  std::int64_t max_rss_kib = 0;
};

// The launcher's line "exited|signalled CODE USER_US SYSTEM_US MAXRSS_KIB" (it has exited, so
// the pipe is at its end).
LauncherReport read_report(int fd) {
  std::string text;
  char buffer[256];
  for (ssize_t n; (n = read(fd, buffer, sizeof buffer)) > 0;)
    text.append(buffer, static_cast<std::size_t>(n));
  std::istringstream in(text);
  std::string kind;
  LauncherReport report;
  in >> kind >> report.code >> report.user_us >> report.system_us >> report.max_rss_kib;
  report.valid = static_cast<bool>(in) && (kind == "exited" || kind == "signalled");
  report.exited = kind == "exited";
  return report;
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
  const std::string launcher = launcher_path();
  ProcessRun run;
  if (!launcher.empty() && access(argv[0].c_str(), X_OK) != 0) return run;  // spawn_failed
  std::vector<char*> args, env;
  if (!launcher.empty()) args.push_back(const_cast<char*>(launcher.c_str()));
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  for (auto& e : env_strings) env.push_back(e.data());
  env.push_back(nullptr);
  int report_pipe[2] = {-1, -1};  // the launcher's report on its file descriptor 3
  if (!launcher.empty() && pipe2(report_pipe, O_CLOEXEC) != 0) return run;
  const std::string stdout_path =
      options.stdout_path.empty() ? std::string("/dev/null") : options.stdout_path.string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  if (!launcher.empty()) posix_spawn_file_actions_adddup2(&actions, report_pipe[1], 3);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int spawn_error = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), env.data());
  posix_spawn_file_actions_destroy(&actions);
  if (!launcher.empty()) close(report_pipe[1]);
  if (spawn_error != 0) {
    if (!launcher.empty()) close(report_pipe[0]);
    return run;
  }
  int status = 0;
  rusage usage{};
  bool timed_out = false;
  if (!wait_with_timeout(pid, options.timeout_s, start, status, usage)) {
    // Our own child, by its pid. The launcher kills and reaps its child on SIGTERM; SIGKILL if it
    // has not exited a second later (its child then gets SIGKILL from PR_SET_PDEATHSIG).
    const auto stop = std::chrono::steady_clock::now();
    if (launcher.empty() || kill(pid, SIGTERM) != 0 ||
        !wait_with_timeout(pid, kLauncherGrace_s, stop, status, usage)) {
      kill(pid, SIGKILL);
      wait4(pid, &status, 0, &usage);
    }
    timed_out = true;
  }
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!launcher.empty()) {
    const LauncherReport report = read_report(report_pipe[0]);
    close(report_pipe[0]);
    if (timed_out) {
      run.outcome = ProcessOutcome::timed_out;
    } else if (report.valid) {
      run.outcome = report.exited ? ProcessOutcome::exited : ProcessOutcome::signalled;
      run.exit_code = report.exited ? report.code : -1;
      run.cpu_s = 1e-6 * static_cast<double>(report.user_us + report.system_us);
      run.max_rss_bytes = report.max_rss_kib * 1024;
    }  // else the launcher failed: spawn_failed
    return run;
  }
  // Without the launcher, ru_maxrss counts this process's resident set too: not reported.
  run.cpu_s = rusage_cpu_seconds(usage);
  run.max_rss_bytes = -1;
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
