#include "qshape/solver/kkt_backend.hpp"

#include <algorithm>
#include <stdexcept>

#include "qshape/solver/builder.hpp"
#include "qshape/solver/diagonal_sum_structure.hpp"

namespace qshape::solver {

KktBackend::~KktBackend() = default;

BackendKind select_backend(const ConicProblem& problem,
                           const StructureDescription* known_structure) {
  // The builder checked the description on the unscaled problem; the equilibration keeps it
  // (diagonal_sum_structure.hpp allows any positive scaling of the PSD rows).
  if (known_structure != nullptr && known_structure->kind() == kDiagonalSumKind)
    return BackendKind::diagonal_sum;
  if (!diagonal_sum_mismatch(problem)) return BackendKind::diagonal_sum;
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
  const bool sdpa_form = p <= n && n <= 2000 && largest_psd >= 10 && 2 * psd_rows >= m;
  if (sdpa_form) return BackendKind::schur;
  const double dim = static_cast<double>(n + p + m);
  const double nonzeros = 2.0 * (problem.A.nonZeros() + problem.G.nonZeros()) + dim;
  if (dim <= 300 || nonzeros > 0.2 * dim * dim) return BackendKind::dense;
  return BackendKind::sparse_ldl;
}

BackendKind select_backend(const ConicProblem& problem, const StructureDescription* known_structure,
                           PsdDirection direction) {
  const BackendKind kind = select_backend(problem, known_structure);
  if (direction == PsdDirection::hkm && (kind == BackendKind::dense || kind == BackendKind::schur))
    return BackendKind::sparse_ldl;
  return kind;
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
      backend = make_diagonal_sum_backend(options);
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
