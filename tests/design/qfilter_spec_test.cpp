// Bad input to the optimal Q-filter specification: each error names its field.
#include <limits>

#include <catch2/catch.hpp>

#include "qshape/filters/qdesign/qfilter_problem.hpp"

using namespace qshape::filters;

namespace {
QFilterSpec good() {
  return QFilterSpec::paper_notch(26400.0, 1000.0, 0.9524, 2, 4);
}
}  // namespace

TEST_CASE("a valid paper specification passes validate", "[qfilter][spec]") {
  REQUIRE_NOTHROW(good().validate());
  const QFilterSpec s = QFilterSpec::paper_notch_bandwidth(26400.0, 1000.0, 400.0, 2, 4);
  REQUIRE(s.notch_denominator[2] == Approx(0.952400111309246 * 0.952400111309246).epsilon(1e-14));
  REQUIRE(s.bounds.size() == 2);
  REQUIRE(std::get<QPointBound>(s.bounds[1]).hz == 13200.0);
  REQUIRE(std::get<QPointBound>(s.bounds[0]).limit() ==
          Approx(std::pow(10.0, -2.5)).epsilon(1e-15));
}

TEST_CASE("m > nk + 1 is rejected", "[qfilter][spec]") {
  QFilterSpec s = good();
  s.delay = 6;
  REQUIRE_THROWS_WITH(s.validate(), Catch::Contains("delay"));
  REQUIRE_THROWS_AS(build_qfilter_problem(s), std::invalid_argument);
  s.delay = -1;
  REQUIRE_THROWS_WITH(s.validate(), Catch::Contains("delay"));
  s = good();
  s.fir_order = -1;
  REQUIRE_THROWS_WITH(s.validate(), Catch::Contains("fir_order"));
}

TEST_CASE("eps <= 0 (non-finite dB) and NaN bounds are rejected", "[qfilter][spec]") {
  QFilterSpec s = good();
  std::get<QPointBound>(s.bounds[0]).limit_db =
      -std::numeric_limits<double>::infinity();  // eps = 0
  REQUIRE_THROWS_WITH(s.validate(), Catch::Contains("bounds[0].limit_db"));
  std::get<QPointBound>(s.bounds[0]).limit_db = std::numeric_limits<double>::quiet_NaN();
  REQUIRE_THROWS_WITH(s.validate(), Catch::Contains("bounds[0].limit_db"));
  std::get<QPointBound>(s.bounds[0]).limit_db = std::numeric_limits<double>::infinity();
  REQUIRE_THROWS_WITH(s.validate(), Catch::Contains("bounds[0].limit_db"));
}

TEST_CASE("frequencies outside [0, fs/2] and NaN frequencies are rejected", "[qfilter][spec]") {
  QFilterSpec s = good();
  s.bounds.push_back(QPointBound{13200.5, -40.0});
  REQUIRE_THROWS_WITH(s.validate(), Catch::Contains("bounds[2].hz"));
  std::get<QPointBound>(s.bounds[2]).hz = -1.0;
  REQUIRE_THROWS_WITH(s.validate(), Catch::Contains("bounds[2].hz"));
  std::get<QPointBound>(s.bounds[2]).hz = std::numeric_limits<double>::quiet_NaN();
  REQUIRE_THROWS_WITH(s.validate(), Catch::Contains("bounds[2].hz"));
  std::get<QPointBound>(s.bounds[2]).hz = 13200.0;  // Nyquist itself is allowed
  REQUIRE_NOTHROW(s.validate());
}

TEST_CASE("an unstable A_nf is rejected", "[qfilter][spec]") {
  QFilterSpec s = good();
  s.notch_denominator = Polynomial{1.0, -2.5, 1.0};  // roots 2 and 0.5
  REQUIRE_THROWS_WITH(s.validate(), Catch::Contains("notch_denominator"));
  s.notch_denominator = Polynomial{1.0, -2.0, 1.0};  // double root on the unit circle
  REQUIRE_THROWS_WITH(s.validate(), Catch::Contains("notch_denominator"));
  s.notch_denominator = Polynomial{0.0, 1.0};
  REQUIRE_THROWS_WITH(s.validate(), Catch::Contains("notch_denominator[0]"));
}

TEST_CASE("other bad fields: sample rate, B_nf[0], weight", "[qfilter][spec]") {
  QFilterSpec s = good();
  s.sample_rate_hz = std::numeric_limits<double>::quiet_NaN();
  REQUIRE_THROWS_WITH(s.validate(), Catch::Contains("sample_rate_hz"));
  s.sample_rate_hz = -1.0;
  REQUIRE_THROWS_WITH(s.validate(), Catch::Contains("sample_rate_hz"));
  s = good();
  s.notch_numerator = Polynomial{0.0, 1.0};
  REQUIRE_THROWS_WITH(s.validate(), Catch::Contains("notch_numerator[0]"));
  s = good();
  s.objective = QFilterObjective::weighted_sensitivity_hinf;
  REQUIRE_THROWS_WITH(s.validate(), Catch::Contains("weight"));
  s.weight = TransferFunction({1.0}, {1.0, -1.2}, 1.0 / 26400.0);
  REQUIRE_THROWS_WITH(s.validate(), Catch::Contains("weight"));
  s.weight = TransferFunction({1.0}, {1.0, -0.5}, 1.0 / 1000.0);
  REQUIRE_THROWS_WITH(s.validate(), Catch::Contains("weight"));
  s.weight = TransferFunction({1.0}, {1.0, -0.5}, 1.0 / 26400.0);
  REQUIRE_NOTHROW(s.validate());
  s.objective = QFilterObjective::k_hinf;
  REQUIRE_THROWS_WITH(s.validate(), Catch::Contains("weight"));
}

TEST_CASE("NaN in notch coefficients is rejected where the polynomial is made", "[qfilter][spec]") {
  REQUIRE_THROWS_AS(Polynomial(std::vector<double>{1.0, std::numeric_limits<double>::quiet_NaN()}),
                    std::invalid_argument);
  REQUIRE_THROWS_AS(
      QFilterSpec::paper_notch(26400.0, 1000.0, std::numeric_limits<double>::quiet_NaN(), 2, 4),
      std::invalid_argument);
}
