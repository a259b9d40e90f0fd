// Sweep base "run": every point is the case study of a run config with some keys overridden. The
// reference is the second route through the same job: `qshape run` on a config file that states
// the overrides, whose summary.json and fig5_sensitivity.csv give the expected numbers.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "scratch_files.hpp"
#include "sweep/point_evaluator.hpp"
#include "sweep/sweep_output.hpp"
#include "sweep/sweep_runner.hpp"
#include "sweep/sweep_spec.hpp"

using namespace qshape::experiments;
using nlohmann::json;
using qshape::sweep_test::read_text;

namespace {

std::filesystem::path base_scratch(const std::string& name) {
  return qshape::sweep_test::fresh_scratch_dir("sweeprun", name);
}

// A short run (8192 analysed samples, a 300-point grid, no figures and no Fig. 6 designs, which
// a sweep point skips): the sweep's base config.
const char* kShortRun =
    "[simulation]\nsamples = 8192\nsettle_samples = 1024\nwelch_segment_length = 1024\n"
    "[figure6]\nvcm_centers_hz = []\nma_centers_hz = []\n"
    "[output]\nfigures = false\nfrequency_points = 300\ntime_trace_samples = 100\n";

SweepSpec load_base_sweep(const std::filesystem::path& dir, const std::string& sweep_text) {
  std::ofstream(dir / "short.toml") << kShortRun;
  std::ofstream(dir / "s.toml") << sweep_text;
  return load_sweep_spec(dir / "s.toml", &describe_experiment);
}

std::vector<SweepRow> run_base_sweep(const SweepSpec& spec, const std::filesystem::path& out,
                                     int jobs) {
  return qshape::sweep_test::run_and_read_rows(spec, out, jobs);
}

// max_f (s_ddob_db - s_baseline_db) and its frequency, from the run's fig5_sensitivity.csv.
std::pair<double, double> largest_amplification(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header: frequency_hz,s_baseline_db,s_ddob_db
  double best = -INFINITY, where = 0.0;
  while (std::getline(in, line)) {
    double f = 0, sb = 0, sd = 0;
    char comma = 0;
    std::istringstream row(line);
    row >> f >> comma >> sb >> comma >> sd;
    if (sd - sb > best) {
      best = sd - sb;
      where = f;
    }
  }
  return {best, where};
}

void check_close(const json& metric, const json& reference, const char* name) {
  INFO(name << ": sweep " << metric.dump() << ", qshape run " << reference.dump());
  REQUIRE(metric.is_number());
  REQUIRE(reference.is_number());
  CHECK(metric.get<double>() == Approx(reference.get<double>()).epsilon(1e-9).margin(1e-12));
}

}  // namespace

