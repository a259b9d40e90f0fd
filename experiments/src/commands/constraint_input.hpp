#pragma once
// The frequency bounds a user types for `qshape qfilter`: `--constraint [KIND:]HZ:DB` (the text
// form of frequency_bound.hpp) and the `--constraints` CSV of `hz,db` or `kind,hz,db` lines. Every
// error is std::invalid_argument naming the option or FILE:LINE.
#include <istream>
#include <string>
#include <vector>

#include "qshape/filters/qdesign/qfilter_spec.hpp"

namespace qshape::cli {

// "HZ:DB" (|Q|), "q:HZ:DB" or "sensitivity:HZ:DB", e.g. "0:-50"; both numbers finite.
filters::FrequencyBound parse_constraint_option(const std::string& text);

// CSV `hz,db` (|Q|) or `kind,hz,db`: one bound per line; an optional header line `hz,db`; blank
// lines and lines starting with '#' are skipped. `source` (the file name) starts every message; for
// each bound read, "--constraints SOURCE:LINE" is appended to `sources` (where later checks point).
std::vector<filters::FrequencyBound> parse_constraints_csv(std::istream& in,
                                                           const std::string& source,
                                                           std::vector<std::string>& sources);
// The same from a file.
std::vector<filters::FrequencyBound> read_constraints_csv(const std::string& path,
                                                          std::vector<std::string>& sources);

}  // namespace qshape::cli
