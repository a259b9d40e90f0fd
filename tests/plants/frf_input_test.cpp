// Bad input of the FRF reader and of the fit, each with the message it must carry, plus the
// magnitude/phase column format and the report of a Ceres run that did not converge.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "qshape/filters/fit/model_fit.hpp"
#include "qshape/filters/fit/nmp_replacement.hpp"

using namespace qshape::filters;
using namespace qshape::filters::fit;
using Catch::Contains;

namespace {
constexpr double kTs = 1e-3;  // Nyquist 500 Hz

FrequencyResponseData parse(const std::string& text) {
  std::istringstream in(text);
  return parse_frf_csv(in, kTs, "frf.csv");
}
}  // namespace

TEST_CASE("FRF csv: re/im and mag/phase headers", "[fit][input]") {
  const auto a = parse("hz,re,im\n10,1.5,-2\n# comment\n\n20,0,1\n");
  REQUIRE(a.size() == 2);
  CHECK(a.response[0] == std::complex<double>(1.5, -2.0));
  CHECK(a.source_lines == std::vector<int>{2, 5});
  const auto b = parse("hz,mag_db,phase_deg\n10,20,-90\n");
  // 20 dB, -90 deg is -10 j.
  CHECK(b.response[0].real() == Approx(0.0).margin(1e-12));
  CHECK(b.response[0].imag() == Approx(-10.0).epsilon(1e-14));
}

TEST_CASE("FRF csv: each bad input names the line", "[fit][input]") {
  CHECK_THROWS_WITH(parse("hz,re,im\n10,1,0\n20,1,0\n20,1,0\n"),
                    Contains("frf.csv:4") && Contains("increasing"));
  CHECK_THROWS_WITH(parse("hz,re,im\n10,1,0\n5,1,0\n"),
                    Contains("frf.csv:3") && Contains("increasing"));
  CHECK_THROWS_WITH(parse("hz,re,im\n10,1,0\n20,nan,0\n"),
                    Contains("frf.csv:3") && Contains("NaN"));
  CHECK_THROWS_WITH(parse("hz,re,im\n10,1,0\n600,1,0\n"),
                    Contains("frf.csv:3") && Contains("Nyquist"));
  CHECK_THROWS_WITH(parse("hz,re,im\n10,1\n"), Contains("frf.csv:2") && Contains("3 comma"));
  CHECK_THROWS_WITH(parse("hz,re,im\n10,abc,0\n"), Contains("frf.csv:2") && Contains("abc"));
  CHECK_THROWS_WITH(parse("freq,real,imag\n10,1,0\n"), Contains("frf.csv:1") && Contains("header"));
  CHECK_THROWS_WITH(parse("hz,re,im\n"), Contains("no data rows"));
  CHECK_THROWS_WITH(parse("hz,re,im\n-1,1,0\n"), Contains("frf.csv:2") && Contains("negative"));
  // 7000 dB is |H| = 10^350, beyond the largest double.
  CHECK_THROWS_WITH(parse("hz,mag_db,phase_deg\n10,0,0\n20,7000,0\n"),
                    Contains("frf.csv:3") && Contains("overflows"));
  // A NUL inside a field ends no number: "1\0x" is not 1.
  std::string nul = "hz,re,im\n10,1";
  nul += '\0';
  nul += "x,0\n";
  CHECK_THROWS_WITH(parse(nul), Contains("frf.csv:2") && Contains("cannot parse"));
}

TEST_CASE("fit: impossible order and too few points", "[fit][input]") {
  const auto data = parse("hz,re,im\n10,1,0\n20,0.9,-0.1\n30,0.8,-0.2\n");
  FitOptions o;
  o.numerator_degree = -1;
  CHECK_THROWS_WITH(fit_frequency_response(data, o), Contains("numerator_degree"));
  o = FitOptions{};
  o.denominator_degree = 1;
  o.integrators = 2;
  CHECK_THROWS_WITH(fit_frequency_response(data, o), Contains("integrators"));
  o = FitOptions{};
  o.numerator_degree = 4;
  o.denominator_degree = 4;
  CHECK_THROWS_WITH(fit_frequency_response(data, o),
                    Contains("too few points") && Contains("lines 2-4 of frf.csv"));
  o = FitOptions{};
  o.band_low_hz = 100.0;
  o.band_high_hz = 200.0;
  CHECK_THROWS_WITH(fit_frequency_response(data, o), Contains("band"));
  o = FitOptions{};
  o.max_pole_radius = 1.5;
  CHECK_THROWS_WITH(fit_frequency_response(data, o), Contains("max_pole_radius"));
  NmpReplacementOptions r;
  r.replacement_radius = 1.0;
  CHECK_THROWS_WITH(
      replace_nonminimum_phase_zeros(Polynomial{1.0, 2.0}, Polynomial{1.0}, 0, data, r),
      Contains("replacement_radius"));
}

TEST_CASE("fit: a Ceres run stopped early is reported with Ceres' summary", "[fit][input]") {
  // A lightly damped 6th-order model from a poor (Levy-only) start with one Ceres iteration.
  FrequencyResponseData data;
  data.sample_time = kTs;
  const int n = 200;
  data.frequency_hz.resize(n);
  data.response.resize(n);
  const TransferFunction truth(Polynomial{0.0, 0.3, 0.1},
                               Polynomial::from_roots({std::polar(0.97, 0.6),
                                                       std::polar(0.97, -0.6),
                                                       std::polar(0.9, 1.9),
                                                       std::polar(0.9, -1.9),
                                                       {0.5, 0.0},
                                                       {-0.3, 0.0}}),
                               kTs);
  for (int k = 0; k < n; ++k) {
    data.frequency_hz[k] = 1.0 + 498.0 * k / (n - 1);
    const double w = 2.0 * std::numbers::pi * data.frequency_hz[k] * kTs;
    // 20 % multiplicative ripple: the model cannot match, the cost stays far from zero.
    data.response[k] = truth.evaluate(w) * (1.0 + 0.2 * std::sin(37.0 * w));
  }
  FitOptions o;
  o.numerator_degree = 2;
  o.denominator_degree = 6;
  o.delay = 0;
  o.sk_iterations = 1;
  o.max_iterations = 1;
  const FitResult r = fit_frequency_response(data, o);
  CHECK(r.status == FitStatus::iteration_limit);
  CHECK_THAT(r.ceres_brief_report, Contains("NO_CONVERGENCE"));
  CHECK(std::string(to_string(r.status)) == "iteration_limit");
}
