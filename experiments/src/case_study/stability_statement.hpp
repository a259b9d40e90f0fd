#pragma once
// What is stable and what is not, in words, for the case-study summaries. The nominal-stability
// report judges two different things: the maps from the disturbance d and the noise n to the PES
// and the inputs (what Theorem 1 is about, and all that S and the simulation see), and every pole
// of the implemented loop, which also holds the modes of the copies of P̂_j that the observers run
// (y - P̂_j u_j). A copy of a model with poles at z = 1 makes the second unstable while the first
// is stable; the statement names both so that neither reads as a contradiction of the other.
#include <string>

#include "qshape/filters/dob/nominal_stability.hpp"

namespace qshape::experiments {

struct StabilityStatement {
  bool disturbance_maps_stable = false;  // every map from d and n (maps_from_disturbance_stable)
  bool implemented_loop_stable = false;  // every pole of the implemented loop inside the circle
  std::string disturbance_maps;          // "stable" or "not stable"
  std::string implemented_loop;          // "stable" or "not stable"
  std::string explanation;               // one sentence: which poles, and what excites them
};

// channel_names: what the summaries call channels 1 and 2 (e.g. "VCM", "MA").
StabilityStatement describe_stability(const filters::NominalStabilityReport& report,
                                      const std::string& channel1_name,
                                      const std::string& channel2_name);

}  // namespace qshape::experiments
