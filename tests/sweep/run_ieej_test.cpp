// Sweep base "run" on the IEEJ benchmark (experiments/sweeps/ieej-cases.toml): every point is one
// case against the DDOB designed on the nominal case. The reference is the second route through
// the same job: the IEEJ case study itself (run_ieej_case_study, as `qshape run` runs it) on the
// same config, whose table of the cases, summary.json and ieej_sensitivity.csv give the expected
// numbers. Shortened: 8192 analysed samples, a 300-point grid, three of the nine cases.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "case_study/ieej_case_study.hpp"
#include "config/case_study_config.hpp"
#include "scratch_files.hpp"
#include "sweep/point_evaluator.hpp"
#include "sweep/sweep_output.hpp"
#include "sweep/sweep_runner.hpp"
#include "sweep/sweep_spec.hpp"

using namespace qshape::experiments;
using nlohmann::json;
using qshape::sweep_test::read_text;

namespace {

std::filesystem::path ieej_scratch(const std::string& name) {
  return qshape::sweep_test::fresh_scratch_dir("sweepieej", name);
}

const std::filesystem::path kIeejConfig =
    std::filesystem::path(QSHAPE_SOURCE_DIR) / "experiments" / "configs" / "ieej-benchmark.toml";

SweepSpec load_ieej_sweep(const std::filesystem::path& dir, const std::string& sweep_text) {
  std::ofstream(dir / "s.toml") << sweep_text;
  return load_sweep_spec(dir / "s.toml", &describe_experiment);
}

std::vector<SweepRow> run_ieej_sweep(const SweepSpec& spec, const std::filesystem::path& out,
                                     int jobs) {
  return qshape::sweep_test::run_and_read_rows(spec, out, jobs);
}

// A number of the case study (NaN as null, as the sweep records it).
json number(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

// Exactly the case study's value: the same computation on the same inputs.
void check_equal(const json& metric, const json& reference, const char* name) {
  INFO(name << ": sweep " << metric.dump() << ", case study " << reference.dump());
  REQUIRE(metric.is_number());
  REQUIRE(reference.is_number());
  CHECK(metric.get<double>() == reference.get<double>());
}

// max_f (s_ddob_db - s_baseline_db), max s_ddob_db and max s_baseline_db with their frequencies,
// from the case study's ieej_sensitivity.csv (the nominal case).
struct CsvPeaks {
  double amplification_db = -INFINITY, amplification_hz = 0.0;
  double s_ddob_db = -INFINITY, s_ddob_hz = 0.0, s_baseline_db = -INFINITY;
};

CsvPeaks sensitivity_peaks(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  REQUIRE(line == "frequency_hz,s_baseline_db,s_ddob_db");
  CsvPeaks p;
  int rows = 0;
  while (std::getline(in, line)) {
    double f = 0, sb = 0, sd = 0;
    char comma = 0;
    std::istringstream row(line);
    row >> f >> comma >> sb >> comma >> sd;
    ++rows;
    if (sd - sb > p.amplification_db) {
      p.amplification_db = sd - sb;
      p.amplification_hz = f;
    }
    if (sd > p.s_ddob_db) {
      p.s_ddob_db = sd;
      p.s_ddob_hz = f;
    }
    p.s_baseline_db = std::max(p.s_baseline_db, sb);
  }
  REQUIRE(rows == 300);
  return p;
}

void check_close(const json& metric, double reference, const char* name) {
  INFO(name << ": sweep " << metric.dump() << ", ieej_sensitivity.csv " << reference);
  REQUIRE(metric.is_number());
  CHECK(metric.get<double>() == Approx(reference).epsilon(1e-9).margin(1e-9));
}

const char* kMetrics =
    "metrics = [\"stable\", \"stability_verdict\", \"spectral_radius\", \"mu_peak\", "
    "\"mu_peak_hz\", \"mu_baseline_peak\", \"pes_3sigma_baseline\", \"pes_3sigma_ddob\", "
    "\"pes_reduction_ratio\", \"position_3sigma_baseline\", \"position_3sigma_ddob\", "
    "\"pzt_max_baseline\", \"pzt_max_ddob\", \"q1_center_hz\", \"q2_center_hz\", \"q1_depth_db\", "
    "\"q1_s_ddob_db\", \"q1_s_baseline_db\", \"q2_depth_db\", \"q2_s_ddob_db\", \"peak_db\", "
    "\"peak_hz\", \"s_peak_db_ddob\", \"s_peak_hz_ddob\", \"s_peak_db_baseline\", \"q1_status\", "
    "\"q1_gamma\", \"q1_db_dc\", \"q1_db_nyquist\", \"q1_hinf_sensitivity_factor\", "
    "\"q2_status\", \"q2_gamma\", \"q2_db_nyquist\", \"q2_iterations\", "
    "\"spectrum_outside_ddob\"]\n";

}  // namespace

TEST_CASE("IEEJ sweep rows equal the IEEJ case study's rows", "[sweep][run][ieej]") {
  const auto dir = ieej_scratch("rows");
  // Two cases around the nominal RT, the nominal last: the design is shared, whatever order.
  const SweepSpec spec =
      load_ieej_sweep(dir, std::string("name = \"ieej\"\nbase = \"run\"\n") + kMetrics +
                               "[parameters]\nconfig = \"" + kIeejConfig.string() +
                               "\"\nsamples = 8192\nfrequency_points = 300\n"
                               "[axes]\nplant = [\"HT-5\", \"LT\", \"RT\"]\n");
  const auto rows = run_ieej_sweep(spec, dir / "two", 2);
  REQUIRE(rows.size() == 3);

  // The case study on the same config (what `qshape run` writes, without the figures).
  CaseStudyConfig config = load_case_study_config(kIeejConfig);
  config.samples = 8192;
  config.frequency_points = 300;
  config.figures = false;
  config.ieej.cases = {"LT", "RT", "HT-5"};
  const IeejCaseStudySummary study = run_ieej_case_study(config, dir / "run");
  const json summary = json::parse(read_text(dir / "run" / "summary.json"));
  REQUIRE(study.cases.size() == 3);
  REQUIRE(study.band1.enabled);
  REQUIRE(study.band2.enabled);

  const char* names[] = {"HT-5", "LT", "RT"};
  const int in_study[] = {2, 0, 1};  // the row of each point in the case study's table
  for (int i = 0; i < 3; ++i) {
    INFO("point " << i << ", case " << names[i]);
    const SweepRow& row = rows[static_cast<std::size_t>(i)];
    const IeejCaseRow& r = study.cases[static_cast<std::size_t>(in_study[i])];
    const json& s = summary["cases"][static_cast<std::size_t>(in_study[i])];
    REQUIRE(row.axes["plant"] == names[i]);
    REQUIRE(r.name == names[i]);
    REQUIRE(s["case"] == names[i]);
    // Every case is stable with the bounds of ieej-benchmark.toml (its comment on the LT cases).
    REQUIRE(r.stable);
    REQUIRE(row.status == "ok");
    CHECK(row.message.empty());
    const json& m = row.metrics;
    CHECK(m["stable"] == true);
    CHECK(m["stability_verdict"] == s["stability_verdict"]);
    check_equal(m["spectral_radius"], s["spectral_radius"], "spectral_radius");
    check_equal(m["mu_peak"], number(r.mu_peak), "mu_peak");
    check_equal(m["mu_peak_hz"], number(r.mu_peak_hz), "mu_peak_hz");
    check_equal(m["mu_baseline_peak"], number(r.mu_baseline_peak), "mu_baseline_peak");
    check_equal(m["pes_3sigma_baseline"], number(r.pes_3sigma_baseline_nm), "pes_3sigma_baseline");
    check_equal(m["pes_3sigma_ddob"], number(r.pes_3sigma_ddob_nm), "pes_3sigma_ddob");
    check_equal(m["pes_reduction_ratio"], number(r.pes_ratio), "pes_reduction_ratio");
    check_equal(m["pes_3sigma_ddob"], s["pes_3sigma_ddob"], "pes_3sigma_ddob (summary.json)");
    check_equal(m["position_3sigma_baseline"], number(r.position_3sigma_baseline_nm),
                "position_3sigma_baseline");
    check_equal(m["position_3sigma_ddob"], number(r.position_3sigma_ddob_nm),
                "position_3sigma_ddob");
    check_equal(m["pzt_max_baseline"], number(r.pzt_max_baseline_nm), "pzt_max_baseline");
    check_equal(m["pzt_max_ddob"], number(r.pzt_max_ddob_nm), "pzt_max_ddob");
    // The design of the nominal case: the same in every row.
    check_equal(m["q1_center_hz"], summary["vcm_ddob"]["center_hz"], "q1_center_hz");
    check_equal(m["q2_center_hz"], summary["pzt_ddob"]["center_hz"], "q2_center_hz");
    CHECK(m["q1_status"] == summary["vcm_ddob"]["q_status"]);
    CHECK(m["q2_status"] == summary["pzt_ddob"]["q_status"]);
    check_equal(m["q1_gamma"], summary["vcm_ddob"]["gamma"], "q1_gamma");
    check_equal(m["q2_gamma"], summary["pzt_ddob"]["gamma"], "q2_gamma");
    check_equal(m["q1_db_dc"], summary["vcm_ddob"]["db_dc"], "q1_db_dc");
    check_equal(m["q1_db_nyquist"], summary["vcm_ddob"]["db_nyquist"], "q1_db_nyquist");
    check_equal(m["q2_db_nyquist"], summary["pzt_ddob"]["db_nyquist"], "q2_db_nyquist");
    check_equal(m["q1_hinf_sensitivity_factor"], summary["vcm_ddob"]["hinf_sensitivity_factor"],
                "q1_hinf_sensitivity_factor");
    CHECK(m["q2_iterations"].get<int>() > 0);
    // |S| at the DDOB centres, with and without the DDOBs.
    const json& at = s["sensitivity_at_centers_db"];
    check_equal(m["q1_s_ddob_db"], at["vcm_ddob"]["ddob"], "q1_s_ddob_db");
    check_equal(m["q1_s_baseline_db"], at["vcm_ddob"]["baseline"], "q1_s_baseline_db");
    check_equal(
        m["q1_depth_db"],
        json(at["vcm_ddob"]["ddob"].get<double>() - at["vcm_ddob"]["baseline"].get<double>()),
        "q1_depth_db");
    check_equal(m["q2_s_ddob_db"], at["pzt_ddob"]["ddob"], "q2_s_ddob_db");
    check_equal(
        m["q2_depth_db"],
        json(at["pzt_ddob"]["ddob"].get<double>() - at["pzt_ddob"]["baseline"].get<double>()),
        "q2_depth_db");
    // The DDOBs attenuate at their centres (depth < 0) on every case, as designed on RT.
    CHECK(m["q1_depth_db"].get<double>() < 0.0);
    CHECK(m["q2_depth_db"].get<double>() < 0.0);
    // The paper plant's spectrum check has no IEEJ counterpart.
    CHECK(m["spectrum_outside_ddob"].is_null());
  }
  // The sensitivity curves of the nominal case RT (the case study writes that one's).
  const CsvPeaks peaks = sensitivity_peaks(dir / "run" / "ieej_sensitivity.csv");
  const json& rt = rows[2].metrics;
  check_close(rt["peak_db"], peaks.amplification_db, "peak_db");
  check_close(rt["peak_hz"], peaks.amplification_hz, "peak_hz");
  check_close(rt["s_peak_db_ddob"], peaks.s_ddob_db, "s_peak_db_ddob");
  check_close(rt["s_peak_hz_ddob"], peaks.s_ddob_hz, "s_peak_hz_ddob");
  check_close(rt["s_peak_db_baseline"], peaks.s_baseline_db, "s_peak_db_baseline");
  // The cases differ: the plant axis reaches the loop.
  CHECK(rows[0].metrics["pes_3sigma_baseline"] != rows[1].metrics["pes_3sigma_baseline"]);
  CHECK(rows[0].metrics["mu_peak"] != rows[2].metrics["mu_peak"]);

  // One job gives the same files (there, the design is built by the one worker).
  run_ieej_sweep(spec, dir / "one", 1);
  CHECK(read_text(dir / "one" / "points.csv") == read_text(dir / "two" / "points.csv"));
  CHECK(read_text(dir / "one" / "points.jsonl") == read_text(dir / "two" / "points.jsonl"));
}

TEST_CASE("IEEJ sweep: plant cases that are unknown or of the other plant", "[sweep][run][ieej]") {
  const auto dir = ieej_scratch("bad");
  const std::string ieej = "\"" + kIeejConfig.string() + "\"";
  // An unknown case: the sweep is rejected when loaded, naming the key, its line and the case.
  CHECK_THROWS_WITH(
      make_point_evaluator(load_ieej_sweep(dir, "base = \"run\"\n[parameters]\nconfig = " + ieej +
                                                    "\n[axes]\nplant = [\"RT\", \"XT+5\"]\n")),
      Catch::Contains("s.toml:5") && Catch::Contains("key 'axes.plant'") &&
          Catch::Contains("parameter 'plant'") && Catch::Contains("unknown plant case 'XT+5'") &&
          Catch::Contains("\"HT-5\""));
  CHECK_THROWS_WITH(
      make_point_evaluator(load_ieej_sweep(
          dir, "base = \"run\"\n[parameters]\nconfig = " + ieej + "\nplant = \"rt\"\n")),
      Catch::Contains("s.toml:4") && Catch::Contains("parameters.plant") &&
          Catch::Contains("unknown plant case 'rt'"));

  // A case of the other plant model, or none for the benchmark: rows with status "invalid"
  // naming the parameter and its line (nothing is computed for them).
  const SweepSpec spec =
      load_ieej_sweep(dir,
                      "name = \"bad\"\nbase = \"run\"\ncombine = \"zip\"\nmetrics = [\"stable\"]\n"
                      "[axes]\nconfig = [\"builtin:paper\", " +
                          ieej + "]\nplant = [\"LT\", \"paper\"]\n");
  const auto rows = run_ieej_sweep(spec, dir / "out", 2);
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].status == "invalid");
  CHECK_THAT(rows[0].message, Catch::Contains("s.toml:7") && Catch::Contains("parameter 'plant'") &&
                                  Catch::Contains("'LT' is a case of the IEEJ benchmark"));
  CHECK(rows[0].metrics.value("stable", json()).is_null());
  CHECK(rows[1].status == "invalid");
  CHECK_THAT(rows[1].message, Catch::Contains("s.toml:7") && Catch::Contains("parameter 'plant'") &&
                                  Catch::Contains("\"paper\" is the paper's plant") &&
                                  Catch::Contains("ieej_benchmark"));

  const SweepSpec no_case =
      load_ieej_sweep(dir,
                      "name = \"none\"\nbase = \"run\"\nmetrics = [\"stable\"]\n"
                      "[parameters]\nconfig = " +
                          ieej + "\n[axes]\nq1_n_k = [16, 24]\n");
  const auto none = run_ieej_sweep(no_case, dir / "none", 1);
  REQUIRE(none.size() == 2);
  for (const auto& row : none) {
    CHECK(row.status == "invalid");
    CHECK_THAT(row.message, Catch::Contains("parameter 'plant'") &&
                                Catch::Contains("runs the IEEJ benchmark") &&
                                Catch::Contains("\"RT\""));
  }
}
