#include <catch2/catch.hpp>

#include "fake_experiment.hpp"
#include "sweep/bound_parameter.hpp"
#include "sweep/point_evaluator.hpp"
#include "sweep/sweep_points.hpp"
#include "sweep/sweep_spec.hpp"

using namespace qshape::experiments;
using qshape::testing::fake_descriptor;

namespace {
SweepSpec parse(const std::string& text) {
  return parse_sweep_spec(text, "s.toml", &fake_descriptor);
}
}  // namespace

TEST_CASE("a product sweep expands with the last axis fastest", "[sweep]") {
  const auto spec = parse(
      "base = \"fake\"\n"
      "[axes]\n"
      "x = { from = 1, to = 2, step = 0.5 }\n"
      "n = [10, 20]\n");
  const auto points = expand_points(spec);
  REQUIRE(points.size() == 6);
  const double xs[] = {1.0, 1.0, 1.5, 1.5, 2.0, 2.0};
  const int ns[] = {10, 20, 10, 20, 10, 20};
  for (int i = 0; i < 6; ++i) {
    CHECK(points[i].index == i);
    CHECK(points[i].parameters["x"].get<double>() == xs[i]);
    CHECK(points[i].parameters["n"].get<int>() == ns[i]);
    CHECK(points[i].parameters["label"] == "a");  // the default of the base
  }
  // Distinct points, distinct hashes; the same point hashes the same in another parse.
  CHECK(points[0].hash != points[1].hash);
  CHECK(expand_points(parse("base = \"fake\"\n[axes]\nn = [10]\nx = [1.0]\n"))[0].hash ==
        points[0].hash);
}

TEST_CASE("zip pairs axes and log ranges hit both ends", "[sweep]") {
  const auto spec = parse(
      "base = \"fake\"\ncombine = \"zip\"\n[axes]\n"
      "x = { from = 10, to = 1000, count = 3, scale = \"log\" }\nn = [1, 2, 3]\n");
  const auto points = expand_points(spec);
  REQUIRE(points.size() == 3);
  CHECK(points[0].parameters["x"].get<double>() == Approx(10.0));
  CHECK(points[1].parameters["x"].get<double>() == Approx(100.0));
  CHECK(points[2].parameters["x"].get<double>() == Approx(1000.0));
  CHECK(points[2].parameters["n"].get<int>() == 3);
}

TEST_CASE("sweep file errors name the key and the line", "[sweep]") {
  CHECK_THROWS_WITH(parse("base = \"fake\"\n[axes]\nzzz = [1]\n"),
                    Catch::Contains("s.toml:3") && Catch::Contains("axes.zzz") &&
                        Catch::Contains("unknown axis"));
  CHECK_THROWS_WITH(parse("base = \"fake\"\nmetrics = [\"square\", \"nope\"]\n"),
                    Catch::Contains("s.toml:2") && Catch::Contains("unknown metric 'nope'"));
  CHECK_THROWS_WITH(parse("base = \"fake\"\n[axes]\nx = { from = 5, to = 1, step = 1 }\n"),
                    Catch::Contains("s.toml:3") && Catch::Contains("empty range"));
  CHECK_THROWS_WITH(parse("base = \"fake\"\n[axes]\nx = []\n"), Catch::Contains("empty axis"));
  CHECK_THROWS_WITH(parse("base = \"fake\"\n[axes]\nx = [\"a\"]\n"),
                    Catch::Contains("axes.x") && Catch::Contains("wrong value type"));
  CHECK_THROWS_WITH(parse("base = \"fake\"\ncombine = \"zip\"\n[axes]\nx = [1.0, 2.0]\nn = [1]\n"),
                    Catch::Contains("equal lengths"));
  CHECK_THROWS_WITH(parse("base = \"nope\"\n"),
                    Catch::Contains("s.toml:1") && Catch::Contains("base"));
  CHECK_THROWS_WITH(parse("base = \"fake\"\n[parameters]\nx = \n"), Catch::Contains("s.toml:3"));
  CHECK_THROWS_WITH(parse("base = \"fake\"\nextra = 1\n"), Catch::Contains("key 'extra'"));
  CHECK_THROWS_WITH(parse("name = 3\nbase = \"fake\"\n"),
                    Catch::Contains("s.toml:1") && Catch::Contains("key 'name'"));
}

TEST_CASE("huge or overflowing ranges are refused at their line", "[sweep]") {
  // A step so small that the count overflows any integer.
  CHECK_THROWS_WITH(
      parse("base = \"fake\"\n[axes]\nx = { from = 0.0, to = 1e300, step = 1e-300 }\n"),
      Catch::Contains("s.toml:3") && Catch::Contains("more than 10^6 values"));
  // A span beyond the largest double: to - from is infinite.
  CHECK_THROWS_WITH(
      parse("base = \"fake\"\n[axes]\nx = { from = -1.5e308, to = 1.5e308, count = 3 }\n"),
      Catch::Contains("s.toml:3") && Catch::Contains("not all finite"));
  // Two axes of 10^4 values: 10^8 points would be held in memory.
  CHECK_THROWS_WITH(parse("base = \"fake\"\n[axes]\nn = { from = 1, to = 10000, step = 1 }\n"
                          "x = { from = 0.0, to = 1.0, count = 10000 }\n"),
                    Catch::Contains("s.toml:4") && Catch::Contains("more than 10^6 points"));
}

