#pragma once
// A result as a JSON number. NaN and infinities (the objectives of an infeasible problem, a
// quantity that was not computed) are not JSON numbers, so they are written as null.
#include <cmath>

#include <nlohmann/json.hpp>

namespace qshape::experiments {

inline nlohmann::json json_number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

}  // namespace qshape::experiments
