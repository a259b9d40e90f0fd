#pragma once
// Argument checks shared by the filters library's sources (internal). Errors are
// std::invalid_argument; the callers put the field's name in the message.
#include <cmath>
#include <stdexcept>
#include <string>

namespace qshape::filters::detail {

// Throws std::invalid_argument(message) unless `ok`.
inline void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

// A sample time must be finite and > 0 (seconds); the message names the argument "sample_time".
inline void require_positive_sample_time(double ts) {
  if (!std::isfinite(ts) || ts <= 0.0)
    throw std::invalid_argument("sample_time: must be finite and > 0 seconds, got " +
                                std::to_string(ts));
}

}  // namespace qshape::filters::detail
