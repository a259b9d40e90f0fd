// A small sweep driven from C++: the paper's notch Q filter (reduced form) with its DC bound
// swept from -60 to -40 dB, re-solved by one qshape::solver::Solver (set up once, for the shape
// all points share). One line per point, then "status: optimal" when every point solved.
#include <cstdio>
#include <string_view>

#include "qshape/filters/qdesign/qfilter_reduced_problem.hpp"
#include "qshape/filters/qdesign/qfilter_spec.hpp"
#include "qshape/solver/solver.hpp"
#include "qshape/solver/status.hpp"

namespace {

qshape::solver::ConicProblem point(double dc_db) {
  auto spec = qshape::filters::QFilterSpec::paper_notch(26400.0, 1000.0, 0.952400111309246, 2, 16);
  spec.bounds = {qshape::filters::QPointBound{0.0, dc_db},
                 qshape::filters::QPointBound{13200.0, -50.0}};
  return qshape::filters::build_qfilter_reduced_problem(spec).problem;
}

}  // namespace

int main() {
  constexpr int kPoints = 5;
  qshape::solver::Solver solver(point(-60.0));
  bool all_optimal = true;
  std::printf("%8s %-16s %5s %14s\n", "dc_db", "status", "iter", "objective");
  for (int k = 0; k < kPoints; ++k) {
    const double dc_db = -60.0 + 20.0 * k / (kPoints - 1);
    solver.update(point(dc_db));  // same shape: only the bound's right-hand side changes
    const qshape::solver::SolveResult r = solver.solve();
    all_optimal = all_optimal && r.status == qshape::solver::SolverStatus::optimal;
    const std::string_view status = qshape::solver::to_string(r.status);
    std::printf("%8.1f %-16.*s %5d %14.8f\n", dc_db, static_cast<int>(status.size()), status.data(),
                r.iterations, r.objective_primal);
  }
  std::printf("status: %s\n", all_optimal ? "optimal" : "not all points optimal");
  return all_optimal ? 0 : 1;
}
