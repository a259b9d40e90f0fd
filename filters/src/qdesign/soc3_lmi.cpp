// SOC(3) as a 2x2 LMI (soc3_lmi.hpp).
#include "qdesign/soc3_lmi.hpp"

#include <algorithm>
#include <vector>

namespace qshape::filters::detail {

solver::ConstraintId add_soc3_as_lmi(const solver::LinearExpression& t,
                                     const solver::LinearExpression& u1,
                                     const solver::LinearExpression& u2, const std::string& name,
                                     solver::ProblemBuilder& builder) {
  // F(x) = F0 + sum_k x_k F_k with the entries (0,0), (1,0), (1,1) of F below.
  const solver::LinearExpression entries[3] = {t + u1, u2, t - u1};
  auto matrix = [](double a, double b, double c) {
    Eigen::MatrixXd m(2, 2);
    m << a, b, b, c;
    return m;
  };
  auto coefficient = [](const solver::LinearExpression& e, solver::Index k) {
    const auto it = e.terms().find(k);
    return it == e.terms().end() ? 0.0 : it->second;
  };
  std::vector<solver::Index> variables;
  for (const solver::LinearExpression& e : entries)
    for (const auto& term : e.terms()) variables.push_back(term.first);
  std::sort(variables.begin(), variables.end());
  variables.erase(std::unique(variables.begin(), variables.end()), variables.end());
  std::vector<solver::ProblemBuilder::DenseLmiTerm> terms;
  for (const solver::Index k : variables)
    terms.push_back({solver::Variable{builder.id(), k},
                     matrix(coefficient(entries[0], k), coefficient(entries[1], k),
                            coefficient(entries[2], k))});
  return builder.add_lmi(
      matrix(entries[0].constant(), entries[1].constant(), entries[2].constant()), terms, name);
}

}  // namespace qshape::filters::detail
