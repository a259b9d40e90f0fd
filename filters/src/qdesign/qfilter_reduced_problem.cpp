// The reduced (P-free) conic form of the optimal Q-filter problem; the maths and the layout are in
// qfilter_reduced_problem.hpp.
#include "qshape/filters/qdesign/qfilter_reduced_problem.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include <Eigen/QR>
#include <Eigen/SparseCore>

#include "qdesign/band_gram_lmi.hpp"
#include "qdesign/named_bound_cones.hpp"
#include "qdesign/soc3_lmi.hpp"
#include "qshape/filters/qdesign/qfilter_problem.hpp"
#include "qshape/solver/builder.hpp"
#include "qshape/solver/diagonal_sum_structure.hpp"

namespace qshape::filters {
namespace {

using solver::ConeKind;
using solver::Index;
using Triplet = Eigen::Triplet<double, int>;

constexpr double kInvSqrt2 = 1.0 / std::numbers::sqrt2;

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

// b_j = X(L, j) as expressions: the border of X.
class Border {
 public:
  Border(const solver::VariableBlock& x, Index fir_length) : x_(x), fir_length_(fir_length) {}
  // constant + weights' b (zero weights skipped, so no explicit zeros reach A or G).
  solver::LinearExpression combination(const Eigen::RowVectorXd& weights,
                                       double constant = 0.0) const {
    solver::LinearExpression e(constant);
    for (Index j = 0; j < weights.size(); ++j)
      if (weights(j) != 0.0) e.add(x_.entry(fir_length_, j), weights(j));
    return e;
  }

