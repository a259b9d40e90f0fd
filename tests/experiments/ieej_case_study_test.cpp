// The IEEJ benchmark case (experiments/configs/ieej-benchmark.toml), shortened: the
// 9-case table, its outputs, and the bad-config cases (config keys of the benchmark model, an
// infeasible Q specification, an unstable design), each naming the key, its line and what to
// change, with nothing written.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "case_study/ieej_case_study.hpp"
#include "config/case_study_config.hpp"
#include "config_error.hpp"
#include "test_data.hpp"

namespace qe = qshape::experiments;
using qshape::testing::config_error;

namespace {

std::string shipped_config_text() {
  std::ifstream in(qshape::testing::source_dir() / "experiments" / "configs" /
                   "ieej-benchmark.toml");
  REQUIRE(in.good());
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Replaces the first line starting with `key =` after the header `[table]`.
std::string with_value(std::string text, const std::string& table, const std::string& key,
                       const std::string& value) {
  const std::size_t header = text.find("[" + table + "]");
  REQUIRE(header != std::string::npos);
  const std::size_t line = text.find("\n" + key + " =", header);
  REQUIRE(line != std::string::npos);
  const std::size_t end = text.find('\n', line + 1);
  text.replace(line + 1, end - line - 1, key + " = " + value);
  return text;
}

// The shipped config with a shorter record and a coarser grid (the design rule is unchanged).
std::string shortened_text() {
  std::string t = shipped_config_text();
  t = with_value(t, "simulation", "samples", "8192");
  t = with_value(t, "simulation", "settle_samples", "2048");
  t = with_value(t, "simulation", "welch_segment_length", "2048");
  t = with_value(t, "output", "frequency_points", "400");
  t = with_value(t, "output", "formats", "[\"png\"]");
  t = with_value(t, "output", "time_trace_samples", "1000");
  return t;
}

// The table of the reproduction report (papers/dscc2012-ddob/README.md, "The IEEJ benchmark
// case", "The nine cases"), from the full 1.1 s run of the shipped config.
struct ReportedCase {
  const char* name;
  double pes_baseline, pes_ddob, ratio;  // 3 sigma PES [nm] and baseline / DDOB
  double yc_baseline, yc_ddob;           // 3 sigma y_c [nm]
  double radius;                         // r of the loop with DDOBs (hidden_modes_unstable)
  double mu, mu_khz, mu_baseline;        // mu peak, where, and the baseline's
};
const ReportedCase kReported[] = {
    {"LT", 8.22, 6.66, 1.235, 7.12, 5.88, 0.9938, 1.34, 15.4, 1.37},
    {"RT", 7.82, 6.76, 1.158, 6.94, 6.06, 0.9938, 2.53, 5.3, 2.45},
    {"HT", 8.19, 7.14, 1.147, 7.42, 6.53, 0.9938, 5.01, 5.1, 4.82},
    {"LT+5", 8.06, 6.48, 1.245, 6.94, 5.70, 0.9937, 1.34, 15.4, 1.38},
    {"RT+5", 7.64, 6.55, 1.167, 6.75, 5.85, 0.9937, 2.54, 5.3, 2.47},
    {"HT+5", 7.99, 6.92, 1.155, 7.20, 6.30, 0.9937, 5.06, 5.1, 4.86},
    {"LT-5", 8.39, 6.87, 1.222, 7.31, 6.09, 0.9938, 1.34, 15.4, 1.40},
    {"RT-5", 8.03, 7.00, 1.147, 7.16, 6.30, 0.9938, 2.54, 5.3, 2.47},
    {"HT-5", 8.42, 7.40, 1.138, 7.66, 6.79, 0.9938, 5.03, 5.1, 4.83},
};

int line_of(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  REQUIRE(at != std::string::npos);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

std::filesystem::path fresh_ieej_directory(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("qshape-ieej-test-" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

std::string error_of_run(const std::string& text, const std::filesystem::path& dir) {
  try {
    (void)qe::run_ieej_case_study(qe::parse_case_study_config(text, "ieej-short.toml"), dir);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("the shipped IEEJ config describes the benchmark case", "[ieej][config]") {
  const qe::CaseStudyConfig c =
      qe::parse_case_study_config(shipped_config_text(), "ieej-benchmark.toml");
  CHECK(c.plant == qe::PlantModel::ieej_benchmark);
  CHECK(c.sample_rate_hz == 50400.0);
  CHECK(c.q1.auto_center);
  CHECK(c.q2.auto_center);
  CHECK(c.ieej.nominal_case == "RT");
  CHECK(c.ieej.cases.size() == 9);
  CHECK(c.ieej.substeps == 10);
  CHECK(c.settle_samples + c.samples == 55440);  // the benchmark's 1.1 s
  CHECK_THAT(c.locate("ieej.pzt_search_hz"), Catch::StartsWith("ieej-benchmark.toml:"));
}

TEST_CASE("the shortened IEEJ case reproduces the reported 9-case table", "[ieej][case_study]") {
  const auto dir = fresh_ieej_directory("run");
  const qe::CaseStudyConfig config = qe::parse_case_study_config(shortened_text(), "short.toml");
  int progress_calls = 0;
  const qe::IeejCaseStudySummary s = qe::run_ieej_case_study(
      config, dir, [&progress_calls](const qe::CaseStudyProgress&) { ++progress_calls; });
  INFO(qe::ieej_summary_text(s));
  CHECK(progress_calls == 7 + 9);  // steps 1-5, 7, 8, and one line per case in step 6
  REQUIRE(s.cases.size() == 9);
  for (const qe::IeejCaseRow& r : s.cases) {
    INFO("case " << r.name);
    std::printf(
        "ieej %-5s PES %.3f -> %.3f (ratio %.4f) y_c %.3f -> %.3f pzt %.2f -> %.2f r %.5f "
        "(baseline %.5f) mu %.3f at %.0f Hz (baseline %.3f)\n",
        r.name.c_str(), r.pes_3sigma_baseline_nm, r.pes_3sigma_ddob_nm, r.pes_ratio,
        r.position_3sigma_baseline_nm, r.position_3sigma_ddob_nm, r.pzt_max_baseline_nm,
        r.pzt_max_ddob_nm, r.ddob_poles.spectral_radius_without_copies,
        r.baseline_poles.spectral_radius_without_copies, r.mu_peak, r.mu_peak_hz,
        r.mu_baseline_peak);
    CHECK(r.simulated);
    CHECK(std::isfinite(r.pes_3sigma_baseline_nm));
    CHECK(std::isfinite(r.pes_3sigma_ddob_nm));
    CHECK(std::isfinite(r.pes_ratio));
    CHECK(std::isfinite(r.position_3sigma_ddob_nm));
    CHECK(std::isfinite(r.pzt_max_ddob_nm));
    CHECK(std::isfinite(r.mu_peak));
    CHECK(r.pes_3sigma_baseline_nm > 0.0);
    CHECK(r.pes_3sigma_ddob_nm > 0.0);
    CHECK(r.baseline_poles.verdict == qshape::filters::NominalStabilityVerdict::stable);
    // Against the report's full run (kReported). Tolerances, and why:
    //  - 3 sigma (PES, y_c): 6 %. The record here is 8192 samples (0.16 s) instead of 50 400, so
    //    the sample standard deviation of these narrow-band records moves by a few % (3 to 5 %
    //    seen), and Q2's centre is one Welch bin away (below).
    //  - the ratio of two such 3 sigma: 8 % (their errors add; 5 to 7 % seen).
    //  - r of the loop with DDOBs: 1e-4. It is Q1's notch radius 1 - pi 100 / 50400, a design
    //    value independent of the record: the printed 4 digits, and the one-bin shift of Q2.
    //  - mu peaks: this run's grid has 400 points instead of 1500 (about 2 % apart), so a peak
    //    found on it is at most the report's (+ its rounding) and may miss the top of a narrow
    //    resonance by up to 8 % (5 to 6 % seen); its frequency is within 2 % + the printed 0.05
    //    kHz.
    const ReportedCase* reported = nullptr;
    for (const ReportedCase& c : kReported)
      if (r.name == c.name) reported = &c;
    REQUIRE(reported != nullptr);
    CHECK(r.pes_3sigma_baseline_nm == Approx(reported->pes_baseline).epsilon(0.06));
    CHECK(r.pes_3sigma_ddob_nm == Approx(reported->pes_ddob).epsilon(0.06));
    CHECK(r.pes_ratio == Approx(reported->ratio).epsilon(0.08));
    CHECK(r.position_3sigma_baseline_nm == Approx(reported->yc_baseline).epsilon(0.06));
    CHECK(r.position_3sigma_ddob_nm == Approx(reported->yc_ddob).epsilon(0.06));
    CHECK(r.ddob_poles.verdict == qshape::filters::NominalStabilityVerdict::hidden_modes_unstable);
    CHECK(r.ddob_poles.spectral_radius_without_copies == Approx(reported->radius).margin(1e-4));
    // The baseline loops: radius 0.9895 to 0.9925 (printed digits).
    CHECK(r.baseline_poles.spectral_radius_without_copies >= 0.9895 - 5e-5);
    CHECK(r.baseline_poles.spectral_radius_without_copies <= 0.9925 + 5e-5);
    CHECK(r.mu_peak <= reported->mu + 0.005);
    CHECK(r.mu_peak >= 0.92 * reported->mu);
    CHECK(r.mu_baseline_peak <= reported->mu_baseline + 0.005);
    CHECK(r.mu_baseline_peak >= 0.92 * reported->mu_baseline);
    CHECK(std::abs(r.mu_peak_hz - 1000.0 * reported->mu_khz) <=
          0.02 * 1000.0 * reported->mu_khz + 50.0);
  }
  // Design values that do not depend on the record length match the report to its printed
  // digits: m1 = 3, P̂1's error 0.85 % to 3 kHz, P̂2's 3.4e-5 to 8 kHz, both Q optimal with
  // n_k = 24, Theorem 1's verdict hidden_modes_unstable.
  CHECK(s.m1 == 3);
  CHECK(s.m2 == 1);
  CHECK(s.p1_hat_max_relative_error == Approx(0.0085).margin(5e-5));
  CHECK(s.p2_hat_max_relative_error == Approx(3.4e-5).margin(5e-7));
  CHECK(s.p1_hat_band_hz == 3000.0);
  CHECK(s.p2_hat_band_hz == 8000.0);
  CHECK(s.q1.status == "optimal");
  CHECK(s.q2.status == "optimal");
  CHECK(s.q1.n_k == 24);
  CHECK(s.q2.n_k == 24);
  CHECK(s.theorem1_verdict == "hidden_modes_unstable");
  // The centres are Welch bins of the baseline PES: 246 and 6669 Hz in the report (L = 4096);
  // here L = 2048, whose bins are fs / 2048 = 24.6 Hz apart, so within one bin.
  const double bin_hz = config.sample_rate_hz / 2048.0;
  CHECK(std::abs(s.band1.center_hz - 246.0) <= bin_hz);
  CHECK(std::abs(s.band2.center_hz - 6669.0) <= bin_hz);
  std::printf(
      "ieej design: m1 %d m2 %d P1 err %.5g P2 err %.5g bands %.2f %.2f Hz, gamma %.8g "
      "%.8g, status %s %s, theorem 1 %s r %.5f\n",
      s.m1, s.m2, s.p1_hat_max_relative_error, s.p2_hat_max_relative_error, s.band1.center_hz,
      s.band2.center_hz, s.q1.gamma, s.q2.gamma, s.q1.status.c_str(), s.q2.status.c_str(),
      s.theorem1_verdict.c_str(), s.theorem1_spectral_radius);
  // The bands lie at the baseline PES peaks, inside their search ranges.
  CHECK(s.band1.automatic);
  CHECK(s.band1.center_hz >= config.ieej.vcm_search_low_hz);
  CHECK(s.band1.center_hz <= config.ieej.vcm_search_high_hz);
  CHECK(s.band2.center_hz >= config.ieej.pzt_search_low_hz);
  CHECK(s.band2.center_hz <= config.ieej.pzt_search_high_hz);
  CHECK(s.q1.db_dc <= config.dc_db + 1e-4);
  CHECK(s.q2.db_dc <= config.dc_db + 1e-4);
  CHECK(s.q1.db_nyquist <= config.nyquist_db + 1e-4);
  CHECK(s.q2.db_nyquist <= config.nyquist_db + 1e-4);
  CHECK(s.q1.verification == "passed");
  CHECK(s.q2.verification == "passed");

  // The CSV and JSON tables hold the 9 rows; the figures it lists exist.
  std::ifstream csv(dir / "ieej_cases.csv");
  REQUIRE(csv.good());
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  CHECK(lines == 10);
  std::ifstream in(dir / "summary.json");
  REQUIRE(in.good());
  const nlohmann::json j = nlohmann::json::parse(in);
  REQUIRE(j["cases"].size() == 9);
  for (const auto& row : j["cases"]) {
    CHECK(row["pes_3sigma_baseline"].is_number());
    CHECK(row["pes_3sigma_ddob"].is_number());
    CHECK(row["mu_peak"].is_number());
    CHECK(row["stability_verdict"].is_string());
  }
  CHECK(j["cases"][1]["case"] == "RT");
  REQUIRE(j["figures"].size() == 5);  // 5 figures x png
  for (const auto& f : j["figures"]) {
    const auto path = dir / f.get<std::string>();
    CHECK(std::filesystem::exists(path));
    CHECK(std::filesystem::file_size(path) > 1000);
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("IEEJ config errors name the key and the line", "[ieej][config]") {
  CHECK(config_error("[q1]\ncenter_hz = \"auto\"\n") ==
        "bad.toml:2: key 'q1.center_hz': \"auto\" needs plant.model = \"ieej_benchmark\" (set a "
        "centre in Hz)");
  CHECK(config_error("[q2]\ncenter_hz = \"peak\"\n") ==
        "bad.toml:2: key 'q2.center_hz': expected a positive number (Hz) or \"auto\"");
  CHECK(config_error("[ieej]\nsubsteps = 4\n") ==
        "bad.toml:2: key 'ieej.substeps': only used with plant.model = \"ieej_benchmark\"");
  CHECK_THAT(config_error("[plant]\nmodel = \"ieej\"\n"),
             Catch::StartsWith("bad.toml:2: key 'plant.model': expected \"paper\"") &&
                 Catch::Contains("\"ieej_benchmark\""));
  const std::string ieej = shipped_config_text();
  const int seed_line = static_cast<int>(std::count(ieej.begin(), ieej.end(), '\n')) + 3;
  CHECK_THAT(config_error(ieej + "\n[disturbance]\nseed = 3\n"),
             Catch::StartsWith("bad.toml:" + std::to_string(seed_line) +
                               ": key 'disturbance.seed': not used with plant.model"));
  const std::string reversed = with_value(ieej, "ieej", "vcm_search_hz", "[3000.0, 100.0]");
  CHECK(config_error(reversed) ==
        "bad.toml:" + std::to_string(line_of(reversed, "vcm_search_hz =")) +
            ": key 'ieej.vcm_search_hz': expected [low, high] with low < high (Hz)");
  CHECK_THAT(config_error(with_value(ieej, "ieej", "substeps", "0")),
             Catch::Contains("key 'ieej.substeps': expected an integer in [1, 1000], got 0"));
}

TEST_CASE("IEEJ run-time config errors name the key, with nothing written", "[ieej][config]") {
  const auto dir = fresh_ieej_directory("bad-keys");
  const std::string text = shortened_text();
  SECTION("an unknown case") {
    const std::string t = with_value(text, "ieej", "cases", "[\"RT\", \"XT\"]");
    const std::string what = error_of_run(t, dir);
    CHECK_THAT(what, Catch::StartsWith("ieej-short.toml:" + std::to_string(line_of(t, "cases =")) +
                                       ": key 'ieej.cases': no case 'XT'"));
    CHECK_THAT(what, Catch::Contains("Nothing was written"));
  }
  SECTION("the nominal case not run") {
    const std::string t = with_value(text, "ieej", "nominal_case", "\"HT\"");
    CHECK_THAT(error_of_run(with_value(t, "ieej", "cases", "[\"RT\"]"), dir),
               Catch::Contains("key 'ieej.nominal_case': case 'HT' is not among the cases run"));
  }
  SECTION("a sample rate that is not the benchmark's") {
    const std::string t = with_value(text, "plant", "sample_rate_hz", "50000");
    CHECK_THAT(
        error_of_run(t, dir),
        Catch::StartsWith("ieej-short.toml:" + std::to_string(line_of(t, "sample_rate_hz =")) +
                          ": key 'plant.sample_rate_hz': expected 50400"));
  }
  SECTION("a missing data file") {
    const std::string t = with_value(text, "ieej", "data_file", "\"/nonexistent/ieej.json\"");
    CHECK_THAT(error_of_run(t, dir), Catch::Contains("key 'ieej.data_file'") &&
                                         Catch::Contains("cannot open '/nonexistent/ieej.json'"));
  }
  CHECK_FALSE(std::filesystem::exists(dir));
}

TEST_CASE("an infeasible IEEJ Q specification names the key and the smallest feasible n_k",
          "[ieej][case_study]") {
  const auto dir = fresh_ieej_directory("infeasible");
  const std::string t = with_value(shortened_text(), "q2", "n_k", "0");
  const std::string what = error_of_run(t, dir);
  CHECK_THAT(what, Catch::StartsWith("ieej-short.toml:" + std::to_string(line_of(t, "n_k = 0")) +
                                     ": key 'q2.n_k'"));
  CHECK_THAT(what, Catch::Contains("is infeasible"));
  CHECK_THAT(what, Catch::Contains("Set q2.n_k to at least"));
  CHECK_THAT(what, Catch::Contains("Nothing was written"));
  CHECK_FALSE(std::filesystem::exists(dir));
}

TEST_CASE("an unstable IEEJ design names the Q keys and what to change", "[ieej][case_study]") {
  // A VCM DDOB passband of 2 kHz reaches past the band where P̂1 holds (3 kHz): with the
  // benchmark's RT plant the loop is unstable, although Theorem 1 (P = P̂) is satisfied. The
  // nominal case alone is run: the design and its check need no other case.
  const auto dir = fresh_ieej_directory("unstable");
  std::string t = with_value(shortened_text(), "q1", "bandwidth_hz", "2000.0");
  t = with_value(t, "ieej", "cases", "[\"RT\"]");
  const std::string what = error_of_run(t, dir);
  CHECK_THAT(what, Catch::StartsWith("the DDOB designed on the nominal case RT makes the "
                                     "benchmark's RT loop unstable"));
  CHECK_THAT(what, Catch::Contains("Change the Q specification: ieej-short.toml:" +
                                   std::to_string(line_of(t, "center_hz = \"auto\"")) +
                                   ": key 'q1.center_hz' (auto: "));
  CHECK_THAT(what, Catch::Contains(
                       "ieej-short.toml:" + std::to_string(line_of(t, "bandwidth_hz = 2000.0")) +
                       ": key 'q1.bandwidth_hz'"));
  CHECK_THAT(what, Catch::Contains("key 'constraints.extra'; or switch a DDOB off with "
                                   "q1.enabled / q2.enabled = false"));
  CHECK_THAT(what, Catch::Contains("Nothing was written"));
  CHECK_FALSE(std::filesystem::exists(dir));
}

TEST_CASE("an IEEJ run that fails while writing says what was written", "[ieej][case_study]") {
  // A directory where the second table goes makes its atomic rename fail after the first table
  // was written.
  const auto dir = fresh_ieej_directory("half-written");
  std::filesystem::create_directories(dir / "ieej_three_sigma.csv");
  std::string t = with_value(shortened_text(), "output", "figures", "false");
  t = with_value(t, "ieej", "cases", "[\"RT\"]");
  try {
    (void)qe::run_ieej_case_study(qe::parse_case_study_config(t, "ieej-short.toml"), dir);
    FAIL("expected a failure");
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    CHECK_THAT(what, Catch::StartsWith("step 7 (figures): "));
    CHECK_THAT(what, Catch::Contains("before the failure (1 files): ieej_pes_spectra.csv."));
    CHECK_THAT(what, Catch::Contains("Not written: the remaining figures, ieej_cases.csv and "
                                     "summary.json"));
  }
  CHECK(std::filesystem::exists(dir / "ieej_pes_spectra.csv"));
  CHECK_FALSE(std::filesystem::exists(dir / "summary.json"));
  CHECK_FALSE(std::filesystem::exists(dir / "ieej_cases.csv"));
  std::filesystem::remove_all(dir);
}
