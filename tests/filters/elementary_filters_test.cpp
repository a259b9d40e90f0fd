#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "qshape/filters/systems/elementary_filters.hpp"
#include "reference_data.hpp"

using namespace qshape::filters;
namespace ref = qshape::filters::testing;

namespace {
constexpr double notch_fs = 50400.0;
constexpr double notch_ts = 1.0 / notch_fs;
using std::numbers::pi;
}  // namespace

TEST_CASE("notch product matches the generator's closed-form coefficients", "[filters][notch]") {
  const auto& entry = ref::find_entry("systems", "notch_product");
  const TransferFunction f = notch_product({{3000.0, notch_alpha_from_bandwidth(400.0, notch_ts)},
                                            {6500.0, notch_alpha_from_bandwidth(600.0, notch_ts)}},
                                           notch_ts);
  const Polynomial num(ref::to_std_vector(entry.at("num")));
  const Polynomial den(ref::to_std_vector(entry.at("den")));
  REQUIRE(f.numerator().size() == num.size());
  for (std::size_t k = 0; k < num.size(); ++k) {
    CHECK(f.numerator()[k] == Approx(num[k]).epsilon(1e-14).margin(1e-15));
    CHECK(f.denominator()[k] == Approx(den[k]).epsilon(1e-14).margin(1e-15));
  }
}

TEST_CASE("notch has a zero at w0 and alpha = 1 - pi bw / fs", "[filters][notch]") {
  const double f0 = 3000.0, bw = 400.0;
  const TransferFunction f = notch_from_bandwidth(f0, bw, notch_ts);
  CHECK(notch_alpha_from_bandwidth(bw, notch_ts) ==
        Approx(1.0 - pi * bw / notch_fs).epsilon(1e-15));
  CHECK(std::abs(f.evaluate(2 * pi * f0 * notch_ts)) <= 1e-12);
  // F_nf(1) = (2 - 2 cos w0) / (1 - 2 alpha cos w0 + alpha^2): close to, but not exactly, one.
  const double w0 = 2 * pi * f0 * notch_ts, alpha = 1.0 - pi * bw / notch_fs;
  CHECK(f.dc_gain() ==
        Approx((2 - 2 * std::cos(w0)) / (1 - 2 * alpha * std::cos(w0) + alpha * alpha))
            .epsilon(1e-12));
  // The -3 dB width of this notch is close to bw for narrow notches.
  double lo = f0, hi = f0;
  while (std::abs(f.evaluate(2 * pi * lo * notch_ts)) < std::sqrt(0.5)) lo -= 0.1;
  while (std::abs(f.evaluate(2 * pi * hi * notch_ts)) < std::sqrt(0.5)) hi += 0.1;
  CHECK(hi - lo == Approx(bw).epsilon(0.05));
  CHECK(f.poles().size() == 2);
  CHECK(std::abs(f.poles()[0]) == Approx(1.0 - pi * bw / notch_fs).epsilon(1e-12));
}

TEST_CASE("band-pass filters peak at the centre frequency", "[filters][bandpass]") {
  const double f0 = 1000.0, w0 = 2 * pi * f0 * notch_ts;
  const TransferFunction bp = bandpass_from_bandwidth(f0, 400.0, notch_ts);
  CHECK(std::abs(bp.evaluate(w0)) == Approx(1.0).epsilon(1e-12));
  CHECK(std::abs(bp.evaluate(0.0)) <= 1e-15);
  CHECK(std::abs(bp.evaluate(pi)) <= 1e-12);
  const TransferFunction complement = notch_complement(f0, 0.95, notch_ts);
  CHECK(std::abs(complement.evaluate(w0) - 1.0) <= 1e-12);
  CHECK(complement.relative_degree() == 1);
}

TEST_CASE("binomial low-pass matches the binomial coefficients", "[filters][lowpass]") {
  const auto& entry = ref::find_entry("systems", "binomial4");
  const TransferFunction lp = binomial_lowpass(4, notch_ts);
  const auto expected = ref::to_std_vector(entry.at("num"));
  for (std::size_t k = 0; k < expected.size(); ++k) CHECK(lp.numerator()[k] == expected[k]);
  CHECK(lp.dc_gain() == 1.0);
  CHECK(std::abs(lp.evaluate(pi)) <= 1e-15);
}
