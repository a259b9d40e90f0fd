#pragma once
// Variables and affine expressions of the problem builder (builder.hpp).
//
// A LinearExpression is  constant + sum_k coefficient_k * x_k  over the scalar variables x_k of
// one ProblemBuilder, stored as a sparse map from the variable's index (its column in the
// ConicProblem) to the coefficient. Handles remember the builder that made them, so that a
// handle of another builder is an error (std::invalid_argument) instead of a silent wrong index.
#include <cstdint>
#include <map>
#include <string>
#include <utility>

#include "qshape/solver/problem.hpp"

namespace qshape::solver {

class LinearExpression;

// One scalar variable. A default-constructed Variable refers to nothing; using it in a
// constraint is an error.
struct Variable {
  std::uint64_t owner = 0;  // id of the ProblemBuilder that made it, 0 for none
  Index index = -1;         // column in ConicProblem (c, A, G), -1 for none
};

// A named block of consecutive variables: a scalar, a vector of n entries, or a symmetric
// matrix X of order n whose variables are svec(X) (problem.hpp: lower triangle column by column,
// off-diagonal entries times sqrt(2)), so that <C, X> = svec(C)'svec(X).
class VariableBlock {
 public:
  VariableBlock() = default;

  const std::string& name() const { return name_; }
  Index size() const { return size_; }      // number of scalar variables
  Index offset() const { return offset_; }  // column of the first one
  // Order n of a matrix block, 0 for scalar and vector blocks.
  Index matrix_order() const { return order_; }
  bool is_matrix() const { return order_ > 0; }
  // Id of the ProblemBuilder that made it, 0 for a default-constructed block.
  std::uint64_t owner() const { return owner_; }

  // Entry k (0-based) of the block: of svec(X) for a matrix block. Throws std::invalid_argument
  // naming the block when k is out of range.
  Variable operator[](Index k) const;
  // The matrix entry X(i, j) = X(j, i) as an expression: svec entry (i, j) divided by sqrt(2)
  // off the diagonal. Throws for a block that is not a matrix or an (i, j) out of range.
  LinearExpression entry(Index i, Index j) const;
  // Position of X(i, j) = X(j, i) in svec(X): column-by-column lower-triangle order.
  Index svec_index(Index i, Index j) const;

 private:
  friend class ProblemBuilder;
  VariableBlock(std::uint64_t owner, std::string name, Index offset, Index size, Index order)
      : owner_(owner), name_(std::move(name)), offset_(offset), size_(size), order_(order) {}

  std::uint64_t owner_ = 0;
  std::string name_;
  Index offset_ = 0;
  Index size_ = 0;
  Index order_ = 0;
};

// constant + sum coefficient_k x_k. Terms with equal index add up; zero coefficients are kept
// (they are harmless and show what the caller wrote).
class LinearExpression {
 public:
  LinearExpression() = default;
  // The constant expression `value`.
  explicit LinearExpression(double value) : constant_(value) {}
  // 1 * v (implicit: a variable is an expression).
  LinearExpression(Variable v);  // NOLINT(google-explicit-constructor)

  // sum_k coefficients(k) * block[k]. Throws std::invalid_argument naming the block when the
  // sizes differ.
  static LinearExpression weighted_sum(const VariableBlock& block, const Vector& coefficients);
  // sum_k block[k].
  static LinearExpression sum(const VariableBlock& block);

  // this += coefficient * v.
  LinearExpression& add_term(Variable v, double coefficient);
  // this += scale * other. Throws std::invalid_argument when the two come from different
  // builders.
  LinearExpression& add(const LinearExpression& other, double scale = 1.0);
  LinearExpression& add_constant(double value);

  double constant() const { return constant_; }
  const std::map<Index, double>& terms() const { return terms_; }
  // Builder of the variables, 0 when there are none (a constant) or only default handles.
  std::uint64_t owner() const { return owner_; }

 private:
  std::map<Index, double> terms_;
  double constant_ = 0.0;
  std::uint64_t owner_ = 0;
};

// The obvious operators, all in terms of add(): a + b, a - b, s * a, -a.
LinearExpression operator+(LinearExpression a, const LinearExpression& b);
LinearExpression operator-(LinearExpression a, const LinearExpression& b);
LinearExpression operator*(double scale, const LinearExpression& a);
LinearExpression operator-(const LinearExpression& a);

}  // namespace qshape::solver
