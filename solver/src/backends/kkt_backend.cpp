#include "qshape/solver/kkt_backend.hpp"

#include <algorithm>
#include <stdexcept>

#include "qshape/solver/builder.hpp"
#include "qshape/solver/diagonal_sum_structure.hpp"
#include "qshape/solver/memory_estimate.hpp"

namespace qshape::solver {

KktBackend::~KktBackend() = default;

BackendKind select_backend(const ConicProblem& problem,
                           const StructureDescription* known_structure) {
  // The builder checked the description on the unscaled problem; the equilibration keeps it
  // (diagonal_sum_structure.hpp allows any positive scaling of the PSD rows).
  if (known_structure != nullptr && (known_structure->kind() == kDiagonalSumKind ||
                                     known_structure->kind() == kDiagonalSumBlocksKind))
    return BackendKind::diagonal_sum;
  if (!diagonal_sum_mismatch(problem) || !diagonal_sum_blocks_mismatch(problem))
    return BackendKind::diagonal_sum;
  const Index n = problem.num_variables();
  const Index p = problem.num_equalities();
  const Index m = problem.num_cone_rows();
  Index psd_rows = 0;
  Index largest_psd = 0;
  for (const ConeSpec& cone : problem.cones) {
    if (cone.kind != ConeKind::psd) continue;
    psd_rows += cone.size();
    largest_psd = std::max(largest_psd, cone.dim);
  }
  // Beyond n = 2000 the Schur matrix (n^2) is still the smaller choice when the sparse KKT
  // matrix would hold larger dense PSD blocks (theta problems: one block of order 250 is a dense
  // 31375^2 square in the KKT pattern, against M of order 3028).
  const bool sdpa_form =
      p <= n && largest_psd >= 10 && 2 * psd_rows >= m &&
      (n <= 2000 || estimate_solve_memory(problem, BackendKind::schur).backend_bytes <
                        estimate_solve_memory(problem, BackendKind::sparse_ldl).backend_bytes);
  if (sdpa_form) return BackendKind::schur;
  const double dim = static_cast<double>(n + p + m);
  const double nonzeros = 2.0 * (problem.A.nonZeros() + problem.G.nonZeros()) + dim;
  if (dim <= 300 || nonzeros > 0.2 * dim * dim) return BackendKind::dense;
  return BackendKind::sparse_ldl;
}

BackendKind select_backend(const ConicProblem& problem, const StructureDescription* known_structure,
                           PsdDirection direction) {
  // hkm_dual forms H^{-1} only, which of the built-in backends the schur backend alone uses.
  if (direction == PsdDirection::hkm_dual) return BackendKind::schur;
  const BackendKind kind = select_backend(problem, known_structure);
  if (direction == PsdDirection::hkm && (kind == BackendKind::dense || kind == BackendKind::schur))
    return BackendKind::sparse_ldl;
  return kind;
}

PsdDirection resolve_psd_direction(const ConicProblem& problem, BackendKind kind,
                                   PsdDirection requested) {
  if (requested != PsdDirection::automatic) return requested;
  if (kind != BackendKind::schur) return PsdDirection::nesterov_todd;
  Index largest_psd = 0;
  for (const ConeSpec& cone : problem.cones)
    if (cone.kind == ConeKind::psd) largest_psd = std::max(largest_psd, cone.dim);
  return largest_psd >= kHkmDualMinOrder ? PsdDirection::hkm_dual : PsdDirection::nesterov_todd;
}

std::unique_ptr<KktBackend> make_kkt_backend(BackendKind kind, const ConicProblem& scaled_problem,
                                             const Options& options) {
  if (kind == BackendKind::automatic)
    kind = select_backend(scaled_problem, options.known_structure.get(), options.psd_direction);
  std::unique_ptr<KktBackend> backend;
  switch (kind) {
    case BackendKind::automatic:
    case BackendKind::dense:
      backend = make_dense_backend(options);
      break;
    case BackendKind::sparse_ldl:
      backend = make_sparse_ldl_backend(options);
      break;
    case BackendKind::schur:
      backend = make_schur_backend(options);
      break;
    case BackendKind::diagonal_sum:
      // One block: the backend with the low-rank elimination of many cone rows; several: the
      // sum of the blocks' Gram matrices.
      backend =
          diagonal_sum_mismatch(scaled_problem) && !diagonal_sum_blocks_mismatch(scaled_problem)
              ? make_diagonal_sum_blocks_backend(options)
              : make_diagonal_sum_backend(options);
      break;
    case BackendKind::custom:
      if (!options.custom_backend)
        throw std::invalid_argument("options.custom_backend: must be set when backend is custom");
      backend = options.custom_backend(scaled_problem);
      break;
  }
  if (!backend) throw std::invalid_argument("options.custom_backend: returned no backend");
  return backend;
}

}  // namespace qshape::solver
