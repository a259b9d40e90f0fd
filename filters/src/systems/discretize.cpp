#include "qshape/filters/systems/discretize.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/LU>
#include <unsupported/Eigen/MatrixFunctions>

#include "support/argument_checks.hpp"

namespace qshape::filters {
namespace {

using Eigen::MatrixXd;

// Van Loan: exp([A B; 0 0] t) = [e^{At}, int_0^t e^{As} ds B; 0, I].
struct HoldIntegrals {
  MatrixXd phi;    // e^{A t}
  MatrixXd gamma;  // int_0^t e^{A s} ds B
};

HoldIntegrals hold_integrals(const MatrixXd& a, const MatrixXd& b, double t) {
  const Eigen::Index n = a.rows(), m = b.cols();
  MatrixXd block = MatrixXd::Zero(n + m, n + m);
  block.topLeftCorner(n, n) = a * t;
  block.topRightCorner(n, m) = b * t;
  const MatrixXd e = block.exp();
  return {e.topLeftCorner(n, n), e.topRightCorner(n, m)};
}

}  // namespace

StateSpace discretize_zoh(const ContinuousStateSpace& sys, double sample_time, double input_delay) {
  detail::require_positive_sample_time(sample_time);
  if (!std::isfinite(input_delay) || input_delay < 0.0) {
    throw std::invalid_argument("input_delay: must be finite and >= 0 seconds");
  }
  // input_delay = d Ts + theta, 0 <= theta < Ts. Round-off of the division must not turn an exact
  // multiple of Ts into (d-1) Ts + (Ts - tiny), so snap theta to 0 within 1e-12 Ts.
  double whole = std::floor(input_delay / sample_time);
  double theta = input_delay - whole * sample_time;
  if (theta > sample_time * (1.0 - 1e-12)) {
    whole += 1.0;
    theta = 0.0;
  }
  if (theta < 1e-12 * sample_time) theta = 0.0;
  const auto d = static_cast<Eigen::Index>(whole);
  const bool fractional = theta > 0.0;
  const Eigen::Index n = sys.states(), m = sys.inputs(), p = sys.outputs();

  // x[k+1] = Phi x[k] + Gamma1 u[k-d-1] + Gamma0 u[k-d].
  const HoldIntegrals late = hold_integrals(sys.a(), sys.b(), sample_time - theta);
  MatrixXd phi = late.phi;
  const MatrixXd& gamma0 = late.gamma;
  MatrixXd gamma1 = MatrixXd::Zero(n, m);
  if (fractional) {
    const HoldIntegrals early = hold_integrals(sys.a(), sys.b(), theta);
    phi = late.phi * early.phi;
    gamma1 = late.phi * early.gamma;
  }

  // Stored inputs w_j = u[k-j], j = 1..q, after the plant states.
  const Eigen::Index q = d + (fractional ? 1 : 0);
  const Eigen::Index total = n + q * m;
  MatrixXd ad = MatrixXd::Zero(total, total);
  MatrixXd bd = MatrixXd::Zero(total, m);
  MatrixXd cd = MatrixXd::Zero(p, total);
  MatrixXd dd = MatrixXd::Zero(p, m);
  ad.topLeftCorner(n, n) = phi;
  cd.leftCols(n) = sys.c();
  // Where u[k-j] lives: the input (j == 0) or the stored block j.
  auto place = [&](Eigen::Index j, const MatrixXd& state_gain, const MatrixXd& output_gain) {
    if (j == 0) {
      bd.topRows(n) += state_gain;
      dd += output_gain;
    } else {
      ad.block(0, n + (j - 1) * m, n, m) += state_gain;
      cd.block(0, n + (j - 1) * m, p, m) += output_gain;
    }
  };
  const MatrixXd zero_output = MatrixXd::Zero(p, m);
  const MatrixXd zero_state = MatrixXd::Zero(n, m);
  place(d, gamma0, fractional ? zero_output : sys.d());
  if (fractional) place(d + 1, gamma1, sys.d());
  // Shift register: w_1[k+1] = u[k], w_j[k+1] = w_{j-1}[k].
  if (q > 0) bd.block(n, 0, m, m).setIdentity();
  for (Eigen::Index j = 2; j <= q; ++j) {
    ad.block(n + (j - 1) * m, n + (j - 2) * m, m, m).setIdentity();
  }
  return StateSpace(ad, bd, cd, dd, sample_time);
}

StateSpace discretize_tustin(const ContinuousStateSpace& sys, double sample_time,
                             std::optional<double> prewarp_hz) {
  detail::require_positive_sample_time(sample_time);
  // s = (2/h) (z-1)/(z+1); pre-warping replaces Ts by h = 2 tan(w_p Ts/2) / w_p.
  double h = sample_time;
  if (prewarp_hz) {
    const double nyquist = 0.5 / sample_time;
    if (!std::isfinite(*prewarp_hz) || *prewarp_hz <= 0.0 || *prewarp_hz >= nyquist) {
      throw std::invalid_argument("prewarp_hz: must lie in (0, " + std::to_string(nyquist) +
                                  ") Hz");
    }
    const double wp = 2.0 * std::numbers::pi * *prewarp_hz;
    h = 2.0 * std::tan(wp * sample_time / 2.0) / wp;
  }
  const Eigen::Index n = sys.states();
  const MatrixXd left = MatrixXd::Identity(n, n) - 0.5 * h * sys.a();
  const Eigen::PartialPivLU<MatrixXd> lu(left);
  if (n > 0 && !(lu.rcond() > 1e-14)) {
    throw std::invalid_argument("sys: A has an eigenvalue at 2/h; the Tustin map is singular");
  }
  // Same realisation as the generalised bilinear transform with alpha = 1/2.
  const MatrixXd ad = lu.solve(MatrixXd::Identity(n, n) + 0.5 * h * sys.a());
  const MatrixXd bd = lu.solve(h * sys.b());
  const MatrixXd cd =
      Eigen::PartialPivLU<MatrixXd>(left.transpose()).solve(sys.c().transpose()).transpose();
  const MatrixXd dd = sys.d() + 0.5 * sys.c() * bd;
  return StateSpace(ad, bd, cd, dd, sample_time);
}

}  // namespace qshape::filters
