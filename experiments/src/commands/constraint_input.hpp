#pragma once
// The frequency bounds a user types for `qshape qfilter`: `--constraint KIND:...` (the text form
// of frequency_bound.hpp), `--band ON:F1-F2:DB` and the `--constraints` CSV of `hz,db` or
// `kind,hz,db` lines. Every error is std::invalid_argument naming the option or FILE:LINE.
#include <istream>
#include <string>
#include <vector>

#include "qshape/filters/qdesign/qfilter_spec.hpp"

namespace qshape::cli {

// Any text of filters::parse_frequency_bound: "HZ:DB" (|Q|), "q:HZ:DB", "sensitivity:HZ:DB",
// "q-band:F1-F2:DB", "sensitivity-band:F1-F2:DB", e.g. "0:-50"; every number finite.
filters::FrequencyBound parse_constraint_option(const std::string& text);

// "ON:F1-F2:DB" with ON q (|Q|) or sensitivity (|1 - z^-m Q|), the band kinds: "q:11000-13200:-50"
// is "q-band:11000-13200:-50".
filters::FrequencyBound parse_band_option(const std::string& text);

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
