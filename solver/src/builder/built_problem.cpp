// BuiltProblem and ProblemLayout: finding blocks and constraints, and reading their values and
// multipliers out of a SolveResult.
#include <stdexcept>

#include "qshape/solver/builder.hpp"

namespace qshape::solver {
namespace {

void require_size(const Vector& v, Index expected, const char* field) {
  if (v.size() != expected)
    throw std::invalid_argument(std::string("result.") + field + ": has " +
                                std::to_string(v.size()) + " entries, the problem needs " +
                                std::to_string(expected));
}

}  // namespace

const VariableBlock& ProblemLayout::block(const std::string& name) const {
  for (const VariableBlock& b : blocks)
    if (b.name() == name) return b;
  throw std::invalid_argument("variable block \"" + name + "\": unknown");
}

const ConstraintLocation& ProblemLayout::constraint(const std::string& name) const {
  if (!name.empty())
    for (const ConstraintLocation& c : constraints)
      if (c.name == name) return c;
  throw std::invalid_argument("constraint \"" + name + "\": unknown");
}

const ConstraintLocation& ProblemLayout::constraint(ConstraintId id) const {
  if (id.owner == 0 || id.owner != builder || id.index < 0 ||
      id.index >= static_cast<Index>(constraints.size()))
    throw std::invalid_argument("constraint #" + std::to_string(id.index) +
                                ": unknown or foreign handle");
  return constraints[static_cast<std::size_t>(id.index)];
}

double BuiltProblem::primal_objective(const SolveResult& result) const {
  return sense == ObjectiveSense::maximize ? -result.objective_primal : result.objective_primal;
}

double BuiltProblem::dual_objective(const SolveResult& result) const {
  return sense == ObjectiveSense::maximize ? -result.objective_dual : result.objective_dual;
}

Vector BuiltProblem::value(const SolveResult& result, const VariableBlock& block) const {
  require_size(result.x, problem.num_variables(), "x");
  const VariableBlock& known = layout.block(block.name());
  if (block.owner() != layout.builder || block.offset() != known.offset())
    throw std::invalid_argument("variable block \"" + block.name() + "\": foreign handle");
  return result.x.segment(known.offset(), known.size());
}

Vector BuiltProblem::value(const SolveResult& result, const std::string& block_name) const {
  return value(result, layout.block(block_name));
}

double BuiltProblem::value(const SolveResult& result, const LinearExpression& expression) const {
  require_size(result.x, problem.num_variables(), "x");
  if (!expression.terms().empty() && expression.owner() != layout.builder)
    throw std::invalid_argument("expression: uses variables of another ProblemBuilder");
  double sum = expression.constant();
  for (const auto& [index, coefficient] : expression.terms()) {
    if (index < 0 || index >= problem.num_variables())
      throw std::invalid_argument("expression: unknown variable index " + std::to_string(index));
    sum += coefficient * result.x(index);
  }
  return sum;
}

Eigen::MatrixXd BuiltProblem::matrix_value(const SolveResult& result,
                                           const VariableBlock& block) const {
  if (!block.is_matrix())
    throw std::invalid_argument("variable block \"" + block.name() + "\": is not a matrix block");
  return smat(value(result, block), block.matrix_order());
}

Vector BuiltProblem::dual(const SolveResult& result, ConstraintId id) const {
  const ConstraintLocation& c = layout.constraint(id);
  if (c.kind == ConstraintKind::equality) {
    require_size(result.y, problem.num_equalities(), "y");
    return result.y.segment(c.first_row, c.num_rows);
  }
  require_size(result.z, problem.num_cone_rows(), "z");
  return result.z.segment(c.first_row, c.num_rows);
}

Vector BuiltProblem::dual(const SolveResult& result, const std::string& name) const {
  const ConstraintLocation& c = layout.constraint(name);
  const auto index = static_cast<Index>(&c - layout.constraints.data());
  return dual(result, ConstraintId{layout.builder, index});
}

Eigen::MatrixXd BuiltProblem::lmi_dual(const SolveResult& result, ConstraintId id) const {
  const ConstraintLocation& c = layout.constraint(id);
  if (c.kind != ConstraintKind::lmi && c.kind != ConstraintKind::psd_variable)
    throw std::invalid_argument("constraint \"" + c.name + "\": is not an LMI");
  return smat(dual(result, id), c.matrix_order);
}

Eigen::MatrixXd BuiltProblem::lmi_dual(const SolveResult& result, const std::string& name) const {
  const ConstraintLocation& c = layout.constraint(name);
  const auto index = static_cast<Index>(&c - layout.constraints.data());
  return lmi_dual(result, ConstraintId{layout.builder, index});
}

}  // namespace qshape::solver
