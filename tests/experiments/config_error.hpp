#pragma once
// Test support: the message with which a case-study config text is refused.
#include <stdexcept>
#include <string>

#include "config/case_study_config.hpp"

namespace qshape::testing {

// The std::invalid_argument message of parse_case_study_config(text, "bad.toml"), or "no error".
inline std::string config_error(const std::string& text) {
  try {
    (void)experiments::parse_case_study_config(text, "bad.toml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace qshape::testing
