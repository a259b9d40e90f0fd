// Every bad-input case throws std::invalid_argument naming the parameter.
#include <catch2/catch.hpp>

#include <limits>

#include "qshape/filters/systems.hpp"

using namespace qshape::filters;
using Catch::Matchers::Contains;

namespace {
constexpr double ts = 1.0 / 50400.0;
constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();
}  // namespace

TEST_CASE("sample time <= 0 is rejected naming sample_time", "[filters][bad_input]") {
  CHECK_THROWS_WITH(TransferFunction({1.0}, {1.0, -0.5}, 0.0), Contains("sample_time"));
  CHECK_THROWS_WITH(TransferFunction({1.0}, {1.0, -0.5}, -1e-3), Contains("sample_time"));
  CHECK_THROWS_AS(TransferFunction({1.0}, {1.0, -0.5}, 0.0), std::invalid_argument);
  const Eigen::MatrixXd one = Eigen::MatrixXd::Constant(1, 1, 0.5);
  CHECK_THROWS_WITH(StateSpace(one, one, one, one, 0.0), Contains("sample_time"));
  const ContinuousStateSpace c(-one, one, one, one);
  CHECK_THROWS_WITH(discretize_zoh(c, -1.0), Contains("sample_time"));
  CHECK_THROWS_WITH(discretize_tustin(c, 0.0), Contains("sample_time"));
  CHECK_THROWS_WITH(notch(1000.0, 0.9, 0.0), Contains("sample_time"));
}

TEST_CASE("NaN coefficients are rejected naming the polynomial", "[filters][bad_input]") {
  CHECK_THROWS_WITH(TransferFunction({1.0, not_a_number}, {1.0, -0.5}, ts), Contains("numerator"));
  CHECK_THROWS_WITH(TransferFunction({1.0}, {1.0, not_a_number}, ts), Contains("denominator"));
  CHECK_THROWS_AS(TransferFunction({1.0}, {1.0, not_a_number}, ts), std::invalid_argument);
  Eigen::MatrixXd a = Eigen::MatrixXd::Constant(1, 1, 0.5);
  a(0, 0) = not_a_number;
  const Eigen::MatrixXd one = Eigen::MatrixXd::Ones(1, 1);
  CHECK_THROWS_WITH(StateSpace(a, one, one, one, ts), Contains("A"));
}

TEST_CASE("an empty denominator is rejected naming denominator", "[filters][bad_input]") {
  CHECK_THROWS_WITH(TransferFunction(std::vector<double>{1.0}, std::vector<double>{}, ts),
                    Contains("denominator") && Contains("empty"));
  CHECK_THROWS_AS(TransferFunction(std::vector<double>{1.0}, std::vector<double>{}, ts),
                  std::invalid_argument);
}

TEST_CASE("a zero leading denominator coefficient is rejected naming denominator[0]",
          "[filters][bad_input]") {
  CHECK_THROWS_WITH(TransferFunction({1.0}, {0.0, 1.0}, ts), Contains("denominator[0]"));
  CHECK_THROWS_AS(TransferFunction({1.0}, {0.0, 1.0}, ts), std::invalid_argument);
}

TEST_CASE("mismatched sample times are rejected naming sample_time", "[filters][bad_input]") {
  const TransferFunction a({1.0}, {1.0, -0.5}, ts);
  const TransferFunction b({1.0}, {1.0, -0.5}, 2.0 * ts);
  CHECK_THROWS_WITH(series(a, b), Contains("sample_time"));
  CHECK_THROWS_WITH(parallel(a, b), Contains("sample_time"));
  CHECK_THROWS_WITH(feedback(a, b), Contains("sample_time"));
  CHECK_THROWS_AS(series(a, b), std::invalid_argument);
  CHECK_THROWS_WITH(series(to_state_space(a), to_state_space(b)), Contains("sample_time"));
  CHECK_THROWS_WITH(feedback(to_state_space(a), to_state_space(b)), Contains("sample_time"));
}

TEST_CASE("the inverse of a non-minimum-phase model is rejected naming plant",
          "[filters][bad_input]") {
  // Zero at z = 1.6.
  const TransferFunction p({0.0, 1.0, -1.6}, {1.0, -0.5}, ts);
  CHECK_THROWS_WITH(inverse_with_delay(p, 1), Contains("plant") && Contains("non-minimum-phase"));
  CHECK_THROWS_AS(inverse_with_delay(p, 1), std::invalid_argument);
  // A delay shorter than the relative degree would be non-causal.
  const TransferFunction q({0.0, 0.0, 1.0, 0.2}, {1.0, -0.5}, ts);
  CHECK_THROWS_WITH(inverse_with_delay(q, 1), Contains("m:"));
}

TEST_CASE("norms of unstable models are rejected naming sys", "[filters][bad_input]") {
  const TransferFunction unstable({1.0}, {1.0, -1.01}, ts);
  CHECK_THROWS_WITH(hinf_norm(unstable), Contains("sys") && Contains("stable"));
  CHECK_THROWS_WITH(h2_norm(unstable), Contains("sys") && Contains("stable"));
}

TEST_CASE("filter parameters are range checked", "[filters][bad_input]") {
  CHECK_THROWS_WITH(notch(30000.0, 0.9, ts), Contains("center_hz"));
  CHECK_THROWS_WITH(notch(3000.0, 1.0, ts), Contains("alpha"));
  CHECK_THROWS_WITH(notch_from_bandwidth(3000.0, -5.0, ts), Contains("bandwidth_hz"));
  CHECK_THROWS_WITH(binomial_lowpass(0, ts), Contains("order"));
  ModalModel model;
  model.modes.push_back({1.0, -3.0, 0.01});
  CHECK_THROWS_WITH(to_state_space(model), Contains("modes[0].frequency_hz"));
  const ContinuousStateSpace c(-Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Ones(1, 1),
                               Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Zero(1, 1));
  CHECK_THROWS_WITH(discretize_zoh(c, ts, -1e-6), Contains("input_delay"));
  CHECK_THROWS_WITH(discretize_tustin(c, ts, 40000.0), Contains("prewarp_hz"));
}
