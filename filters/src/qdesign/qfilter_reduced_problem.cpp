// The reduced (P-free) conic form of the optimal Q-filter problem; the maths and the layout are in
// qfilter_reduced_problem.hpp.
#include "qshape/filters/qdesign/qfilter_reduced_problem.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/QR>
#include <Eigen/SparseCore>

#include "qshape/filters/qdesign/qfilter_problem.hpp"

namespace qshape::filters {
namespace {

using solver::ConeKind;
using solver::Index;
using Triplet = Eigen::Triplet<double, int>;

constexpr double kInvSqrt2 = 1.0 / std::numbers::sqrt2;

// Index of (row, col), row >= col, in svec of an order-n matrix (lower triangle, column-major).
Index svec_index(Index row, Index col, Index n) {
  return col * n - col * (col - 1) / 2 + (row - col);
}

Eigen::VectorXd padded(const Polynomial& p, Index length) {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(length);
  for (Index i = 0; i < length && i < static_cast<Index>(p.size()); ++i)
    v(i) = p[static_cast<std::size_t>(i)];
  return v;
}

// C_beta (L x N): (C theta)_i = sum_j beta_{i-j} theta_j, the coefficients of beta * theta.
Eigen::MatrixXd convolution_matrix(const Polynomial& beta, Index fir_length, Index taps) {
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(fir_length, taps);
  for (Index j = 0; j < taps; ++j)
    for (Index k = 0; k < static_cast<Index>(beta.size()) && j + k < fir_length; ++k)
      c(j + k, j) = beta[static_cast<std::size_t>(k)];
  return c;
}

// a~ = J (a zero-padded to L).
Eigen::VectorXd reversed_padded_denominator(const ReducedFirFactors& f) {
  return padded(f.denominator, f.fir_length).reverse();
}

// The affine map s = h - G x, collected row by row; border coefficients are given per entry b_j
// of X and converted to svec coordinates (x = sqrt(2) b_j).
class RowCollector {
 public:
  explicit RowCollector(const QFilterReducedLayout& layout) : layout_(layout) {}
  Index rows() const { return rows_; }
  Index add_row() { return rows_++; }
  void add(Index row, Index col, double value) {
    if (value != 0.0) t_.emplace_back(static_cast<int>(row), static_cast<int>(col), value);
  }
  // value * b_j.
  void add_border(Index row, Index j, double value) {
    add(row, layout_.border_index(j), value * kInvSqrt2);
  }
  solver::SparseMatrix matrix(Index cols) const {
    solver::SparseMatrix m(rows_, cols);
    m.setFromTriplets(t_.begin(), t_.end());
    return m;
  }

