#include "qshape/solver/settings.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace qshape::solver {
namespace {

void require(bool ok, const std::string& field, const char* rule) {
  if (!ok) throw std::invalid_argument(field + ": " + rule);
}

bool positive(double v) {
  return std::isfinite(v) && v > 0.0;
}
bool nonnegative(double v) {
  return std::isfinite(v) && v >= 0.0;
}

}  // namespace

std::string_view to_string(PsdDirection direction) {
  switch (direction) {
    case PsdDirection::nesterov_todd:
      return "nt";
    case PsdDirection::hkm:
      return "hkm";
    case PsdDirection::hkm_dual:
      return "hkm-dual";
    case PsdDirection::automatic:
      return "auto";
  }
  return "unknown";
}

void Tolerances::validate(const char* prefix) const {
  const std::string p(prefix);
  require(positive(gap_abs), p + ".gap_abs", "must be finite and positive");
  require(positive(gap_rel), p + ".gap_rel", "must be finite and positive");
  require(positive(feasibility), p + ".feasibility", "must be finite and positive");
  require(positive(infeasibility), p + ".infeasibility", "must be finite and positive");
}

void Options::validate() const {
  require(max_iterations >= 0, "options.max_iterations", "must be >= 0");
  tolerances.validate("options.tolerances");
  reduced_tolerances.validate("options.reduced_tolerances");
  require(equilibration_iterations >= 0, "options.equilibration_iterations", "must be >= 0");
  require(positive(equilibration_min_scale) && equilibration_min_scale <= 1.0,
          "options.equilibration_min_scale", "must be in (0, 1]");
  require(std::isfinite(equilibration_max_scale) && equilibration_max_scale >= 1.0,
          "options.equilibration_max_scale", "must be finite and >= 1");
  require(nonnegative(static_regularization), "options.static_regularization",
          "must be finite and >= 0");
  require(nonnegative(static_regularization_proportional),
          "options.static_regularization_proportional", "must be finite and >= 0");
  require(positive(dynamic_threshold), "options.dynamic_threshold", "must be finite and positive");
  require(std::isfinite(dynamic_growth) && dynamic_growth > 1.0, "options.dynamic_growth",
          "must be finite and > 1");
  require(dynamic_max_retries >= 0, "options.dynamic_max_retries", "must be >= 0");
  require(refinement_max_steps >= 0, "options.refinement_max_steps", "must be >= 0");
  require(positive(refinement_rel_tol), "options.refinement_rel_tol",
          "must be finite and positive");
  require(std::isfinite(refinement_stop_ratio) && refinement_stop_ratio >= 1.0,
          "options.refinement_stop_ratio", "must be finite and >= 1");
  require(std::isfinite(max_step_fraction) && max_step_fraction > 0.0 && max_step_fraction < 1.0,
          "options.max_step_fraction", "must be in (0, 1)");
  require(verbosity >= 0 && verbosity <= 1, "options.verbosity", "must be 0 or 1");
  require(!std::isnan(log_delay_s) && log_delay_s >= 0.0, "options.log_delay_s",
          "must be >= 0 (infinity: never)");
  require(!std::isnan(time_limit_s) && time_limit_s > 0.0, "options.time_limit_s",
          "must be positive (infinity for no limit)");
  require(psd_direction != PsdDirection::hkm ||
              (backend != BackendKind::dense && backend != BackendKind::schur),
          "options.psd_direction",
          "hkm needs a backend that applies H (sparse_ldl, diagonal_sum, custom or automatic), "
          "not dense or schur");
  require(psd_direction != PsdDirection::hkm_dual ||
              (backend == BackendKind::automatic || backend == BackendKind::schur ||
               backend == BackendKind::custom),
          "options.psd_direction",
          "hkm-dual needs a backend that solves with H^{-1} alone (schur, custom or automatic)");
  require(backend != BackendKind::custom || static_cast<bool>(custom_backend),
          "options.custom_backend", "must be set when options.backend is custom");
}

}  // namespace qshape::solver
