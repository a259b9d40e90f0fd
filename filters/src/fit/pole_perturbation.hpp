#pragma once
// Internal: random restarts of the model fit (model_fit.cpp). The poles of a model are moved at
// random, conjugate pairs together, by a generator that depends only on (seed, index), so the
// fit is reproducible and independent of the platform's <random> distributions.
#include <complex>
#include <cstdint>
#include <vector>

namespace qshape::filters::fit::detail {

// A pair r e^{+-j a}: a -> a exp(scale n1) (kept in (0, pi)), 1 - r -> (1 - r) exp(5 scale n2);
// a real pole p = radius tanh(x): x -> x + 5 scale n, with n1, n2, n ~ N(0, 1). Results stay
// inside radius (1 - 1e-6).
std::vector<std::complex<double>> perturb_poles(const std::vector<std::complex<double>>& poles,
                                                double scale, double radius, std::uint64_t seed,
                                                int index);

}  // namespace qshape::filters::fit::detail
