#pragma once
// Sweep base "run": the full DDOB loop of a run config (`qshape run`) per point, through the case
// study's own steps without its figures: compute_case_study for the paper's plant; for the IEEJ
// benchmark (plant.model = "ieej_benchmark") one case per point (the `plant` parameter) against
// the DDOB designed once on ieej.nominal_case (design_ieej_nominal, shared by the points), as
// run_ieej_case_study evaluates each case. Parameters: run_parameters.hpp; metrics:
// run_metrics.hpp.
#include "sweep/point_evaluator.hpp"

namespace qshape::experiments {

ExperimentDescriptor run_experiment_descriptor();

// Loads every run config the sweep names and checks every parameter value and axis value (kind
// and range): std::invalid_argument as "FILE:LINE: key 'axes.q1_n_k': ...".
std::unique_ptr<PointEvaluator> make_run_evaluator(const SweepSpec& spec);

}  // namespace qshape::experiments
