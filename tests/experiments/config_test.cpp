// The case-study TOML config: the built-in paper values, overlays, and every kind of error naming
// the key and the file line.
#include <filesystem>
#include <fstream>
#include <string>
#include <variant>

#include <catch2/catch.hpp>

#include "config/case_study_config.hpp"
#include "config_error.hpp"
#include "qshape/filters/qdesign/frequency_bound.hpp"
#include "test_data.hpp"

namespace qe = qshape::experiments;
namespace qf = qshape::filters;
using qshape::testing::config_error;

TEST_CASE("the built-in config holds the paper's case study", "[config]") {
  const qe::CaseStudyConfig c = qe::default_case_study_config();
  // DSCC 2012 Sec. 5: fs = 7200 rpm x 220 sectors, m1 = 2, m2 = 1, Q1 1000 Hz / 400 Hz,
  // Q2 3000 Hz / 600 Hz, |Q| <= -50 dB at DC and Nyquist, Fig. 6 centres.
  CHECK(c.sample_rate_hz == 7200.0 / 60.0 * 220.0);
  CHECK(c.m1 == 2);
  CHECK(c.m2 == 1);
  CHECK(c.q1.center_hz == 1000.0);
  CHECK(c.q1.bandwidth_hz == 400.0);
  CHECK(c.q2.center_hz == 3000.0);
  CHECK(c.q2.bandwidth_hz == 600.0);
  CHECK(c.dc_db == -50.0);
  CHECK(c.nyquist_db == -50.0);
  CHECK(c.fig6_vcm_centers_hz == std::vector<double>{500.0, 900.0, 1500.0});
  CHECK(c.fig6_ma_centers_hz == std::vector<double>{2300.0, 3100.0, 3900.0});
  REQUIRE(c.disturbance.peaks.size() == 2);
  CHECK(c.disturbance.peaks[0].center_hz == 1000.0);
  CHECK(c.disturbance.peaks[1].center_hz == 3000.0);
  CHECK(c.formats.size() == 2);
  // The file in the source tree is the one compiled in.
  std::ifstream in(qshape::testing::source_dir() / "experiments" / "configs" / "paper.toml");
  REQUIRE(in.good());
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(text == std::string(qe::builtin_paper_toml()));
  CHECK_THAT(c.locate("q1.bandwidth_hz"), Catch::StartsWith("paper.toml (built-in):"));
}

TEST_CASE("a variant config overrides only the keys it sets", "[config]") {
  const qe::CaseStudyConfig c = qe::parse_case_study_config(
      "[q1]\ncenter_hz = 900\n\n[simulation]\nsamples = 50000\n", "variant.toml");
  CHECK(c.q1.center_hz == 900.0);  // an integer is accepted for a number
  CHECK(c.q1.bandwidth_hz == 400.0);
  CHECK(c.samples == 50000);
  CHECK(c.q2.center_hz == 3000.0);
  CHECK(c.locate("q1.center_hz") == "variant.toml:2: key 'q1.center_hz'");
  CHECK_THAT(c.locate("q2.center_hz"), Catch::StartsWith("paper.toml (built-in):"));
}

