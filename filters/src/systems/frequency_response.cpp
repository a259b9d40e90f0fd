#include "qshape/filters/systems/frequency_response.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "support/argument_checks.hpp"
#include "systems/schur_resolvent.hpp"

namespace qshape::filters {
Eigen::VectorXd linear_grid(double start, double stop, int n) {
  if (n < 1) throw std::invalid_argument("n: number of grid points must be >= 1");
  if (!std::isfinite(start) || !std::isfinite(stop)) {
    throw std::invalid_argument("start/stop: grid limits must be finite");
  }
  if (n == 1) return Eigen::VectorXd::Constant(1, start);
  return Eigen::VectorXd::LinSpaced(n, start, stop);
}

Eigen::VectorXd log_grid(double start, double stop, int n) {
  if (!(start > 0.0) || !(stop > 0.0)) throw std::invalid_argument("start/stop: must be > 0");
  Eigen::VectorXd exponents = linear_grid(std::log10(start), std::log10(stop), n);
  Eigen::VectorXd out = exponents.unaryExpr([](double e) { return std::pow(10.0, e); });
  out[0] = start;
  out[out.size() - 1] = n > 1 ? stop : start;
  return out;
}

Eigen::VectorXd hz_to_rad_per_sample(const Eigen::VectorXd& f_hz, double sample_time) {
  detail::require_positive_sample_time(sample_time);
  return f_hz * (2.0 * std::numbers::pi * sample_time);
}

Eigen::VectorXd rad_per_sample_to_hz(const Eigen::VectorXd& w, double sample_time) {
  detail::require_positive_sample_time(sample_time);
  return w / (2.0 * std::numbers::pi * sample_time);
}

Eigen::VectorXcd frequency_response(const TransferFunction& h, const Eigen::VectorXd& w) {
  Eigen::VectorXcd out(w.size());
  for (Eigen::Index k = 0; k < w.size(); ++k) out[k] = h.evaluate(w[k]);
  return out;
}

Eigen::VectorXcd frequency_response_hz(const TransferFunction& h, const Eigen::VectorXd& f_hz) {
  return frequency_response(h, hz_to_rad_per_sample(f_hz, h.sample_time()));
}

Eigen::VectorXcd frequency_response(const StateSpace& sys, const Eigen::VectorXd& w, int output,
                                    int input) {
  const detail::SchurResolvent resolvent(sys.channel(output, input));
  Eigen::VectorXcd out(w.size());
  for (Eigen::Index k = 0; k < w.size(); ++k) out[k] = resolvent.at(w[k])(0, 0);
  return out;
}

Eigen::VectorXcd frequency_response_hz(const StateSpace& sys, const Eigen::VectorXd& f_hz,
                                       int output, int input) {
  return frequency_response(sys, hz_to_rad_per_sample(f_hz, sys.sample_time()), output, input);
}

std::vector<Eigen::MatrixXcd> frequency_response_mimo(const StateSpace& sys,
                                                      const Eigen::VectorXd& w) {
  const detail::SchurResolvent resolvent(sys);
  std::vector<Eigen::MatrixXcd> out;
  out.reserve(static_cast<std::size_t>(w.size()));
  for (Eigen::Index k = 0; k < w.size(); ++k) out.push_back(resolvent.at(w[k]));
  return out;
}

Eigen::VectorXd magnitude_db(const Eigen::VectorXcd& h) {
  return h.cwiseAbs().unaryExpr([](double m) { return 20.0 * std::log10(m); });
}

Eigen::VectorXd phase_deg(const Eigen::VectorXcd& h, bool unwrap) {
  constexpr double to_deg = 180.0 / std::numbers::pi;
  Eigen::VectorXd phase(h.size());
  for (Eigen::Index k = 0; k < h.size(); ++k) phase[k] = std::arg(h[k]) * to_deg;
  if (unwrap) {
    double offset = 0.0;
    for (Eigen::Index k = 1; k < h.size(); ++k) {
      const double raw = std::arg(h[k]) * to_deg;
      const double previous_raw = std::arg(h[k - 1]) * to_deg;
      offset -= 360.0 * std::round((raw - previous_raw) / 360.0);
      phase[k] = raw + offset;
    }
  }
  return phase;
}

}  // namespace qshape::filters
