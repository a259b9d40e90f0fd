#pragma once
// Internal: a deterministic restart of the model fit (model_fit.cpp). A local minimum of the
// output error often leaves one resonance of the data unmodelled while a pole pair sits where it
// helps little; this restart moves one pole pair to the frequency where the best model's
// weighted residual (summed over 7 neighbouring points) is largest, lightly damped (r = e^{-0.02
// w}).
#include <complex>
#include <vector>

#include "fit/fit_common.hpp"

namespace qshape::filters::fit::detail {

// Moves pair number `which` (modulo the number of pairs; two real poles form a pair when there is
// none) of `poles` (roots of D_free, conjugate pairs) to the residual peak of num/den over the
// band. Returns the poles unchanged when there are fewer than two.
std::vector<std::complex<double>> relocate_pair_to_residual_peak(
    const std::vector<std::complex<double>>& poles, const BandData& band, const Polynomial& num,
    const Polynomial& den, int delay, int which, double radius);

}  // namespace qshape::filters::fit::detail