TEST_CASE("config errors name the key and the line", "[config]") {
  SECTION("unknown key in a table") {
    CHECK(config_error("[q1]\ncenter_hz = 900\nbw_hz = 400\n") ==
          "bad.toml:3: key 'q1.bw_hz': unknown key (known keys in [q1]: enabled, center_hz, "
          "bandwidth_hz, n_k)");
  }
  SECTION("unknown table") {
    CHECK_THAT(config_error("\n[q3]\ncenter_hz = 1\n"),
               Catch::StartsWith("bad.toml:2: key 'q3': unknown key"));
  }
  SECTION("unknown key in an array of tables") {
    CHECK_THAT(config_error("[[disturbance.peak]]\ncenter_hz = 1000\nbandwidth_hz = 100\nrms = 1\n"
                            "width = 3\n"),
               Catch::StartsWith("bad.toml:5: key 'disturbance.peak[0].width': unknown key"));
  }
  SECTION("wrong type") {
    CHECK(config_error("[q1]\n\nbandwidth_hz = \"wide\"\n") ==
          "bad.toml:3: key 'q1.bandwidth_hz': expected a positive number (Hz)");
    CHECK(config_error("[q2]\nn_k = 3.5\n") ==
          "bad.toml:2: key 'q2.n_k': expected an integer in [0, 512]");
    CHECK(config_error("[output]\nfigures = 1\n") ==
          "bad.toml:2: key 'output.figures': expected true or false");
    CHECK(config_error("q1 = 3\n") == "bad.toml:1: key 'q1': expected a table");
    CHECK(config_error("[output]\nformats = [\"png\", \"jpg\"]\n") ==
          "bad.toml:2: key 'output.formats[1]': expected \"png\" or \"svg\"");
  }
  SECTION("out of range") {
    CHECK(config_error("[q1]\nbandwidth_hz = -400\n") ==
          "bad.toml:2: key 'q1.bandwidth_hz': expected a positive number (Hz), got -400");
    CHECK(config_error("[plant]\nm1 = -1\n") ==
          "bad.toml:2: key 'plant.m1': expected an integer in [0, 16], got -1");
    CHECK(config_error("[simulation]\nwelch_overlap = 1.0\n") ==
          "bad.toml:2: key 'simulation.welch_overlap': expected a number in [0, 1), got 1");
    CHECK(config_error("[disturbance]\nseed = -5\n") ==
          "bad.toml:2: key 'disturbance.seed': expected an integer in [0, 9223372036854775807], "
          "got -5");
    CHECK(config_error("[q1]\ncenter_hz = inf\n") ==
          "bad.toml:2: key 'q1.center_hz': expected a positive number (Hz) (got a non-finite "
          "value)");
  }
  SECTION("cross-field checks") {
    CHECK_THAT(config_error("[q2]\ncenter_hz = 14000\n"),
               Catch::StartsWith("bad.toml:2: key 'q2.center_hz': expected a frequency below "
                                 "Nyquist"));
    CHECK_THAT(config_error("[q1]\nn_k = 0\n"),
               Catch::StartsWith("bad.toml:2: key 'q1.n_k': expected n_k + 1 >= plant.m1 = 2"));
    CHECK_THAT(config_error("[simulation]\nwelch_segment_length = 1000000\n"),
               Catch::StartsWith("bad.toml:2: key 'simulation.welch_segment_length': expected at "
                                 "most simulation.samples"));
    CHECK_THAT(config_error("[constraints]\nextra = [{ hz = 20000.0, db = -20.0 }]\n"),
               Catch::StartsWith("bad.toml:2: key 'constraints.extra[0].hz'"));
    CHECK_THAT(config_error("[constraints]\nextra = [{ hz = 2000.0 }]\n"),
               Catch::Contains("key 'constraints.extra[0].db': missing"));
  }
  SECTION("list elements and unset defaults are named at a line") {
    // An element of a list: the line of the list (paper.toml's fs = 26.4 kHz).
    CHECK_THAT(config_error("[figure6]\nvcm_centers_hz = [100, 20000]\n"),
               Catch::StartsWith("bad.toml:2: key 'figure6.vcm_centers_hz[1]': expected a "
                                 "frequency below Nyquist"));
    // A default of [ieej] set in no file, out of range for the sample rate the user gave.
    CHECK_THAT(config_error("[plant]\nmodel = \"ieej_benchmark\"\nsample_rate_hz = 5990\n[q1]\n"
                            "center_hz = 1000\n[q2]\ncenter_hz = 2000\nbandwidth_hz = 500\n"),
               Catch::StartsWith("bad.toml:3: key 'plant.sample_rate_hz': Nyquist") &&
                   Catch::Contains("default ieej.vcm_search_hz (up to 3000"));
  }
  SECTION("syntax error") {
    CHECK_THAT(config_error("[q1]\ncenter_hz = = 3\n"),
               Catch::StartsWith("bad.toml:2: TOML syntax error"));
  }
}

