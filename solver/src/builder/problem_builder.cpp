// ProblemBuilder: variable blocks, affine constraints, the objective and build(). The signs of
// each row are listed in builder.hpp; LMIs are in lmi_rows.cpp.
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "qshape/solver/builder.hpp"

namespace qshape::solver {
namespace {

// Ids start at 1 so that 0 means "no builder" in handles.
std::uint64_t next_builder_id() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

std::string quoted(const std::string& s) {
  return "\"" + s + "\"";
}

}  // namespace

void BuilderOptions::validate() const {
  if (!std::isfinite(symmetry_tolerance) || symmetry_tolerance < 0.0)
    throw std::invalid_argument("BuilderOptions.symmetry_tolerance: must be finite and >= 0");
}

ProblemBuilder::ProblemBuilder(std::string problem_name, const BuilderOptions& options)
    : id_(next_builder_id()), problem_name_(std::move(problem_name)), options_(options) {
  options_.validate();
}

void ProblemBuilder::check_new_block_name(const std::string& name) const {
  if (name.empty()) throw std::invalid_argument("variable block: name must not be empty");
  for (const VariableBlock& b : blocks_)
    if (b.name() == name)
      throw std::invalid_argument("variable block " + quoted(name) + ": duplicate name");
}

VariableBlock ProblemBuilder::add_scalar(const std::string& name) {
  return add_vector(name, 1);
}

VariableBlock ProblemBuilder::add_vector(const std::string& name, Index n) {
  check_new_block_name(name);
  if (n < 1)
    throw std::invalid_argument("variable block " + quoted(name) + ": size must be >= 1, got " +
                                std::to_string(n));
  blocks_.push_back(VariableBlock(id_, name, num_variables_, n, 0));
  num_variables_ += n;
  return blocks_.back();
}

VariableBlock ProblemBuilder::add_symmetric_matrix(const std::string& name, Index n, bool psd) {
  check_new_block_name(name);
  if (n < 1)
    throw std::invalid_argument("variable block " + quoted(name) +
                                ": matrix order must be >= 1, got " + std::to_string(n));
  const VariableBlock block(id_, name, num_variables_, svec_size(n), n);
  if (psd) {
    // s = svec(X) = h - G x with h = 0, G = -I on the block's columns.
    StoredConstraint stored;
    stored.location.kind = ConstraintKind::psd_variable;
    stored.location.num_rows = block.size();
    stored.location.matrix_order = n;
    for (Index k = 0; k < block.size(); ++k)
      stored.entries.emplace_back(k, block.offset() + k, -1.0);
    stored.rhs = Vector::Zero(block.size());
    add_constraint(name, std::move(stored));  // checks the name against the constraints
  }
  blocks_.push_back(block);
  num_variables_ += block.size();
  return block;
}

std::string ProblemBuilder::describe(Index constraint, const std::string& name) const {
  return name.empty() ? "constraint #" + std::to_string(constraint) : "constraint " + quoted(name);
}

void ProblemBuilder::check_variable(Variable v, const std::string& where) const {
  if (v.owner == 0 || v.index < 0)
    throw std::invalid_argument(where + ": unknown variable handle (default-constructed)");
  if (v.owner != id_) throw std::invalid_argument(where + ": variable of another ProblemBuilder");
  if (v.index >= num_variables_)
    throw std::invalid_argument(where + ": unknown variable index " + std::to_string(v.index));
}

std::string ProblemBuilder::variable_name(Index index) const {
  for (const VariableBlock& b : blocks_)
    if (index >= b.offset() && index < b.offset() + b.size())
      return b.name() + "[" + std::to_string(index - b.offset()) + "]";
  return "variable " + std::to_string(index);
}

void ProblemBuilder::check_expression(const LinearExpression& e, const std::string& where) const {
  if (!std::isfinite(e.constant())) throw std::invalid_argument(where + ": constant is NaN or Inf");
  for (const auto& [index, coefficient] : e.terms()) {
    check_variable(Variable{e.owner(), index}, where);
    if (!std::isfinite(coefficient))
      throw std::invalid_argument(where + ": coefficient of " + variable_name(index) +
                                  " is NaN or Inf");
  }
}

ConstraintId ProblemBuilder::add_constraint(const std::string& name, StoredConstraint stored) {
  if (!name.empty()) {
    for (const StoredConstraint& c : constraints_)
      if (c.location.name == name)
        throw std::invalid_argument("constraint " + quoted(name) + ": duplicate name");
  }
  stored.location.name = name;
  constraints_.push_back(std::move(stored));
  return ConstraintId{id_, static_cast<Index>(constraints_.size()) - 1};
}

// Row i: s_i = signs(i) * rows[i] + shifts(i) = h_i - G_i x, i.e. G_i = -signs(i) * a_i and
// h_i = signs(i) * e0_i + shifts(i) for rows[i] = a_i'x + e0_i.
ConstraintId ProblemBuilder::add_affine_rows(ConstraintKind kind, const std::string& name,
                                             const std::vector<LinearExpression>& rows,
                                             const std::vector<std::string>& fields,
                                             const Vector& signs, const Vector& shifts) {
  const std::string who = describe(static_cast<Index>(constraints_.size()), name);
  StoredConstraint stored;
  stored.location.kind = kind;
  stored.location.num_rows = static_cast<Index>(rows.size());
  stored.rhs.resize(stored.location.num_rows);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    check_expression(rows[i], who + ": " + fields[i]);
    if (!std::isfinite(shifts(i))) throw std::invalid_argument(who + ": rhs is NaN or Inf");
    const Index row = static_cast<Index>(i);
    for (const auto& [index, coefficient] : rows[i].terms())
      stored.entries.emplace_back(row, index, -signs(row) * coefficient);
    stored.rhs(row) = signs(row) * rows[i].constant() + shifts(row);
  }
  return add_constraint(name, std::move(stored));
}

