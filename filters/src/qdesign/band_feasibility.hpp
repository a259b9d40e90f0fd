#pragma once
// A band bound that no taps can meet, found before any solve (internal).
//
// Where the notch's numerator B_nf has a zero on the unit circle (the notch centre f0 of the
// paper's notch), F_nf = 0, so |Q| = |1 - F_nf K| = 1 (0 dB) there for every K: a |Q| band below
// 0 dB that contains such a frequency is infeasible at every nk. That frequency is the
// certificate; the engine is not asked to find one.
#include <optional>
#include <string>

#include "qshape/filters/qdesign/qfilter_spec.hpp"

namespace qshape::filters::detail {

// Why spec.bounds cannot be met ("bounds[1] (|Q| <= -20 dB on 800-1200 Hz) contains 1000 Hz,
// where ..."), or std::nullopt when this test finds nothing.
std::optional<std::string> impossible_band(const QFilterSpec& spec);

}  // namespace qshape::filters::detail
