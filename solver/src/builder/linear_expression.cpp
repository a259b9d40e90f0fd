#include "qshape/solver/linear_expression.hpp"

#include <cmath>
#include <stdexcept>

namespace qshape::solver {

Variable VariableBlock::operator[](Index k) const {
  if (k < 0 || k >= size_)
    throw std::invalid_argument("variable block \"" + name_ + "\": index " + std::to_string(k) +
                                " out of range (size " + std::to_string(size_) + ")");
  return Variable{owner_, offset_ + k};
}

Index VariableBlock::svec_index(Index i, Index j) const {
  if (order_ == 0)
    throw std::invalid_argument("variable block \"" + name_ + "\": is not a matrix block");
  if (i < 0 || j < 0 || i >= order_ || j >= order_)
    throw std::invalid_argument("variable block \"" + name_ + "\": entry (" + std::to_string(i) +
                                ", " + std::to_string(j) + ") out of range (order " +
                                std::to_string(order_) + ")");
  return solver::svec_index(order_, i, j);
}

LinearExpression VariableBlock::entry(Index i, Index j) const {
  const Index k = svec_index(i, j);
  LinearExpression e;
  e.add_term((*this)[k], i == j ? 1.0 : M_SQRT1_2);
  return e;
}

LinearExpression::LinearExpression(Variable v) {
  add_term(v, 1.0);
}

LinearExpression LinearExpression::weighted_sum(const VariableBlock& block,
                                                const Vector& coefficients) {
  if (coefficients.size() != block.size())
    throw std::invalid_argument(
        "variable block \"" + block.name() + "\": " + std::to_string(coefficients.size()) +
        " coefficients for a block of size " + std::to_string(block.size()));
  LinearExpression e;
  for (Index k = 0; k < block.size(); ++k) e.add_term(block[k], coefficients(k));
  return e;
}

LinearExpression LinearExpression::sum(const VariableBlock& block) {
  return weighted_sum(block, Vector::Ones(block.size()));
}

LinearExpression& LinearExpression::add_term(Variable v, double coefficient) {
  if (v.owner != 0) {
    if (owner_ != 0 && owner_ != v.owner)
      throw std::invalid_argument(
          "LinearExpression: combines variables of two different ProblemBuilders");
    owner_ = v.owner;
  }
  terms_[v.index] += coefficient;
  return *this;
}

LinearExpression& LinearExpression::add(const LinearExpression& other, double scale) {
  if (other.owner_ != 0 && owner_ != 0 && other.owner_ != owner_)
    throw std::invalid_argument(
        "LinearExpression: combines variables of two different ProblemBuilders");
  if (other.owner_ != 0) owner_ = other.owner_;
  for (const auto& [index, coefficient] : other.terms_) terms_[index] += scale * coefficient;
  constant_ += scale * other.constant_;
  return *this;
}

LinearExpression& LinearExpression::add_constant(double value) {
  constant_ += value;
  return *this;
}

LinearExpression operator+(LinearExpression a, const LinearExpression& b) {
  return a.add(b);
}

LinearExpression operator-(LinearExpression a, const LinearExpression& b) {
  return a.add(b, -1.0);
}

LinearExpression operator*(double scale, const LinearExpression& a) {
  return LinearExpression().add(a, scale);
}

LinearExpression operator-(const LinearExpression& a) {
  return LinearExpression().add(a, -1.0);
}

}  // namespace qshape::solver
