#pragma once
// Step 2a: the optimal band-pass Q filters of the case study (paper Sec. 4-5) from the config.
#include <string>

#include "config/case_study_config.hpp"
#include "qshape/filters/qdesign/qfilter_design.hpp"

namespace qshape::experiments {

struct BandpassQRequest {
  std::string key;  // config table of the channel, "q1" or "q2" (for messages)
  double center_hz = 0.0;
  double bandwidth_hz = 0.0;
  int delay = 0;      // m_i
  int fir_order = 0;  // n_k
  // Bounds for this Q only (the |Q| bound at the other centre), after constraints.extra.
  std::vector<filters::FrequencyBound> extra{};
};

// The QFilterSpec of the paper: F_nf the notch of (13) at center_hz with alpha = 1 - pi bw / fs,
// the |Q| bounds at DC and Nyquist from [constraints], then constraints.extra (any kind), then
// request.extra.
filters::QFilterSpec bandpass_q_spec(const CaseStudyConfig& config,
                                     const BandpassQRequest& request);

// Solves the optimal design. An infeasible specification throws CaseStudyInfeasibleError (a
// std::invalid_argument) naming `<key>.n_k` (with its file line) and the smallest feasible n_k; a
// solver failure throws CaseStudyNumericalError.
filters::QFilterDesign design_bandpass_q(const CaseStudyConfig& config,
                                         const BandpassQRequest& request);

}  // namespace qshape::experiments
