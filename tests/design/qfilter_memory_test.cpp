// The memory guard of the optimal Q-filter design (qfilter_memory.hpp): the estimate against the
// peak resident memory of real designs (the `qshape qfilter` binary run as a child process, its
// peak RSS from wait4's rusage), and designs above the limit refused before anything is allocated.
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "qshape/filters/qdesign/frequency_bound.hpp"
#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "qshape/filters/qdesign/qfilter_memory.hpp"
#include "skip.hpp"

using namespace qshape::filters;

namespace {

QFilterSpec paper(int nk) {
  return QFilterSpec::paper_notch_bandwidth(26400.0, 1000.0, 400.0, 2, nk);
}

QFilterSolveOptions with_formulation(QFilterFormulation formulation) {
  QFilterSolveOptions options;
  options.formulation = formulation;
  return options;
}

// The estimate may be at most this many times the measured growth: it counts the buffers the
// solve can hold at once (qfilter_memory.hpp), and the measured peak is some 3/4 of that.
constexpr double kLoosestFactor = 2.0;
constexpr double kMeasurementNoise = 1048576.0;

// `qshape qfilter` on the design of paper(nk) (the same spec: fs 26400, f0 1000, bw 400, m 2).
std::vector<std::string> qfilter_arguments(int nk, const std::string& backend) {
  return {QSHAPE_CLI_BINARY,
          "qfilter",
          "--fs",
          "26400",
          "--f0",
          "1000",
          "--bw",
          "400",
          "--m",
          "2",
          "--nk",
          std::to_string(nk),
          "--backend",
          backend,
          "--json"};
}

// Runs the command with its output to /dev/null and returns its peak resident set (KiB), from
// the rusage of wait4; the command must exit with 0.
double peak_rss_kib(const std::vector<std::string>& arguments) {
  std::vector<char*> argv;
  for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  REQUIRE(spawned == 0);
  int status = 0;
  struct rusage usage {};
  REQUIRE(wait4(pid, &status, 0, &usage) == pid);
  INFO(arguments[0] << " " << arguments[1] << " ... --nk " << arguments[11]);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);
  return static_cast<double>(usage.ru_maxrss);  // Linux: KiB
}

}  // namespace

TEST_CASE("memory estimate: an upper bound of the measured peak memory, within a factor",
          "[qfilter][memory]") {
#ifdef __SANITIZE_ADDRESS__
  // AddressSanitizer's shadow memory, redzones and quarantine are not the design's memory.
  return qshape::testing::skip_check("peak memory is not measured under AddressSanitizer",
                                     qshape::testing::SkipKind::not_applicable);
#endif
  // The growth of the peak resident memory of `qshape qfilter` over the same design at n_k 4
  // (the process's own code, libraries and small buffers), per route.
  struct Route {
    const char* name;
    const char* backend;  // --backend of the command line
    QFilterSolveOptions options;
    std::vector<int> nks;
  };
  const std::vector<Route> routes = {
      {"structured (reduced form, diagonal_sum)",
       "structured",
       with_formulation(QFilterFormulation::reduced),
       {128, 256}},
      {"generic (P form)", "generic", with_formulation(QFilterFormulation::p_form), {24, 40}},
  };
  for (const Route& route : routes) {
    // A spawned child's ru_maxrss starts from this process's high-water mark (the kernel carries
    // the parent's over the child's execve), so the growth is only measured right when this
    // test runs in a fresh process, as ctest runs each test case.
    const double baseline_kib = peak_rss_kib(qfilter_arguments(4, route.backend));
    for (const int nk : route.nks) {
      const double peak_kib = peak_rss_kib(qfilter_arguments(nk, route.backend));
      const double measured = (peak_kib - baseline_kib) * 1024.0;
      const double estimate = estimated_design_bytes(paper(nk), route.options);
      std::printf(
          "qfilter memory %s n_k %d: measured growth %.1f MiB, estimate %.1f MiB "
          "(ratio %.2f)\n",
          route.name, nk, measured / 1048576.0, estimate / 1048576.0, estimate / measured);
      INFO(route.name << " n_k " << nk << ": measured " << measured << " B, estimate " << estimate
                      << " B");
      // 1 MiB for the noise of the measurement (heap arenas, page rounding): at n_k 24 the P
      // form's growth read 4.0 to 4.5 MiB in runs of one build.
      CHECK(estimate + kMeasurementNoise >= measured);
      CHECK(estimate <= kLoosestFactor * measured);
    }
  }
}

