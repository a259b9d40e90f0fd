#pragma once
// Internal pieces shared by the model fit and the NMP-zero replacement: the band selection, the
// per-point weights, the error table and the linear least squares of the initial fits.
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "qshape/filters/fit/fit_options.hpp"
#include "qshape/filters/fit/frequency_data.hpp"

namespace qshape::filters::fit::detail {

// The band's points: q_k = e^{-j w_k}, data, weights c_k (relative: extra_k / |H_k|).
struct BandData {
  std::vector<int> index;  // positions in the full data
  std::vector<std::complex<double>> q;
  std::vector<std::complex<double>> h;
  std::vector<double> weight;
  int size() const { return static_cast<int>(index.size()); }
};

// Throws std::invalid_argument for a zero response under relative weighting (naming the line)
// and for an empty band ("band_low_hz/band_high_hz").
BandData select_band(const FrequencyResponseData& data, double low_hz, double high_hz,
                     Weighting weighting, const Eigen::VectorXd& extra_weights);

// "lines 12-80 of file.csv" or "points 3-70".
std::string band_location(const FrequencyResponseData& data, const BandData& band);

// z^-m N(q) / D(q) at one point.
std::complex<double> evaluate_model(const Polynomial& num, const Polynomial& den, int delay,
                                    std::complex<double> q);

struct ErrorSummary {
  std::vector<FitErrorRow> table;
  double max_in_band = 0.0;
};
ErrorSummary error_table(const FrequencyResponseData& data, const Polynomial& num,
                         const Polynomial& den, int delay, double low_hz, double high_hz);

// 1/2 sum c_k^2 |model_k - h_k|^2 over the band.
double weighted_cost(const BandData& band, const Polynomial& num, const Polynomial& den, int delay);

// argmin ||a x - rhs|| by column-pivoted QR of a with unit-norm columns (zero columns unscaled):
// the scaling keeps the QR accurate when numerator and denominator columns differ by orders of
// magnitude (e.g. a double-integrator plant). Used by the SK and vector-fitting passes.
Eigen::VectorXd column_scaled_least_squares(const Eigen::MatrixXd& a, const Eigen::VectorXd& rhs);

}  // namespace qshape::filters::fit::detail
