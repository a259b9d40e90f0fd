#pragma once
// A solver object for many solves of problems of one shape (sweeps): the problem is validated and
// the per-shape work done once, at construction; the data can then change and be solved again.
//
//   qshape::solver::Solver solver(problem, options);
//   for (double level : levels) {
//     solver.update_rhs(b, h_for(level));
//     const SolveResult r = solver.solve();
//   }
//
// Reused across solves (depends on the shape: cones, sizes, sparsity patterns of A and G):
//   - the resolved backend kind and the KKT backend object, with its symbolic analysis:
//     sparse_ldl: the KKT pattern, AMD ordering, LDL symbolic factorisation and all storage;
//     schur: the assembler's workspaces and the storage of M;
//     diagonal_sum: the Gram matrix's FFT buffers (plans are cached per size anyway) and
//     workspaces;
//     dense: nothing (its analysis is a copy of A and G);
//     custom: the backend options.custom_backend built once, at construction;
//   - the validated options and the problem's storage.
// Recomputed for every change of data, so that each solve() returns what solve(problem(),
// options) returns (every field, bit for bit, except the timings):
//   - the equilibration: the Ruiz factors and the scaled A and G after update_values (they depend
//     on the values of A and G), the objective and right-hand-side scalars and the scaled c, b
//     and h after every update;
//   - after update_values: the value part of the backend's analysis (KktBackend::update_values;
//     the schur block structure and the diagonal_sum coordinates carry G's values), and the
//     backend kind for BackendKind::automatic, which looks at values (a different kind gets a
//     new backend analysed from scratch); a custom backend gets update_values for every change;
//   - each solve: the iterations from the cold starting point (no warm start), the NT scalings
//     and every factorisation. A switch to the dense backend lasts for that solve only.
// SolveResult::solve_time_s and timings start at the call of solve(): the construction's work
// and the updates are not in them. A Solver is not thread safe; use one per thread (the objects
// share nothing).
#include <memory>

#include "qshape/solver/problem.hpp"
#include "qshape/solver/settings.hpp"
#include "qshape/solver/solution.hpp"

namespace qshape::solver {

namespace detail {
struct PreparedProblem;
}

class Solver {
 public:
  // Validates the problem and the options (std::invalid_argument naming the field) and does the
  // per-shape work. Keeps copies of both: the arguments need not outlive the Solver.
  explicit Solver(const ConicProblem& problem, const Options& options = {});
  ~Solver();
  // A moved-from Solver may only be destroyed or assigned to.
  Solver(Solver&&) noexcept;
  Solver& operator=(Solver&&) noexcept;
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;

  // Solves the current problem. Infeasibility, limits and numerical trouble are statuses.
  SolveResult solve();

  // New data of the current shape. Checked before anything changes (on an exception the problem
  // stays as it was): std::invalid_argument naming the field ("c", "b", "h", "A", "G") on a
  // wrong size, a NaN or Inf, or (A, G) whose sparsity pattern differs from the current one
  // (stored entries, zeros included, as after makeCompressed()).
  void update_objective(const Vector& c);
  void update_rhs(const Vector& b, const Vector& h);
  void update_values(const SparseMatrix& A, const SparseMatrix& G);
  // All the data of `next` (c, b, h, A, G, objective_offset, name) at once, with the checks
  // above and "cones" for different cones; A and G count as changed (update_values) only when a
  // value differs. For callers that build a whole problem per point.
  void update(const ConicProblem& next);
  // Whether update(other) would accept `other`: same cones, sizes and patterns of A and G.
  bool has_shape_of(const ConicProblem& other) const;

  // The current problem (A and G of full shape) and the options.
  const ConicProblem& problem() const;
  const Options& options() const { return options_; }

 private:
  Options options_;
  std::unique_ptr<detail::PreparedProblem> prepared_;
};

}  // namespace qshape::solver