TEST_CASE("integer ranges are exact up to the int64 limits", "[sweep]") {
  // Near 2^63 a double cannot hold the values (2^63 - 1 rounds to 2^63); the range is counted in
  // integers: 9223372036854775805, ...806, ...807.
  const auto spec = parse(
      "base = \"fake\"\n[axes]\n"
      "n = { from = 9223372036854775805, to = 9223372036854775807, step = 1 }\n");
  REQUIRE(spec.axes[0].values.size() == 3);
  CHECK(spec.axes[0].values[2].get<long long>() == 9223372036854775807LL);
  CHECK(spec.axes[0].values[0].get<long long>() == 9223372036854775805LL);
  const auto wide = parse(
      "base = \"fake\"\n[axes]\n"
      "n = { from = -9223372036854775808, to = 9223372036854775807, step = 9223372036854775807 "
      "}\n");
  // -2^63, -1, 2^63 - 2: the next one would pass 'to'.
  REQUIRE(wide.axes[0].values.size() == 3);
  CHECK(wide.axes[0].values[1].get<long long>() == -1);
  CHECK(wide.axes[0].values[2].get<long long>() == 9223372036854775806LL);
}

TEST_CASE("shards split the points deterministically and K/N is checked", "[sweep]") {
  const auto points =
      expand_points(parse("base = \"fake\"\n[axes]\nn = { from = 0, to = 9, step = 1 }\n"));
  int seen = 0;
  for (int k = 1; k <= 3; ++k) {
    for (const auto& p : points)
      seen += belongs_to(p, parse_shard(std::to_string(k) + "/3")) ? 1 : 0;
  }
  CHECK(seen == 10);  // every point in exactly one shard
  for (const char* bad : {"0/3", "4/3", "a/3", "3", "1/0", "-1/2", "1/2x"})
    CHECK_THROWS_WITH(parse_shard(bad), Catch::Contains("--shard"));
}

TEST_CASE("sweep `constraints` take bound tables, read as the bounds' text", "[sweep][band]") {
  // The qfilter base's parameter `constraints`: a table becomes the text of its bound, which the
  // base parses (frequency_bounds_of); compared with parse_frequency_bound of the same text.
  const SweepSpec spec = parse_sweep_spec(
      "base = \"qfilter\"\n[parameters]\n"
      "constraints = [{ on = \"q\", band_hz = [11000, 13200], db = -50 }, [5000, -20],\n"
      "  { on = \"sensitivity\", hz = 3000, db = -6 }]\n"
      "[axes]\nconstraints = [[\"q:0:-50\"], [{ on = \"sensitivity\", band_hz = [1, 2.5], "
      "db = 3 }]]\n",
      "s.toml", &describe_experiment);
  const auto bounds = frequency_bounds_of("constraints", spec.parameters["constraints"]);
  const std::vector<std::string> texts = {"q-band:11000-13200:-50", "q:5000:-20",
                                          "sensitivity:3000:-6"};
  REQUIRE(bounds.size() == texts.size());
  for (std::size_t i = 0; i < texts.size(); ++i)
    CHECK(qshape::filters::to_string(bounds[i]) ==
          qshape::filters::to_string(qshape::filters::parse_frequency_bound(texts[i])));
  CHECK(bounds[0].index() ==
        qshape::filters::FrequencyBound(qshape::filters::QBandBound{}).index());
  REQUIRE(spec.axes.size() == 1);
  REQUIRE(spec.axes[0].values.size() == 2);
  const auto axis_bound = frequency_bounds_of("constraints", spec.axes[0].values[1]);
  REQUIRE(axis_bound.size() == 1);
  const auto* band = std::get_if<qshape::filters::SensitivityBandBound>(&axis_bound[0]);
  REQUIRE(band != nullptr);
  CHECK(band->low_hz == 1.0);
  CHECK(band->high_hz == 2.5);
  CHECK(band->limit_db == 3.0);
}

TEST_CASE("bad bound tables in a sweep name the line and the entry", "[sweep][band]") {
  auto sweep_error = [](const std::string& text) {
    try {
      (void)parse_sweep_spec(text, "s.toml", &describe_experiment);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(sweep_error("base = \"qfilter\"\n[parameters]\nconstraints = [\n  [1, 2],\n"
                         "  { on = \"q\", band_hz = [1], db = -50 }]\n"),
             Catch::StartsWith("s.toml:5: key 'parameters.constraints[1].band_hz': expected [F1, "
                               "F2]"));
  CHECK_THAT(sweep_error("base = \"qfilter\"\n[axes]\nconstraints = [[], [{ hz = 1 }]]\n"),
             Catch::StartsWith("s.toml:3: key 'axes.constraints[1][0].db': missing"));
  CHECK_THAT(sweep_error("base = \"qfilter\"\n[parameters]\n"
                         "constraints = [{ band_hz = [1, 2], db = 3, width = 1 }]\n"),
             Catch::StartsWith("s.toml:3: key 'parameters.constraints[0].width': unknown key"));
  // A band the base's validation refuses (empty): the parser's message through the base.
  const SweepSpec spec = parse_sweep_spec(
      "base = \"qfilter\"\n[parameters]\nconstraints = [{ band_hz = [2, 1], db = 3 }]\n", "s.toml",
      &describe_experiment);
  CHECK(spec.parameters["constraints"] == nlohmann::json::array({"q-band:2-1:3"}));
}