TEST_CASE("run-base sweep points equal `qshape run` of the equivalent configs", "[sweep][run]") {
  const auto dir = base_scratch("direct");
  const SweepSpec spec = load_base_sweep(
      dir,
      "name = \"direct\"\nbase = \"run\"\ncombine = \"zip\"\n"
      "metrics = [\"stable\", \"stability_verdict\", \"spectral_radius\", \"mu_peak\", "
      "\"mu_peak_hz\", \"pes_3sigma_baseline\", \"pes_3sigma_ddob\", \"pes_reduction_ratio\", "
      "\"spectrum_outside_ddob\", \"q1_depth_db\", \"q1_s_ddob_db\", \"q1_s_baseline_db\", "
      "\"q2_depth_db\", \"peak_db\", \"peak_hz\", \"s_peak_db_ddob\", \"s_peak_hz_ddob\", "
      "\"s_peak_db_baseline\", \"q1_status\", \"q1_gamma\", \"q1_db_dc\", \"q1_db_nyquist\", "
      "\"q1_hinf_sensitivity_factor\", \"q1_db_other_center\", \"q1_constraint_margin_db\", "
      "\"q2_status\", \"q2_gamma\", \"q2_db_dc\", \"q2_iterations\"]\n"
      "[parameters]\nconfig = \"short.toml\"\n"
      "[axes]\nseed = [7, 8, 9]\nq1_bandwidth_hz = [300.0, 500.0, 400.0]\n"
      "q1_center_hz = [1000.0, 1200.0, 900.0]\nq2_enabled = [true, true, false]\n");
  const auto rows = run_base_sweep(spec, dir / "out", 2);
  REQUIRE(rows.size() == 3);

  struct Point {
    int seed;
    double bw, centre;
    bool q2;
    const char* key;  // the centre as summary.json's sensitivity_db prints it
  };
  const Point points[] = {{7, 300.0, 1000.0, true, "1000"},
                          {8, 500.0, 1200.0, true, "1200"},
                          {9, 400.0, 900.0, false, "900"}};
  const std::string cli = QSHAPE_CLI_PATH;
  for (int i = 0; i < 3; ++i) {
    INFO("point " << i);
    const Point& p = points[i];
    const auto config = dir / ("run" + std::to_string(i) + ".toml");
    std::ofstream(config) << kShortRun << "[q1]\ncenter_hz = " << p.centre
                          << "\nbandwidth_hz = " << p.bw
                          << "\n[q2]\nenabled = " << (p.q2 ? "true" : "false")
                          << "\n[disturbance]\nseed = " << p.seed << "\n";
    const auto out = dir / ("run" + std::to_string(i));
    REQUIRE(std::system(
                (cli + " run " + config.string() + " --out " + out.string() + " > /dev/null 2>&1")
                    .c_str()) == 0);
    const json s = json::parse(read_text(out / "summary.json"));
    const SweepRow& row = rows[i];
    REQUIRE(row.status == "ok");
    const json& m = row.metrics;
    CHECK(m["stable"] == s["stable"]);
    CHECK(m["stability_verdict"] == s["stability"]["verdict"]);
    check_close(m["spectral_radius"], s["stability"]["closed_loop_spectral_radius"],
                "spectral_radius");
    check_close(m["mu_peak"], s["mu_peak"], "mu_peak");
    check_close(m["mu_peak_hz"], s["mu_peak_hz"], "mu_peak_hz");
    check_close(m["pes_3sigma_baseline"], s["pes_3sigma_baseline"], "pes_3sigma_baseline");
    check_close(m["pes_3sigma_ddob"], s["pes_3sigma_ddob"], "pes_3sigma_ddob");
    check_close(m["pes_reduction_ratio"], s["pes_reduction_ratio"], "pes_reduction_ratio");
    check_close(m["spectrum_outside_ddob"], s["spectrum_check"]["outside_fraction_ddob"],
                "spectrum_outside_ddob");
    const json& at = s["sensitivity_db"][p.key];
    check_close(m["q1_s_ddob_db"], at["ddob"], "q1_s_ddob_db");
    check_close(m["q1_s_baseline_db"], at["baseline"], "q1_s_baseline_db");
    check_close(m["q1_depth_db"], json(at["ddob"].get<double>() - at["baseline"].get<double>()),
                "q1_depth_db");
    check_close(m["s_peak_db_ddob"], s["sensitivity_peak_db"]["ddob"], "s_peak_db_ddob");
    check_close(m["s_peak_hz_ddob"], s["sensitivity_peak_db"]["ddob_hz"], "s_peak_hz_ddob");
    check_close(m["s_peak_db_baseline"], s["sensitivity_peak_db"]["baseline"],
                "s_peak_db_baseline");
    const auto [amplification, amplification_hz] =
        largest_amplification(out / "fig5_sensitivity.csv");
    check_close(m["peak_db"], json(amplification), "peak_db");
    check_close(m["peak_hz"], json(amplification_hz), "peak_hz");
    CHECK(m["q1_status"] == s["q1"]["status"]);
    check_close(m["q1_gamma"], s["q1"]["gamma"], "q1_gamma");
    check_close(m["q1_db_dc"], s["q1_db_dc"], "q1_db_dc");
    check_close(m["q1_db_nyquist"], s["q1_db_nyquist"], "q1_db_nyquist");
    check_close(m["q1_hinf_sensitivity_factor"], s["q1"]["hinf_sensitivity_factor"],
                "q1_hinf_sensitivity_factor");
    // The design meets its bounds: DC, Nyquist, the extras of paper.toml, the other centre.
    CHECK(m["q1_constraint_margin_db"].get<double>() < 1e-4);
    if (p.q2) {
      check_close(m["q2_gamma"], s["q2"]["gamma"], "q2_gamma");
      check_close(m["q2_db_dc"], s["q2_db_dc"], "q2_db_dc");
      // other_center_db of paper.toml bounds |Q1| at the MA centre (3000 Hz).
      CHECK(m["q1_db_other_center"].get<double>() <= -60.0 + 1e-4);
      CHECK(m["q2_iterations"].get<int>() > 0);
    } else {
      CHECK(s["q2"]["status"] == "disabled");
      CHECK(m["q2_status"] == "disabled");
      CHECK(m["q2_gamma"].is_null());
      CHECK(m["q2_depth_db"].is_null());
      CHECK(m["q1_db_other_center"].is_null());
      CHECK(m["q2_iterations"].is_null());
    }
  }
  // The seed axis reaches the disturbance: the baseline PES differs from point to point.
  CHECK(rows[0].metrics["pes_3sigma_baseline"] != rows[1].metrics["pes_3sigma_baseline"]);
}

