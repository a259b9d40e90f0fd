// A user program built against the installed qshape: it must compile, link and run.
#include <cmath>
#include <cstdio>

// The umbrella headers: each must compile on its own in a user program.
#include <qshape/filters.hpp>
#include <qshape/solver.hpp>

int main() {
  Eigen::MatrixXd X(2, 2);
  X << 2.0, 1.0, 1.0, 3.0;
  const auto packed = qshape::solver::svec(X);
  // svec(X)'svec(X) = trace(X X) = 4 + 1 + 1 + 9.
  if (std::abs(packed.squaredNorm() - 15.0) > 1e-12) return 1;
  std::printf("consumer linked against qshape %s\n", qshape::version());
  return 0;
}
