#pragma once
// A problem builder for the conic engine: named variable blocks, affine expressions
// (linear_expression.hpp), named constraints and an objective, turned by build() into the
// engine's standard form (problem.hpp)
//
//     minimise c'x  s.t.  A x = b,  s = h - G x in K,
//
// with the signs and the svec packing (sqrt(2) off the diagonal) done here, for expressions
// e = a'x + d (d the constant):
//   equality      e == r        A row a, b = r - d           (A x - b = e - r)
//   inequality    e <= r        G row a, h = r - d           (s = r - e)
//                 e >= r        G row -a, h = d - r          (s = e - r)
//   second order  ||(e_1..e_k)|| <= e_0   G rows -a_i, h_i = d_i: s = (e_0, e_1, .., e_k)
//   LMI           F0 + sum_i x_i F_i >= 0   G(:, i) = -svec(F_i), h = svec(F0): smat(s) = F(x)
//   PSD matrix variable X   G = -I on svec(X), h = 0: s = svec(X)
//
// Order of the cones in ConicProblem::cones (and of the rows of G, h, s, z):
//   1. the psd cone of each PSD matrix variable, in the order of the blocks;
//   2. one nonnegative cone with every inequality row, in the order they were added (absent
//      when there are none);
//   3. the second-order cones, in the order they were added;
//   4. the LMIs (psd cones), in the order they were added.
// The rows of A (and y) are the equalities in the order they were added. Variables are the
// blocks in the order they were added, each block consecutive.
//
// Every error is a std::invalid_argument naming the constraint (`constraint "name"`, or
// `constraint #k` when unnamed, k counting all constraints from 0, the cones of PSD matrix
// variables included) or the variable block, and the field (lhs, rhs, bound, entries[i], F0,
// terms[i].matrix, terms[i].variable).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "qshape/solver/io/problem_file.hpp"
#include "qshape/solver/linear_expression.hpp"
#include "qshape/solver/problem.hpp"
#include "qshape/solver/solution.hpp"

namespace qshape::solver {

using io::ObjectiveSense;

struct BuilderOptions {
  // LMI matrices must be symmetric up to |F_ij - F_ji| <= symmetry_tolerance * max_kl |F_kl|;
  // the builder uses (F_ij + F_ji) / 2, as svec() does. Default 1e-10.
  double symmetry_tolerance = 1e-10;
  // Throws std::invalid_argument naming the field unless finite and >= 0.
  void validate() const;
};

enum class ConstraintKind { equality, inequality, second_order, lmi, psd_variable };

// Handle of one constraint (index counts every constraint, named or not, from 0).
struct ConstraintId {
  std::uint64_t owner = 0;
  Index index = -1;
};

// Where a constraint ended up in the ConicProblem.
struct ConstraintLocation {
  std::string name;  // "" when unnamed; the block's name for a PSD matrix variable's cone
  ConstraintKind kind = ConstraintKind::equality;
  // Rows of A (and of b, y) for an equality; rows of G (and of h, s, z) otherwise.
  Index first_row = 0;
  Index num_rows = 0;
  Index cone = -1;         // index in ConicProblem::cones holding the rows, -1 for equalities
  Index matrix_order = 0;  // order of the matrix for lmi and psd_variable, 0 otherwise
};

// The variable blocks and constraints of a built problem, to find them by name or handle.
struct ProblemLayout {
  std::uint64_t builder = 0;                    // ProblemBuilder::id() of the builder
  std::vector<VariableBlock> blocks;            // in the order they were added
  std::vector<ConstraintLocation> constraints;  // indexed by ConstraintId::index

  // Throw std::invalid_argument naming what was looked for when it is unknown.
  const VariableBlock& block(const std::string& name) const;
  const ConstraintLocation& constraint(const std::string& name) const;
  const ConstraintLocation& constraint(ConstraintId id) const;
};

// What a builder on top of this one knows of the problem's structure (for example the
// diagonal-sum form of the reduced Q-filter problem, diagonal_sum_structure.hpp), carried into
// BuiltProblem::structure so that a caller can pick a structured backend without re-detecting it.
class StructureDescription {
 public:
  virtual ~StructureDescription() = default;
  virtual std::string kind() const = 0;
  // std::nullopt when `problem` has the described structure, else why not. build() calls it and
  // refuses a description that does not hold.
  virtual std::optional<std::string> mismatch(const ConicProblem& problem) const = 0;
};

struct BuiltProblem {
  ConicProblem problem;  // validated; always "minimise c'x + objective_offset"
  // The caller's sense: for maximise, problem.c and objective_offset are negated.
  ObjectiveSense sense = ObjectiveSense::minimize;
  ProblemLayout layout;
  // Optional (null when none was attached, see ProblemBuilder::set_structure).
  std::shared_ptr<const StructureDescription> structure;

  // Objectives of `result` in the caller's sense (negated back for maximise).
  double primal_objective(const SolveResult& result) const;
  double dual_objective(const SolveResult& result) const;