ConstraintId ProblemBuilder::add_equality(const LinearExpression& lhs, double rhs,
                                          const std::string& name) {
  // Stored as a G-like row with sign -1 (A row a, b = rhs - e0); build() puts it into A.
  return add_affine_rows(ConstraintKind::equality, name, {lhs}, {"lhs"}, Vector::Constant(1, -1.0),
                         Vector::Constant(1, rhs));
}

ConstraintId ProblemBuilder::add_less_equal(const LinearExpression& lhs, double rhs,
                                            const std::string& name) {
  return add_affine_rows(ConstraintKind::inequality, name, {lhs}, {"lhs"},
                         Vector::Constant(1, -1.0), Vector::Constant(1, rhs));
}

ConstraintId ProblemBuilder::add_greater_equal(const LinearExpression& lhs, double rhs,
                                               const std::string& name) {
  return add_affine_rows(ConstraintKind::inequality, name, {lhs}, {"lhs"}, Vector::Constant(1, 1.0),
                         Vector::Constant(1, -rhs));
}

ConstraintId ProblemBuilder::add_second_order_cone(const LinearExpression& bound,
                                                   const std::vector<LinearExpression>& entries,
                                                   const std::string& name) {
  std::vector<LinearExpression> rows{bound};
  std::vector<std::string> fields{"bound"};
  for (std::size_t i = 0; i < entries.size(); ++i) {
    rows.push_back(entries[i]);
    fields.push_back("entries[" + std::to_string(i) + "]");
  }
  const Index k = static_cast<Index>(rows.size());
  return add_affine_rows(ConstraintKind::second_order, name, rows, fields, Vector::Ones(k),
                         Vector::Zero(k));
}

void ProblemBuilder::set_objective(const LinearExpression& objective, ObjectiveSense sense) {
  check_expression(objective, "objective");
  objective_ = objective;
  sense_ = sense;
}

void ProblemBuilder::minimize(const LinearExpression& objective) {
  set_objective(objective, ObjectiveSense::minimize);
}

void ProblemBuilder::maximize(const LinearExpression& objective) {
  set_objective(objective, ObjectiveSense::maximize);
}

void ProblemBuilder::set_structure(std::shared_ptr<const StructureDescription> structure) {
  structure_ = std::move(structure);
}

