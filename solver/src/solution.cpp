#include "qshape/solver/solution.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace qshape::solver {

std::string SolveTimings::report() const {
  return fmt::format(
      "setup {:.3g} ms, residuals {:.3g} ms, factor {:.3g} ms, KKT solves {:.3g} ms, step "
      "lengths {:.3g} ms, scaling {:.3g} ms, finish {:.3g} ms, other {:.3g} ms",
      1e3 * setup_s, 1e3 * residuals_s, 1e3 * factor_s, 1e3 * kkt_solve_s, 1e3 * step_length_s,
      1e3 * scaling_s, 1e3 * finish_s, 1e3 * other_s);
}

std::string SolveResult::brief_report() const {
  // DIMACS errors are NaN for certificates: report "n/a" then.
  double worst = 0.0;
  bool defined = true;
  for (double e : dimacs_errors) {
    if (std::isnan(e))
      defined = false;
    else
      worst = std::max(worst, std::abs(e));
  }
  const std::string dimacs = defined ? fmt::format("{:.1e}", worst) : std::string("n/a");
  return fmt::format(
      "{}: primal {:.10g}, dual {:.10g}, {} iterations, {:.3f} s, max DIMACS "
      "error {}, backend {} ({})",
      to_string(status), objective_primal, objective_dual, iterations, solve_time_s, dimacs,
      backend, to_string(psd_direction));
}

std::string SolveResult::full_report() const {
  std::string out = brief_report();
  out += fmt::format("\n  DIMACS errors: {:.2e} {:.2e} {:.2e} {:.2e} {:.2e} {:.2e}",
                     dimacs_errors[0], dimacs_errors[1], dimacs_errors[2], dimacs_errors[3],
                     dimacs_errors[4], dimacs_errors[5]);
  out += "\n  time: " + timings.report();
  out += "\n  " + message;
  return out;
}

}  // namespace qshape::solver
