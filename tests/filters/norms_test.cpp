#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>

#include "qshape/filters/systems/norms.hpp"
#include "reference_data.hpp"

using namespace qshape::filters;
namespace ref = qshape::filters::testing;

namespace {

StateSpace reference_model(const nlohmann::json& e) {
  const double ts = e.at("sample_time").get<double>();
  if (e.at("kind") == "tf") {
    return to_state_space(
        TransferFunction(ref::to_std_vector(e.at("num")), ref::to_std_vector(e.at("den")), ts));
  }
  return StateSpace(ref::to_matrix(e.at("a")), ref::to_matrix(e.at("b")), ref::to_matrix(e.at("c")),
                    ref::to_matrix(e.at("d")), ts);
}

}  // namespace

TEST_CASE("H-infinity norm matches the dense-grid + refinement reference to 1e-8",
          "[filters][norms][reference]") {
  for (const auto& entry : ref::reference().at("systems")) {
    if (!entry.contains("hinf")) continue;
    const StateSpace sys = reference_model(entry);
    const HinfResult r = hinf_norm(sys);
    const double expected = entry.at("hinf").at("value").get<double>();
    const double error = std::abs(r.value - expected) / expected;
    INFO(entry.at("name").get<std::string>()
         << ": hinf " << r.value << " (ref " << expected << ", rel error " << error << ") at w = "
         << r.peak_frequency << ", upper " << r.upper_bound << ", iterations " << r.iterations);
    CHECK(r.status == NormStatus::converged);
    CHECK(error <= 1e-8);
    // The certificate brackets the reference value.
    CHECK(r.upper_bound >= expected * (1.0 - 1e-12));
    CHECK(r.upper_bound <= r.value * (1.0 + 3e-10));
    CHECK(r.peak_frequency_hz ==
          Approx(r.peak_frequency / (2.0 * std::numbers::pi * sys.sample_time())));
    if (entry.at("kind") != "tf") continue;
    // The SISO route (Chebyshev crossings, direct evaluation of N/D) on the same model.
    const TransferFunction h(ref::to_std_vector(entry.at("num")),
                             ref::to_std_vector(entry.at("den")),
                             entry.at("sample_time").get<double>());
    const HinfResult t = hinf_norm(h);
    const double tf_error = std::abs(t.value - expected) / expected;
    INFO("transfer-function route: hinf " << t.value << " (rel error " << tf_error << "), upper "
                                          << t.upper_bound);
    CHECK(t.status == NormStatus::converged);
    CHECK(tf_error <= 1e-8);
    CHECK(t.upper_bound >= expected * (1.0 - 1e-12));
    CHECK(t.upper_bound <= t.value * (1.0 + 3e-10));
  }
}

TEST_CASE("H-infinity norm of random 2x2 MIMO models (6, 8, 12 states) matches the reference",
          "[filters][norms][reference][hinf_mimo]") {
  // The reference peaks are sharp (pole radii up to 0.999), so the peak frequency is pinned too.
  for (const char* name : {"mimo2x2", "mimo2x2_order8", "mimo2x2_order12"}) {
    const auto& entry = ref::find_entry("systems", name);
    const StateSpace sys = reference_model(entry);
    REQUIRE(sys.inputs() == 2);
    REQUIRE(sys.outputs() == 2);
    const HinfResult r = hinf_norm(sys);
    const double expected = entry.at("hinf").at("value").get<double>();
    const double expected_w = entry.at("hinf").at("w").get<double>();
    const double error = std::abs(r.value - expected) / expected;
    INFO(name << " (" << sys.states() << " states): hinf " << r.value << " (ref " << expected
              << ", rel error " << error << ") at w = " << r.peak_frequency << " (ref "
              << expected_w << "), upper " << r.upper_bound << ", iterations " << r.iterations);
    CHECK(r.status == NormStatus::converged);
    CHECK(error <= 1e-8);
    CHECK(r.upper_bound >= expected * (1.0 - 1e-12));
    CHECK(r.upper_bound <= r.value * (1.0 + 3e-10));
    CHECK(std::abs(r.peak_frequency - expected_w) <= 1e-6);
  }
}

TEST_CASE("H2 norm matches scipy's discrete Lyapunov solution to 1e-8",
          "[filters][norms][reference]") {
  for (const auto& entry : ref::reference().at("systems")) {
    if (!entry.contains("h2")) continue;
    const double value = h2_norm(reference_model(entry));
    const double expected = entry.at("h2").get<double>();
    INFO(entry.at("name").get<std::string>() << ": h2 " << value << " (ref " << expected << ")");
    CHECK(std::abs(value - expected) <= 1e-8 * expected);
  }
}

TEST_CASE("closed forms: first-order low-pass and FIR", "[filters][norms]") {
  const double ts = 1e-3, a = 0.8;
  // 1/(1 - a z^-1): peak 1/(1-a) at DC, H2^2 = 1/(1-a^2).
  const TransferFunction h({1.0}, {1.0, -a}, ts);
  const HinfResult r = hinf_norm(h);
  CHECK(r.value == Approx(1.0 / (1.0 - a)).epsilon(1e-12));
  CHECK(r.peak_frequency == Approx(0.0).margin(1e-6));
  CHECK(h2_norm(h) == Approx(1.0 / std::sqrt(1.0 - a * a)).epsilon(1e-13));
  // 1 - z^-1: peak 2 at Nyquist, H2 = sqrt(2).
  const TransferFunction d({1.0, -1.0}, {1.0}, ts);
  CHECK(hinf_norm(d).value == Approx(2.0).epsilon(1e-12));
  CHECK(hinf_norm(d).peak_frequency == Approx(std::numbers::pi).epsilon(1e-6));
  CHECK(h2_norm(d) == Approx(std::sqrt(2.0)).epsilon(1e-14));
  CHECK(hinf_norm(TransferFunction::gain(0.0, ts)).value == 0.0);
}

TEST_CASE("discrete Lyapunov solution satisfies the Stein equation", "[filters][norms]") {
  const StateSpace sys = reference_model(ref::find_entry("systems", "resonant20"));
  const Eigen::MatrixXd q = sys.b() * sys.b().transpose();
  const Eigen::MatrixXd p = discrete_lyapunov(sys.a(), q);
  const Eigen::MatrixXd residual = p - sys.a() * p * sys.a().transpose() - q;
  CHECK(residual.cwiseAbs().maxCoeff() <= 1e-12 * p.cwiseAbs().maxCoeff());
}
