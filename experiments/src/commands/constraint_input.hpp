#pragma once
// The |Q| bounds a user types for `qshape qfilter`: `--constraint HZ:DB` and the `--constraints`
// CSV of `hz,db` lines. Every error is std::invalid_argument naming the option or FILE:LINE.
#include <istream>
#include <string>
#include <vector>

#include "qshape/filters/qdesign/qfilter_spec.hpp"

namespace qshape::cli {

// "HZ:DB", e.g. "0:-50"; both numbers finite.
filters::MagnitudeConstraint parse_constraint_option(const std::string& text);

// CSV `hz,db`: one bound per line; an optional header line `hz,db`; blank lines and lines
// starting with '#' are skipped. `source` (the file name) starts every message; for each bound
// read, "--constraints SOURCE:LINE" is appended to `sources` (where later checks point).
std::vector<filters::MagnitudeConstraint> parse_constraints_csv(std::istream& in,
                                                                const std::string& source,
                                                                std::vector<std::string>& sources);
// The same from a file.
std::vector<filters::MagnitudeConstraint> read_constraints_csv(const std::string& path,
                                                               std::vector<std::string>& sources);

}  // namespace qshape::cli
