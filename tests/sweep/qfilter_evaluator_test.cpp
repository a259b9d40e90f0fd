// The qfilter sweep base on parameters that no design can take: whole-number parameters beyond
// the range of int are refused with std::invalid_argument naming the parameter (the sweep runner
// turns it into the point's status "invalid"), as are fractional ones; their conversion to int
// would be undefined behaviour. Points evaluated with a worker's state (the engine's set-up kept
// between points of one problem shape) give the same rows as stateless evaluations.
#include <stdexcept>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "qshape/filters/qdesign/qfilter_solver_cache.hpp"
#include "sweep/qfilter_evaluator.hpp"

namespace qe = qshape::experiments;

TEST_CASE("qfilter points with out-of-range whole numbers are refused, naming the parameter",
          "[sweep][qfilter]") {
  const auto evaluator = qe::make_qfilter_evaluator();
  for (const auto& [key, value] : std::initializer_list<std::pair<const char*, double>>{
           {"nk", 1e20}, {"nk", -1e20}, {"m", 3e9}, {"grid_points", 1e300}, {"nk", 2.5}}) {
    INFO(key << " = " << value);
    nlohmann::json p = evaluator->descriptor().default_parameters;
    p[key] = value;
    CHECK_THROWS_AS(evaluator->evaluate(p, {"gamma"}), std::invalid_argument);
    CHECK_THROWS_WITH(evaluator->evaluate(p, {"gamma"}),
                      Catch::Contains(std::string("parameter '") + key + "'"));
  }
}

TEST_CASE("qfilter points through a worker's state give the rows of stateless evaluations",
          "[sweep][qfilter]") {
  // Consecutive points of one shape (only the DC bound moves) reuse the worker's engine set-up;
  // a change of n_k is a new shape, then the first shape comes back, then the sensitivity
  // objective. Every metric but the wall-clock solve time must be the same as without the state
  // (the engine's re-solves are bit for bit those of cold solves).
  const auto evaluator = qe::make_qfilter_evaluator();
  const auto state = evaluator->make_worker_state();
  REQUIRE(state != nullptr);
  const std::vector<std::string> metrics = evaluator->descriptor().metrics;
  struct Point {
    int nk;
    double dc_db;
    const char* objective;
  };
  for (const Point& point : std::initializer_list<Point>{{16, -60.0, "k"},
                                                         {16, -50.0, "k"},
                                                         {16, -40.0, "k"},
                                                         {12, -50.0, "k"},
                                                         {16, -45.0, "k"},
                                                         {16, -45.0, "sensitivity"},
                                                         {16, -55.0, "sensitivity"}}) {
    INFO("nk " << point.nk << ", dc " << point.dc_db << " dB, objective " << point.objective);
    nlohmann::json p = evaluator->descriptor().default_parameters;
    p["nk"] = point.nk;
    p["dc_db"] = point.dc_db;
    p["objective"] = point.objective;
    p["grid_points"] = 200;
    qe::PointOutcome cold = evaluator->evaluate(p, metrics);
    qe::PointOutcome warm = evaluator->evaluate_with(p, metrics, state.get());
    CHECK(cold.status == "ok");
    CHECK(warm.status == cold.status);
    CHECK(warm.message == cold.message);
    REQUIRE(cold.metrics.contains("gamma"));
    CHECK(cold.metrics["gamma"].is_number());
    for (auto* m : {&cold.metrics, &warm.metrics})
      if (m->contains("solve_time_s")) m->erase("solve_time_s");
    CHECK(warm.metrics.dump() == cold.metrics.dump());
  }
}

TEST_CASE("a Q-filter solver cache reuses the set-up for one shape and designs as without it",
          "[sweep][qfilter]") {
  namespace qf = qshape::filters;
  qf::QFilterSolverCache cache;
  for (double dc_db : {-60.0, -50.0, -40.0}) {
    INFO("dc " << dc_db << " dB");
    qf::QFilterSpec spec = qf::QFilterSpec::paper_notch(26400.0, 1000.0, 0.952400111309246, 2, 16);
    spec.bounds = {qf::QPointBound{0.0, dc_db}, qf::QPointBound{13200.0, -50.0}};
    const qf::QFilterDesign cold = qf::design_optimal_qfilter(spec);
    const qf::QFilterDesign warm = qf::design_optimal_qfilter(spec, cache);
    CHECK(cold.status == qf::QFilterStatus::optimal);
    CHECK(warm.status == cold.status);
    CHECK(warm.iterations == cold.iterations);
    CHECK(warm.gamma == cold.gamma);
    CHECK(warm.taps == cold.taps);
  }
  CHECK(cache.reused() == 2);
}

TEST_CASE("qfilter `constraints` as KIND:HZ:DB strings give the points of the hz, db pairs",
          "[sweep][qfilter]") {
  // The pair form is the reference for |Q| bounds; strings and mixed lists must design the same
  // Q bit for bit. A sensitivity string bounds |1 - z^-m Q|, reported by the verification.
  const auto evaluator = qe::make_qfilter_evaluator();
  const std::vector<std::string> metrics = evaluator->descriptor().metrics;
  auto point = [&](const nlohmann::json& constraints) {
    nlohmann::json p = evaluator->descriptor().default_parameters;
    p["nk"] = 16;
    p["grid_points"] = 200;
    p["constraints"] = constraints;
    qe::PointOutcome o = evaluator->evaluate(p, metrics);
    o.metrics.erase("solve_time_s");
    return o;
  };
  const auto pairs = point(nlohmann::json::parse("[[5000, -20], [9000.5, -30]]"));
  REQUIRE(pairs.status == "ok");
  for (const char* text : {R"(["q:5000:-20", "9000.5:-30"])", R"([[5000, -20], "q:9000.5:-30"])",
                           R"(["Q: 5000 : -20", [9000.5, -30]])"}) {
    INFO(text);
    const auto strings = point(nlohmann::json::parse(text));
    CHECK(strings.status == "ok");
    CHECK(strings.metrics.dump() == pairs.metrics.dump());
  }
  const auto s = point(nlohmann::json::parse(R"(["sensitivity:1250:-12"])"));
  REQUIRE(s.status == "ok");
  CHECK(s.metrics["verification"] == "passed");
  CHECK(s.metrics["constraint_margin_db"].get<double>() <= 1e-5);
  CHECK(s.metrics["gamma"].get<double>() != pairs.metrics["gamma"].get<double>());

  // Bad entries name the parameter and quote the parser.
  for (const auto& [text, what] : std::initializer_list<std::pair<const char*, const char*>>{
           {R"(["sensitivity:abc:-6"])", "hz: 'abc' is not a number"},
           {R"(["band:1:2"])",
            "unknown bound kind 'band' (known: q, sensitivity, q-band, sensitivity-band)"},
           {R"(["q:nan:-6"])", "hz: 'nan' is not a finite number"},
           {R"([[1000]])", "not a [hz, db] pair"},
           {R"([[-5, -6]])", "hz >= 0"}}) {
    INFO(text);
    nlohmann::json p = evaluator->descriptor().default_parameters;
    p["constraints"] = nlohmann::json::parse(text);
    CHECK_THROWS_WITH(evaluator->evaluate(p, {"gamma"}),
                      Catch::StartsWith("parameter 'constraints': expected extra bounds") &&
                          Catch::Contains(what));
  }
}
