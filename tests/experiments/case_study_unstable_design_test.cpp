// The main job's unstable-design case (a bad config): a Q specification whose loop with
// the true plant is unstable stops the run with a message naming the Q keys and what to change,
// and nothing is written.
#include <filesystem>
#include <string>

#include <catch2/catch.hpp>

#include "case_study/case_study.hpp"
#include "config/case_study_config.hpp"

namespace qe = qshape::experiments;

TEST_CASE("an unstable paper design names the Q keys and what to change", "[case_study]") {
  // Without the extra |Q| bounds above 11 kHz the VCM DDOB's inner loop
  // 1 + (P1/P̂1 - 1) z^-m1 Q1 is unstable with the true plant (papers/dscc2012-ddob/README.md).
  const auto dir = std::filesystem::temp_directory_path() / "qshape-case-study-test-unstable";
  std::filesystem::remove_all(dir);
  const auto config = qe::parse_case_study_config(
      "[simulation]\nsamples = 16384\nsettle_samples = 1024\nwelch_segment_length = 1024\n"
      "[output]\nfrequency_points = 400\ntime_trace_samples = 1000\n"
      "[constraints]\nextra = []\n",
      "unstable.toml");
  try {
    (void)qe::run_case_study(config, dir);
    FAIL("expected std::invalid_argument");
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    CHECK_THAT(what, Catch::StartsWith("the loop with the designed DDOB(s) is unstable"));
    CHECK_THAT(what, Catch::Contains("closed_loop_unstable"));
    CHECK_THAT(what, Catch::Contains("Change the Q specification: paper.toml (built-in):") &&
                         Catch::Contains("key 'q1.center_hz'") &&
                         Catch::Contains("key 'q2.center_hz'"));
    CHECK_THAT(what, Catch::Contains("switch a DDOB off with q1.enabled / q2.enabled = false"));
    CHECK_THAT(what, Catch::Contains("Nothing was written"));
  }
  CHECK_FALSE(std::filesystem::exists(dir));
}
