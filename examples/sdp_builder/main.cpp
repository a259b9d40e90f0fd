// The Lovasz theta number of the 5-cycle as an SDP written with the ProblemBuilder:
//     maximise <J, X>  s.t.  trace X = 1,  X_ij = 0 on the edges ij of C5,  X >= 0 (PSD),
// whose value is sqrt(5) (Lovasz 1979), solved by the conic engine.
#include <cmath>
#include <cstdio>
#include <string>

#include <qshape/solver/builder.hpp>
#include <qshape/solver/solve.hpp>

namespace qs = qshape::solver;

int main() {
  qs::ProblemBuilder builder("theta of C5");
  const qs::VariableBlock X = builder.add_symmetric_matrix("X", 5);  // psd = true: X >= 0
  qs::LinearExpression trace, total;
  for (int i = 0; i < 5; ++i) {
    trace.add(X.entry(i, i));
    for (int j = 0; j < 5; ++j) total.add(X.entry(i, j));
  }
  builder.add_equality(trace, 1.0, "trace");
  for (int i = 0; i < 5; ++i)
    builder.add_equality(X.entry(i, (i + 1) % 5), 0.0, "edge " + std::to_string(i));
  builder.maximize(total);

  const qs::BuiltProblem built = builder.build();
  const qs::SolveResult result = qs::solve(built.problem);

  // DIMACS errors of the returned point (dimacs.hpp): 1 primal, 3 dual, 5 gap.
  std::printf("status: %s\n", std::string(qs::to_string(result.status)).c_str());
  std::printf("objective: %.12g (sqrt(5) = %.12g)\n", built.primal_objective(result),
              std::sqrt(5.0));
  std::printf("primal residual: %.3g\ndual residual: %.3g\nrelative gap: %.3g\n",
              result.dimacs_errors[0], result.dimacs_errors[2], result.dimacs_errors[4]);
  std::printf("iterations: %d, backend %s\n", result.iterations, result.backend.c_str());
  return result.status == qs::SolverStatus::optimal ? 0 : 1;
}