// Many magnitude bounds at a small n_k: the backend eliminates their 3p cone rows in O(p n)
// memory (the low-rank form), so the estimate's cone term is 36 p n + 9 min(p, n)^2, not the
// direct form's 9 p^2 (300 MiB at p = 2048, where the design grows by some 18 MiB).
TEST_CASE("memory estimate: many magnitude bounds stay O(p n)", "[qfilter][memory]") {
#ifdef __SANITIZE_ADDRESS__
  return qshape::testing::skip_check("peak memory is not measured under AddressSanitizer",
                                     qshape::testing::SkipKind::not_applicable);
#endif
  constexpr int kNk = 32, kBounds = 2048;
  QFilterSpec spec = paper(kNk);
  const auto csv = std::filesystem::temp_directory_path() /
                   ("qshape_memory_bounds_" + std::to_string(getpid()) + ".csv");
  {
    std::ofstream out(csv);
    out << "hz,db\n0,-50\n13200,-50\n";
    for (int i = 0; i < kBounds; ++i) {
      const std::string hz = std::to_string(6000.0 + 7200.0 * i / (kBounds - 1));
      out << hz << ",-40\n";
      spec.bounds.push_back(parse_frequency_bound(hz + ":-40"));
    }
  }
  std::vector<std::string> arguments = qfilter_arguments(kNk, "structured");
  arguments.insert(arguments.end() - 1, {"--constraints", csv.string()});
  const double baseline_kib = peak_rss_kib(qfilter_arguments(4, "structured"));
  const double measured = (peak_rss_kib(arguments) - baseline_kib) * 1024.0;
  std::filesystem::remove(csv);
  const double estimate =
      estimated_design_bytes(spec, with_formulation(QFilterFormulation::reduced));
  std::printf(
      "qfilter memory, n_k %d with %d bounds: measured growth %.1f MiB, estimate %.1f MiB\n", kNk,
      kBounds + 2, measured / 1048576.0, estimate / 1048576.0);
  CHECK(estimate + kMeasurementNoise >= measured);
  CHECK(estimate <= kLoosestFactor * measured + kMeasurementNoise);
}

TEST_CASE("memory guard: a design above the limit is refused naming fir_order",
          "[qfilter][memory]") {
  QFilterSolveOptions options;
  options.memory_limit_bytes = 1u << 20;  // 1 MiB
  // n_k 64: 8 * 64 * 66^2 bytes = 2.2 MB > 1 MiB.
  REQUIRE_THROWS_WITH(design_optimal_qfilter(paper(64), options),
                      Catch::StartsWith("QFilterSpec.fir_order: n_k = 64 needs about") &&
                          Catch::Contains("more than the memory limit of 1 MiB"));
  // n_k 8: 8 * 64 * 10^2 bytes = 51 kB: designed.
  const QFilterDesign small = design_optimal_qfilter(paper(8), options);
  CHECK(small.status == QFilterStatus::optimal);
  // With the machine's own limit, n_k = 100000 (about 5.5 TiB) is refused at once: without the
  // guard the reduced problem's build would throw std::bad_alloc, or its pages the OOM killer.
  REQUIRE(design_memory_limit_bytes(QFilterSolveOptions{}) > 0.0);
  REQUIRE_THROWS_WITH(design_optimal_qfilter(paper(100000)),
                      Catch::StartsWith("QFilterSpec.fir_order: n_k = 100000 needs about 5.5 TiB"));
  // The P form grows as n_k^4: at n_k 512 the estimate is about 518 GiB.
  REQUIRE_THROWS_WITH(
      design_optimal_qfilter(paper(512), with_formulation(QFilterFormulation::p_form)),
      Catch::Contains("for the P form"));
  // A band bound adds two diagonal-sum blocks of about the order of X to the structured route:
  // n_k 512 stays within a few times the design without it. On a generic backend its Gram
  // variables cost (L + 3)^2 more variables, terabytes, and the design is refused.
  QFilterSpec banded = paper(512);
  banded.bounds.push_back(QBandBound{11000, 13200, -50});
  const double structured = estimated_design_bytes(banded, QFilterSolveOptions{});
  CHECK(structured > 2.0 * estimated_design_bytes(paper(512), QFilterSolveOptions{}));
  CHECK(structured < 6.0 * estimated_design_bytes(paper(512), QFilterSolveOptions{}));
  QFilterSolveOptions generic;
  generic.solver.backend = qshape::solver::BackendKind::sparse_ldl;
  CHECK(estimated_design_bytes(banded, generic) > 1000.0 * structured);
  REQUIRE_THROWS_WITH(design_optimal_qfilter(banded, generic),
                      Catch::Contains("for the reduced form on a generic backend"));
}

TEST_CASE("memory limit: an explicit limit is used as given", "[qfilter][memory]") {
  QFilterSolveOptions options;
  options.memory_limit_bytes = 123456789;
  CHECK(design_memory_limit_bytes(options) == 123456789.0);
}
