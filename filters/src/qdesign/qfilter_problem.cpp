// Conic form of the optimal Q-filter problem on the problem builder (qshape/solver/builder.hpp);
// see qfilter_problem.hpp for the variables and the layout.
#include "qshape/filters/qdesign/qfilter_problem.hpp"

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/SparseCore>

#include "qdesign/bound_lmi_rows.hpp"
#include "qdesign/named_bound_cones.hpp"
#include "qdesign/soc3_lmi.hpp"
#include "qshape/solver/builder.hpp"

namespace qshape::filters {
namespace {

using solver::Index;
using solver::LinearExpression;
using solver::ProblemBuilder;
using solver::SparseMatrix;
using solver::VariableBlock;
using Triplet = Eigen::Triplet<double, int>;

// The three problems of qfilter_problem.hpp.
enum class Form { optimal, sdpa, feasibility };

// theta as affine expressions of the variables: the free taps are variables; in the substituted
// form the first m taps are the constants fixed by (15).
class Taps {
 public:
  Taps(const VariableBlock* free, Index first_free, const Eigen::VectorXd& fixed)
      : free_(free), first_free_(first_free), fixed_(fixed) {}
  bool is_free(Index j) const { return j >= first_free_; }
  solver::Variable variable(Index j) const { return (*free_)[j - first_free_]; }
  double fixed(Index j) const { return fixed_(j); }
  // constant + weights' theta (zero weights skipped, so no explicit zeros reach G).
  LinearExpression combination(const Eigen::RowVectorXd& weights, double constant = 0.0) const {
    LinearExpression e(constant);
    for (Index j = 0; j < weights.size(); ++j) {
      if (weights(j) == 0.0) continue;
      if (is_free(j))
        e.add_term(variable(j), weights(j));
      else
        e.add_constant(weights(j) * fixed_(j));
    }
    return e;
  }

