#pragma once
// Sweep base "run": the full DDOB loop of a run config (`qshape run`) per point, through the case
// study's own steps (compute_case_study) without its figures. Parameters: run_parameters.hpp;
// metrics: run_metrics.hpp.
#include "sweep/point_evaluator.hpp"

namespace qshape::experiments {

ExperimentDescriptor run_experiment_descriptor();

// Loads every run config the sweep names and checks every parameter value and axis value (kind
// and range): std::invalid_argument as "FILE:LINE: key 'axes.q1_n_k': ...".
std::unique_ptr<PointEvaluator> make_run_evaluator(const SweepSpec& spec);

}  // namespace qshape::experiments
