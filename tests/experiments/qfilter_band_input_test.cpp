// The text entry points of the band bounds of `qshape qfilter`: --band, --constraint with the
// band kinds, and --spec FILE.toml ([[bound]] tables, every field of the command line, options
// given on the command line winning). Each bound read is compared with parse_frequency_bound of
// the equivalent text, a separate route; the messages must name the file, line and field.
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "commands/constraint_input.hpp"
#include "commands/qfilter_spec_file.hpp"
#include "qfilter_cli_run.hpp"
#include "qshape/filters/qdesign/frequency_bound.hpp"
#include "test_data.hpp"

namespace qf = qshape::filters;  // as in config_test.cpp (one unity batch may hold both)

namespace {

using qshape::cli::QFilterArguments;

// Two bounds are the same when their kind and text (every number, shortest exact) agree.
bool band_input_same(const qf::FrequencyBound& a, const qf::FrequencyBound& b) {
  return a.index() == b.index() && qf::to_string(a) == qf::to_string(b);
}

// apply_qfilter_spec on TEXT named "spec.toml", the options in `given` taken as on the command
// line.
QFilterArguments band_input_spec(const std::string& text, std::set<std::string> given = {},
                                 QFilterArguments args = {}) {
  qshape::cli::apply_qfilter_spec(
      text, "spec.toml",
      [&given](std::string_view option) { return given.contains(std::string(option)); }, args);
  return args;
}

std::string band_input_spec_error(const std::string& text) {
  try {
    (void)band_input_spec(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

const std::string kBandInputPaper = "fs = 26400.0\nf0 = 1000.0\nbw = 400.0\nm = 2\nnk = 8\n";

}  // namespace

TEST_CASE("qfilter --band ON:F1-F2:DB is the band kind's text", "[cli][qfilter][band]") {
  CHECK(band_input_same(qshape::cli::parse_band_option("q:11000-13200:-50"),
                        qf::parse_frequency_bound("q-band:11000-13200:-50")));
  CHECK(band_input_same(qshape::cli::parse_band_option("sensitivity:100.5-2e3:-6"),
                        qf::parse_frequency_bound("sensitivity-band:100.5-2000:-6")));
  CHECK(band_input_same(qshape::cli::parse_band_option("Q: 11000-13200 :-50"),
                        qf::QBandBound{11000.0, 13200.0, -50.0}));
  // --constraint takes the full kind texts.
  CHECK(band_input_same(qshape::cli::parse_constraint_option("q-band:11000-13200:-50"),
                        qf::QBandBound{11000.0, 13200.0, -50.0}));
  CHECK_THROWS_WITH(qshape::cli::parse_band_option("band:1-2:3"),
                    Catch::StartsWith("--band 'band:1-2:3': expected ON:F1-F2:DB"));
  CHECK_THROWS_WITH(qshape::cli::parse_band_option("q:11000:-50"),
                    Catch::StartsWith("--band 'q:11000:-50': band: '11000' is not F1-F2"));
  CHECK_THROWS_WITH(qshape::cli::parse_band_option("q-band:1-2:3"),
                    Catch::StartsWith("--band 'q-band:1-2:3': expected ON:F1-F2:DB"));
}

TEST_CASE("qfilter --band: bad bands exit 2 naming the option", "[cli][qfilter][band]") {
  const std::vector<std::string> paper = {"--fs", "26400", "--f0", "1000", "--bw",
                                          "400",  "--m",   "2",    "--nk", "8"};
  for (const auto& [band, what] : std::vector<std::pair<std::string, std::string>>{
           {"q:11000-14000:-50", "high_hz: 14000 Hz is outside [0, fs/2]"},
           {"q:13000-12000:-50", "is empty"},
           {"sensitivity:100-100:-6", "is empty"},
           {"q:100-200:nan", "db: 'nan' is not a finite number"}}) {
    std::vector<std::string> args = paper;
    args.insert(args.end(), {"--band", band});
    const auto run = qshape::testing::run_qfilter(args);
    INFO(run.err);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Catch::Contains("--band '" + band + "'") && Catch::Contains(what));
  }
}

TEST_CASE("qfilter --spec: the fields and [[bound]] tables of a good file",
          "[cli][qfilter][spec]") {
  const QFilterArguments a = band_input_spec(kBandInputPaper +
                                             "objective = \"sensitivity\"\nbackend = \"generic\"\n"
                                             "direction = \"nt\"\nverify = \"full\"\n"
                                             "export_form = \"reduced\"\npoints = 50\n"
                                             "search_nk = 12\njson = true\n"
                                             "constraint = [\"sensitivity:3000:-6\"]\n"
                                             "band = [\"sensitivity:100-200:-3\"]\n"
                                             "[[bound]]\nhz = 0\ndb = -50\n"
                                             "[[bound]]\non = \"q\"\nband_hz = [11000, 13200]\n"
                                             "db = -50.5\n"
                                             "[[bound]]\non = \"sensitivity\"\nhz = 500.25\n"
                                             "db = 6\n"
                                             "[[bound]]\non = \"sensitivity\"\n"
                                             "band_hz = [0.1, 1e3]\ndb = -1\n");
  CHECK(a.fs == 26400.0);
  CHECK(a.f0 == 1000.0);
  CHECK(a.bw == 400.0);
  CHECK(a.m == 2);
  CHECK(a.nk == 8);
  CHECK(a.objective == "sensitivity");
  CHECK(a.backend == "generic");
  CHECK(a.direction == "nt");
  CHECK(a.verify == "full");
  CHECK(a.export_form == "reduced");
  CHECK(a.points == 50);
  CHECK(a.search_nk == 12);
  CHECK(a.json);
  const std::vector<std::string> texts = {
      "sensitivity:3000:-6",      "sensitivity-band:100-200:-3", "0:-50",
      "q-band:11000-13200:-50.5", "sensitivity:500.25:6",        "sensitivity-band:0.1-1000:-1"};
  REQUIRE(a.file_bounds.size() == texts.size());
  for (std::size_t i = 0; i < texts.size(); ++i) {
    INFO(texts[i]);
    CHECK(band_input_same(a.file_bounds[i], qf::parse_frequency_bound(texts[i])));
  }
  // Where each came from: the line of its string, or of its [[bound]] header.
  REQUIRE(a.file_bound_sources.size() == texts.size());
  CHECK(a.file_bound_sources[0] == "spec.toml:14: constraint[0]");
  CHECK(a.file_bound_sources[2] == "spec.toml:16: bound[0]");
  CHECK(a.file_bound_sources[3] == "spec.toml:19: bound[1]");
  CHECK(a.origins.at("--fs") == "spec.toml:1: fs");
  CHECK(a.origins.at("--search-nk") == "spec.toml:12: search_nk");
}

TEST_CASE("qfilter --spec: options given on the command line win", "[cli][qfilter][spec]") {
  QFilterArguments cli;
  cli.fs = 48000.0;
  cli.alpha = 0.9;
  cli.constraints = {"0:-40"};
  const QFilterArguments a = band_input_spec(
      kBandInputPaper + "[[bound]]\non = \"q\"\nband_hz = [11000, 13200]\ndb = -50\n",
      {"--fs", "--alpha", "--constraint"}, cli);
  CHECK(a.fs == 48000.0);
  CHECK(std::isnan(a.bw));  // --alpha overrides the file's bw (they are alternatives)
  CHECK(a.alpha == 0.9);
  CHECK(a.f0 == 1000.0);  // not given: the file's
  CHECK(a.m == 2);
  CHECK(a.file_bounds.empty());  // a bound option replaces the file's bounds
  CHECK(a.constraints == std::vector<std::string>{"0:-40"});
  CHECK_FALSE(a.origins.contains("--fs"));
  CHECK(a.origins.at("--f0") == "spec.toml:2: f0");
  // A value is still checked when the command line overrides it.
  CHECK_THROWS_WITH(band_input_spec("fs = \"fast\"\n", {"--fs"}),
                    "spec.toml:1: fs: expected a number");
}

TEST_CASE("qfilter --spec: each error names the file, line and field", "[cli][qfilter][spec]") {
  for (const auto& [text, start] : std::vector<std::pair<std::string, std::string>>{
           {kBandInputPaper + "speed = 3\n", "spec.toml:6: speed: unknown key"},
           {kBandInputPaper + "alpha = 0.9\n", "spec.toml:6: alpha: give exactly one of bw"},
           {"fs = \"x\"\n", "spec.toml:1: fs: expected a number"},
           {"fs = nan\n", "spec.toml:1: fs: expected a finite number"},
           {"\nm = 1.5\n", "spec.toml:2: m: expected an integer"},
           {"nk = -3\n", "spec.toml:1: nk: expected an integer in [0, 1000000000]"},
           {"backend = \"fast\"\n", "spec.toml:1: backend: expected one of \"structured\", "},
           {"json = 1\n", "spec.toml:1: json: expected true or false"},
           {"fs = = 1\n", "spec.toml:1: TOML syntax error"},
           {"constraint = [\"q:abc:1\"]\n", "spec.toml:1: constraint[0]: --constraint 'q:abc:1'"},
           {"band = \"q:1-2:3\"\n", "spec.toml:1: band: expected an array"},
           {kBandInputPaper + "[[bound]]\nhz = 0\ndb = -50\n[[bound]]\n\nband_hz = [1]\ndb = -50\n",
            "spec.toml:11: bound[1].band_hz: expected [F1, F2]"},
           {kBandInputPaper + "[[bound]]\nband_hz = [1, \"x\"]\ndb = -50\n",
            "spec.toml:7: bound[0].band_hz[1]: expected a frequency"},
           {kBandInputPaper + "[[bound]]\nhz = 0\nband_hz = [1, 2]\ndb = -50\n",
            "spec.toml:8: bound[0].band_hz: give exactly one of hz (a point) and band_hz"},
           {kBandInputPaper + "[[bound]]\ndb = -50\n",
            "spec.toml:6: bound[0].hz: missing: give hz = F (a point) or band_hz"},
           {kBandInputPaper + "[[bound]]\nhz = 1\n", "spec.toml:6: bound[0].db: missing"},
           {kBandInputPaper + "[[bound]]\nhz = 1\ndb = -50\nwidth = 3\n",
            "spec.toml:9: bound[0].width: unknown key"},
           {kBandInputPaper + "[[bound]]\non = \"k\"\nhz = 1\ndb = -50\n",
            "spec.toml:7: bound[0].on: expected \"q\" (|Q|) or \"sensitivity\""},
           {kBandInputPaper + "[[bound]]\nhz = -1\ndb = -50\n",
            "spec.toml:7: bound[0].hz: expected a frequency >= 0"},
           {kBandInputPaper + "[[bound]]\nhz = 1\ndb = inf\n",
            "spec.toml:8: bound[0].db: expected a number (dB) (got a non-finite value)"},
       }) {
    INFO(text);
    CHECK_THAT(band_input_spec_error(text), Catch::StartsWith(start));
  }
}

TEST_CASE("qfilter --spec: bad bands exit 2 with the validation and the [[bound]] line",
          "[cli][qfilter][spec]") {
  const std::filesystem::path path =
      qshape::testing::qfilter_temp_file("qshape_band_input_", "spec.toml");
  for (const auto& [band, what] : std::vector<std::pair<std::string, std::string>>{
           {"[11000, 14000]", "bounds[1].high_hz: 14000 Hz is outside [0, fs/2] = [0, 13200]"},
           {"[13000, 12000]", "bounds[1]: the band 13000-12000 Hz is empty"},
           {"[500, 500]", "bounds[1]: the band 500-500 Hz is empty"},
           {"[-1, 500]", "bounds[1].low_hz: -1 Hz is outside [0, fs/2]"}}) {
    std::ofstream(path) << kBandInputPaper << "[[bound]]\nhz = 0\ndb = -50\n\n[[bound]]\n"
                        << "on = \"q\"\nband_hz = " << band << "\ndb = -50\n";
    const auto run = qshape::testing::run_qfilter({"--spec", path.string()});
    INFO(run.err);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err,
               Catch::Contains(path.string() + ":10: bound[1]: ") && Catch::Contains(what));
  }
  // A scalar the file set: its line instead of the option; the command line's value wins.
  std::ofstream(path) << "fs = 26400.0\nf0 = 20000.0\nbw = 400.0\nm = 2\nnk = 8\n";
  auto run = qshape::testing::run_qfilter({"--spec", path.string()});
  CHECK(run.exit_code == 2);
  CHECK_THAT(run.err, Catch::Contains(path.string() + ":2: f0: the notch centre must lie"));
  run = qshape::testing::run_qfilter({"--spec", path.string(), "--f0", "15000"});
  CHECK(run.exit_code == 2);
  CHECK_THAT(run.err, Catch::Contains("--f0: the notch centre must lie"));
  std::ofstream(path) << "f0 = 1000.0\nbw = 400.0\nm = 2\nnk = 8\n";
  run = qshape::testing::run_qfilter({"--spec", path.string()});
  CHECK(run.exit_code == 2);
  CHECK_THAT(run.err, Catch::Contains("--fs: required"));
  std::filesystem::remove(path);
  run = qshape::testing::run_qfilter({"--spec", path.string()});
  CHECK(run.exit_code == 2);
  CHECK_THAT(run.err, Catch::Contains("--spec " + path.string() + ": cannot read the file"));
}

TEST_CASE("qfilter --spec example file: the paper design with a |Q| band, band_hz in the JSON",
          "[cli][qfilter][spec]") {
  const std::string example =
      std::string(QSHAPE_SOURCE_DIR) + "/experiments/configs/qfilter_band_example.toml";
  // --nk 8 on the command line wins over the file's nk = 32 (and keeps the solve short).
  const auto run = qshape::testing::run_qfilter({"--spec", example, "--nk", "8", "--json"});
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(run.out);
  CHECK(j["fs_hz"] == 26400.0);
  CHECK(j["nk"] == 8);
  CHECK(j["m"] == 2);
  CHECK(j["status"] == "optimal");
  REQUIRE(j["constraints"].size() == 2);
  CHECK_FALSE(j["constraints"][0].contains("band_hz"));
  CHECK(j["constraints"][0]["kind"] == "q");
  const nlohmann::json& band = j["constraints"][1];
  CHECK(band["kind"] == "q-band");
  CHECK(band["band_hz"] == nlohmann::json::array({11000.0, 13200.0}));
  CHECK(band["limit_db"] == -50.0);
  // The peak's frequency lies in the band (up to rounding: it comes back from an angle, and at
  // an edge it can be a few ulps outside, e.g. 10999.999999999998).
  CHECK(band["hz"].get<double>() >= 11000.0 * (1 - 1e-12));
  CHECK(band["hz"].get<double>() <= 13200.0 * (1 + 1e-12));
}