 private:
  const solver::VariableBlock& x_;
  Index fir_length_;
};

// Row k (KYP): diag_k(Y) - r_a(k) x_c = 0, r_a(k) = sum_j a_j a_{j+k}.
void add_kyp_rows(const solver::VariableBlock& x, Index fir_length, const Eigen::VectorXd& a,
                  solver::ProblemBuilder& builder) {
  const Index L = fir_length;
  for (Index k = 0; k < L; ++k) {
    solver::LinearExpression e;
    for (Index j = 0; j + k < L; ++j) e.add(x.entry(j + k, j));
    const double r = k < a.size() ? a.head(a.size() - k).dot(a.tail(a.size() - k)) : 0.0;
    if (r != 0.0) e.add(x.entry(L, L), -r);
    builder.add_equality(e, 0.0, "kyp[" + std::to_string(k) + "]");
  }
}

// Equality rows coefficients * b = rhs, named prefix[r].
void add_border_rows(const Border& border, const Eigen::MatrixXd& coefficients,
                     const Eigen::VectorXd& rhs, const std::string& prefix,
                     solver::ProblemBuilder& builder) {
  for (Index r = 0; r < coefficients.rows(); ++r)
    builder.add_equality(border.combination(coefficients.row(r)), rhs(r),
                         prefix + "[" + std::to_string(r) + "]");
}

// The band kinds' Gram matrices Y1, Y2 as PSD blocks "bounds[i].y1", "bounds[i].y2" with their
// identities as equality rows (band_gram_lmi.hpp), in the order of the bounds (overlapping bands
// of one level merged).
void add_band_blocks(const QFilterSpec& spec, const std::vector<solver::LinearExpression>& theta,
                     solver::ProblemBuilder& builder) {
  const std::vector<std::optional<FrequencyBound>> bounds = detail::merged_band_bounds(spec.bounds);
  for (std::size_t i = 0; i < bounds.size(); ++i) {
    if (!bounds[i]) continue;
    std::visit(
        [&](const auto& bound) {
          using Kind = std::decay_t<decltype(bound)>;
          if constexpr (std::is_same_v<Kind, QBandBound> ||
                        std::is_same_v<Kind, SensitivityBandBound>) {
            detail::add_band_gram_blocks(detail::band_sum_of_squares(bound, spec), theta,
                                         "bounds[" + std::to_string(i) + "]", builder);
          } else {
            static_assert(!Kind::owns_lmis, "a kind with LMIs needs its diagonal-sum blocks");
          }
        },
        *bounds[i]);
  }
}

// The cones of the frequency bounds (19): slack = constant + taps theta with theta = M b, named
// "bounds[i][k]" (cone k of bounds[i]).
void add_bound_cones(const QFilterSpec& spec, const Border& border,
                     const Eigen::MatrixXd& taps_from_border, solver::ProblemBuilder& builder) {
  for (const detail::NamedBoundCone& named : detail::second_order_bound_cones(spec)) {
    const BoundCone& bc = named.cone;
    const Eigen::MatrixXd coefficient = bc.taps * taps_from_border;
    std::vector<solver::LinearExpression> entries;
    for (Index r = 1; r < bc.cone.size(); ++r)
      entries.push_back(border.combination(coefficient.row(r), bc.constant(r)));
    builder.add_second_order_cone(border.combination(coefficient.row(0), bc.constant(0)), entries,
                                  named.name);
  }
}

// The equaliser of the denominator a (see ReducedFirFactors): for each root r of a with
// |r| > kEqualisedRootRadius the factor 1 + r z^-1 + ... + (r z^-1)^n = (1 - (r z^-1)^(n+1)) /
// (1 - r z^-1), whose roots r e^{2 pi i j / (n + 1)}, j = 1..n, lie inside the unit circle. On
// the circle a D then has, for each such root, the factor 1 - (r e^{-jw})^(n+1) of modulus within
// 1 -+ |r|^(n+1) in place of 1 - r e^{-jw}, whose modulus falls to 1 - |r| at the root's angle.
// n is the smallest with |r|^(n+1) <= kEqualiserResidual, at most max_degree / (the number of
// such roots): a narrow notch (alpha near 1) would otherwise ask for hundreds of rows.
constexpr double kEqualisedRootRadius = 0.8;
constexpr double kEqualiserResidual = 0.3;

Polynomial denominator_equaliser(const Polynomial& a, int max_degree) {
  std::vector<std::complex<double>> near_circle;
  for (const std::complex<double>& r : a.roots())
    if (std::abs(r) > kEqualisedRootRadius && std::abs(r) < 1.0) near_circle.push_back(r);
  if (near_circle.empty()) return Polynomial{1.0};
  const int cap = max_degree / static_cast<int>(near_circle.size());
  std::vector<std::complex<double>> roots;
  for (const std::complex<double>& r : near_circle) {
    // Capped in double: for |r| within 1e-12 of 1 the wanted n does not fit an int.
    const double wanted = std::ceil(std::log(kEqualiserResidual) / std::log(std::abs(r))) - 1.0;
    const int n = static_cast<int>(std::min(wanted, static_cast<double>(cap)));
    for (int j = 1; j <= n; ++j)
      roots.push_back(r * std::polar(1.0, 2.0 * std::numbers::pi * j / (n + 1)));
  }
  return Polynomial::from_roots(roots);
}

}  // namespace

Index QFilterReducedLayout::border_index(Index j) const {
  return solver::svec_index(order, fir_length, j);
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
  if (spec.objective != QFilterObjective::k_hinf) {
    // deg D <= 2 N: partial equalisers of a few taps per root (|r|^(n+1) near 1) cost more
    // iterations than none, and longer ones cost Gram rows.
    f.equaliser = denominator_equaliser(f.denominator, 2 * (spec.fir_order + 1));
    f.numerator = (f.numerator * f.equaliser).trimmed();
    f.denominator = (f.denominator * f.equaliser).trimmed();
  }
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

  solver::ProblemBuilder builder("qfilter reduced m=" + std::to_string(spec.delay) +
                                 " nk=" + std::to_string(spec.fir_order));
  // x = svec(X), X >= 0 (cone 0); minimise x_c = X(L, L) = gamma.
  const solver::VariableBlock x = builder.add_symmetric_matrix("X", L + 1, true);
  builder.minimize(x.entry(L, L));
  const Border border(x, L);
  add_kyp_rows(x, L, padded(out.factors.denominator, out.factors.denominator.size()), builder);
  // (N' J) b = 0 <=> N' g = 0: g in the range of C_beta.
  add_border_rows(border, left_null.transpose().rowwise().reverse(),
                  Eigen::VectorXd::Zero(L - n_taps), "range", builder);
  // Causality (15): T theta = a_nf with theta = M b.
  const Eigen::MatrixXd t = causality_matrix(spec.notch_numerator, spec.delay, spec.fir_order);
  add_border_rows(border, t * taps_from_border, causality_rhs(spec.notch_denominator, spec.delay),
                  "causality", builder);
  add_bound_cones(spec, border, taps_from_border, builder);
  // The band bounds' Gram matrices are further diagonal-sum blocks.
  if (has_bound_lmis(spec.bounds)) {
    std::vector<solver::LinearExpression> theta;
    for (Index j = 0; j < n_taps; ++j) theta.push_back(border.combination(taps_from_border.row(j)));
    add_band_blocks(spec, theta, builder);
    // Y2 has the order of E's degree; of order 1 (E of degree 1, no notch) it has no border and
    // the blocks' structure does not hold: a generic backend then solves the problem.
    if (detail::band_fir_of_q(spec).constant.size() - 1 >= 2)
      builder.set_structure(std::make_shared<solver::DiagonalSumBlocksDescription>());
  } else {
    builder.set_structure(std::make_shared<solver::DiagonalSumDescription>());
  }

  solver::BuiltProblem built = builder.build();  // checks the diagonal-sum structure
  out.problem = std::move(built.problem);
  out.builder_layout = std::move(built.layout);
  out.structure = std::move(built.structure);
  const solver::ProblemLayout& names = out.builder_layout;
  QFilterReducedLayout& layout = out.layout;
  layout.fir_length = L;
  layout.order = L + 1;
  layout.corner_index = x.offset() + x.svec_index(L, L);
  layout.range_row_offset = names.constraint("kyp[" + std::to_string(L - 1) + "]").first_row + 1;
  layout.range_rows = L - n_taps;
  layout.causality_row_offset = layout.range_row_offset + layout.range_rows;
  layout.causality_rows = spec.delay;
  layout.psd_cone = int(names.constraint("X").cone);
  layout.first_magnitude_cone = int(out.problem.cones.size());
  for (const solver::ConstraintLocation& c : names.constraints)
    if (c.kind == solver::ConstraintKind::second_order && c.name.rfind("bounds[", 0) == 0) {
      layout.first_magnitude_cone = int(c.cone);
      break;
    }
  return out;
}

Eigen::MatrixXd QFilterReducedProblem::x_matrix(const Eigen::VectorXd& x) const {
  if (x.size() != problem.num_variables())
    throw std::invalid_argument("x: expected " + std::to_string(problem.num_variables()) +
                                " entries, got " + std::to_string(x.size()));
  return solver::smat(x.head(solver::svec_size(layout.order)), layout.order);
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
  if (has_bound_lmis(spec.bounds))
    throw std::invalid_argument(
        "point: the band bounds' Gram variables have no closed form in the taps");
  return solver::svec(-reduced_certificate_lmi(spec, theta, gamma_value, p_matrix));
}

QFilterReducedSdpaDual build_qfilter_reduced_sdpa_dual(const QFilterReducedProblem& reduced) {
  const solver::ConicProblem& primal = reduced.problem;
  const Index n_x = primal.num_variables();
  const Index n_y = primal.num_equalities();
  // The primal's variables are the svec entries of its matrix variables (X, then each band's Y1
  // and Y2), whose PSD cones lead with G = -I and h = 0 on their rows (checked): the dual slack
  // of each block is Z_b itself. The other cones are SOC(3) (the point bounds).
  std::vector<const solver::VariableBlock*> blocks;
  for (const solver::VariableBlock& block : reduced.builder_layout.blocks)
    if (block.is_matrix()) blocks.push_back(&block);
  Index psd_rows = 0;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const solver::ConeSpec& cone = primal.cones.at(b);
    if (cone.kind != ConeKind::psd || cone.dim != blocks[b]->matrix_order() ||
        blocks[b]->offset() != psd_rows)
      throw std::invalid_argument("reduced: cone " + std::to_string(b) +
                                  " is not the PSD cone of matrix variable " + blocks[b]->name());
    psd_rows += cone.size();
  }
  if (psd_rows != n_x) throw std::invalid_argument("reduced: variables outside the PSD blocks");
  {
    const solver::SparseMatrix g_psd = primal.G.topRows(psd_rows);
    const solver::SparseMatrix minus_identity =
        -Eigen::MatrixXd::Identity(psd_rows, n_x).sparseView();
    if (g_psd.nonZeros() != psd_rows || (g_psd - minus_identity).norm() != 0.0 ||
        primal.h.head(psd_rows).cwiseAbs().maxCoeff() != 0.0)
      throw std::invalid_argument("reduced: G is not -I or h is not zero on the PSD cones");
  }
  const Index n_cones = static_cast<Index>(primal.cones.size() - blocks.size());
  for (std::size_t i = blocks.size(); i < primal.cones.size(); ++i)
    if (primal.cones[i].kind != ConeKind::second_order || primal.cones[i].dim != 3)
      throw std::invalid_argument("reduced: cone " + std::to_string(i) + " is not SOC(3)");
  const solver::SparseMatrix g_soc = primal.G.bottomRows(primal.num_cone_rows() - psd_rows);

