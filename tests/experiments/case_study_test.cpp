// The main job, shortened: the paper's claims and the bad-input cases.
#include <filesystem>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "case_study/case_study.hpp"
#include "config/case_study_config.hpp"

namespace qe = qshape::experiments;

namespace {

// The paper config with a shorter record and a coarser grid (the design itself is unchanged).
qe::CaseStudyConfig shortened(const std::string& extra = "") {
  return qe::parse_case_study_config(
      "[simulation]\nsamples = 65536\nsettle_samples = 4096\nwelch_segment_length = 2048\n"
      "[output]\nfrequency_points = 600\ntime_trace_samples = 1000\n" +
          extra,
      "shortened.toml");
}

std::filesystem::path fresh_directory(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("qshape-case-study-test-" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

}  // namespace

TEST_CASE("the shortened case study meets the paper's claims", "[case_study]") {
  const auto dir = fresh_directory("paper");
  int progress_calls = 0;
  const qe::CaseStudySummary s = qe::run_case_study(
      shortened(), dir, [&progress_calls](const qe::CaseStudyProgress&) { ++progress_calls; });
  INFO(qe::summary_text(s));
  CHECK(progress_calls == 8);
  // "the magnitudes of position errors are decreased to be less than one half"
  CHECK(s.pes_reduction_ratio >= 2.0);
  // two deep notches at the Q centres: at least 40 dB below the baseline
  REQUIRE(s.sensitivity_db.count("1000") == 1);
  REQUIRE(s.sensitivity_db.count("3000") == 1);
  CHECK(s.sensitivity_db.at("1000").ddob_db <= s.sensitivity_db.at("1000").baseline_db - 40.0);
  CHECK(s.sensitivity_db.at("3000").ddob_db <= s.sensitivity_db.at("3000").baseline_db - 40.0);
  // |Q| <= -50 dB at DC and Nyquist (the solver's tolerance: 1e-6 relative, ~1e-5 dB)
  CHECK(s.q1.db_dc <= -50.0 + 1e-4);
  CHECK(s.q1.db_nyquist <= -50.0 + 1e-4);
  CHECK(s.q2.db_dc <= -50.0 + 1e-4);
  CHECK(s.q2.db_nyquist <= -50.0 + 1e-4);
  CHECK(s.stable);
  CHECK(s.mu_peak < 1.0);
  // Both judgements in words: P̂1 keeps the VCM's two rigid-body poles at z = 1, so the MA
  // observer's copy of it leaves exactly two poles of the implemented loop on the circle.
  CHECK(s.stability_statement.disturbance_maps == "stable");
  CHECK(s.stability_statement.implemented_loop == "not stable");
  CHECK_THAT(s.stability_statement.explanation, Catch::StartsWith("2 pole(s)") &&
                                                    Catch::Contains("copy of P̂1 (VCM)") &&
                                                    Catch::Contains("MA observer"));
  CHECK_THAT(qe::summary_text(s), !Catch::Contains("verdict") &&
                                      Catch::Contains("(Theorem 1): stable\n") &&
                                      Catch::Contains("implemented loop: not stable: 2 pole(s)"));
  // the simulated PES spectra agree with |S|^2 x the disturbance spectrum (99.9 % intervals)
  CHECK(s.spectrum_check_bins > 300);
  CHECK(s.spectrum_check_outside_baseline <= 0.01);
  CHECK(s.spectrum_check_outside_ddob <= 0.01);

  // summary.json holds the acceptance keys, and the figures it lists exist.
  std::ifstream in(dir / "summary.json");
  REQUIRE(in.good());
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* key :
       {"pes_3sigma_baseline", "pes_3sigma_ddob", "pes_reduction_ratio", "sensitivity_db",
        "q1_db_dc", "q1_db_nyquist", "q2_db_dc", "q2_db_nyquist", "stable", "mu_peak", "figures"})
    CHECK(j.contains(key));
  CHECK(j["sensitivity_db"]["1000"].contains("baseline"));
  CHECK(j["sensitivity_db"]["3000"].contains("ddob"));
  CHECK(j["pes_reduction_ratio"].get<double>() == Approx(s.pes_reduction_ratio));
  CHECK(j["stability"]["maps_from_d_and_n"] == "stable");
  CHECK(j["stability"]["implemented_loop"] == "not stable");
  CHECK(j["stability"]["explanation"] == s.stability_statement.explanation);
  REQUIRE(j["figures"].size() == 14);  // 7 figures x (png, svg)
  for (const auto& f : j["figures"]) {
    const auto path = dir / f.get<std::string>();
    CHECK(std::filesystem::exists(path));
    CHECK(std::filesystem::file_size(path) > 1000);
  }
  for (const char* name : {"fig4_p1_vs_p1hat", "fig5_sensitivity", "fig6_q_configurations",
                           "fig7_pes_spectra", "fig8_pes_time", "q_filters", "mu_weights"}) {
    CHECK(std::filesystem::exists(dir / (std::string(name) + ".csv")));
    CHECK(std::filesystem::exists(dir / (std::string(name) + ".gp")));
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("an infeasible Q specification names the key and the smallest feasible n_k",
          "[case_study]") {
  // m1 = 2 with n_k = 2 cannot meet -50 dB at DC and Nyquist (../shared/qfilter/reference.csv:
  // the first feasible order is 3).
  const auto dir = fresh_directory("infeasible");
  const auto config = shortened("[q1]\nn_k = 2\n");
  try {
    (void)qe::run_case_study(config, dir);
    FAIL("expected std::invalid_argument");
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    CHECK_THAT(what, Catch::StartsWith("shortened.toml:"));
    CHECK_THAT(what, Catch::Contains("key 'q1.n_k'"));
    CHECK_THAT(what, Catch::Contains("infeasible"));
    CHECK_THAT(what, Catch::Contains("Set q1.n_k to at least"));
    CHECK_THAT(what, Catch::Contains("Nothing was written"));
  }
  CHECK_FALSE(std::filesystem::exists(dir));
}
