#pragma once
// What the engine needs before its first iteration (internal), split by what it depends on so
// that the Solver object (qshape/solver/solver.hpp) can redo only the part new data invalidates:
//   per shape (cones, sizes, patterns of A and G): the backend kind, the backend object and the
//     symbolic part of its analysis (KktBackend::analyze);
//   per data: the full-shape copy of the problem, its equilibration and the equilibrated
//     problem (the Ruiz factors and the scaled A and G only when A or G changed), and the value
//     part of the backend's analysis (KktBackend::update_values).
// The one-shot solve() goes through the same functions.
#include <memory>

#include "engine/equilibration.hpp"
#include "qshape/solver/kkt_backend.hpp"

namespace qshape::solver::detail {

struct PreparedProblem {
  // The problem solved: validated, A and G of full shape (p x n and m x n). Either `owned` or,
  // for a one-shot solve of a problem that has full shape already, the caller's (not copied).
  const ConicProblem& problem() const { return *source; }
  ConicProblem owned;
  const ConicProblem* source = nullptr;
  Equilibration equilibration;
  // The equilibrated problem. The backend may keep a reference to it, so it is assigned in place
  // and never moved after prepare().
  ConicProblem scaled;
  BackendKind kind = BackendKind::automatic;  // the resolved kind (never automatic)
  // The resolved search direction (resolve_psd_direction; never automatic).
  PsdDirection direction = PsdDirection::nesterov_todd;
  std::unique_ptr<KktBackend> backend;  // analysed on `scaled`
};

// Whether prepare() copies the problem: always (the Solver object, which owns and updates it),
// or only when A or G needs its full shape (a one-shot solve; `problem` then outlives the
// PreparedProblem).
enum class ProblemCopy { always, when_reshaped };

// Validates (std::invalid_argument naming the field), gives A and G full shape, equilibrates and
// builds and analyses the backend. Returned by pointer: `scaled` must keep its address.
std::unique_ptr<PreparedProblem> prepare(const ConicProblem& problem, const Options& options,
                                         ProblemCopy copy);

// After new values in prepared.owned (validated, same shape): equilibrates again and, when the
// values of A or G changed (matrices_changed), refreshes the backend. A backend kind that the
// new values change (select_backend looks at values) gets a new backend, analysed from scratch.
void refresh(PreparedProblem& prepared, const Options& options, bool matrices_changed);

// A and G with zero rows and zero columns (which validate() accepts) resized to full shape, and
// compressed.
void give_full_shape(ConicProblem& problem);

}  // namespace qshape::solver::detail
