#include "qshape/solver/memory_estimate.hpp"

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

namespace qshape::solver {
namespace {

constexpr double kDouble = 8.0;
constexpr double kIndex = 4.0;

double physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page_size = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page_size <= 0) return 0.0;
  return static_cast<double>(pages) * static_cast<double>(page_size);
}

// cgroup v2's limit of this process's group ("max" or absent: none, 0 returned).
double cgroup_memory_limit_bytes() {
  std::ifstream in("/sys/fs/cgroup/memory.max");
  std::string text;
  if (!(in >> text) || text == "max") return 0.0;
  try {
    return std::stod(text);
  } catch (const std::exception&) {
    return 0.0;
  }
}

const char* backend_label(BackendKind kind) {
  switch (kind) {
    case BackendKind::dense:
      return "dense";
    case BackendKind::schur:
      return "schur";
    case BackendKind::diagonal_sum:
      return "diagonal_sum";
    case BackendKind::custom:
      return "custom";
    case BackendKind::automatic:
    case BackendKind::sparse_ldl:
      break;
  }
  return "sparse_ldl";
}

struct ConeSizes {
  double psd_order_squares = 0.0;    // sum of d^2 over PSD blocks
  double dense_block_entries = 0.0;  // sum of s^2 over PSD and second-order blocks
};

ConeSizes cone_sizes(const ConicProblem& problem) {
  ConeSizes sizes;
  for (const ConeSpec& cone : problem.cones) {
    if (cone.kind == ConeKind::nonnegative) continue;
    const double s = static_cast<double>(cone.size());
    sizes.dense_block_entries += s * s;
    if (cone.kind == ConeKind::psd)
      sizes.psd_order_squares += static_cast<double>(cone.dim) * static_cast<double>(cone.dim);
  }
  return sizes;
}

}  // namespace

MemoryEstimate estimate_solve_memory(const ConicProblem& problem, BackendKind kind) {
  const double n = static_cast<double>(problem.num_variables());
  const double p = static_cast<double>(problem.num_equalities());
  const double m = static_cast<double>(problem.num_cone_rows());
  const double nonzeros = static_cast<double>(problem.A.nonZeros() + problem.G.nonZeros());
  const ConeSizes sizes = cone_sizes(problem);
  MemoryEstimate estimate;
  estimate.engine_bytes = 2.0 * (kDouble + kIndex) * nonzeros + 40.0 * kDouble * (n + p + m) +
                          12.0 * kDouble * sizes.psd_order_squares;
  switch (kind) {
    case BackendKind::dense: {
      const double order = n + p + m;
      estimate.backend_bytes = kDouble * (4.0 * order * order + m * n);
      break;
    }
    case BackendKind::schur:
      estimate.backend_bytes =
          kDouble * (3.0 * n * n + 2.0 * p * n + 2.0 * p * p + 12.0 * sizes.psd_order_squares);
      break;
    case BackendKind::diagonal_sum:
      // The blocks' products and Gram matrices, and the dense Schur system of the equality rows
      // (with several blocks all of them; the matrix and its factor).
      estimate.backend_bytes = kDouble * (24.0 * sizes.psd_order_squares + 2.0 * p * p);
      break;
    case BackendKind::custom:
      break;
    case BackendKind::automatic:
    case BackendKind::sparse_ldl: {
      // Full symmetric pattern: the diagonal, A and G twice, and the dense cone blocks.
      const double entries = (n + p + m) + 2.0 * nonzeros + sizes.dense_block_entries;
      estimate.backend_bytes = 38.0 * entries;
      break;
    }
  }
  return estimate;
}

double machine_memory_bytes() {
  static const double bytes = [] {
    const double physical = physical_memory_bytes();
    const double cgroup = cgroup_memory_limit_bytes();
    if (physical > 0.0 && cgroup > 0.0) return std::min(physical, cgroup);
    return std::max(physical, cgroup);
  }();
  return bytes;
}

double memory_limit_bytes(const Options& options) {
  if (options.memory_limit_bytes > 0) return static_cast<double>(options.memory_limit_bytes);
  return machine_memory_bytes();
}

std::string format_bytes(double bytes) {
  if (bytes >= 1099511627776.0) return fmt::format("{:.1f} TiB", bytes / 1099511627776.0);
  if (bytes >= 1073741824.0) return fmt::format("{:.1f} GiB", bytes / 1073741824.0);
  return fmt::format("{:.0f} MiB", bytes / 1048576.0);
}

void check_solve_memory(const ConicProblem& problem, BackendKind kind, const Options& options) {
  const double limit = memory_limit_bytes(options);
  if (limit <= 0.0) return;
  const MemoryEstimate estimate = estimate_solve_memory(problem, kind);
  if (estimate.total_bytes() <= limit) return;
  // The Schur route keeps only M of order n: say so when it would fit (PSD blocks under NT).
  std::string hint;
  if (kind != BackendKind::schur && kind != BackendKind::custom) {
    const double schur = estimate_solve_memory(problem, BackendKind::schur).total_bytes();
    if (schur <= limit)
      hint = fmt::format("; the schur backend (Nesterov-Todd direction) needs about {}",
                         format_bytes(schur));
  }
  throw std::invalid_argument(fmt::format(
      "problem: {} variables, {} equalities and {} cone rows need about {} on the {} backend "
      "({} of it the backend's), more than the memory limit of {} (options.memory_limit_bytes; "
      "0 means this machine's memory){}",
      problem.num_variables(), problem.num_equalities(), problem.num_cone_rows(),
      format_bytes(estimate.total_bytes()), backend_label(kind),
      format_bytes(estimate.backend_bytes), format_bytes(limit), hint));
}

}  // namespace qshape::solver
