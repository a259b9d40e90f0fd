// A bound's LMI F0 + sum_k v_k F_k >= 0 with v = (theta, aux) and theta_j = c_j + sum_l w_jl x_l
// in the builder's variables x becomes F0 + sum_j c_j F_j + sum_l x_l (sum_j w_jl F_j) + ...
#include "qdesign/bound_lmi_rows.hpp"

#include "qdesign/band_gram_lmi.hpp"

#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include <Eigen/SparseCore>

namespace qshape::filters::detail {
namespace {

using solver::Index;
using Triplet = Eigen::Triplet<double, Index>;

void push_symmetric(std::vector<Triplet>& t, Index row, Index col, double value) {
  t.emplace_back(row, col, value);
  if (row != col) t.emplace_back(col, row, value);
}

void add_one_lmi(const BoundLmi& lmi, const std::vector<solver::LinearExpression>& theta,
                 const solver::VariableBlock* aux, const std::string& name,
                 std::uint64_t builder_id, solver::ProblemBuilder& builder) {
  const Index taps = static_cast<Index>(theta.size());
  std::vector<Triplet> constant;
  std::map<Index, std::vector<Triplet>> by_variable;  // builder column -> entries
  for (const BoundLmiEntry& e : lmi.entries) {
    if (e.variable < 0) {
      push_symmetric(constant, e.row, e.col, e.value);
    } else if (e.variable < taps) {
      const solver::LinearExpression& t = theta[static_cast<std::size_t>(e.variable)];
      if (t.constant() != 0.0) push_symmetric(constant, e.row, e.col, e.value * t.constant());
      for (const auto& [column, weight] : t.terms())
        push_symmetric(by_variable[column], e.row, e.col, e.value * weight);
    } else {
      if (aux == nullptr || e.variable - taps >= aux->size())
        throw std::logic_error(name + ": auxiliary variable out of range");
      push_symmetric(by_variable[(*aux)[e.variable - taps].index], e.row, e.col, e.value);
    }
  }
  auto sparse = [&](const std::vector<Triplet>& t) {
    solver::SparseMatrix m(lmi.order, lmi.order);
    m.setFromTriplets(t.begin(), t.end());
    m.prune(0.0);
    return m;
  };
  std::vector<solver::ProblemBuilder::SparseLmiTerm> terms;
  terms.reserve(by_variable.size());
  for (const auto& [column, entries] : by_variable)
    terms.push_back({solver::Variable{builder_id, column}, sparse(entries)});
  builder.add_lmi(sparse(constant), terms, name);
}

}  // namespace

void add_bound_lmis(const QFilterSpec& spec, const std::vector<solver::LinearExpression>& theta,
                    solver::ProblemBuilder& builder) {
  if (static_cast<Index>(theta.size()) != spec.fir_order + 1)
    throw std::logic_error("add_bound_lmis: theta must hold nk + 1 expressions");
  const std::vector<std::optional<FrequencyBound>> bounds = merged_band_bounds(spec.bounds);
  for (std::size_t i = 0; i < bounds.size(); ++i) {
    if (!bounds[i]) continue;
    const BoundLmis lmis = bound_lmis(*bounds[i], spec);
    if (lmis.lmis.empty()) continue;
    const std::string prefix = "bounds[" + std::to_string(i) + "]";
    solver::VariableBlock aux;
    if (lmis.auxiliary_variables > 0)
      aux = builder.add_vector(prefix + ".gram", lmis.auxiliary_variables);
    for (const BoundLmi& lmi : lmis.lmis)
      add_one_lmi(lmi, theta, lmis.auxiliary_variables > 0 ? &aux : nullptr,
                  prefix + "." + lmi.suffix, builder.id(), builder);
  }
}

}  // namespace qshape::filters::detail