TEST_CASE("run-base sweep rows are the same for --jobs 1 and --jobs 2", "[sweep][run]") {
  const auto dir = base_scratch("jobs");
  const SweepSpec spec =
      load_base_sweep(dir,
                      "name = \"jobs\"\nbase = \"run\"\n"
                      "[parameters]\nconfig = \"short.toml\"\n"
                      "[axes]\nseed = [1, 2]\nq1_bandwidth_hz = [300.0, 600.0]\n");
  // Fresh evaluators: with two jobs the first points also build the shared plants concurrently.
  run_base_sweep(spec, dir / "one", 1);
  run_base_sweep(spec, dir / "two", 2);
  CHECK(read_text(dir / "one" / "points.csv") == read_text(dir / "two" / "points.csv"));
  CHECK(read_text(dir / "one" / "points.jsonl") == read_text(dir / "two" / "points.jsonl"));
  const auto rows = read_result_rows(dir / "one");
  REQUIRE(rows.size() == 4);
  for (const auto& row : rows) {
    CHECK(row.status == "ok");
    CHECK(row.metrics["stable"] == true);
    // Every default metric is recorded for an ok point (none is a timing).
    for (const auto& name : spec.metrics) CHECK(!row.metrics[name].is_null());
  }
  // Same seed, same disturbance: the baseline PES does not depend on the Q1 bandwidth.
  CHECK(rows[0].metrics["pes_3sigma_baseline"] == rows[1].metrics["pes_3sigma_baseline"]);
  CHECK(rows[0].metrics["pes_3sigma_ddob"] != rows[1].metrics["pes_3sigma_ddob"]);
}

TEST_CASE("run-base points that fail are rows with their status", "[sweep][run]") {
  const auto dir = base_scratch("status");
  // n_k = 1 leaves no free tap for the bounds (infeasible); a centre above Nyquist is invalid;
  // without the extra bounds near Nyquist the VCM DDOB destabilises the loop (paper.toml notes).
  const SweepSpec spec =
      load_base_sweep(dir,
                      "name = \"status\"\nbase = \"run\"\ncombine = \"zip\"\n"
                      "metrics = [\"stable\", \"mu_peak\", \"pes_3sigma_ddob\", "
                      "\"q1_gamma\", \"q1_status\"]\n"
                      "[parameters]\nconfig = \"short.toml\"\nq2_enabled = false\n"
                      "[axes]\nq1_n_k = [1, 16, 16, 16]\n"
                      "q1_center_hz = [1000.0, 20000.0, 1000.0, 1000.0]\n"
                      "constraints = [[], [], [], [[11000.0, -50.0], [12000.0, -50.0], "
                      "[12700.0, -50.0]]]\n");
  const auto rows = run_base_sweep(spec, dir / "out", 2);
  REQUIRE(rows.size() == 4);
  CHECK(rows[0].status == "infeasible");
  CHECK_THAT(rows[0].message, Catch::Contains("s.toml:9") && Catch::Contains("q1.n_k") &&
                                  Catch::Contains("at least"));
  CHECK(rows[0].metrics["q1_gamma"].is_null());
  CHECK(rows[1].status == "invalid");
  CHECK_THAT(rows[1].message, Catch::Contains("s.toml:10") && Catch::Contains("q1.center_hz") &&
                                  Catch::Contains("Nyquist"));
  CHECK(rows[2].status == "unstable");
  CHECK_THAT(rows[2].message, Catch::Contains("unstable"));
  CHECK(rows[2].metrics["stable"] == false);
  CHECK(rows[2].metrics["mu_peak"].get<double>() > 1.0);  // nor robustly stable
  CHECK(rows[2].metrics["q1_status"] == "optimal");
  CHECK(rows[2].metrics["pes_3sigma_ddob"].is_null());  // not simulated
  CHECK(rows[3].status == "ok");
  CHECK(rows[3].metrics["stable"] == true);

  // `qshape run` rejects the unstable configuration too, naming the keys to change.
  const auto config = dir / "unstable.toml";
  std::ofstream(config) << kShortRun << "[q2]\nenabled = false\n[constraints]\nextra = []\n";
  const auto err = dir / "err.txt";
  const std::string cli = QSHAPE_CLI_PATH;
  CHECK(std::system((cli + " run " + config.string() + " --out " + (dir / "u").string() +
                     " > /dev/null 2> " + err.string())
                        .c_str()) != 0);
  CHECK_THAT(read_text(err), Catch::Contains("unstable") && Catch::Contains("q1.center_hz"));
}

