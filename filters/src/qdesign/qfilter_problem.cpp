// Conic form of the optimal Q-filter problem; see qfilter_problem.hpp for the layout.
#include "qshape/filters/qdesign/qfilter_problem.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/SparseCore>

namespace qshape::filters {
namespace {

using solver::ConeKind;
using solver::Index;
using Triplet = Eigen::Triplet<double, int>;

// Index of (row, col), row >= col, in svec of an order-n matrix (lower triangle, column-major).
Index svec_index(Index row, Index col, Index n) {
  return col * n - col * (col - 1) / 2 + (row - col);
}

// Collects the affine map s = h - G x row by row. Taps are addressed by their index in theta; a
// tap fixed by causality (substituted form) moves its contribution into h.
class ConeRows {
 public:
  ConeRows(const QFilterLayout& layout, const Eigen::VectorXd& fixed_taps)
      : layout_(layout), fixed_(fixed_taps) {}

  Index add_rows(Index count) {
    const Index first = static_cast<Index>(h_.size());
    h_.resize(h_.size() + static_cast<std::size_t>(count), 0.0);
    return first;
  }
  void set_h(Index row, double value) { h_[static_cast<std::size_t>(row)] = value; }
  // G(row, x_col) += value.
  void add_g(Index row, Index col, double value) {
    if (value != 0.0) g_.emplace_back(static_cast<int>(row), static_cast<int>(col), value);
  }
  // The term value * theta_j of G x (so s gets -value * theta_j).
  void add_tap(Index row, Index tap, double value) {
    if (tap < layout_.first_free_tap) {
      h_[static_cast<std::size_t>(row)] -= value * fixed_(tap);
    } else {
      add_g(row, layout_.free_tap_offset + tap - layout_.first_free_tap, value);
    }
  }
  void finish(solver::ConicProblem& problem, Index num_variables) const {
    problem.h = Eigen::Map<const Eigen::VectorXd>(h_.data(), static_cast<Index>(h_.size()));
    problem.G.resize(static_cast<Index>(h_.size()), num_variables);
    problem.G.setFromTriplets(g_.begin(), g_.end());
  }