  // Values of the variables of `result`. Each throws std::invalid_argument when result.x does
  // not have the problem's size or the block / handle is unknown.
  Vector value(const SolveResult& result, const VariableBlock& block) const;
  Vector value(const SolveResult& result, const std::string& block_name) const;
  double value(const SolveResult& result, const LinearExpression& expression) const;
  // smat of a matrix block's svec(X): the matrix X itself.
  Eigen::MatrixXd matrix_value(const SolveResult& result, const VariableBlock& block) const;

  // The multipliers of a constraint: its segment of y (equality) or z (cones), those of the
  // minimised problem (A'y + G'z + c = 0, z in K).
  Vector dual(const SolveResult& result, ConstraintId id) const;
  Vector dual(const SolveResult& result, const std::string& name) const;
  // The dual of an LMI or PSD matrix variable as a symmetric matrix: smat of its z segment, so
  // that <Z, F(x)> is its part of the complementarity s'z.
  Eigen::MatrixXd lmi_dual(const SolveResult& result, ConstraintId id) const;
  Eigen::MatrixXd lmi_dual(const SolveResult& result, const std::string& name) const;
};

// Collects blocks, constraints and the objective; build() may be called any number of times.
// Each builder has its own id (ProblemBuilder::id()), which its handles carry; a copy of a builder
// keeps the id, so handles made before the copy stay valid in both.
class ProblemBuilder {
 public:
  explicit ProblemBuilder(std::string problem_name = "", const BuilderOptions& options = {});

  // Variable blocks. Names must be non-empty and unique; n >= 1.
  VariableBlock add_scalar(const std::string& name);
  VariableBlock add_vector(const std::string& name, Index n);
  // A symmetric matrix X of order n as svec(n) variables. psd = true also constrains X >= 0
  // (a psd cone s = svec(X), registered as a constraint under the block's name).
  VariableBlock add_symmetric_matrix(const std::string& name, Index n, bool psd = true);

  // Constraints; `name` is optional ("" = unnamed) but unique when given.
  ConstraintId add_equality(const LinearExpression& lhs, double rhs, const std::string& name = "");
  ConstraintId add_less_equal(const LinearExpression& lhs, double rhs,
                              const std::string& name = "");
  ConstraintId add_greater_equal(const LinearExpression& lhs, double rhs,
                                 const std::string& name = "");
  // ||(entries[0], .., entries[k-1])||_2 <= bound (k may be 0: bound >= 0).
  ConstraintId add_second_order_cone(const LinearExpression& bound,
                                     const std::vector<LinearExpression>& entries,
                                     const std::string& name = "");

  // F0 + sum_i terms[i].variable * terms[i].matrix >= 0 (PSD), symmetric matrices of one order.
  struct DenseLmiTerm {
    Variable variable;
    Eigen::MatrixXd matrix;
  };
  struct SparseLmiTerm {
    Variable variable;
    SparseMatrix matrix;  // both triangles stored, symmetric up to the tolerance
  };
  ConstraintId add_lmi(const Eigen::MatrixXd& F0, const std::vector<DenseLmiTerm>& terms,
                       const std::string& name = "");
  ConstraintId add_lmi(const SparseMatrix& F0, const std::vector<SparseLmiTerm>& terms,
                       const std::string& name = "");

  // The objective (default: minimise 0). The last call wins.
  void minimize(const LinearExpression& objective);
  void maximize(const LinearExpression& objective);

  // Attaches a structure description to the built problem (null removes it).
  void set_structure(std::shared_ptr<const StructureDescription> structure);

  Index num_variables() const { return num_variables_; }
  std::uint64_t id() const { return id_; }

  // The standard form, validated (validate() of problem.hpp). Throws std::invalid_argument when
  // there are no variables or an attached structure description does not hold.
  BuiltProblem build() const;

 private:
  // One constraint in local rows: entries (row, variable, value) of its A or G rows, and rhs
  // (b or h).
  struct StoredConstraint {
    ConstraintLocation location;
    std::vector<Eigen::Triplet<double, Index>> entries;
    Vector rhs;
  };

  std::string describe(Index constraint, const std::string& name) const;
  std::string variable_name(Index index) const;  // "block[k]"
  void check_expression(const LinearExpression& e, const std::string& where) const;
  void check_variable(Variable v, const std::string& where) const;
  void check_new_block_name(const std::string& name) const;
  ConstraintId add_constraint(const std::string& name, StoredConstraint stored);
  ConstraintId add_affine_rows(ConstraintKind kind, const std::string& name,
                               const std::vector<LinearExpression>& rows,
                               const std::vector<std::string>& fields, const Vector& signs,
                               const Vector& shifts);
  void set_objective(const LinearExpression& objective, ObjectiveSense sense);

  std::uint64_t id_;
  std::string problem_name_;
  BuilderOptions options_;
  Index num_variables_ = 0;
  std::vector<VariableBlock> blocks_;
  std::vector<StoredConstraint> constraints_;
  LinearExpression objective_;
  ObjectiveSense sense_ = ObjectiveSense::minimize;
  std::shared_ptr<const StructureDescription> structure_;
};

}  // namespace qshape::solver