  solver::ProblemBuilder builder(primal.name +
                                 " (conic dual of the reduced form; optimal value = -gamma)");
  // u = (y, z_1, .., z_p); minimise b'y + h'z (= -gamma at the optimum).
  solver::VariableBlock y;
  if (n_y > 0) y = builder.add_vector("y", n_y);
  std::vector<solver::VariableBlock> z;
  for (Index i = 0; i < n_cones; ++i)
    z.push_back(builder.add_vector("z[" + std::to_string(i) + "]", 3));
  solver::LinearExpression objective;
  for (Index i = 0; i < n_y; ++i) objective.add_term(y[i], primal.b(i));
  for (Index i = 0; i < n_cones; ++i)
    for (Index k = 0; k < 3; ++k)
      objective.add_term(z[static_cast<std::size_t>(i)][k], primal.h(psd_rows + 3 * i + k));
  builder.minimize(objective);

  // One LMI per block b: Z_b = smat_b(c + A'y + G_soc'z) >= 0 (the rows of c + A'y + G_soc'z of
  // b's svec entries), one term per multiplier that touches b: smat_b of its column there.
  const solver::SparseMatrix at = primal.A.transpose();  // n_x x n_y, column i = row i of A
  const solver::SparseMatrix gt = g_soc.transpose();
  for (const solver::VariableBlock* block : blocks) {
    const Index n = block->matrix_order(), offset = block->offset();
    std::vector<Index> row_of(static_cast<std::size_t>(block->size())), col_of(row_of.size());
    std::vector<double> scale(row_of.size());  // d X_rc / d svec(X)_k
    for (Index c = 0; c < n; ++c)
      for (Index r = c; r < n; ++r) {
        const auto k = static_cast<std::size_t>(block->svec_index(r, c));
        row_of[k] = r;
        col_of[k] = c;
        scale[k] = block->entry(r, c).terms().begin()->second;
      }
    // smat of the entries (global variable index, value) that fall in this block; null if none.
    auto smat_of = [&](const std::vector<std::pair<Index, double>>& entries) {
      std::vector<Triplet> t;
      for (const auto& [global, v] : entries) {
        if (global < offset || global >= offset + block->size()) continue;
        const auto k = static_cast<std::size_t>(global - offset);
        t.emplace_back(int(row_of[k]), int(col_of[k]), scale[k] * v);
        if (row_of[k] != col_of[k]) t.emplace_back(int(col_of[k]), int(row_of[k]), scale[k] * v);
      }
      solver::SparseMatrix m(n, n);
      m.setFromTriplets(t.begin(), t.end());
      return m;
    };
    auto column = [](const solver::SparseMatrix& transposed, Index j) {
      std::vector<std::pair<Index, double>> entries;
      for (solver::SparseMatrix::InnerIterator it(transposed, j); it; ++it)
        entries.emplace_back(it.row(), it.value());
      return entries;
    };
    std::vector<std::pair<Index, double>> c_entries;
    for (Index k = offset; k < offset + block->size(); ++k)
      if (primal.c(k) != 0.0) c_entries.emplace_back(k, primal.c(k));
    std::vector<solver::ProblemBuilder::SparseLmiTerm> terms;
    auto add_term = [&](solver::Variable v, const std::vector<std::pair<Index, double>>& col) {
      solver::SparseMatrix m = smat_of(col);
      if (m.nonZeros() > 0) terms.push_back({v, std::move(m)});
    };
    for (Index i = 0; i < n_y; ++i) add_term(y[i], column(at, i));
    for (Index i = 0; i < n_cones; ++i)
      for (Index k = 0; k < 3; ++k)
        add_term(z[static_cast<std::size_t>(i)][k], column(gt, 3 * i + k));
    builder.add_lmi(smat_of(c_entries), terms, block->name() == "X" ? "Z" : "Z." + block->name());
  }
  // Blocks after them: z_i = (t, u1, u2) in SOC(3) as [t + u1, u2; u2, t - u1] >= 0.
  for (Index i = 0; i < n_cones; ++i) {
    const solver::VariableBlock& zi = z[static_cast<std::size_t>(i)];
    detail::add_soc3_as_lmi(zi[0], zi[1], zi[2], zi.name(), builder);
  }

  QFilterReducedSdpaDual out;
  out.equality_multipliers = n_y;
  out.problem = builder.build().problem;
  return out;
}

}  // namespace qshape::filters