TEST_CASE("run-base `constraints` strings give the rows of the hz, db pairs", "[sweep][run]") {
  // The paper's extra |Q| bounds as pairs (the reference), as strings of both forms mixed with
  // a pair, and a sensitivity bound above Nyquist (invalid, named at the sweep file's line).
  const auto dir = base_scratch("bound_strings");
  const SweepSpec spec =
      load_base_sweep(dir,
                      "name = \"bounds\"\nbase = \"run\"\n"
                      "metrics = [\"stable\", \"q1_gamma\", \"q2_gamma\", "
                      "\"pes_3sigma_ddob\", \"q1_db_other_center\"]\n"
                      "[parameters]\nconfig = \"short.toml\"\n[axes]\nconstraints = [\n"
                      "  [[11000.0, -50.0], [12000.0, -50.0], [12700.0, -50.0]],\n"
                      "  [\"q:11000:-50\", \"12000:-50\", [12700.0, -50.0]],\n"
                      "  [\"sensitivity:20000:-6\"]]\n");
  const auto rows = run_base_sweep(spec, dir / "out", 2);
  REQUIRE(rows.size() == 3);
  REQUIRE(rows[0].status == "ok");
  CHECK(rows[1].status == "ok");
  CHECK(rows[1].metrics.dump() == rows[0].metrics.dump());
  CHECK(rows[2].status == "invalid");
  CHECK_THAT(rows[2].message, Catch::Contains("s.toml:7") &&
                                  Catch::Contains("constraints.extra[0].hz") &&
                                  Catch::Contains("outside [0, fs/2]"));
  // The CSV writes the bounds' text, which reads back with the same parser.
  const std::string csv = read_text(dir / "out" / "points.csv");
  CHECK_THAT(csv, Catch::Contains(",q:11000:-50 q:12000:-50 q:12700:-50,") &&
                      Catch::Contains(",sensitivity:20000:-6,"));
}