 private:
  const QFilterReducedLayout& layout_;
  Index rows_ = 0;
  std::vector<Triplet> t_;
};

// Row k: diag_k(Y) - r_a(k) x_c (svec coefficient 1 on diagonal 0, 1/sqrt(2) below it).
void add_kyp_rows(const QFilterReducedLayout& layout, const Eigen::VectorXd& a,
                  RowCollector& rows) {
  const Index L = layout.fir_length;
  for (Index k = 0; k < L; ++k) {
    const Index row = rows.add_row();
    const double tau = k == 0 ? 1.0 : kInvSqrt2;
    for (Index j = 0; j + k < L; ++j) rows.add(row, svec_index(j + k, j, layout.order), tau);
    const double r = k < a.size() ? a.head(a.size() - k).dot(a.tail(a.size() - k)) : 0.0;
    rows.add(row, layout.corner_index, -r);
  }
}

// The rows of a linear map of the border given as a dense matrix over b (rows x L).
void add_border_rows(const Eigen::MatrixXd& coefficients, RowCollector& rows) {
  for (Index r = 0; r < coefficients.rows(); ++r) {
    const Index row = rows.add_row();
    for (Index j = 0; j < coefficients.cols(); ++j) rows.add_border(row, j, coefficients(r, j));
  }
}

// The cones of one frequency bound: slack = constant + taps theta with theta = M b, so
// h = constant and the border gets -(taps M).
void add_bound_cones(const QFilterSpec& spec, const FrequencyBound& bound,
                     const Eigen::MatrixXd& taps_from_border, RowCollector& rows,
                     std::vector<double>& h, std::vector<solver::ConeSpec>& cones) {
  for (const BoundCone& bc : bound_cones(bound, spec)) {
    cones.push_back(bc.cone);
    const Eigen::MatrixXd coefficient = bc.taps * taps_from_border;
    for (Index r = 0; r < bc.cone.size(); ++r) {
      const Index row = rows.add_row();
      h.push_back(bc.constant(r));
      for (Index j = 0; j < coefficient.cols(); ++j) rows.add_border(row, j, -coefficient(r, j));
    }
  }
}

}  // namespace

Index QFilterReducedLayout::border_index(Index j) const {
  return svec_index(fir_length, j, order);
}

ReducedFirFactors reduced_fir_factors(const QFilterSpec& spec) {
  spec.validate();
  ReducedFirFactors f;
  switch (spec.objective) {
    case QFilterObjective::k_hinf:
      break;
    case QFilterObjective::sensitivity_hinf:
      f.numerator = spec.notch_numerator.trimmed();
      f.denominator = spec.notch_denominator.trimmed();
      break;
    case QFilterObjective::weighted_sensitivity_hinf:
      f.numerator = (spec.notch_numerator * spec.weight->numerator()).trimmed();
      f.denominator = (spec.notch_denominator * spec.weight->denominator()).trimmed();
      break;
  }
  if (f.numerator.is_zero())
    throw std::invalid_argument("QFilterSpec.notch_numerator: the objective's FIR factor is zero");
  const int taps = spec.fir_order + 1;
  f.fir_length = std::max(taps + f.numerator.degree(), f.denominator.degree() + 1);
  return f;
}

QFilterReducedProblem build_qfilter_reduced_problem(const QFilterSpec& spec) {
  QFilterReducedProblem out;
  out.factors = reduced_fir_factors(spec);  // validates spec
  out.spec = spec;
  out.fixed_taps = causal_taps(spec.notch_numerator, spec.notch_denominator, spec.delay);
  const Index n_taps = spec.fir_order + 1;
  const Index L = out.factors.fir_length;

  QFilterReducedLayout& layout = out.layout;
  layout.fir_length = L;
  layout.order = L + 1;
  layout.corner_index = svec_index(L, L, layout.order);
  const Index num_variables = solver::svec_size(layout.order);

  // T^+ and the left null space of C_beta from one Householder QR, C = Q [R1; 0]: T^+ = R1^-1 Q1'
  // and the last L - N columns of Q are an orthonormal basis of the left null space (C has full
  // column rank for any nonzero beta, being banded lower-trapezoidal with a nonzero diagonal
  // after its leading zeros are dropped; orthogonality of Q holds to rounding whatever the
  // conditioning of C).
  Eigen::MatrixXd left_null(L, L - n_taps);
  if (L == n_taps && out.factors.numerator.size() == 1) {
    out.taps_from_fir = Eigen::MatrixXd::Identity(n_taps, L) / out.factors.numerator[0];
  } else {
    const Eigen::MatrixXd c = convolution_matrix(out.factors.numerator, L, n_taps);
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(c);
    const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(L, L);
    out.taps_from_fir = qr.matrixQR()
                            .topLeftCorner(n_taps, n_taps)
                            .triangularView<Eigen::Upper>()
                            .solve(q.leftCols(n_taps).transpose());
    left_null = q.rightCols(L - n_taps);
  }
  // theta = M b with M = -T^+ J (g = -J b).
  const Eigen::MatrixXd taps_from_border = -out.taps_from_fir.rowwise().reverse();

  solver::ConicProblem& problem = out.problem;
  problem.name =
      "qfilter reduced m=" + std::to_string(spec.delay) + " nk=" + std::to_string(spec.fir_order);
  problem.c = Eigen::VectorXd::Zero(num_variables);
  problem.c(layout.corner_index) = 1.0;

  // Equality rows.
  RowCollector a_rows(layout);
  add_kyp_rows(layout, padded(out.factors.denominator, out.factors.denominator.size()), a_rows);
  layout.range_row_offset = a_rows.rows();
  layout.range_rows = L - n_taps;
  // (N' J) b = 0 <=> N' g = 0.
  add_border_rows(left_null.transpose().rowwise().reverse(), a_rows);
  layout.causality_row_offset = a_rows.rows();
  layout.causality_rows = spec.delay;
  const Eigen::MatrixXd t = causality_matrix(spec.notch_numerator, spec.delay, spec.fir_order);
  add_border_rows(t * taps_from_border, a_rows);
  problem.A = a_rows.matrix(num_variables);
  problem.b = Eigen::VectorXd::Zero(a_rows.rows());
  problem.b.tail(spec.delay) = causality_rhs(spec.notch_denominator, spec.delay);

  // Cones: X in PSD (s = x), then the magnitude cones (19).
  RowCollector g_rows(layout);
  std::vector<double> h(static_cast<std::size_t>(num_variables), 0.0);
  layout.psd_cone = 0;
  problem.cones.push_back({ConeKind::psd, layout.order});
  for (Index k = 0; k < num_variables; ++k) g_rows.add(g_rows.add_row(), k, -1.0);
  layout.first_magnitude_cone = 1;
  for (const FrequencyBound& bound : spec.bounds)
    add_bound_cones(spec, bound, taps_from_border, g_rows, h, problem.cones);
  problem.G = g_rows.matrix(num_variables);
  problem.h = Eigen::Map<const Eigen::VectorXd>(h.data(), static_cast<Index>(h.size()));
  solver::validate(problem);
  return out;
}

Eigen::MatrixXd QFilterReducedProblem::x_matrix(const Eigen::VectorXd& x) const {
  if (x.size() != problem.num_variables())
    throw std::invalid_argument("x: expected " + std::to_string(problem.num_variables()) +
                                " entries, got " + std::to_string(x.size()));
  return solver::smat(x, layout.order);
}

Eigen::VectorXd QFilterReducedProblem::fir(const Eigen::VectorXd& x) const {
  const Index L = layout.fir_length;
  Eigen::VectorXd g(L);
  for (Index j = 0; j < L; ++j) g(L - 1 - j) = -x(layout.border_index(j)) * kInvSqrt2;
  return g;
}

Eigen::VectorXd QFilterReducedProblem::taps(const Eigen::VectorXd& x) const {
  Eigen::VectorXd theta = taps_from_fir * fir(x);
  theta.head(spec.delay) = fixed_taps;
  return theta;
}

Eigen::MatrixXd p_from_diagonal_sums(const Eigen::MatrixXd& z) {
  if (z.rows() != z.cols() || z.rows() < 1)
    throw std::invalid_argument("z: expected a nonempty square matrix");
  const Index n = z.rows() - 1;
  Eigen::MatrixXd p(n, n);
  for (Index j = 0; j < n; ++j)
    for (Index i = 0; i < n; ++i) p(i, j) = z(i, j) + (i > 0 && j > 0 ? p(i - 1, j - 1) : 0.0);
  return p;
}

Eigen::MatrixXd QFilterReducedProblem::p(const Eigen::VectorXd& x) const {
  const Eigen::MatrixXd xm = x_matrix(x);
  const Index L = layout.fir_length;
  const Eigen::VectorXd a_tilde = reversed_padded_denominator(factors);
  const Eigen::MatrixXd z = xm.topLeftCorner(L, L) - gamma(x) * a_tilde * a_tilde.transpose();
  Eigen::MatrixXd p_matrix = p_from_diagonal_sums(z);
  return 0.5 *
         (p_matrix + p_matrix.transpose());  // exact symmetry (it is symmetric up to rounding)
}

Eigen::MatrixXd reduced_certificate_lmi(const QFilterSpec& spec, const Eigen::VectorXd& taps,
                                        double gamma, const Eigen::MatrixXd& p) {
  const ReducedFirFactors f = reduced_fir_factors(spec);
  const Index L = f.fir_length;
  if (taps.size() != spec.fir_order + 1)
    throw std::invalid_argument("taps: expected " + std::to_string(spec.fir_order + 1) +
                                " entries, got " + std::to_string(taps.size()));
  if (p.rows() != L - 1 || p.cols() != L - 1)
    throw std::invalid_argument("p: expected a " + std::to_string(L - 1) + " x " +
                                std::to_string(L - 1) + " matrix");
  const Eigen::VectorXd g = convolution_matrix(f.numerator, L, taps.size()) * taps;
  const Eigen::VectorXd a_tilde = reversed_padded_denominator(f);
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(L + 1, L + 1);
  m.block(1, 1, L - 1, L - 1) = p;     // Phi'P Phi
  m.topLeftCorner(L - 1, L - 1) -= p;  // - E'P E
  m.topLeftCorner(L, L) -= gamma * a_tilde * a_tilde.transpose();
  m.block(0, L, L, 1) = g.reverse();  // J g
  m.block(L, 0, 1, L) = g.reverse().transpose();
  m(L, L) = -gamma;
  return m;
}

Eigen::VectorXd QFilterReducedProblem::point(const Eigen::VectorXd& theta, double gamma_value,
                                             const Eigen::MatrixXd& p_matrix) const {
  return solver::svec(-reduced_certificate_lmi(spec, theta, gamma_value, p_matrix));
}

QFilterReducedSdpaDual build_qfilter_reduced_sdpa_dual(const QFilterReducedProblem& reduced) {
  const solver::ConicProblem& primal = reduced.problem;
  const Index n_x = primal.num_variables();
  const Index n_y = primal.num_equalities();
  const Index n_cones = static_cast<Index>(primal.cones.size()) - 1;
  const Index n_u = n_y + 3 * n_cones;
  // The primal's PSD rows of G are -I with h = 0 (checked): its dual slack is Z itself.
  if (primal.h.head(n_x).cwiseAbs().maxCoeff() != 0.0)
    throw std::invalid_argument("reduced: h is not zero on the PSD cone");
  const solver::SparseMatrix g_soc = primal.G.bottomRows(primal.num_cone_rows() - n_x);

  QFilterReducedSdpaDual out;
  out.equality_multipliers = n_y;
  solver::ConicProblem& dual = out.problem;
  dual.name = primal.name + " (conic dual of the reduced form; optimal value = -gamma)";
  dual.c.resize(n_u);
  dual.c << primal.b, primal.h.tail(3 * n_cones);  // minimise b'y + h'z  (= -gamma at optimum)
  // Block 0: svec(Z) = c + A'y + G_soc'z >= 0  <=>  s = h_d - G_d u with h_d = c, G_d = -[A' G'].
  std::vector<Triplet> t;
  const solver::SparseMatrix at = primal.A.transpose();
  const solver::SparseMatrix gt = g_soc.transpose();
  for (Index k = 0; k < at.outerSize(); ++k)
    for (solver::SparseMatrix::InnerIterator it(at, k); it; ++it)
      t.emplace_back(static_cast<int>(it.row()), static_cast<int>(it.col()), -it.value());
  for (Index k = 0; k < gt.outerSize(); ++k)
    for (solver::SparseMatrix::InnerIterator it(gt, k); it; ++it)
      t.emplace_back(static_cast<int>(it.row()), static_cast<int>(n_y + it.col()), -it.value());
  dual.cones.push_back({ConeKind::psd, primal.cones[0].dim});
  // Blocks 1..: (t, u1, u2) -> svec([t + u1, u2; u2, t - u1]) = (t + u1, sqrt2 u2, t - u1).
  for (Index i = 0; i < n_cones; ++i) {
    if (primal.cones[static_cast<std::size_t>(i + 1)].kind != ConeKind::second_order ||
        primal.cones[static_cast<std::size_t>(i + 1)].dim != 3)
      throw std::invalid_argument("reduced: cone " + std::to_string(i + 1) + " is not SOC(3)");
    const int row = static_cast<int>(n_x + 3 * i);
    const int col = static_cast<int>(n_y + 3 * i);
    t.emplace_back(row, col, -1.0);
    t.emplace_back(row, col + 1, -1.0);
    t.emplace_back(row + 1, col + 2, -std::numbers::sqrt2);
    t.emplace_back(row + 2, col, -1.0);
    t.emplace_back(row + 2, col + 1, 1.0);
    dual.cones.push_back({ConeKind::psd, 2});
  }
  dual.G.resize(n_x + 3 * n_cones, n_u);
  dual.G.setFromTriplets(t.begin(), t.end());
  dual.h = Eigen::VectorXd::Zero(n_x + 3 * n_cones);
  dual.h.head(n_x) = primal.c;
  dual.A.resize(0, n_u);
  dual.b.resize(0);
  solver::validate(dual);
  return out;
}

}  // namespace qshape::filters
