#pragma once
// Options, status and result of the reduced-order discrete model fit (model_fit.hpp).
//
// The model is  P̂(z^-1) = z^-m N(z^-1) / D(z^-1),  N and D in ascending powers of z^-1 with
// D[0] = 1, deg N = numerator_degree, deg D = denominator_degree.
#include <complex>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "qshape/filters/systems/polynomial.hpp"
#include "qshape/filters/systems/transfer_function.hpp"

namespace qshape::filters::fit {

enum class DelayMode {
  fixed,   // use FitOptions::delay
  search,  // fit every m in [min_delay, max_delay] and keep the lowest weighted cost
};

enum class Weighting {
  relative,  // residual (model - data) / |data|: the relative complex error (default)
  absolute,  // residual model - data
};

enum class FitStatus {
  converged,        // Ceres reported CONVERGENCE
  iteration_limit,  // Ceres stopped at max_iterations (NO_CONVERGENCE); see the Ceres report
  failed,           // Ceres reported FAILURE or the solution is unusable; see the Ceres report
};
const char* to_string(FitStatus status);

struct FitOptions {
  int numerator_degree = 2;    // deg N in z^-1 (N has numerator_degree + 1 coefficients), >= 0
  int denominator_degree = 2;  // deg D in z^-1, >= integrators
  DelayMode delay_mode = DelayMode::fixed;
  int delay = 0;      // m for DelayMode::fixed, >= 0
  int min_delay = 0;  // searched range for DelayMode::search
  int max_delay = 4;
  // Poles fixed at z = 1 (rigid-body / integrator modes): D = (1 - z^-1)^integrators D_free, with
  // only D_free fitted. They count in denominator_degree.
  int integrators = 0;
  // Fit band: the points with band_low_hz <= f <= band_high_hz are fitted and the error is
  // reported over them.
  double band_low_hz = 0.0;
  double band_high_hz = std::numeric_limits<double>::infinity();
  Weighting weighting = Weighting::relative;
  // Optional extra per-point weights (empty, or one finite value >= 0 per data point), multiplying
  // the residual of that point.
  Eigen::VectorXd weights;
  // Stability by parameterisation: every fitted pole has |p| < max_pole_radius (in (0, 1]).
  double max_pole_radius = 0.9999;
  // Several starts, each refined by Ceres; the lowest final cost is kept (see FitResult::starts).
  // Start 1, linear_fit.hpp: Levy (first pass) then Sanathanan-Koerner re-weighted passes, run
  // until the denominator changes less than sk_tolerance (relative, max norm) or sk_iterations.
  int sk_iterations = 100;
  double sk_tolerance = 1e-13;
  // Start 2, vector_fitting.hpp: vector fitting with pole relocation (z domain) from lightly
  // damped poles spread over the band; 0 leaves this start out.
  int vector_fitting_iterations = 30;
  double vector_fitting_tolerance = 1e-10;  // stop when the poles' polynomial changes less
  // Then perturbed_starts restarts from the best model so far, its poles moved: the even ones
  // (1st, 3rd, ...) put one pole pair, in turn, at the frequency of the largest residual with 2 %
  // damping; the odd ones move every pole at random (angle x exp(perturbation_scale n1),
  // log(1 - |p|) + 5 perturbation_scale n2, n ~ N(0, 1)) from a generator seeded with `seed` (any
  // value): the same options give the same fit. The best start is then polished by one more
  // Ceres run.
  int perturbed_starts = 8;  // in [0, 1000]
  double perturbation_scale = 0.1;
  std::uint64_t seed = 1;
  // A start "reached the best cost" when its final cost <= best (1 + best_cost_tolerance)
  // + 1e-20 E0, E0 = 1/2 sum c_k^2 |H_k|^2 the cost of the zero model (so that exact data, fitted
  // to rounding by several starts, counts them all).
  double best_cost_tolerance = 1e-4;
  // Ceres Levenberg-Marquardt refinement.
  // Ceres stops on a relative cost change below function_tolerance, a step below
  // parameter_tolerance (relative) or a gradient below gradient_tolerance (max norm).
  int max_iterations = 500;
  double function_tolerance = 1e-12;
  double gradient_tolerance = 1e-14;
  double parameter_tolerance = 1e-12;
  bool full_report = false;  // also keep Ceres' FullReport (long)

  // Throws std::invalid_argument naming the field.
  void validate() const;
};

struct FitErrorRow {
  double frequency_hz = 0.0;
  std::complex<double> data;
  std::complex<double> model;
  double relative_error = 0.0;  // |model - data| / |data|
  bool in_band = false;
};

struct DelayCandidate {
  int delay = 0;
  double cost = 0.0;
  double max_relative_error = 0.0;
  FitStatus status = FitStatus::converged;
};

// One refined start of the fit.
struct FitStart {
  std::string origin;         // "sanathanan-koerner", "vector-fitting", "relocated 1",
                              // "perturbed 2", ..., "given"
  double initial_cost = 0.0;  // 1/2 sum of squared weighted residuals at the start (stable poles)
  double final_cost = 0.0;    // after Ceres
  FitStatus status = FitStatus::failed;
};

struct FitResult {
  Polynomial numerator;    // N, ascending powers of z^-1
  Polynomial denominator;  // D, D[0] = 1
  int delay = 0;           // m
  double sample_time = 0.0;
  FitStatus status = FitStatus::failed;

  std::vector<FitErrorRow> error_table;  // every data point
  int points_in_band = 0;
  double max_relative_error = 0.0;          // over the band, after Ceres
  double initial_max_relative_error = 0.0;  // over the band, of the linear (Levy/SK) fit
  double initial_cost = 0.0;  // 1/2 sum of squared weighted residuals of the linear fit
  double final_cost = 0.0;    // same after Ceres
  int sk_iterations = 0;
  std::string ceres_brief_report;
  std::string ceres_full_report;           // only with FitOptions::full_report
  std::vector<DelayCandidate> candidates;  // one per tried delay (search), else one

  // How the optimum was found (for the kept delay): every refined start, how many ended within
  // best_cost_tolerance of the best final cost, the origin of the kept one, and a warning (empty
  // when at least two starts agree) when a single start found the best cost, i.e. the optimum
  // was not confirmed by a second start.
  std::vector<FitStart> starts;
  int starts_at_best = 0;
  std::string best_start;
  std::string warning;

  // z^-m N / D.
  TransferFunction model() const;
  // N / D without the delay.
  TransferFunction model_without_delay() const;
};

}  // namespace qshape::filters::fit
