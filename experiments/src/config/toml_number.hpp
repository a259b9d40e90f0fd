#pragma once
// A TOML number: integers and floats alike (a frequency may be written 1000 or 1000.0).
#include <optional>

#include <toml++/toml.h>

namespace qshape::experiments {

// The value of an integer or floating-point node; std::nullopt for any other node.
inline std::optional<double> toml_number(const toml::node& n) {
  if (n.is_floating_point()) return n.as_floating_point()->get();
  if (n.is_integer()) return static_cast<double>(n.as_integer()->get());
  return std::nullopt;
}

}  // namespace qshape::experiments
