#include "fit/pole_perturbation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace qshape::filters::fit::detail {

namespace {

// splitmix64: a small, well-mixed generator with a fully specified output sequence.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  // Uniform in (0, 1).
  double uniform() { return (static_cast<double>(next() >> 11) + 0.5) * 0x1.0p-53; }
  // Box-Muller.
  double normal() {
    const double u1 = uniform();
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  std::uint64_t state_;
};

}  // namespace

std::vector<std::complex<double>> perturb_poles(const std::vector<std::complex<double>>& poles,
                                                double scale, double radius, std::uint64_t seed,
                                                int index) {
  SplitMix64 rng(seed ^ (0xd1b54a32d192ed03ULL * static_cast<std::uint64_t>(index + 1)));
  const double limit = radius * (1.0 - 1e-6);
  std::vector<std::complex<double>> out;
  out.reserve(poles.size());
  for (const auto& p : poles) {
    const bool real = std::abs(p.imag()) <= 1e-9 * std::max(1.0, std::abs(p));
    if (!real && p.imag() < 0.0) continue;  // added with its partner
    if (real) {
      const double x = std::atanh(std::clamp(p.real() / radius, -1.0 + 1e-12, 1.0 - 1e-12));
      out.emplace_back(radius * std::tanh(x + 5.0 * scale * rng.normal()), 0.0);
      continue;
    }
    const double angle =
        std::clamp(std::arg(p) * std::exp(scale * rng.normal()), 1e-4, std::numbers::pi - 1e-4);
    const double gap = std::max(1.0 - std::abs(p), 1e-9) * std::exp(5.0 * scale * rng.normal());
    const double r = std::clamp(1.0 - gap, 0.0, limit);
    out.push_back(std::polar(r, angle));
    out.push_back(std::polar(r, -angle));
  }
  if (out.size() != poles.size()) return poles;  // not in conjugate pairs: leave unchanged
  return out;
}

}  // namespace qshape::filters::fit::detail