TEST_CASE("constraints.extra takes every bound kind as text or as a table", "[config]") {
  // The expected bounds are the literal numbers of the text; the paper's fs is 26.4 kHz.
  const qe::CaseStudyConfig c = qe::parse_case_study_config(
      "[constraints]\nextra = [\"sensitivity:3000:-6\", \"q:500:-20\", \"500:-20\",\n"
      "  { hz = 500, db = -20.0 }, { kind = \"Sensitivity\", hz = 0.1, db = 6 },\n"
      "  { kind = \"q\", hz = 13200.0, db = -50.5 }]\n",
      "kinds.toml");
  REQUIRE(c.extra_bounds.size() == 6);
  const auto* s0 = std::get_if<qf::SensitivityPointBound>(&c.extra_bounds[0]);
  REQUIRE(s0 != nullptr);
  CHECK(s0->hz == 3000.0);
  CHECK(s0->limit_db == -6.0);
  for (int i : {1, 2, 3}) {
    INFO("entry " << i);
    const auto* q = std::get_if<qf::QPointBound>(&c.extra_bounds[i]);
    REQUIRE(q != nullptr);
    CHECK(q->hz == 500.0);
    CHECK(q->limit_db == -20.0);
  }
  const auto* s4 = std::get_if<qf::SensitivityPointBound>(&c.extra_bounds[4]);
  REQUIRE(s4 != nullptr);
  CHECK(s4->hz == 0.1);  // the table's double, exactly, through the text parser
  CHECK(s4->limit_db == 6.0);
  const auto* q5 = std::get_if<qf::QPointBound>(&c.extra_bounds[5]);
  REQUIRE(q5 != nullptr);
  CHECK(q5->hz == 13200.0);
  CHECK(q5->limit_db == -50.5);
  CHECK(qf::to_string(c.extra_bounds[4]) == "sensitivity:0.1:6");
  CHECK(c.locate("constraints.extra[4].hz") == "kinds.toml:3: key 'constraints.extra[4].hz'");
  // The built-in list: |Q| tables.
  const qe::CaseStudyConfig paper = qe::default_case_study_config();
  REQUIRE(paper.extra_bounds.size() == 3);
  CHECK(qf::to_string(paper.extra_bounds[2]) == "q:12700:-50");
}

TEST_CASE("bad constraints.extra entries name the file, line and entry", "[config]") {
  CHECK_THAT(config_error("[constraints]\nextra = [\"sensitivity:abc:-6\"]\n"),
             Catch::StartsWith("bad.toml:2: key 'constraints.extra[0]': hz: 'abc' is not a "
                               "number") &&
                 Catch::Contains("KIND one of q, sensitivity"));
  CHECK_THAT(config_error("[constraints]\nextra = [\n  \"q:1:2\",\n  \"band:1:2\"]\n"),
             Catch::StartsWith("bad.toml:4: key 'constraints.extra[1]': unknown bound kind "
                               "'band' (known: q, sensitivity, q-band, sensitivity-band)"));
  CHECK_THAT(config_error("[constraints]\nextra = [{ kind = \"band\", hz = 1.0, db = 2.0 }]\n"),
             Catch::StartsWith("bad.toml:2: key 'constraints.extra[0]': unknown bound kind "
                               "'band'"));
  CHECK_THAT(config_error("[constraints]\nextra = [\"sensitivity:nan:-6\"]\n"),
             Catch::StartsWith("bad.toml:2: key 'constraints.extra[0]': hz: 'nan' is not a "
                               "finite number"));
  CHECK_THAT(config_error("[constraints]\nextra = [\"q:100:nan\"]\n"),
             Catch::StartsWith("bad.toml:2: key 'constraints.extra[0]': db: 'nan'"));
  CHECK_THAT(config_error("[constraints]\nextra = [{ hz = nan, db = -6.0 }]\n"),
             Catch::StartsWith("bad.toml:2: key 'constraints.extra[0].hz'") &&
                 Catch::Contains("non-finite"));
  CHECK_THAT(config_error("[constraints]\nextra = [{ kind = 3, hz = 1.0, db = 2.0 }]\n"),
             Catch::StartsWith("bad.toml:2: key 'constraints.extra[0].kind': expected a string"));
  CHECK_THAT(
      config_error("[constraints]\nextra = [3]\n"),
      Catch::StartsWith("bad.toml:2: key 'constraints.extra[0]': expected \"[KIND:]HZ:DB\""));
  // Above Nyquist (13.2 kHz): validate_bound's check, at the entry's line.
  CHECK_THAT(config_error("[constraints]\nextra = [\n  \"q:1:2\",\n  \"sensitivity:20000:-6\"]\n"),
             Catch::StartsWith("bad.toml:4: key 'constraints.extra[1].hz': 20000") &&
                 Catch::Contains("outside [0, fs/2]"));
  CHECK_THAT(config_error("[constraints]\nextra = [\"-1:-6\"]\n"),
             Catch::StartsWith("bad.toml:2: key 'constraints.extra[0].hz'"));
}

