#pragma once
// The contract every reader of user input is fuzzed against: it returns a value whose numbers
// are all finite, or throws std::invalid_argument whose message names the file and the line
// ("FILE:LINE: ...") or the option. Anything else is a bug: violation() prints it and traps, so
// that libFuzzer saves the input.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string_view>

namespace qshape::fuzz {

[[noreturn]] inline void violation(std::string_view what, std::string_view detail) {
  std::fprintf(stderr, "contract violation: %.*s: %.*s\n", static_cast<int>(what.size()),
               what.data(), static_cast<int>(detail.size()), detail.data());
  __builtin_trap();
}

// True when `message` starts with "SOURCE:LINE: " with LINE >= 1.
inline bool names_line(std::string_view message, std::string_view source) {
  if (message.substr(0, source.size()) != source) return false;
  std::size_t i = source.size();
  if (i >= message.size() || message[i] != ':') return false;
  ++i;
  const std::size_t digits = i;
  while (i < message.size() && std::isdigit(static_cast<unsigned char>(message[i]))) ++i;
  if (message.substr(digits, i - digits).find_first_not_of('0') == std::string_view::npos)
    return false;  // no digits, or line 0
  return message.substr(i, 2) == ": ";
}

inline void require_finite(double v, std::string_view what) {
  if (!std::isfinite(v)) violation("accepted a non-finite value", what);
}

}  // namespace qshape::fuzz
