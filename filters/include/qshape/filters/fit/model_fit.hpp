#pragma once
// Reduced-order discrete nominal model fit z^-m N(z^-1)/D(z^-1) to frequency-response data.
// Ceres (Levenberg-Marquardt) minimises the weighted complex output error
//   1/2 sum_{k in band} c_k^2 |z_k^-m N(z_k^-1)/D(z_k^-1) - H_k|^2,  c_k = weight (x 1/|H_k|)
// from several starts and keeps the lowest cost (a non-convex problem: one start can end in a
// local minimum). The starts: the Levy/Sanathanan-Koerner linear fit (linear_fit.hpp), vector
// fitting with pole relocation (vector_fitting.hpp), then FitOptions::perturbed_starts restarts
// from the best model so far with its poles moved (a pair to the residual peak, or all at random,
// seeded and reproducible). FitResult
// tells how many starts reached the best cost, and warns when only one did.
// Stable poles by parameterisation: D_free is a product of second-order sections
//   1 + a1 z^-1 + a2 z^-2,  a2 = r^2 tanh(u),  a1 = r (1 + tanh(u)) tanh(v)
// (the open stability triangle of a section scaled to radius r = max_pole_radius, which holds
// complex pairs and real pairs alike), and one section 1 - r tanh(s) z^-1 for an odd degree.
#include "qshape/filters/fit/fit_options.hpp"
#include "qshape/filters/fit/frequency_data.hpp"

namespace qshape::filters::fit {

// Throws std::invalid_argument for invalid options or data (naming the field), and when the band
// holds too few points for the number of unknowns (naming the band and the data lines). A Ceres
// run that does not converge is returned with status != converged and Ceres' own report.
FitResult fit_frequency_response(const FrequencyResponseData& data, const FitOptions& options);

// One Ceres refinement of the same cost from a given model z^-m N/D (m = options.delay, which
// must be DelayMode::fixed; N with numerator_degree + 1 and D with denominator_degree + 1
// coefficients, D[0] != 0; N and D are scaled so that D[0] = 1). With options.integrators = k, D
// must have k roots within 1e-6 of z = 1, which stay fixed. Poles outside max_pole_radius are
// reflected (1/conj p) and clipped inside it first. No other start is tried (the starts options
// are ignored), so the result has one start ("given"), no warning, and initial_cost /
// initial_max_relative_error describe the given model. Use it to polish a known or previous
// model, or to compare the fit's cost with a refinement from the expected model. Throws
// std::invalid_argument as fit_frequency_response does, and naming "numerator" or
// "denominator" for a model of the wrong shape.
FitResult refine_frequency_response(const FrequencyResponseData& data, const FitOptions& options,
                                    const Polynomial& numerator, const Polynomial& denominator);

}  // namespace qshape::filters::fit