 private:
  const QFilterLayout& layout_;
  const Eigen::VectorXd& fixed_;
  std::vector<double> h_;
  std::vector<Triplet> g_;
};

// Sparse rows of R = [A B] (N x (N+1)).
std::vector<std::vector<std::pair<Index, double>>> sparse_rows_ab(const BrlRealisation& real) {
  const Index n = real.states();
  std::vector<std::vector<std::pair<Index, double>>> rows(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i) {
    for (Index j = 0; j < n; ++j)
      if (real.a(i, j) != 0.0) rows[static_cast<std::size_t>(i)].emplace_back(j, real.a(i, j));
    if (real.b(i, 0) != 0.0) rows[static_cast<std::size_t>(i)].emplace_back(n, real.b(i, 0));
  }
  return rows;
}

// s = -M(x) for the LMI (18): the PSD cone of order N + 2 (h = 0: M is linear in x).
void add_brl_lmi(const BrlRealisation& real, const QFilterLayout& layout, Index nk1,
                 ConeRows& rows) {
  const Index n = real.states();
  const Index order = n + 2;
  const Index first = rows.add_rows(solver::svec_size(order));
  // G x = svec(M(x)): column of a variable = svec of its coefficient matrix in M.
  auto add_entry = [&](Index r, Index c, Index col, double value) {  // full-matrix entry (r, c)
    if (r < c) return;  // the symmetric partner (c, r) is added by the caller as well
    rows.add_g(first + svec_index(r, c, order), col, r == c ? value : std::numbers::sqrt2 * value);
  };
  // gamma: -1 at (N, N) and (N+1, N+1).
  add_entry(n, n, layout.gamma_index, -1.0);
  add_entry(n + 1, n + 1, layout.gamma_index, -1.0);
  // Taps: C(theta) in row N+1, columns 0..N-1; D(theta) at (N+1, N).
  for (Index j = 0; j < nk1; ++j) {
    for (Index c = 0; c < n; ++c) {
      const double v = real.c_of_taps(c, j);
      if (v != 0.0) rows.add_tap(first + svec_index(n + 1, c, order), j, std::numbers::sqrt2 * v);
    }
    const double d = real.d_of_taps(j);
    if (d != 0.0) rows.add_tap(first + svec_index(n + 1, n, order), j, std::numbers::sqrt2 * d);
  }
  // P: for the svec basis matrix E of entry (pr, pc), M gets R'ER - blkdiag(E, 0), R = [A B].
  const auto r_rows = sparse_rows_ab(real);
  for (Index pc = 0; pc < n; ++pc) {
    for (Index pr = pc; pr < n; ++pr) {
      const Index col = layout.p_offset + svec_index(pr, pc, n);
      const auto& ra = r_rows[static_cast<std::size_t>(pr)];
      const auto& rb = r_rows[static_cast<std::size_t>(pc)];
      if (pr == pc) {
        for (const auto& [u, alpha] : ra)
          for (const auto& [v, beta] : ra) add_entry(u, v, col, alpha * beta);
        add_entry(pr, pr, col, -1.0);
      } else {
        const double s = 1.0 / std::numbers::sqrt2;  // E = (e_pr e_pc' + e_pc e_pr') / sqrt(2)
        for (const auto& [u, alpha] : ra)
          for (const auto& [v, beta] : rb) {
            add_entry(u, v, col, s * alpha * beta);
            add_entry(v, u, col, s * alpha * beta);
          }
        add_entry(pr, pc, col, -s);
        add_entry(pc, pr, col, -s);
      }
    }
  }
}

// The cones of the frequency bounds (19), last in K, then the assembled G and h. A bound cone
// is slack = constant + taps theta, so h = constant and G has -taps on the tap columns.
void add_magnitude_cones_and_finish(const QFilterSpec& spec, ConeRows& rows, Index num_variables,
                                    QFilterConicProblem& out) {
  out.layout.first_magnitude_cone = static_cast<int>(out.problem.cones.size());
  for (const FrequencyBound& bound : spec.bounds) {
    for (const BoundCone& bc : bound_cones(bound, spec)) {
      out.problem.cones.push_back(bc.cone);
      const Index first = rows.add_rows(bc.cone.size());
      for (Index r = 0; r < bc.cone.size(); ++r) {
        rows.set_h(first + r, bc.constant(r));
        for (Index j = 0; j < bc.taps.cols(); ++j) rows.add_tap(first + r, j, -bc.taps(r, j));
      }
    }
  }
  rows.finish(out.problem, num_variables);
  solver::validate(out.problem);
}

QFilterLayout make_layout(const QFilterSpec& spec, Index p_order, bool with_p) {
  QFilterLayout layout;
  const Index nk1 = spec.fir_order + 1;
  const bool substituted = spec.causality == CausalityForm::substituted;
  layout.first_free_tap = substituted ? spec.delay : 0;
  layout.free_tap_count = nk1 - layout.first_free_tap;
  layout.free_tap_offset = 0;
  layout.gamma_index = layout.free_tap_count;
  layout.p_order = with_p ? p_order : 0;
  layout.p_offset = layout.gamma_index + 1;
  return layout;
}

void add_causality_rows(const QFilterSpec& spec, const QFilterLayout& layout, Index num_variables,
                        solver::ConicProblem& problem) {
  const bool rows_form = layout.first_free_tap == 0 && spec.delay > 0;
  const Index m = rows_form ? spec.delay : 0;
  problem.A.resize(m, num_variables);
  problem.b = Eigen::VectorXd::Zero(m);
  if (m == 0) return;
  const Eigen::MatrixXd t = causality_matrix(spec.notch_numerator, spec.delay, spec.fir_order);
  std::vector<Triplet> triplets;
  for (Index i = 0; i < m; ++i)
    for (Index j = 0; j < t.cols(); ++j)
      if (t(i, j) != 0.0)
        triplets.emplace_back(static_cast<int>(i), static_cast<int>(layout.free_tap_offset + j),
                              t(i, j));
  problem.A.setFromTriplets(triplets.begin(), triplets.end());
  problem.b = causality_rhs(spec.notch_denominator, spec.delay);
}

}  // namespace

Eigen::VectorXd QFilterConicProblem::taps(const Eigen::VectorXd& x) const {
  Eigen::VectorXd theta(spec.fir_order + 1);
  theta.segment(layout.first_free_tap, layout.free_tap_count) =
      x.segment(layout.free_tap_offset, layout.free_tap_count);
  theta.head(spec.delay) = fixed_taps;
  return theta;
}

Eigen::MatrixXd QFilterConicProblem::p(const Eigen::VectorXd& x) const {
  if (layout.p_order == 0) return Eigen::MatrixXd(0, 0);
  return solver::smat(x.segment(layout.p_offset, solver::svec_size(layout.p_order)),
                      layout.p_order);
}

Eigen::VectorXd QFilterConicProblem::point(const Eigen::VectorXd& theta, double gamma,
                                           const Eigen::MatrixXd& p_matrix) const {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(problem.num_variables());
  x.segment(layout.free_tap_offset, layout.free_tap_count) =
      theta.segment(layout.first_free_tap, layout.free_tap_count);
  x(layout.gamma_index) = gamma;
  if (layout.p_order > 0)
    x.segment(layout.p_offset, solver::svec_size(layout.p_order)) = solver::svec(p_matrix);
  return x;
}

QFilterConicProblem build_qfilter_problem(const QFilterSpec& spec) {
  spec.validate();
  QFilterConicProblem out;
  out.spec = spec;
  out.realisation = objective_realisation(spec);
  out.fixed_taps = causal_taps(spec.notch_numerator, spec.notch_denominator, spec.delay);
  const Index n = out.realisation.states();
  out.layout = make_layout(spec, n, true);
  const Index num_variables = out.layout.p_offset + solver::svec_size(n);
  const Index nk1 = spec.fir_order + 1;

  solver::ConicProblem& problem = out.problem;
  problem.name =
      "qfilter m=" + std::to_string(spec.delay) + " nk=" + std::to_string(spec.fir_order);
  problem.c = Eigen::VectorXd::Zero(num_variables);
  problem.c(out.layout.gamma_index) = 1.0;
  add_causality_rows(spec, out.layout, num_variables, problem);

  ConeRows rows(out.layout, out.fixed_taps);
  out.layout.lmi_cone = 0;
  problem.cones.push_back({ConeKind::psd, n + 2});
  add_brl_lmi(out.realisation, out.layout, nk1, rows);
  if (spec.lmi_form == LmiForm::p_form_with_positivity && n > 0) {
    out.layout.positivity_cone = static_cast<int>(problem.cones.size());
    problem.cones.push_back({ConeKind::psd, n});
    const Index first = rows.add_rows(solver::svec_size(n));
    for (Index k = 0; k < solver::svec_size(n); ++k)
      rows.add_g(first + k, out.layout.p_offset + k, -1.0);  // s = svec(P)
  }
  add_magnitude_cones_and_finish(spec, rows, num_variables, out);
  return out;
}

QFilterConicProblem build_qfilter_sdpa_problem(const QFilterSpec& spec) {
  QFilterSpec substituted = spec;
  substituted.causality = CausalityForm::substituted;
  QFilterConicProblem out = build_qfilter_problem(substituted);
  solver::ConicProblem& problem = out.problem;
  const std::vector<Index> offsets = solver::cone_offsets(problem.cones);
  const Index rows = problem.num_cone_rows();
  // s' = T s row-wise: (t, u1, u2) -> svec([t + u1, u2; u2, t - u1]) = (t + u1, sqrt2 u2, t - u1).
  std::vector<Triplet> t;
  for (std::size_t k = 0; k < problem.cones.size(); ++k) {
    const Index o = offsets[k];
    if (problem.cones[k].kind == ConeKind::second_order && problem.cones[k].dim == 3) {
      t.emplace_back(o, o, 1.0);
      t.emplace_back(o, o + 1, 1.0);
      t.emplace_back(o + 1, o + 2, std::numbers::sqrt2);
      t.emplace_back(o + 2, o, 1.0);
      t.emplace_back(o + 2, o + 1, -1.0);
      problem.cones[k] = {ConeKind::psd, 2};
    } else {
      for (Index i = o; i < offsets[k + 1]; ++i) t.emplace_back(i, i, 1.0);
    }
  }
  solver::SparseMatrix transform(rows, rows);
  transform.setFromTriplets(t.begin(), t.end());
  problem.G = transform * problem.G;
  problem.h = transform * problem.h;
  problem.name += " (SDPA form)";
  solver::validate(problem);
  return out;
}

QFilterConicProblem build_qfilter_feasibility_problem(const QFilterSpec& spec) {
  spec.validate();
  QFilterConicProblem out;
  out.spec = spec;
  out.realisation = fir_realisation(spec.fir_order, spec.sample_time());
  out.fixed_taps = causal_taps(spec.notch_numerator, spec.notch_denominator, spec.delay);
  out.layout = make_layout(spec, 0, false);
  out.layout.lmi_cone = -1;
  const Index num_variables = out.layout.gamma_index + 1;

  solver::ConicProblem& problem = out.problem;
  problem.name = "qfilter feasibility m=" + std::to_string(spec.delay) +
                 " nk=" + std::to_string(spec.fir_order);
  problem.c = Eigen::VectorXd::Zero(num_variables);
  problem.c(out.layout.gamma_index) = 1.0;
  add_causality_rows(spec, out.layout, num_variables, problem);

  ConeRows rows(out.layout, out.fixed_taps);
  // (t, free taps) in SOC: keeps the problem bounded.
  problem.cones.push_back({ConeKind::second_order, out.layout.free_tap_count + 1});
  const Index first = rows.add_rows(out.layout.free_tap_count + 1);
  rows.add_g(first, out.layout.gamma_index, -1.0);
  for (Index k = 0; k < out.layout.free_tap_count; ++k)
    rows.add_g(first + 1 + k, out.layout.free_tap_offset + k, -1.0);
  add_magnitude_cones_and_finish(spec, rows, num_variables, out);
  return out;
}

}  // namespace qshape::filters