 private:
  const VariableBlock* free_;
  Index first_free_;
  const Eigen::VectorXd& fixed_;
};

SparseMatrix sparse(Index order, const std::vector<Triplet>& entries) {
  SparseMatrix m(order, order);
  m.setFromTriplets(entries.begin(), entries.end());
  m.prune(0.0);
  return m;
}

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

// The BRL LMI (18), -M(theta, gamma, P) >= 0 of order N + 2, as F0 + sum_i x_i F_i with
// F_i = -dM/dx_i (M is linear in x; F0 collects the fixed taps).
void add_brl_lmi(const BrlRealisation& real, const Taps& taps, const VariableBlock& gamma,
                 const VariableBlock* p, ProblemBuilder& builder) {
  const Index n = real.states();
  const Index order = n + 2;
  std::vector<ProblemBuilder::SparseLmiTerm> terms;
  // gamma: M has -gamma at (N, N) and (N+1, N+1).
  terms.push_back(
      {gamma[0], sparse(order, {{int(n), int(n), 1.0}, {int(n + 1), int(n + 1), 1.0}})});
  // Taps: C(theta) in row and column N+1 (columns 0..N-1), D(theta) at (N+1, N).
  std::vector<Triplet> fixed;
  for (Index j = 0; j < real.c_of_taps.cols(); ++j) {
    std::vector<Triplet> t;
    auto put = [&](Index r, Index c, double v) {
      if (v == 0.0) return;
      t.emplace_back(int(r), int(c), -v);
      t.emplace_back(int(c), int(r), -v);
    };
    for (Index c = 0; c < n; ++c) put(n + 1, c, real.c_of_taps(c, j));
    put(n + 1, n, real.d_of_taps(j));
    if (taps.is_free(j)) {
      terms.push_back({taps.variable(j), sparse(order, t)});
    } else {
      for (const Triplet& e : t) fixed.emplace_back(e.row(), e.col(), taps.fixed(j) * e.value());
    }
  }
  // P: for the svec basis matrix E of P's entry (pr, pc), M gets R'ER - blkdiag(E, 0, 0) with
  // R = [A B].
  if (p != nullptr) {
    const auto r_rows = sparse_rows_ab(real);
    for (Index pc = 0; pc < n; ++pc) {
      for (Index pr = pc; pr < n; ++pr) {
        // E = e (e_pr e_pc' + e_pc e_pr') off the diagonal (e = 1/sqrt(2)), e_pr e_pr' on it.
        const double e = p->entry(pr, pc).terms().begin()->second;
        const auto& ra = r_rows[static_cast<std::size_t>(pr)];
        const auto& rb = r_rows[static_cast<std::size_t>(pc)];
        std::vector<Triplet> t;
        for (const auto& [u, alpha] : ra)
          for (const auto& [v, beta] : rb) {
            t.emplace_back(int(u), int(v), -e * alpha * beta);
            if (pr != pc) t.emplace_back(int(v), int(u), -e * alpha * beta);
          }
        t.emplace_back(int(pr), int(pc), e);
        if (pr != pc) t.emplace_back(int(pc), int(pr), e);
        terms.push_back({(*p)[p->svec_index(pr, pc)], sparse(order, t)});
      }
    }
  }
  builder.add_lmi(sparse(order, fixed), terms, "brl");
}

// The cones of the frequency bounds (19): slack = constant + taps theta in the bound's cone,
// named "bounds[i][k]" (bound i, its cone k). In SDPA form each SOC(3) is a 2x2 LMI (soc3_lmi.hpp).
void add_bound_cones(const QFilterSpec& spec, const Taps& taps, bool sdpa,
                     ProblemBuilder& builder) {
  for (const detail::NamedBoundCone& named : detail::second_order_bound_cones(spec)) {
    const BoundCone& bc = named.cone;
    std::vector<LinearExpression> rows;
    for (Index r = 0; r < bc.cone.size(); ++r)
      rows.push_back(taps.combination(bc.taps.row(r), bc.constant(r)));
    if (sdpa && bc.cone.dim == 3) {
      detail::add_soc3_as_lmi(rows[0], rows[1], rows[2], named.name, builder);
    } else {
      const LinearExpression bound = rows.front();
      rows.erase(rows.begin());
      builder.add_second_order_cone(bound, rows, named.name);
    }
  }
}

QFilterConicProblem build(const QFilterSpec& spec, Form form) {
  spec.validate();
  QFilterConicProblem out;
  out.spec = spec;
  if (form == Form::sdpa) out.spec.causality = CausalityForm::substituted;
  const QFilterSpec& s = out.spec;
  out.realisation = form == Form::feasibility ? fir_realisation(s.fir_order, s.sample_time())
                                              : objective_realisation(s);
  out.fixed_taps = causal_taps(s.notch_numerator, s.notch_denominator, s.delay);
  const Index nk1 = s.fir_order + 1;
  const Index n = form == Form::feasibility ? 0 : out.realisation.states();
  QFilterLayout& layout = out.layout;
  layout.first_free_tap = s.causality == CausalityForm::substituted ? s.delay : 0;
  layout.free_tap_count = nk1 - layout.first_free_tap;

  const std::string sizes = "m=" + std::to_string(s.delay) + " nk=" + std::to_string(s.fir_order);
  ProblemBuilder builder(form == Form::feasibility ? "qfilter feasibility " + sizes
                         : form == Form::sdpa      ? "qfilter " + sizes + " (SDPA form)"
                                                   : "qfilter " + sizes);
  // x = [free taps, gamma (t for feasibility), svec(P)].
  VariableBlock free_taps;
  if (layout.free_tap_count > 0) free_taps = builder.add_vector("taps", layout.free_tap_count);
  const VariableBlock gamma = builder.add_scalar(form == Form::feasibility ? "t" : "gamma");
  VariableBlock p;
  if (n > 0)
    p = builder.add_symmetric_matrix("P", n, s.lmi_form == LmiForm::p_form_with_positivity);
  const Taps taps(&free_taps, layout.first_free_tap, out.fixed_taps);
  builder.minimize(gamma[0]);

  // Causality (15): T theta = a_nf, as equality rows unless substituted.
  if (layout.first_free_tap == 0 && s.delay > 0) {
    const Eigen::MatrixXd t = causality_matrix(s.notch_numerator, s.delay, s.fir_order);
    const Eigen::VectorXd rhs = causality_rhs(s.notch_denominator, s.delay);
    for (Index i = 0; i < t.rows(); ++i)
      builder.add_equality(taps.combination(t.row(i)), rhs(i),
                           "causality[" + std::to_string(i) + "]");
  }
  if (form == Form::feasibility) {
    // ||free taps|| <= t keeps the problem bounded.
    std::vector<LinearExpression> entries;
    for (Index k = 0; k < layout.free_tap_count; ++k) entries.emplace_back(free_taps[k]);
    builder.add_second_order_cone(gamma[0], entries, "bounded");
  } else {
    add_brl_lmi(out.realisation, taps, gamma, n > 0 ? &p : nullptr, builder);
  }
  add_bound_cones(s, taps, form == Form::sdpa, builder);
  if (has_bound_lmis(s.bounds)) {
    std::vector<LinearExpression> theta;
    for (Index j = 0; j < nk1; ++j)
      theta.push_back(taps.combination(Eigen::RowVectorXd::Unit(nk1, j)));
    detail::add_bound_lmis(s, theta, builder);
  }

  solver::BuiltProblem built = builder.build();
  out.problem = std::move(built.problem);
  out.builder_layout = std::move(built.layout);
  const solver::ProblemLayout& names = out.builder_layout;
  layout.free_tap_offset = 0;
  layout.gamma_index = gamma.offset();
  layout.p_order = n;
  layout.p_offset = n > 0 ? p.offset() : gamma.offset() + 1;
  layout.lmi_cone = form == Form::feasibility ? -1 : int(names.constraint("brl").cone);
  layout.positivity_cone =
      n > 0 && s.lmi_form == LmiForm::p_form_with_positivity ? int(names.constraint("P").cone) : -1;
  layout.first_magnitude_cone = int(out.problem.cones.size());
  for (const solver::ConstraintLocation& c : names.constraints)
    // "bounds[i][k]": the point cones (or their 2x2 LMIs); not the band LMIs "bounds[i].y1".
    if (c.name.rfind("bounds[", 0) == 0 && c.name.find('.') == std::string::npos) {
      layout.first_magnitude_cone = int(c.cone);
      break;
    }
  return out;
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
  return build(spec, Form::optimal);
}

QFilterConicProblem build_qfilter_sdpa_problem(const QFilterSpec& spec) {
  return build(spec, Form::sdpa);
}

QFilterConicProblem build_qfilter_feasibility_problem(const QFilterSpec& spec) {
  return build(spec, Form::feasibility);
}

}  // namespace qshape::filters
