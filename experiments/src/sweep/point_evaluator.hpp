#pragma once
// The experiment one sweep point runs. Implementations hold only immutable configuration, so
// one evaluator serves all worker threads at once (evaluate() is const and thread-safe); what a
// worker may reuse between its points lives in its WorkerState.
#include <memory>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "sweep/sweep_spec.hpp"

namespace qshape::experiments {

// Status of one point: "ok", or why it has no metrics ("infeasible", "invalid", "numerical_error",
// ...). A failed point is a row with its status and message; it never aborts the sweep by itself.
struct PointOutcome {
  std::string status = "ok";
  std::string message;
  nlohmann::json metrics = nlohmann::json::object();  // metric name -> number/bool/null
};

class PointEvaluator {
 public:
  virtual ~PointEvaluator() = default;
  virtual const ExperimentDescriptor& descriptor() const = 0;
  // Runs the base experiment with these parameters and records the requested metrics.
  // Bad parameter combinations come back as status "invalid" with the message.
  virtual PointOutcome evaluate(const nlohmann::json& parameters,
                                const std::vector<std::string>& metrics) const = 0;
  // State one worker thread keeps between its points, for evaluators that reuse work across
  // points (the Q-filter evaluator keeps the engine's set-up for points of one problem shape).
  // The runner makes one per worker; a point's outcome must not depend on it.
  class WorkerState {
   public:
    virtual ~WorkerState() = default;
  };
  virtual std::unique_ptr<WorkerState> make_worker_state() const { return nullptr; }
  // evaluate() with the calling worker's state (from make_worker_state(), possibly null).
  virtual PointOutcome evaluate_with(const nlohmann::json& parameters,
                                     const std::vector<std::string>& metrics,
                                     WorkerState* state) const {
    static_cast<void>(state);
    return evaluate(parameters, metrics);
  }
  // A hash of what the points read besides their parameters (the "run" base: its config files),
  // folded into the sweep's content hash so --resume and merge refuse a sweep whose inputs
  // changed. Empty when the parameters are everything.
  virtual std::string fingerprint() const { return {}; }
};

// The descriptor of a base experiment by name ("qfilter", "run"); std::invalid_argument when
// unknown. Fits SweepSpec's DescriptorLookup.
ExperimentDescriptor describe_experiment(std::string_view base);

// The evaluator for spec.base.
std::unique_ptr<PointEvaluator> make_point_evaluator(const SweepSpec& spec);

}  // namespace qshape::experiments