TEST_CASE("run-base sweep errors name the key and the line", "[sweep][run]") {
  const auto dir = base_scratch("errors");
  const auto bad = [&](const std::string& text) {
    const SweepSpec spec = load_base_sweep(dir, text);
    (void)make_point_evaluator(spec);
  };
  CHECK_THROWS_WITH(bad("base = \"run\"\n[axes]\nq1_f0_hz = [900.0]\n"),
                    Catch::Contains("s.toml:3") && Catch::Contains("axes.q1_f0_hz") &&
                        Catch::Contains("unknown axis"));
  // gamma is a metric of the qfilter base; the run base has q1_gamma and q2_gamma.
  CHECK_THROWS_WITH(bad("base = \"run\"\nmetrics = [\"stable\", \"gamma\"]\n"),
                    Catch::Contains("s.toml:2") && Catch::Contains("unknown metric 'gamma'") &&
                        Catch::Contains("'run'"));
  CHECK_THROWS_WITH(bad("base = \"run\"\n[parameters]\nbogus = 1\n"),
                    Catch::Contains("s.toml:3") && Catch::Contains("parameters.bogus"));
  CHECK_THROWS_WITH(
      bad("base = \"run\"\n\n[axes]\nq1_n_k = [8, 600]\n"),
      Catch::Contains("s.toml:4") && Catch::Contains("axes.q1_n_k") && Catch::Contains("[0, 512]"));
  CHECK_THROWS_WITH(bad("base = \"run\"\n[axes]\nq2_enabled = [1]\n"),
                    Catch::Contains("s.toml:3") && Catch::Contains("axes.q2_enabled") &&
                        Catch::Contains("true or false"));
  CHECK_THROWS_WITH(bad("base = \"run\"\n[axes]\nseed = [1.5]\n"),
                    Catch::Contains("axes.seed") && Catch::Contains("whole number"));
  CHECK_THROWS_WITH(bad("base = \"run\"\n[axes]\nplant = [\"paper\", \"ieej-9\"]\n"),
                    Catch::Contains("s.toml:3") && Catch::Contains("axes.plant") &&
                        Catch::Contains("unknown plant case 'ieej-9'"));
  CHECK_THROWS_WITH(bad("base = \"run\"\n[parameters]\nconstraints = [[1000.0]]\n"),
                    Catch::Contains("s.toml:3") && Catch::Contains("parameters.constraints"));
  CHECK_THROWS_WITH(bad("base = \"run\"\n[parameters]\nconstraints = [\"sensitivity:abc:-6\"]\n"),
                    Catch::Contains("s.toml:3") && Catch::Contains("parameters.constraints") &&
                        Catch::Contains("[\"KIND:HZ:DB\", ...]") &&
                        Catch::Contains("hz: 'abc' is not a number"));
  CHECK_THROWS_WITH(bad("base = \"run\"\n[axes]\nconstraints = [[[1.0, 2.0]], [\"band:1:2\"]]\n"),
                    Catch::Contains("s.toml:3") && Catch::Contains("axes.constraints") &&
                        Catch::Contains("unknown bound kind 'band'"));
  CHECK_THROWS_WITH(bad("base = \"run\"\n[parameters]\nconstraints = [[1000.0, nan]]\n"),
                    Catch::Contains("s.toml:3") && Catch::Contains("parameters.constraints") &&
                        Catch::Contains("finite"));
  CHECK_THROWS_WITH(bad("base = \"run\"\n[parameters]\nconfig = \"missing.toml\"\n"),
                    Catch::Contains("s.toml:3") && Catch::Contains("parameters.config") &&
                        Catch::Contains("missing.toml"));
  std::ofstream(dir / "broken.toml") << "[q1]\nn_k = \"many\"\n";
  CHECK_THROWS_WITH(bad("base = \"run\"\n[axes]\nconfig = [\"builtin:paper\", \"broken.toml\"]\n"),
                    Catch::Contains("s.toml:3") && Catch::Contains("axes.config") &&
                        Catch::Contains("broken.toml:2") && Catch::Contains("q1.n_k"));
}

TEST_CASE("a run-base sweep whose config changed is not resumed", "[sweep][run]") {
  const auto dir = base_scratch("resume");
  const std::string text =
      "name = \"resume\"\nbase = \"run\"\nmetrics = [\"stable\"]\n"
      "[parameters]\nconfig = \"short.toml\"\nq2_enabled = false\n";
  const SweepSpec spec = load_base_sweep(dir, text);
  const auto evaluator = make_point_evaluator(spec);
  run_sweep(spec, *evaluator, dir / "out", {});
  SweepRunOptions resume;
  resume.resume = true;
  // Unchanged: everything is taken from the directory.
  CHECK(run_sweep(spec, *evaluator, dir / "out", resume).resumed == 1);
  // The same sweep file over an edited config is another sweep.
  std::ofstream(dir / "short.toml") << kShortRun << "[disturbance]\nseed = 5\n";
  const SweepSpec edited = load_sweep_spec(dir / "s.toml", &describe_experiment);
  const auto edited_evaluator = make_point_evaluator(edited);
  CHECK_THROWS_WITH(run_sweep(edited, *edited_evaluator, dir / "out", resume),
                    Catch::Contains("holds another sweep"));
}
