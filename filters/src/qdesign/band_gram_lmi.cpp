// The band bound's Gram-matrix LMIs; the maths is in band_gram_lmi.hpp.
#include "qdesign/band_gram_lmi.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <variant>

#include "qshape/filters/qdesign/qfilter_spec.hpp"

namespace qshape::filters::detail {
namespace {

using solver::Index;

// (B * theta) as a (length x N) convolution matrix.
Eigen::MatrixXd times_numerator(const QFilterSpec& spec, Index length) {
  const Index n = spec.fir_order + 1;
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(length, n);
  for (Index j = 0; j < n; ++j)
    for (Index k = 0; k < static_cast<Index>(spec.notch_numerator.size()) && j + k < length; ++k)
      c(j + k, j) = spec.notch_numerator[static_cast<std::size_t>(k)];
  return c;
}

// D's coefficients d_0, d_1, d_2 (band_gram_lmi.hpp) and the weight of s2_t in (d * s2)_k.
struct BandWeight {
  double d[3];
  BandWeight(double w1, double w2) {
    const double c1 = std::cos(w1), c2 = std::cos(w2);
    d[0] = -c1 * c2 - 0.5;
    d[1] = 0.5 * (c1 + c2);
    d[2] = -0.25;
  }
  double at(Index t) const { return t >= 0 && t <= 2 ? d[t] : 0.0; }
  // s2_t = sum_i Y2(i, i - t) enters (d * s2)_k with d_|k-t| + d_(k+t) (t > 0) or d_k (t = 0).
  double coefficient(Index k, Index t) const {
    return at(std::abs(k - t)) + (t > 0 ? at(k + t) : 0.0);
  }
};

void check_band(const BandFir& e, const Polynomial& a) {
  const Index L = e.constant.size() - 1;
  if (L < 0 || e.taps.rows() != L + 1)
    throw std::invalid_argument("band_gram_lmis: E must have matching constant and tap rows");
  if (static_cast<Index>(a.size()) > L + 1)
    throw std::invalid_argument("band_gram_lmis: deg A exceeds deg E");
}

Index band_fir_length(const QFilterSpec& spec) {
  return std::max<Index>(static_cast<Index>(spec.notch_numerator.size()) + spec.fir_order,
                         static_cast<Index>(spec.notch_denominator.size()));
}

}  // namespace

double autocorrelation(const Polynomial& a, solver::Index k) {
  double r = 0.0;
  for (Index j = 0; j + k < static_cast<Index>(a.size()); ++j)
    r += a[static_cast<std::size_t>(j)] * a[static_cast<std::size_t>(j + k)];
  return r;
}

BandFir band_fir_of_q(const QFilterSpec& spec) {
  const Index length = band_fir_length(spec);
  BandFir e{Eigen::VectorXd::Zero(length), -times_numerator(spec, length)};
  for (std::size_t k = 0; k < spec.notch_denominator.size(); ++k)
    e.constant(static_cast<Index>(k)) = spec.notch_denominator[k];
  return e;
}

BandFir band_fir_of_sensitivity(const QFilterSpec& spec) {
  const Index length = band_fir_length(spec);
  return {Eigen::VectorXd::Zero(length), times_numerator(spec, length)};
}

BoundLmis band_gram_lmis(const BandFir& e, const Polynomial& a, double level, double w1,
                         double w2) {
  check_band(e, a);
  const Index L = e.constant.size() - 1;
  const Index taps = e.taps.cols();
  const Index n1 = L + 2;  // order of Y11 (S1 of degree L + 1)
  const Index n2 = L;      // order of Y2 (S2 of degree L - 1)
  const BandWeight weight(w1, w2);
  // Free variables after the taps: Y11(i, j), 1 <= j <= i < n1, then Y2(i, j), 0 <= j <= i < n2.
  std::vector<Index> y11_offset(static_cast<std::size_t>(n1), 0);  // column j's first variable
  Index next = taps;
  for (Index j = 1; j < n1; ++j) {
    y11_offset[static_cast<std::size_t>(j)] = next - j;  // + i gives (i, j)
    next += n1 - j;
  }
  auto y11_var = [&](Index i, Index j) { return y11_offset[static_cast<std::size_t>(j)] + i; };
  std::vector<Index> y2_offset(static_cast<std::size_t>(std::max<Index>(n2, 1)), 0);
  for (Index j = 0; j < n2; ++j) {
    y2_offset[static_cast<std::size_t>(j)] = next - j;
    next += n2 - j;
  }
  auto y2_var = [&](Index i, Index j) { return y2_offset[static_cast<std::size_t>(j)] + i; };

  BoundLmi y1{"y1", n1 + 1, {}};
  BoundLmi y2{"y2", n2, {}};
  const Index border = n1;
  // Y11's free entries.
  for (Index j = 1; j < n1; ++j)
    for (Index i = j; i < n1; ++i) y1.entries.push_back({y11_var(i, j), i, j, 1.0});
  // Y11(k, 0) = level r_A(k) - sum_{i > k} Y11(i, i - k) - (d * s2)_k.
  for (Index k = 0; k < n1; ++k) {
    const double r = autocorrelation(a, k);
    if (r != 0.0) y1.entries.push_back({-1, k, 0, level * r});
    for (Index i = k + 1; i < n1; ++i) y1.entries.push_back({y11_var(i, i - k), k, 0, -1.0});
    for (Index t = 0; t < n2; ++t) {
      const double coefficient = weight.coefficient(k, t);
      if (coefficient == 0.0) continue;
      for (Index i = t; i < n2; ++i) y1.entries.push_back({y2_var(i, i - t), k, 0, -coefficient});
    }
  }
  // The border e (its last entry, of degree L + 1, is zero) and the corner.
  for (Index i = 0; i <= L; ++i) {
    if (e.constant(i) != 0.0) y1.entries.push_back({-1, border, i, e.constant(i)});
    for (Index j = 0; j < taps; ++j)
      if (e.taps(i, j) != 0.0) y1.entries.push_back({j, border, i, e.taps(i, j)});
  }
  y1.entries.push_back({-1, border, border, level});
  for (Index j = 0; j < n2; ++j)
    for (Index i = j; i < n2; ++i) y2.entries.push_back({y2_var(i, j), i, j, 1.0});

  BoundLmis out;
  out.auxiliary_variables = next - taps;
  out.lmis.push_back(std::move(y1));
  if (n2 > 0) out.lmis.push_back(std::move(y2));
  return out;
}

namespace {

// The union of b into a when both are bands of one kind and one level that overlap or touch.
template <class Band>
bool merge_band(Band& a, const Band& b) {
  if (a.limit_db != b.limit_db || std::max(a.low_hz, b.low_hz) > std::min(a.high_hz, b.high_hz))
    return false;
  a.low_hz = std::min(a.low_hz, b.low_hz);
  a.high_hz = std::max(a.high_hz, b.high_hz);
  return true;
}

bool merge_bound(FrequencyBound& a, const FrequencyBound& b) {
  if (auto* qa = std::get_if<QBandBound>(&a))
    if (const auto* qb = std::get_if<QBandBound>(&b)) return merge_band(*qa, *qb);
  if (auto* sa = std::get_if<SensitivityBandBound>(&a))
    if (const auto* sb = std::get_if<SensitivityBandBound>(&b)) return merge_band(*sa, *sb);
  return false;
}

}  // namespace

std::vector<std::optional<FrequencyBound>> merged_band_bounds(
    const std::vector<FrequencyBound>& bounds) {
  std::vector<std::optional<FrequencyBound>> out(bounds.begin(), bounds.end());
  // Until no pair merges: a union can reach a band that neither part touched.
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < out.size(); ++i)
      for (std::size_t j = i + 1; out[i] && j < out.size(); ++j)
        if (out[j] && merge_bound(*out[i], *out[j])) {
          out[j].reset();
          merged = true;
        }
  }
  return out;
}

