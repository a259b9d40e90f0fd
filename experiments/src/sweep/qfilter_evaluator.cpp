#include "sweep/qfilter_evaluator.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "output/decibels.hpp"
#include "qshape/filters/qdesign/closed_form.hpp"
#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "qshape/filters/qdesign/qfilter_solver_cache.hpp"
#include "qshape/filters/systems/frequency_response.hpp"
#include "sweep/bound_parameter.hpp"

namespace qshape::experiments {
namespace {

using filters::FrequencyBound;
using filters::QFilterDesign;
using filters::QFilterSpec;
using filters::QPointBound;

double number(const nlohmann::json& p, const char* key) {
  const auto& v = p.at(key);
  if (!v.is_number())
    throw std::invalid_argument(std::string("parameter '") + key + "': not a number");
  return v.get<double>();
}

// A whole number that fits an int: the cast of anything larger (nk = 1e20) is undefined.
int whole(const nlohmann::json& p, const char* key) {
  const double v = number(p, key);
  if (v != std::floor(v))
    throw std::invalid_argument(std::string("parameter '") + key + "': not a whole number");
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    throw std::invalid_argument(std::string("parameter '") + key + "': " + std::to_string(v) +
                                " is out of range (at most " +
                                std::to_string(std::numeric_limits<int>::max()) + ")");
  return static_cast<int>(v);
}

std::vector<FrequencyBound> constraints_of(const nlohmann::json& p, double fs) {
  std::vector<FrequencyBound> out{QPointBound{0.0, number(p, "dc_db")},
                                  QPointBound{fs / 2, number(p, "nyquist_db")}};
  const auto extra = frequency_bounds_of("constraints", p.at("constraints"));
  out.insert(out.end(), extra.begin(), extra.end());
  return out;
}

// A worker's engine set-up, reused while its optimal points keep one problem shape.
struct QFilterWorkerState final : PointEvaluator::WorkerState {
  filters::QFilterSolverCache cache;
};

class QFilterEvaluator final : public PointEvaluator {
 public:
  QFilterEvaluator() : descriptor_(qfilter_experiment_descriptor()) {}
  const ExperimentDescriptor& descriptor() const override { return descriptor_; }

  std::unique_ptr<WorkerState> make_worker_state() const override {
    return std::make_unique<QFilterWorkerState>();
  }

  PointOutcome evaluate(const nlohmann::json& p,
                        const std::vector<std::string>& metrics) const override {
    return evaluate_with(p, metrics, nullptr);
  }

  PointOutcome evaluate_with(const nlohmann::json& p, const std::vector<std::string>& metrics,
                             WorkerState* state) const override {
    auto* worker = dynamic_cast<QFilterWorkerState*>(state);
    const double fs = number(p, "fs_hz");
    const double f0 = number(p, "f0_hz");
    const double alpha_given = number(p, "alpha");
    const double alpha =
        alpha_given > 0 ? alpha_given : 1.0 - std::numbers::pi * number(p, "bw_hz") / fs;
    const int m = whole(p, "m");
    const auto constraints = constraints_of(p, fs);
    const std::string method = p.at("method").get<std::string>();
    QFilterDesign design;
    if (method == "optimal") {
      QFilterSpec spec = QFilterSpec::paper_notch(fs, f0, alpha, m, whole(p, "nk"));
      spec.bounds = constraints;
      const std::string objective = p.at("objective").get<std::string>();
      if (objective == "sensitivity")
        spec.objective = filters::QFilterObjective::sensitivity_hinf;
      else if (objective != "k")
        throw std::invalid_argument("parameter 'objective': expected \"k\" or \"sensitivity\"");
      design = worker != nullptr ? filters::design_optimal_qfilter(spec, worker->cache)
                                 : filters::design_optimal_qfilter(spec);
    } else if (method == "chen-tomizuka") {
      design = filters::design_chen_tomizuka_bandpass(fs, f0, alpha, m, constraints);
    } else {
      throw std::invalid_argument("parameter 'method': expected \"optimal\" or \"chen-tomizuka\"");
    }
    PointOutcome outcome;
    const bool ok = design.status == filters::QFilterStatus::optimal ||
                    design.status == filters::QFilterStatus::closed_form;
    outcome.status = ok ? "ok" : std::string(filters::to_string(design.status));
    outcome.message = design.message;
    const bool has = filters::has_design(design.status);
    nlohmann::json all;
    all["iterations"] = design.iterations;
    all["solve_time_s"] = design.solve_time_s;
    if (has) {
      const auto& v = design.verification;
      all["gamma"] = design.gamma;
      all["hinf_k"] = v.hinf_k;
      all["hinf_sensitivity_factor"] = v.hinf_sensitivity_factor;
      double margin = -INFINITY;
      for (const auto& c : v.constraints) {
        if (c.hz == 0.0) all["q_db_dc"] = c.achieved_db;
        if (c.hz == fs / 2) all["q_db_nyquist"] = c.achieved_db;
        margin = std::max(margin, c.achieved_db - c.limit_db);
      }
      all["constraint_margin_db"] = margin;
      // Depth and peak of the sensitivity factor 1 - z^-m Q on a grid (Hz, DC excluded).
      const int n = whole(p, "grid_points");
      if (n < 2) throw std::invalid_argument("parameter 'grid_points': must be >= 2");
      const Eigen::VectorXd f = filters::linear_grid(fs / 2 / n, fs / 2, n);
      const auto q = filters::frequency_response_hz(design.q, f);
      const double ts = 1.0 / fs;
      int peak = 0;
      Eigen::VectorXd factor(n);
      for (int i = 0; i < n; ++i) {
        const std::complex<double> delay = std::polar(1.0, -2 * std::numbers::pi * f(i) * ts * m);
        factor(i) = std::abs(1.0 - delay * q(i));
        if (factor(i) > factor(peak)) peak = i;
      }
      const std::complex<double> d0 = std::polar(1.0, -2 * std::numbers::pi * f0 * ts * m);
      all["depth_db"] =
          decibels(std::abs(1.0 - d0 * design.q.evaluate(2 * std::numbers::pi * f0 * ts)));
      all["peak_db"] = decibels(factor(peak));
      all["peak_hz"] = f(peak);
      all["q_stable"] = design.q.is_stable();
      all["verification"] = std::string(filters::to_string(v.overall()));
    }
    for (const auto& name : metrics)
      outcome.metrics[name] = all.contains(name) ? all[name] : nlohmann::json();
    return outcome;
  }

 private:
  ExperimentDescriptor descriptor_;
};

}  // namespace

std::unique_ptr<PointEvaluator> make_qfilter_evaluator() {
  return std::make_unique<QFilterEvaluator>();
}

}  // namespace qshape::experiments