namespace {

// Cone group of a constraint in the order of builder.hpp; -1 for equalities.
int cone_group(ConstraintKind kind) {
  switch (kind) {
    case ConstraintKind::psd_variable:
      return 0;
    case ConstraintKind::inequality:
      return 1;
    case ConstraintKind::second_order:
      return 2;
    case ConstraintKind::lmi:
      return 3;
    case ConstraintKind::equality:
      return -1;
  }
  return -1;
}

}  // namespace

BuiltProblem ProblemBuilder::build() const {
  if (num_variables_ == 0)
    throw std::invalid_argument("ProblemBuilder::build: the problem has no variables");
  BuiltProblem out;
  out.sense = sense_;
  out.layout.builder = id_;
  out.layout.blocks = blocks_;
  out.layout.constraints.resize(constraints_.size());
  ConicProblem& P = out.problem;
  P.name = problem_name_;
  // Objective: minimise c'x + offset; for maximise, of the negated expression.
  const double sign = sense_ == ObjectiveSense::maximize ? -1.0 : 1.0;
  P.c = Vector::Zero(num_variables_);
  for (const auto& [index, coefficient] : objective_.terms()) P.c(index) += sign * coefficient;
  P.objective_offset = sign * objective_.constant();

  // Row offsets: equalities in A, then the cone groups in G.
  std::vector<Eigen::Triplet<double, Index>> a_entries, g_entries;
  std::vector<double> b_values, h_values;
  auto place = [&](std::size_t k, std::vector<Eigen::Triplet<double, Index>>& entries,
                   std::vector<double>& rhs) {
    const StoredConstraint& c = constraints_[k];
    ConstraintLocation& where = out.layout.constraints[k];
    where = c.location;
    where.first_row = static_cast<Index>(rhs.size());
    for (const auto& t : c.entries)
      entries.emplace_back(where.first_row + t.row(), t.col(), t.value());
    rhs.insert(rhs.end(), c.rhs.data(), c.rhs.data() + c.rhs.size());
  };
  for (std::size_t k = 0; k < constraints_.size(); ++k)
    if (constraints_[k].location.kind == ConstraintKind::equality) place(k, a_entries, b_values);
  for (int group = 0; group <= 3; ++group) {
    const Index group_start = static_cast<Index>(h_values.size());
    for (std::size_t k = 0; k < constraints_.size(); ++k) {
      const ConstraintKind kind = constraints_[k].location.kind;
      if (cone_group(kind) != group) continue;
      place(k, g_entries, h_values);
      ConstraintLocation& where = out.layout.constraints[k];
      // Inequalities share the one nonnegative cone pushed after the group.
      where.cone = static_cast<Index>(P.cones.size());
      if (kind == ConstraintKind::second_order)
        P.cones.push_back(ConeSpec{ConeKind::second_order, where.num_rows});
      else if (kind != ConstraintKind::inequality)
        P.cones.push_back(ConeSpec{ConeKind::psd, where.matrix_order});
    }
    const Index rows = static_cast<Index>(h_values.size()) - group_start;
    if (group == 1 && rows > 0) P.cones.push_back(ConeSpec{ConeKind::nonnegative, rows});
  }

  auto assemble = [&](const std::vector<Eigen::Triplet<double, Index>>& entries, Index rows) {
    Eigen::SparseMatrix<double, Eigen::ColMajor, Index> wide(rows, num_variables_);
    wide.setFromTriplets(entries.begin(), entries.end());  // sums repeated entries
    return SparseMatrix(wide);
  };
  P.b = Eigen::Map<const Vector>(b_values.data(), static_cast<Index>(b_values.size()));
  P.h = Eigen::Map<const Vector>(h_values.data(), static_cast<Index>(h_values.size()));
  P.A = assemble(a_entries, P.b.size());
  P.G = assemble(g_entries, P.h.size());
  validate(P);
  if (structure_) {
    out.structure = structure_;
    if (const auto why = structure_->mismatch(P))
      throw std::invalid_argument("structure (" + structure_->kind() + "): " + *why);
  }
  return out;
}

}  // namespace qshape::solver