TEST_CASE("a config file that cannot be read is named", "[config]") {
  const auto missing = std::filesystem::temp_directory_path() / "qshape-no-such-config.toml";
  CHECK_THROWS_WITH(qe::load_case_study_config(missing),
                    Catch::Contains("qshape-no-such-config.toml"));
  const auto path = std::filesystem::temp_directory_path() / "qshape-config-test-variant.toml";
  {
    std::ofstream out(path);
    out << "# variant\n[q2]\nn_k = 99999\n";
  }
  CHECK_THROWS_WITH(qe::load_case_study_config(path),
                    Catch::Contains(path.string() + ":3: key 'q2.n_k'"));
  std::filesystem::remove(path);
}

TEST_CASE("constraints.extra takes band bounds as text and as { on, band_hz, db } tables",
          "[config][band]") {
  // The tables read by the reader shared with qfilter --spec; each compared with the parser's
  // reading of the equivalent text.
  const qe::CaseStudyConfig c = qe::parse_case_study_config(
      "[constraints]\nextra = [\"q-band:11000-13200:-50\",\n"
      "  { on = \"q\", band_hz = [11000, 13200], db = -50 },\n"
      "  { on = \"sensitivity\", band_hz = [100.5, 200], db = -6.5 },\n"
      "  { on = \"sensitivity\", hz = 3000, db = -6 },\n"
      "  { kind = \"sensitivity-band\", band_hz = [1, 2], db = 3 },\n"
      "  { hz = 500, db = -20 }]\n",
      "bands.toml");
  const std::vector<std::string> texts = {
      "q-band:11000-13200:-50", "q-band:11000-13200:-50", "sensitivity-band:100.5-200:-6.5",
      "sensitivity:3000:-6",    "sensitivity-band:1-2:3", "q:500:-20"};
  REQUIRE(c.extra_bounds.size() == texts.size());
  for (std::size_t i = 0; i < texts.size(); ++i) {
    INFO(texts[i]);
    const qf::FrequencyBound expected = qf::parse_frequency_bound(texts[i]);
    CHECK(c.extra_bounds[i].index() == expected.index());
    CHECK(qf::to_string(c.extra_bounds[i]) == qf::to_string(expected));
  }
  const auto* band = std::get_if<qf::SensitivityBandBound>(&c.extra_bounds[2]);
  REQUIRE(band != nullptr);
  CHECK(band->low_hz == 100.5);
  CHECK(band->high_hz == 200.0);
  CHECK(band->limit_db == -6.5);
}

TEST_CASE("bad band bounds in constraints.extra name the file, line and field", "[config][band]") {
  // fs 26.4 kHz (paper.toml): Nyquist 13.2 kHz.
  CHECK_THAT(config_error("[constraints]\nextra = [\n  { hz = 1, db = 2 },\n"
                          "  { on = \"q\", band_hz = [11000, 14000], db = -50 }]\n"),
             Catch::StartsWith("bad.toml:4: key 'constraints.extra[1].high_hz': 14000 Hz is "
                               "outside [0, fs/2]"));
  CHECK_THAT(config_error("[constraints]\nextra = [{ band_hz = [13000, 12000], db = -50 }]\n"),
             Catch::StartsWith("bad.toml:2: key 'constraints.extra[0]': the band 13000-12000 Hz "
                               "is empty"));
  CHECK_THAT(config_error("[constraints]\nextra = [{ band_hz = [500, 500], db = -50 }]\n"),
             Catch::StartsWith("bad.toml:2: key 'constraints.extra[0]': the band 500-500 Hz is "
                               "empty"));
  CHECK_THAT(config_error("[constraints]\nextra = [{ band_hz = [500], db = -50 }]\n"),
             Catch::StartsWith("bad.toml:2: key 'constraints.extra[0].band_hz': expected [F1, "
                               "F2]"));
  CHECK_THAT(config_error("[constraints]\nextra = [{ hz = 1, band_hz = [1, 2], db = -50 }]\n"),
             Catch::StartsWith("bad.toml:2: key 'constraints.extra[0].band_hz': give exactly one "
                               "of hz"));
  CHECK_THAT(config_error("[constraints]\nextra = [{ on = \"x\", hz = 1, db = -50 }]\n"),
             Catch::StartsWith("bad.toml:2: key 'constraints.extra[0].on': expected \"q\""));
  CHECK_THAT(
      config_error("[constraints]\nextra = [{ on = \"q\", kind = \"q\", hz = 1, db = 2 }]\n"),
      Catch::StartsWith("bad.toml:2: key 'constraints.extra[0].kind': give 'on' or"));
  CHECK_THAT(config_error("[constraints]\nextra = [{ band = [1, 2], db = -50 }]\n"),
             Catch::StartsWith("bad.toml:2: key 'constraints.extra[0].band': unknown key"));
}
