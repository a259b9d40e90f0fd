// The qfilter sweep base on parameters that no design can take: whole-number parameters beyond
// the range of int are refused with std::invalid_argument naming the parameter (the sweep runner
// turns it into the point's status "invalid"), as are fractional ones; their conversion to int
// would be undefined behaviour.
#include <stdexcept>
#include <string>

#include <catch2/catch.hpp>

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
