// The sweep command line as a cluster would drive it: shards through GNU parallel, then merge.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include "scratch_files.hpp"
#include "skip.hpp"
#include "sweep/sweep_output.hpp"

namespace {

std::filesystem::path cli_scratch(const std::string& name) {
  return qshape::sweep_test::fresh_scratch_dir("sweepcli", name);
}

int run_command(const std::string& command) {
  return std::system(command.c_str());
}

// Closed-form designs: the sweep machinery is under test here, not the solver.
const char* kCliSweep =
    "name = \"cli\"\nbase = \"qfilter\"\n"
    "metrics = [\"depth_db\", \"peak_db\", \"q_db_dc\"]\n"
    "[parameters]\nmethod = \"chen-tomizuka\"\nm = 1\ngrid_points = 200\n"
    "[axes]\nf0_hz = { from = 500, to = 3500, step = 500 }\nbw_hz = [200.0, 400.0]\n";

}  // namespace

TEST_CASE("three shards run by GNU parallel and merged equal the single-process sweep",
          "[sweep][cli]") {
  if (run_command("command -v parallel > /dev/null 2>&1") != 0)
    return qshape::testing::skip_check("GNU parallel not installed (Debian package parallel)");
  const auto dir = cli_scratch("parallel");
  const auto file = dir / "s.toml";
  std::ofstream(file) << kCliSweep;
  const std::string cli = QSHAPE_CLI_PATH;
  REQUIRE(run_command(cli + " sweep " + file.string() + " --out " + (dir / "single").string() +
                      " --jobs 1 2> /dev/null") == 0);
  REQUIRE(run_command("parallel --halt now,fail=1 " + cli + " sweep " + file.string() + " --out " +
                      (dir / "shard{}").string() + " --shard {}/3 ::: 1 2 3 2> /dev/null") == 0);
  REQUIRE(run_command(cli + " sweep merge " + (dir / "shard1").string() + " " +
                      (dir / "shard2").string() + " " + (dir / "shard3").string() + " --out " +
                      (dir / "merged").string() + " 2> /dev/null") == 0);
  const auto single = qshape::experiments::read_result_rows(dir / "single");
  const auto merged = qshape::experiments::read_result_rows(dir / "merged");
  REQUIRE(single.size() == 14);
  REQUIRE(merged.size() == single.size());
  for (std::size_t i = 0; i < single.size(); ++i) {
    INFO("row " << i);
    CHECK(merged[i].to_json() == single[i].to_json());
    CHECK(single[i].status == "ok");
    // A band-pass Q has z^-m Q = 1 at f0, so the sensitivity factor has a deep notch there.
    CHECK(single[i].metrics["depth_db"].get<double>() < -100.0);
  }
}

TEST_CASE("sweep command errors name the option or key", "[sweep][cli]") {
  const auto dir = cli_scratch("errors");
  const auto file = dir / "s.toml";
  std::ofstream(file) << "base = \"qfilter\"\n[axes]\nbogus = [1]\n";
  const std::string cli = QSHAPE_CLI_PATH;
  const auto err = (dir / "err.txt").string();
  const int status = run_command(cli + " sweep " + file.string() + " --out " +
                                 (dir / "o").string() + " 2> " + err);
  CHECK((WIFEXITED(status) && WEXITSTATUS(status) == 2));  // bad input
  std::ifstream in(err);
  const std::string text{std::istreambuf_iterator<char>(in), {}};
  CHECK_THAT(text, Catch::Contains("s.toml:3") && Catch::Contains("axes.bogus"));
  // Sweep files the parser once accepted or crashed on: each is bad input at its line.
  for (const auto& [sweep, line] : std::vector<std::pair<std::string, int>>{
           {"name = 3\nbase = \"qfilter\"\n", 1},
           {"base = \"qfilter\"\n[axes]\nf0_hz = { from = 1.0, to = 1e300, step = 1e-300 }\n", 3},
           {"base = \"qfilter\"\n\n[axes]\nm = { from = 1, to = 2000, step = 1 }\n"
            "nk = { from = 1, to = 2000, step = 1 }\n",
            5}}) {
    std::ofstream(file) << sweep;
    const int code = run_command(cli + " sweep " + file.string() + " --out " +
                                 (dir / "o3").string() + " 2> " + err);
    std::ifstream again(err);
    const std::string message{std::istreambuf_iterator<char>(again), {}};
    INFO(sweep << "stderr: " << message);
    CHECK((WIFEXITED(code) && WEXITSTATUS(code) == 2));
    CHECK_THAT(message, Catch::Contains(file.string() + ":" + std::to_string(line) + ": "));
  }
  std::ofstream(file) << "base = \"qfilter\"\n";
  CHECK(run_command(cli + " sweep " + file.string() + " --out " + (dir / "o2").string() +
                    " --shard 4/3 2> " + err) != 0);
  std::ifstream in2(err);
  CHECK_THAT(std::string(std::istreambuf_iterator<char>(in2), {}), Catch::Contains("--shard"));
}
