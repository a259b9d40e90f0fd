// qshape_rusage_launcher PROGRAM [ARGS...]: runs PROGRAM (an absolute path, with this process's
// environment and standard streams) and writes one line about it to file descriptor 3:
//     exited|signalled CODE_OR_SIGNAL USER_US SYSTEM_US MAXRSS_KIB
// from its wait4 rusage (CPU in microseconds, ru_maxrss in KiB as Linux reports it).
//
// Why a launcher: Linux starts a child's ru_maxrss from the resident set of the memory it
// replaces at exec, i.e. that of the process that spawned it. A benchmark process keeps hundreds
// of MiB resident after an in-process solve (the tuned allocator keeps freed memory), so its
// children would report at least that. This launcher is small (~1-2 MiB resident) when it forks.
//
// SIGTERM to the launcher kills PROGRAM (SIGKILL) and reaps it, so that a timeout leaves no
// zombie behind; PROGRAM also gets SIGKILL when the launcher dies (PR_SET_PDEATHSIG). Exit code
// 0 when the line was written, 2 otherwise; PROGRAM failing to start is "exited 127".
#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>

namespace {

volatile sig_atomic_t child_pid = 0;

void kill_child(int) {
  if (child_pid > 0) kill(child_pid, SIGKILL);
}

long long microseconds(const timeval& t) {
  return static_cast<long long>(t.tv_sec) * 1000000LL + static_cast<long long>(t.tv_usec);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s PROGRAM [ARGS...] (report on file descriptor 3)\n", argv[0]);
    return 2;
  }
  // The report descriptor must not reach PROGRAM.
  if (fcntl(3, F_SETFD, FD_CLOEXEC) != 0) {
    std::fprintf(stderr, "%s: file descriptor 3 is not open\n", argv[0]);
    return 2;
  }
  std::FILE* report = fdopen(3, "w");
  if (report == nullptr) return 2;
  // SIGTERM stays blocked until child_pid is set, so that it cannot be lost in between.
  sigset_t term, previous;
  sigemptyset(&term);
  sigaddset(&term, SIGTERM);
  sigprocmask(SIG_BLOCK, &term, &previous);
  struct sigaction action {};
  action.sa_handler = kill_child;
  sigemptyset(&action.sa_mask);
  sigaction(SIGTERM, &action, nullptr);
  const pid_t launcher = getpid();
  const pid_t pid = fork();
  if (pid < 0) return 2;
  if (pid == 0) {
    sigprocmask(SIG_SETMASK, &previous, nullptr);  // exec keeps the mask
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != launcher) _exit(127);  // the launcher died before prctl took effect
    execv(argv[1], argv + 1);
    _exit(127);
  }
  child_pid = pid;
  sigprocmask(SIG_SETMASK, &previous, nullptr);
  int status = 0;
  rusage usage{};
  pid_t done = 0;
  do {
    done = wait4(pid, &status, 0, &usage);
  } while (done < 0 && errno == EINTR);
  if (done != pid) return 2;
  const bool exited = WIFEXITED(status);
  std::fprintf(report, "%s %d %lld %lld %ld\n", exited ? "exited" : "signalled",
               exited ? WEXITSTATUS(status) : WTERMSIG(status), microseconds(usage.ru_utime),
               microseconds(usage.ru_stime), usage.ru_maxrss);
  return std::fclose(report) == 0 ? 0 : 2;
}
