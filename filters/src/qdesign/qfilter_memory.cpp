#include "qshape/filters/qdesign/qfilter_memory.hpp"

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "qshape/filters/qdesign/qfilter_reduced_problem.hpp"

namespace qshape::filters {
namespace {

constexpr double kDoubleBytes = 8.0;

// Band bounds take the reduced form off the diagonal-sum backend (qfilter_reduced_problem.hpp).
bool uses_diagonal_sum_route(const QFilterSpec& spec, const QFilterSolveOptions& options) {
  return options.formulation == QFilterFormulation::reduced && !has_bound_lmis(spec.bounds) &&
         (options.solver.backend == solver::BackendKind::automatic ||
          options.solver.backend == solver::BackendKind::diagonal_sum);
}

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

// The smaller of the two, whichever is known; 0 when neither is (no check).
double machine_memory_bytes() {
  const double physical = physical_memory_bytes();
  const double cgroup = cgroup_memory_limit_bytes();
  if (physical > 0.0 && cgroup > 0.0) return std::min(physical, cgroup);
  return std::max(physical, cgroup);
}

std::string human_bytes(double bytes) {
  if (bytes >= 1099511627776.0) return fmt::format("{:.1f} TiB", bytes / 1099511627776.0);
  if (bytes >= 1073741824.0) return fmt::format("{:.1f} GiB", bytes / 1073741824.0);
  return fmt::format("{:.0f} MiB", bytes / 1048576.0);
}

}  // namespace

double estimated_design_bytes(const QFilterSpec& spec, const QFilterSolveOptions& options) {
  const double fir_length = reduced_fir_factors(spec).fir_length;  // validates spec
  const double n = fir_length + 1.0;  // order of the reduced form's PSD block
  const double p = static_cast<double>(spec.bounds.size());
  // The HKM direction keeps more n x n matrices per iteration than NT (S, Z^{-1} and the
  // factor of Z, Lz' S Lz) and a second FFT spectrum for the cross-correlation: about 70 n^2
  // doubles measured against NT's 64 at n_k 128 and 256.
  const bool hkm = engine_options(options).psd_direction == solver::PsdDirection::hkm;
  if (uses_diagonal_sum_route(spec, options))
    return kDoubleBytes * ((hkm ? 76.0 : 64.0) * n * n + 12.0 * p * n + 9.0 * p * p);
  double variables = options.formulation == QFilterFormulation::p_form
                         ? fir_length * (fir_length - 1.0) / 2.0 + fir_length + 1.0
                         : n * (n + 1.0) / 2.0;
  // A band bound's Gram variables: (L_b + 1)(L_b + 2) / 2 + L_b (L_b + 1) / 2 with L_b, the
  // degree of its FIR E, at most L + 2.
  for (const FrequencyBound& bound : spec.bounds)
    if (has_bound_lmis({bound})) variables += (fir_length + 3.0) * (fir_length + 3.0);
  return kDoubleBytes * (5.0 * variables * variables + 64.0 * n * n);
}

double design_memory_limit_bytes(const QFilterSolveOptions& options) {
  if (options.memory_limit_bytes > 0) return static_cast<double>(options.memory_limit_bytes);
  static const double machine = machine_memory_bytes();  // read once per process
  return machine;
}

void check_design_memory(const QFilterSpec& spec, const QFilterSolveOptions& options) {
  const double needed = estimated_design_bytes(spec, options);
  const double limit = design_memory_limit_bytes(options);
  if (limit <= 0.0 || needed <= limit) return;
  const char* route =
      uses_diagonal_sum_route(spec, options) ? "the reduced form (diagonal-sum backend)"
      : options.formulation == QFilterFormulation::p_form ? "the P form"
                                                          : "the reduced form on a generic backend";
  throw std::invalid_argument(fmt::format(
      "QFilterSpec.fir_order: n_k = {} needs about {} for {}, more than the memory limit of {} "
      "(QFilterSolveOptions::memory_limit_bytes; 0 means this machine's memory)",
      spec.fir_order, human_bytes(needed), route, human_bytes(limit)));
}

}  // namespace qshape::filters
