#include "fit/fit_common.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <Eigen/Dense>

namespace qshape::filters::fit::detail {

BandData select_band(const FrequencyResponseData& data, double low_hz, double high_hz,
                     Weighting weighting, const Eigen::VectorXd& extra_weights) {
  if (extra_weights.size() != 0 && extra_weights.size() != data.size())
    throw std::invalid_argument("weights: size " + std::to_string(extra_weights.size()) +
                                " differs from the number of data points " +
                                std::to_string(data.size()));
  BandData band;
  for (int k = 0; k < data.size(); ++k) {
    const double f = data.frequency_hz[k];
    if (f < low_hz || f > high_hz) continue;
    double c = extra_weights.size() != 0 ? extra_weights[k] : 1.0;
    if (!std::isfinite(c) || c < 0.0)
      throw std::invalid_argument("weights[" + std::to_string(k) + "] must be finite and >= 0");
    const std::complex<double> h = data.response[k];
    if (weighting == Weighting::relative) {
      if (std::abs(h) == 0.0)
        throw std::invalid_argument(data.location(k) +
                                    ": zero response cannot be fitted with relative weighting");
      c /= std::abs(h);
    }
    const double w = 2.0 * std::numbers::pi * f * data.sample_time;
    band.index.push_back(k);
    band.q.push_back(std::polar(1.0, -w));
    band.h.push_back(h);
    band.weight.push_back(c);
  }
  if (band.index.empty())
    throw std::invalid_argument("band_low_hz/band_high_hz: the band [" + std::to_string(low_hz) +
                                ", " + std::to_string(high_hz) + "] Hz holds no data point");
  return band;
}

std::string band_location(const FrequencyResponseData& data, const BandData& band) {
  const int first = band.index.front();
  const int last = band.index.back();
  if (!data.source_lines.empty())
    return "lines " + std::to_string(data.source_lines[static_cast<std::size_t>(first)]) + "-" +
           std::to_string(data.source_lines[static_cast<std::size_t>(last)]) + " of " + data.source;
  return "points " + std::to_string(first) + "-" + std::to_string(last);
}

std::complex<double> evaluate_model(const Polynomial& num, const Polynomial& den, int delay,
                                    std::complex<double> q) {
  return std::pow(q, delay) * num.evaluate(q) / den.evaluate(q);
}

ErrorSummary error_table(const FrequencyResponseData& data, const Polynomial& num,
                         const Polynomial& den, int delay, double low_hz, double high_hz) {
  ErrorSummary out;
  out.table.reserve(static_cast<std::size_t>(data.size()));
  for (int k = 0; k < data.size(); ++k) {
    FitErrorRow row;
    row.frequency_hz = data.frequency_hz[k];
    row.data = data.response[k];
    const double w = 2.0 * std::numbers::pi * row.frequency_hz * data.sample_time;
    row.model = evaluate_model(num, den, delay, std::polar(1.0, -w));
    const double mag = std::abs(row.data);
    row.relative_error =
        mag > 0.0 ? std::abs(row.model - row.data) / mag : std::numeric_limits<double>::infinity();
    row.in_band = row.frequency_hz >= low_hz && row.frequency_hz <= high_hz;
    if (row.in_band) out.max_in_band = std::max(out.max_in_band, row.relative_error);
    out.table.push_back(row);
  }
  return out;
}

double weighted_cost(const BandData& band, const Polynomial& num, const Polynomial& den,
                     int delay) {
  double cost = 0.0;
  for (int k = 0; k < band.size(); ++k) {
    const auto r = band.weight[k] * (evaluate_model(num, den, delay, band.q[k]) - band.h[k]);
    cost += std::norm(r);
  }
  return 0.5 * cost;
}

Eigen::VectorXd column_scaled_least_squares(const Eigen::MatrixXd& a, const Eigen::VectorXd& rhs) {
  Eigen::VectorXd scale = a.colwise().norm().transpose();
  for (Eigen::Index j = 0; j < scale.size(); ++j)
    if (scale[j] == 0.0) scale[j] = 1.0;
  const Eigen::MatrixXd a_scaled = a * scale.cwiseInverse().asDiagonal();
  return a_scaled.colPivHouseholderQr().solve(rhs).cwiseQuotient(scale);
}

}  // namespace qshape::filters::fit::detail