void add_band_gram_blocks(const BandSumOfSquares& band,
                          const std::vector<solver::LinearExpression>& theta,
                          const std::string& prefix, solver::ProblemBuilder& builder) {
  const BandFir& e = band.e;
  check_band(e, band.a);
  const Index L = e.constant.size() - 1;
  if (static_cast<Index>(theta.size()) != e.taps.cols())
    throw std::logic_error("add_band_gram_blocks: theta must hold one expression per tap");
  const Index n1 = L + 2;  // order of Y11
  const Index n2 = L;      // order of Y2
  const BandWeight weight(band.w1, band.w2);
  const solver::VariableBlock y1 = builder.add_symmetric_matrix(prefix + ".y1", n1 + 1, true);
  solver::VariableBlock y2;
  if (n2 > 0) y2 = builder.add_symmetric_matrix(prefix + ".y2", n2, true);
  for (Index k = 0; k < n1; ++k) {
    solver::LinearExpression row;
    for (Index j = 0; j + k < n1; ++j) row.add(y1.entry(j + k, j));
    for (Index t = 0; t < n2; ++t) {
      const double coefficient = weight.coefficient(k, t);
      if (coefficient == 0.0) continue;
      for (Index j = 0; j + t < n2; ++j) row.add(y2.entry(j + t, j), coefficient);
    }
    builder.add_equality(row, band.level * autocorrelation(band.a, k),
                         prefix + ".gram[" + std::to_string(k) + "]");
  }
  // The border e (zero-padded to n1 entries) and the corner.
  for (Index i = 0; i < n1; ++i) {
    solver::LinearExpression row = y1.entry(n1, i);
    if (i <= L)
      for (Index j = 0; j < e.taps.cols(); ++j)
        if (e.taps(i, j) != 0.0) row.add(theta[static_cast<std::size_t>(j)], -e.taps(i, j));
    builder.add_equality(row, i <= L ? e.constant(i) : 0.0,
                         prefix + ".border[" + std::to_string(i) + "]");
  }
  builder.add_equality(y1.entry(n1, n1), band.level, prefix + ".level");
}

}  // namespace qshape::filters::detail
