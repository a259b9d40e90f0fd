#include "engine/prepared_problem.hpp"

#include "qshape/solver/memory_estimate.hpp"

namespace qshape::solver::detail {
namespace {

BackendKind resolve_kind(const ConicProblem& problem, const Options& options) {
  return options.backend == BackendKind::automatic
             ? select_backend(problem, options.known_structure.get(), options.psd_direction)
             : options.backend;
}

void equilibrate_into(PreparedProblem& prepared, const Options& options) {
  prepared.equilibration = equilibrate(prepared.problem(), options);
  prepared.scaled = apply_equilibration(prepared.problem(), prepared.equilibration);
}

void new_backend(PreparedProblem& prepared, const Options& options) {
  check_solve_memory(prepared.scaled, prepared.kind, options);
  prepared.backend = make_kkt_backend(prepared.kind, prepared.scaled, options);
  prepared.backend->analyze(prepared.scaled);
}

}  // namespace

void give_full_shape(ConicProblem& problem) {
  // No rows means no entries, so resizing loses nothing.
  if (problem.A.cols() != problem.num_variables())
    problem.A.resize(problem.num_equalities(), problem.num_variables());
  if (problem.G.cols() != problem.num_variables())
    problem.G.resize(problem.num_cone_rows(), problem.num_variables());
  // Compressed, so that the Solver object can compare patterns array by array.
  problem.A.makeCompressed();
  problem.G.makeCompressed();
}

std::unique_ptr<PreparedProblem> prepare(const ConicProblem& problem, const Options& options,
                                         ProblemCopy copy) {
  validate(problem);
  options.validate();
  auto prepared = std::make_unique<PreparedProblem>();
  const bool full_shape =
      problem.A.cols() == problem.num_variables() && problem.G.cols() == problem.num_variables();
  if (copy == ProblemCopy::always || !full_shape) {
    prepared->owned = problem;
    give_full_shape(prepared->owned);
    prepared->source = &prepared->owned;
  } else {
    prepared->source = &problem;
  }
  equilibrate_into(*prepared, options);
  prepared->kind = resolve_kind(prepared->problem(), options);
  prepared->direction =
      resolve_psd_direction(prepared->problem(), prepared->kind, options.psd_direction);
  new_backend(*prepared, options);
  return prepared;
}

void refresh(PreparedProblem& prepared, const Options& options, bool matrices_changed) {
  if (matrices_changed) {
    equilibrate_into(prepared, options);
  } else {
    // The Ruiz factors and the scaled A and G depend on A and G only.
    equilibrate_vectors(prepared.problem(), options, prepared.equilibration);
    apply_equilibration_to_vectors(prepared.problem(), prepared.equilibration, prepared.scaled);
  }
  // A custom backend may read any part of the problem: it sees every change.
  if (!matrices_changed && prepared.kind != BackendKind::custom) return;
  const BackendKind kind = resolve_kind(prepared.problem(), options);
  if (kind != prepared.kind) {
    prepared.kind = kind;
    prepared.direction = resolve_psd_direction(prepared.problem(), kind, options.psd_direction);
    new_backend(prepared, options);
    return;
  }
  prepared.backend->update_values(prepared.scaled);
}

}  // namespace qshape::solver::detail
