#include <csignal>
#include <filesystem>
#include <fstream>

#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include "fake_experiment.hpp"
#include "scratch_files.hpp"
#include "sweep/sweep_output.hpp"
#include "sweep/sweep_runner.hpp"

using namespace qshape::experiments;
using qshape::sweep_test::read_text;
using qshape::testing::fake_descriptor;
using qshape::testing::FakeEvaluator;

namespace {

const char* kFakeSweep =
    "name = \"t\"\nbase = \"fake\"\nmetrics = [\"square\", \"sum\", \"ratio\"]\n"
    "[axes]\nx = { from = 0, to = 3, step = 0.25 }\nn = [-1, 0, 1, 2, 3]\n";

std::filesystem::path runner_scratch(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() /
             ("qshape-sweep-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

SweepSpec spec() {
  return parse_sweep_spec(kFakeSweep, "t.toml", &fake_descriptor);
}

std::vector<nlohmann::json> rows_of(const std::filesystem::path& dir) {
  std::vector<nlohmann::json> out;
  for (const auto& r : read_result_rows(dir)) out.push_back(r.to_json());
  return out;
}

}  // namespace

TEST_CASE("sweep rows are the same whatever the number of jobs", "[sweep]") {
  const auto one = runner_scratch("jobs1"), two = runner_scratch("jobs2");
  FakeEvaluator evaluator;
  SweepRunOptions options;
  options.jobs = 1;
  const auto s1 = run_sweep(spec(), evaluator, one, options);
  options.jobs = 2;
  run_sweep(spec(), evaluator, two, options);
  REQUIRE(s1.shard_points == 13 * 5);
  CHECK(s1.not_ok == 13);  // n = -1 is invalid for every x
  CHECK(read_text(one / "points.csv") == read_text(two / "points.csv"));
  CHECK(read_text(one / "points.jsonl") == read_text(two / "points.jsonl"));
  // Independent check of a row: x = 0.5, n = 2 is point 2 * 5 + 3.
  const auto rows = rows_of(one);
  CHECK(rows[13]["axes"]["x"].get<double>() == 0.5);
  CHECK(rows[13]["metrics"]["square"].get<double>() == 0.25);
  CHECK(rows[13]["metrics"]["ratio"].get<double>() == Approx(0.5 / 3));
  CHECK(rows[10]["status"] == "invalid");
  CHECK(!std::filesystem::exists(one / "progress.jsonl"));
}

TEST_CASE("three shards merged equal the single-process sweep", "[sweep]") {
  const auto whole = runner_scratch("whole"), merged = runner_scratch("merged");
  FakeEvaluator evaluator;
  run_sweep(spec(), evaluator, whole, {});
  std::vector<std::filesystem::path> shards;
  for (int k = 1; k <= 3; ++k) {
    SweepRunOptions options;
    options.shard = parse_shard(std::to_string(k) + "/3");
    shards.push_back(runner_scratch("shard" + std::to_string(k)));
    run_sweep(spec(), evaluator, shards.back(), options);
  }
  CHECK_THROWS_WITH(merge_sweeps({shards[0], shards[1]}, merged), Catch::Contains("2 of 3 shards"));
  CHECK_THROWS_WITH(merge_sweeps({shards[0], shards[0], shards[1]}, merged),
                    Catch::Contains("twice"));
  merge_sweeps(shards, merged);
  CHECK(rows_of(merged) == rows_of(whole));
  CHECK(read_text(merged / "points.csv") == read_text(whole / "points.csv"));
}

TEST_CASE("a sweep killed half-way resumes to the uninterrupted result", "[sweep]") {
  const auto reference = runner_scratch("reference"), killed = runner_scratch("killed");
  FakeEvaluator evaluator;
  run_sweep(spec(), evaluator, reference, {});

  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    SweepRunOptions options;
    options.jobs = 2;
    // SIGKILL from inside the run: no destructor, no flush beyond what the runner did itself.
    options.on_point_logged = [](long long finished) {
      if (finished == 30) ::kill(::getpid(), SIGKILL);
    };
    run_sweep(spec(), evaluator, killed, options);
    ::_exit(0);  // not reached
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  REQUIRE(WIFSIGNALED(status));
  REQUIRE(WTERMSIG(status) == SIGKILL);
  REQUIRE(!std::filesystem::exists(killed / "points.csv"));

  SweepRunOptions resume;
  resume.resume = true;
  FakeEvaluator counting;
  const auto s = run_sweep(spec(), counting, killed, resume);
  CHECK(s.resumed >= 30);
  CHECK(s.resumed + s.evaluated == 65);
  CHECK(counting.calls.load() == s.evaluated);
  CHECK(rows_of(killed) == rows_of(reference));
}

TEST_CASE("fail-fast stops, and bad output directories are refused", "[sweep]") {
  FakeEvaluator evaluator;
  SweepRunOptions options;
  options.fail_fast = true;
  options.jobs = 1;
  const auto dir = runner_scratch("failfast");
  const auto s = run_sweep(spec(), evaluator, dir, options);
  CHECK(s.completion == SweepCompletion::stopped_early);
  CHECK(s.evaluated == 1);  // the first point (n = -1) is invalid
  CHECK(!std::filesystem::exists(dir / "points.csv"));

  // An existing sweep is not overwritten without --resume.
  const auto done = runner_scratch("done");
  run_sweep(spec(), evaluator, done, {});
  CHECK_THROWS_WITH(run_sweep(spec(), evaluator, done, {}), Catch::Contains("--resume"));
  // A path below a regular file cannot be a directory.
  const auto file = runner_scratch("file");
  std::ofstream(file) << "x";
  CHECK_THROWS_WITH(run_sweep(spec(), evaluator, file / "sub", {}), Catch::Contains("--out"));
}
