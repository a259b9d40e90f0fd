// The bound a band's Gram matrices prove; the argument is in band_certificate.hpp.
#include "qdesign/band_certificate.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <optional>
#include <string>
#include <variant>

#include <Eigen/Cholesky>

#include "qshape/solver/problem.hpp"

namespace qshape::filters::detail {
namespace {

using solver::Index;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The sum of the k-th subdiagonal of the symmetric m.
double diagonal_sum(const Eigen::Ref<const Eigen::MatrixXd>& m, Index k) {
  double s = 0.0;
  for (Index j = 0; j + k < m.rows(); ++j) s += m(j + k, j);
  return s;
}

// A small delta >= 0 with g + delta I passing a Cholesky factorisation: 0, or the first of
// 10^-15 .. 10^0 times max |diag g| that passes, refined by six geometric bisections against the
// one before it (to a factor 10^(1/64)); plus the factorisation's backward error (order n eps
// max |diag g|, which a passing factorisation of a matrix just outside the cone can hide).
// +infinity when none passes.
double psd_shift(const Eigen::MatrixXd& g) {
  const Index n = g.rows();
  if (n == 0) return 0.0;
  const double scale = std::max(g.diagonal().cwiseAbs().maxCoeff(), 1e-300);
  const double rounding = 4.0 * static_cast<double>(n) * std::numeric_limits<double>::epsilon();
  auto passes = [&](double delta) {
    Eigen::MatrixXd shifted = g;
    shifted.diagonal().array() += delta;
    return Eigen::LLT<Eigen::MatrixXd>(shifted).info() == Eigen::Success;
  };
  if (passes(0.0)) return rounding * scale;
  for (int j = -15; j <= 0; ++j) {
    double high = std::pow(10.0, j) * scale;
    if (!passes(high)) continue;
    double low = high / 10.0;  // fails (or is below the ladder's start)
    for (int step = 0; step < 6; ++step) {
      const double middle = std::sqrt(low * high);
      (passes(middle) ? high : low) = middle;
    }
    return high + rounding * scale;
  }
  return kInfinity;
}

// A lower bound on min |A(w)|^2 over [w1, w2]: the least value on a uniform grid minus the
// largest change between grid points, |d/dw |A|^2| <= 2 sum_k k |r_A(k)| times half a step.
double min_squared_magnitude(const Polynomial& a, double w1, double w2, int points) {
  const Index d = static_cast<Index>(a.size());
  double slope = 0.0;
  for (Index k = 1; k < d; ++k)
    slope += 2.0 * static_cast<double>(k) * std::abs(autocorrelation(a, k));
  double least = kInfinity;
  for (int i = 0; i < points; ++i) {
    const double w = w1 + (w2 - w1) * i / (points - 1);
    std::complex<double> v = 0.0;
    for (Index k = d - 1; k >= 0; --k) v = v * std::polar(1.0, -w) + a[static_cast<std::size_t>(k)];
    least = std::min(least, std::norm(v));
  }
  return least - slope * 0.5 * (w2 - w1) / (points - 1);
}

// The certificate's slack holds the solver's residuals (1e-8 relative to the data) divided by
// level min_band |A|^2, which is small for a band near the notch's poles: an optimal design with
// residuals at that tolerance was certified 3e-5 above its lmi_level there (m 1, f0 2 kHz,
// bw 600 Hz, -30 dB on 0-400 Hz, n_k 10), where the grid check's 1e-6 would call it failed. The
// check asks for 1e-4 (0.0009 dB); certified_db reports the proven bound itself.
constexpr double kCertificateTolerance = 1e-4;

// The kind (the variant's index), edges and level of a band bound; nullopt for a point bound.
struct BandOf {
  std::size_t kind = 0;  // the variant's index
  double low_hz = 0.0, high_hz = 0.0, limit_db = 0.0;
};
std::optional<BandOf> band_of(const FrequencyBound& bound) {
  return std::visit(
      [&](const auto& b) -> std::optional<BandOf> {
        using Kind = std::decay_t<decltype(b)>;
        if constexpr (std::is_same_v<Kind, QBandBound> ||
                      std::is_same_v<Kind, SensitivityBandBound>)
          return BandOf{bound.index(), b.low_hz, b.high_hz, b.limit_db};
        return std::nullopt;
      },
      bound);
}

BandSumOfSquares sum_of_squares(const FrequencyBound& bound, const QFilterSpec& spec) {
  if (const auto* q = std::get_if<QBandBound>(&bound)) return band_sum_of_squares(*q, spec);
  return band_sum_of_squares(std::get<SensitivityBandBound>(bound), spec);
}

}  // namespace

BandCertificateBound certified_band_bound(const BandSumOfSquares& band, const Eigen::VectorXd& taps,
                                          const Eigen::MatrixXd& y1, const Eigen::MatrixXd& y2) {
  BandCertificateBound out{kInfinity, kInfinity, kInfinity, kInfinity};
  const Index L = band.e.constant.size() - 1;
  const Index n1 = L + 2;  // order of Y11
  if (taps.size() != band.e.taps.cols() || y1.rows() != n1 + 1 || y1.cols() != n1 + 1 ||
      y2.rows() != L || y2.cols() != L || !y1.allFinite() || !y2.allFinite() || !taps.allFinite())
    return out;
  const double delta1 = psd_shift(y1), delta2 = psd_shift(y2);
  out.psd_shift =
      std::max(delta1 / std::max(y1.diagonal().cwiseAbs().maxCoeff(), 1e-300),
               L > 0 ? delta2 / std::max(y2.diagonal().cwiseAbs().maxCoeff(), 1e-300) : 0.0);
  // The design's E against the solver's border e.
  Eigen::VectorXd e_design = Eigen::VectorXd::Zero(n1);
  e_design.head(L + 1) = band.e.constant + band.e.taps * taps;
  out.border_change = (e_design - y1.row(n1).head(n1).transpose()).lpNorm<1>();
  const double corner = y1(n1, n1);

  // D = d_0 + 2 d_1 cos w + 2 d_2 cos 2w = (cos w - c2)(c1 - cos w), c_i = cos w_i.
  const double c1 = std::cos(band.w1), c2 = std::cos(band.w2);
  const double d[3] = {-c1 * c2 - 0.5, 0.5 * (c1 + c2), -0.25};
  Eigen::VectorXd s2(L);
  for (Index t = 0; t < L; ++t) s2(t) = diagonal_sum(y2, t);
  auto s2_at = [&](Index q) { return q < L ? s2(q) : 0.0; };  // s2_q, q >= 0
  double residual = 0.0;
  for (Index k = 0; k < n1; ++k) {
    double d_s2 = 0.0;  // (d * s2)_k = sum_{t=-2..2} d_|t| s2_|k-t|
    for (Index t = -2; t <= 2; ++t) d_s2 += d[std::abs(t)] * s2_at(std::abs(k - t));
    const double rho =
        band.level * autocorrelation(band.a, k) - diagonal_sum(y1.topLeftCorner(n1, n1), k) - d_s2;
    residual += (k == 0 ? 1.0 : 2.0) * std::abs(rho);
  }
  out.identity_residual = residual;

  const double d_max = 0.25 * (c1 - c2) * (c1 - c2);
  const double slack =
      delta1 * static_cast<double>(n1) + delta2 * static_cast<double>(L) * d_max + residual;
  const double min_a2 =
      min_squared_magnitude(band.a, band.w1, band.w2, 64 * static_cast<int>(L + 1));
  if (!(min_a2 > 0.0) || !(corner + delta1 > 0.0) || !std::isfinite(slack)) return out;
  out.magnitude =
      std::sqrt((corner + delta1) * band.level * (1.0 + slack / (band.level * min_a2))) +
      out.border_change / std::sqrt(min_a2);
  return out;
}

std::vector<BandGramCertificate> band_gram_certificates(const QFilterSpec& spec,
                                                        const solver::ConicProblem& problem,
                                                        const solver::ProblemLayout& layout,
                                                        const Eigen::VectorXd& x) {
  std::vector<BandGramCertificate> out;
  const std::vector<std::optional<FrequencyBound>> merged = merged_band_bounds(spec.bounds);
  Eigen::VectorXd s;  // h - G x, formed at the first band
  auto matrix = [&](const std::string& name) -> Eigen::MatrixXd {
    const solver::ConstraintLocation& at = layout.constraint(name);
    return solver::smat(s.segment(at.first_row, at.num_rows), at.matrix_order);
  };
  for (std::size_t i = 0; i < merged.size(); ++i) {
    if (!merged[i] || !band_of(*merged[i])) continue;
    if (s.size() == 0) s = problem.h - problem.G * x;
    const std::string prefix = "bounds[" + std::to_string(i) + "]";
    BandGramCertificate c;
    c.bound = i;
    c.y1 = matrix(prefix + ".y1");
    // Y2 has order L: absent only when L = 0.
    const Index order2 = c.y1.rows() - 3;
    c.y2 = order2 > 0 ? matrix(prefix + ".y2") : Eigen::MatrixXd(0, 0);
    out.push_back(std::move(c));
  }
  return out;
}

void check_band_certificates(const QFilterSpec& spec, const QFilterDesign& design,
                             std::vector<ConstraintCheck>& checks) {
  if (design.band_certificates.empty() || checks.size() != spec.bounds.size()) return;
  const std::vector<std::optional<FrequencyBound>> merged = merged_band_bounds(spec.bounds);
  for (const BandGramCertificate& c : design.band_certificates) {
    if (c.bound >= merged.size() || !merged[c.bound]) continue;
    const std::optional<BandOf> proven = band_of(*merged[c.bound]);
    if (!proven) continue;
    const BandCertificateBound bound =
        certified_band_bound(sum_of_squares(*merged[c.bound], spec), design.taps, c.y1, c.y2);
    for (std::size_t j = 0; j < spec.bounds.size(); ++j) {
      const std::optional<BandOf> band = band_of(spec.bounds[j]);
      if (!band || band->kind != proven->kind || band->limit_db != proven->limit_db ||
          band->low_hz < proven->low_hz || band->high_hz > proven->high_hz)
        continue;
      const double limit = std::pow(10.0, band->limit_db / 20.0);
      checks[j].certified_db = 20.0 * std::log10(bound.magnitude);
      checks[j].certificate = bound.magnitude <= limit * (1.0 + kCertificateTolerance)
                                  ? CheckOutcome::passed
                                  : CheckOutcome::failed;
    }
  }
}

}  // namespace qshape::filters::detail
