#pragma once
// Internal: the Ceres (Levenberg-Marquardt) refinement of one start of the model fit, with
// stable poles by parameterisation (section_product.hpp). model_fit.cpp runs it for every start.
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fit/fit_common.hpp"
#include "qshape/filters/fit/fit_options.hpp"

namespace qshape::filters::fit::detail {

struct Refinement {
  Polynomial numerator;
  Polynomial denominator;                        // with the integrators
  std::vector<std::complex<double>> free_poles;  // roots of D_free (without the integrators)
  double initial_cost = 0.0;
  double final_cost = 0.0;
  FitStatus status = FitStatus::failed;
  std::string brief_report;
  std::string full_report;  // only with FitOptions::full_report
};

// Least-squares numerator for a fixed denominator (linear in b).
Eigen::VectorXd numerator_for_denominator(const BandData& band, int nb, int delay,
                                          const Polynomial& den);

// Refines from the free poles (roots in z of D_free, conjugate pairs; reflected and clipped into
// max_pole_radius) and a numerator of size numerator_degree + 1, or, when `numerator` is empty,
// the least-squares numerator for those poles.
Refinement refine_from_poles(const BandData& band, const FitOptions& options, int delay,
                             const std::vector<std::complex<double>>& free_poles,
                             const Eigen::VectorXd& numerator);

}  // namespace qshape::filters::fit::detail
