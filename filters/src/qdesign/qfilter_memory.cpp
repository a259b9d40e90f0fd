#include "qshape/filters/qdesign/qfilter_memory.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "qshape/filters/qdesign/qfilter_reduced_problem.hpp"
#include "qshape/solver/memory_estimate.hpp"

namespace qshape::filters {
namespace {

constexpr double kDoubleBytes = 8.0;

// The reduced form on the structured backend, with or without band bounds.
bool uses_diagonal_sum_route(const QFilterSolveOptions& options) {
  return options.formulation == QFilterFormulation::reduced &&
         (options.solver.backend == solver::BackendKind::automatic ||
          options.solver.backend == solver::BackendKind::diagonal_sum);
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
  if (uses_diagonal_sum_route(options) && !has_bound_lmis(spec.bounds)) {
    const double direct_rows = std::min(p, n);  // the direct cone block's (3p)^2, p < 0.4 n
    return kDoubleBytes *
           ((hkm ? 76.0 : 64.0) * n * n + 36.0 * p * n + 9.0 * direct_rows * direct_rows);
  }
  if (uses_diagonal_sum_route(options)) {
    // Several blocks (diagonal_sum_blocks_backend.hpp): each band adds Y1 and Y2 of orders
    // L_b + 3 and L_b (L_b <= L + 2), and the dense Schur system holds every row: n for X,
    // 2 L_b + 5 per band, 3 per point bound (its factor, the system and one temporary).
    double squares = n * n;
    double rows = n + 3.0 * p;
    for (const FrequencyBound& bound : spec.bounds)
      if (has_bound_lmis({bound})) {
        const double band_length = fir_length + 2.0;
        squares += (band_length + 3.0) * (band_length + 3.0) + band_length * band_length;
        rows += 2.0 * band_length + 5.0;
      }
    return kDoubleBytes * ((hkm ? 76.0 : 64.0) * squares + 3.0 * rows * rows);
  }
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
  return solver::machine_memory_bytes();
}

void check_design_memory(const QFilterSpec& spec, const QFilterSolveOptions& options) {
  const double needed = estimated_design_bytes(spec, options);
  const double limit = design_memory_limit_bytes(options);
  if (limit <= 0.0 || needed <= limit) return;
  const char* route = uses_diagonal_sum_route(options) ? "the reduced form (diagonal-sum backend)"
                      : options.formulation == QFilterFormulation::p_form
                          ? "the P form"
                          : "the reduced form on a generic backend";
  throw std::invalid_argument(fmt::format(
      "QFilterSpec.fir_order: n_k = {} needs about {} for {}, more than the memory limit of {} "
      "(QFilterSolveOptions::memory_limit_bytes; 0 means this machine's memory)",
      spec.fir_order, solver::format_bytes(needed), route, solver::format_bytes(limit)));
}

}  // namespace qshape::filters
