#include "case_study/q_design_step.hpp"

#include <sstream>
#include <stdexcept>

#include "case_study/case_study_errors.hpp"

namespace qshape::experiments {

filters::QFilterSpec bandpass_q_spec(const CaseStudyConfig& config,
                                     const BandpassQRequest& request) {
  filters::QFilterSpec spec = filters::QFilterSpec::paper_notch_bandwidth(
      config.sample_rate_hz, request.center_hz, request.bandwidth_hz, request.delay,
      request.fir_order);
  spec.bounds = {filters::QPointBound{0.0, config.dc_db},
                 filters::QPointBound{0.5 * config.sample_rate_hz, config.nyquist_db}};
  spec.bounds.insert(spec.bounds.end(), config.extra_bounds.begin(), config.extra_bounds.end());
  spec.bounds.insert(spec.bounds.end(), request.extra.begin(), request.extra.end());
  spec.objective = filters::QFilterObjective::k_hinf;  // the paper's objective, min ||K||_inf
  return spec;
}

filters::QFilterDesign design_bandpass_q(const CaseStudyConfig& config,
                                         const BandpassQRequest& request) {
  const filters::QFilterSpec spec = bandpass_q_spec(config, request);
  // NT, not the library's automatic HKM: where the bounds are inactive the optimal taps are not
  // unique (the IEEJ case's Q1: gamma equal to 1e-9, taps 3e-3 apart between the directions),
  // and the loop analysis of the reproduction reports was made with the NT design.
  filters::QFilterSolveOptions options;
  options.direction = filters::QFilterDirection::nesterov_todd;
  filters::QFilterDesign design = filters::design_optimal_qfilter(spec, options);
  if (filters::has_design(design.status)) return design;

  std::ostringstream what;
  what << request.key << " (centre " << request.center_hz << " Hz, bandwidth "
       << request.bandwidth_hz << " Hz, m = " << request.delay << ", n_k = " << request.fir_order
       << ")";
  if (design.status == filters::QFilterStatus::infeasible ||
      design.status == filters::QFilterStatus::almost_infeasible) {
    const filters::FirOrderSearch search = filters::find_smallest_feasible_fir_order(spec, 512);
    std::ostringstream msg;
    msg << config.locate(request.key + ".n_k") << ": the Q specification " << what.str()
        << " is infeasible: " << design.message << ". ";
    if (search.fir_order >= 0) {
      msg << "Set " << request.key << ".n_k to at least " << search.fir_order;
    } else {
      msg << "No n_k up to 512 meets the bounds";
    }
    msg << ", or relax constraints.dc_db / constraints.nyquist_db / constraints.extra.";
    throw CaseStudyInfeasibleError(msg.str());
  }
  throw CaseStudyNumericalError("the optimal Q design " + what.str() + " stopped with status " +
                                std::string(filters::to_string(design.status)) + ": " +
                                design.message);
}

}  // namespace qshape::experiments
