#pragma once
// The sweep parameter `constraints` of both bases: extra frequency bounds as a list whose entries
// are [hz, db] pairs (|Q| bounds, "q:HZ:DB") or the text of filters::parse_frequency_bound
// ("sensitivity:3000:-6", "q-band:11000-13200:-50"), mixed freely. A bound table in the sweep
// file ({ on, hz | band_hz, db }) reaches here as that text: the sweep reader converts it with
// the shared table reader (config/bound_table.hpp).
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "qshape/filters/qdesign/frequency_bound.hpp"

namespace qshape::experiments {

// The bounds of the value; std::invalid_argument "parameter 'NAME': expected ..." quoting the
// parser's message for a bad entry. Frequencies against Nyquist are left to validate_bound.
std::vector<filters::FrequencyBound> frequency_bounds_of(std::string_view name,
                                                         const nlohmann::json& value);

// The value as the bounds' text (to_string), separated by spaces: "q:3000:-20 sensitivity:500:-6"
// (each re-parses with parse_frequency_bound). Empty for an empty list.
std::string frequency_bounds_text(const std::vector<filters::FrequencyBound>& bounds);

}  // namespace qshape::experiments
