#pragma once
// 20 log10 |H|: the dB of a magnitude, as the summaries, sweep metrics and tables print them.
#include <cmath>

namespace qshape::experiments {

inline double decibels(double magnitude) {
  return 20.0 * std::log10(magnitude);
}

}  // namespace qshape::experiments
