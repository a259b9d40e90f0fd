#include "sweep/run_evaluator.hpp"

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "case_study/case_study.hpp"
#include "case_study/case_study_errors.hpp"
#include "sweep/run_metrics.hpp"
#include "sweep/run_parameters.hpp"
#include "sweep/run_plant_cache.hpp"
#include "sweep/sweep_points.hpp"

namespace qshape::experiments {
namespace {

// "FILE:LINE: key 'KEY'" (the line when known) for messages about the sweep file.
std::string sweep_key(const SweepSpec& spec, int line, const std::string& key) {
  return line > 0 ? fmt::format("{}:{}: key '{}'", spec.source, line, key)
                  : fmt::format("{}: key '{}'", spec.source, key);
}

// A run config named by a sweep: its text (for the fingerprint) and the parsed config.
struct BaseConfig {
  std::string text;
  CaseStudyConfig config;
};

BaseConfig load_base_config(const SweepSpec& spec, const std::string& name) {
  if (name == kBuiltinPaperConfig)
    return {std::string(builtin_paper_toml()), default_case_study_config()};
  std::filesystem::path path(name);
  if (path.is_relative() && !spec.directory.empty()) path = spec.directory / path;
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::invalid_argument("cannot read the run config '" + path.string() +
                                "' (a path relative to the sweep file, or \"builtin:paper\")");
  std::ostringstream text;
  text << in.rdbuf();
  return {text.str(), parse_case_study_config(text.str(), path.string())};
}

class RunEvaluator final : public PointEvaluator {
 public:
  explicit RunEvaluator(const SweepSpec& spec)
      : descriptor_(run_experiment_descriptor()), plants_(check_and_load(spec)) {}

  const ExperimentDescriptor& descriptor() const override { return descriptor_; }
  std::string fingerprint() const override { return fingerprint_; }

  PointOutcome evaluate(const nlohmann::json& p,
                        const std::vector<std::string>& metrics) const override {
    const CaseStudyConfig config = resolve(p);  // bad parameters: std::invalid_argument
    PointOutcome outcome;
    try {
      const auto plants = plants_.plants_for(config);
      const CaseStudyComputeOptions options{Figure6Designs::skip, UnstableLoopHandling::report};
      const CaseStudyComputation computed = compute_case_study(config, *plants, options);
      const nlohmann::json all = run_metrics(config, computed);
      for (const auto& name : metrics) outcome.metrics[name] = all.value(name, nlohmann::json());
      status_of(computed, outcome);
    } catch (const CaseStudyInfeasibleError& e) {
      fail(outcome, metrics, "infeasible", e.what());
    } catch (const CaseStudyNumericalError& e) {
      fail(outcome, metrics, "numerical_error", e.what());
    }
    return outcome;
  }

 private:
  static void fail(PointOutcome& outcome, const std::vector<std::string>& metrics,
                   const char* status, const std::string& message) {
    outcome.status = status;
    outcome.message = message;
    outcome.metrics = nlohmann::json::object();
    for (const auto& name : metrics) outcome.metrics[name] = nullptr;
  }

  // ok; unstable (the loop with DDOBs, PES not simulated); almost_optimal (a Q design met only
  // the solver's reduced tolerances: metrics recorded, flagged as for the qfilter base).
  static void status_of(const CaseStudyComputation& c, PointOutcome& outcome) {
    const CaseStudySummary& s = c.summary;
    if (c.completion == CaseStudyCompletion::stopped_unstable) {
      outcome.status = "unstable";
      outcome.message =
          fmt::format("the loop with DDOBs is unstable (verdict {}, spectral radius {:g})",
                      filters::to_string(s.stability_verdict), s.closed_loop_spectral_radius);
      for (const auto& m : s.stability_messages) outcome.message += "; " + m;
      return;
    }
    for (const auto* q : {&c.q1, &c.q2}) {
      if (*q && (*q)->status != filters::QFilterStatus::optimal) {
        outcome.status = std::string(filters::to_string((*q)->status));
        outcome.message += (outcome.message.empty() ? "" : "; ") +
                           std::string(q == &c.q1 ? "q1: " : "q2: ") + (*q)->message;
      }
    }
  }

  CaseStudyConfig resolve(const nlohmann::json& p) const {
    const auto& name = p.at("config");
    check_run_parameter("config", name);
    const auto it = configs_.find(name.get<std::string>());
    if (it == configs_.end())
      throw std::invalid_argument("parameter 'config': '" + name.get<std::string>() +
                                  "' is not a config of this sweep");
    CaseStudyConfig config = it->second;
    apply_run_parameters(p, locations_, config);
    // compute_case_study runs the paper's plant; the IEEJ benchmark has its own pipeline
    // (ieej_case_study.hpp), not yet a sweep base.
    if (config.plant != PlantModel::paper)
      throw std::invalid_argument(config.locate("plant.model") +
                                  ": the sweep base 'run' runs the paper plant (\"paper\") only");
    return config;
  }

  // Checks the sweep's values, loads its configs and returns the plant keys its points need.
  std::vector<std::string> check_and_load(const SweepSpec& spec) {
    std::set<std::string> config_names;
    const auto check = [&](const std::string& name, const nlohmann::json& value, int line,
                           const std::string& key) {
      try {
        check_run_parameter(name, value);
        if (name == "config") config_names.insert(value.get<std::string>());
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(sweep_key(spec, line, key) + ": " + e.what());
      }
    };
    std::set<std::string> swept;
    for (const auto& axis : spec.axes) {
      swept.insert(axis.name);
      for (const auto& v : axis.values) check(axis.name, v, axis.line, "axes." + axis.name);
      locations_[axis.name] = {spec.source, axis.line};
    }
    for (const auto& [name, value] : spec.parameters.items()) {
      if (swept.contains(name)) continue;  // the axis overrides it
      const auto line = spec.parameter_lines.find(name);
      const int at = line == spec.parameter_lines.end() ? 0 : line->second;
      check(name, value, at, "parameters." + name);
      if (at > 0) locations_[name] = {spec.source, at};
    }
    const bool swept_config = swept.contains("config");
    const std::string config_key = swept_config ? "axes.config" : "parameters.config";
    const int config_line = swept_config ? locations_.at("config").line
                            : spec.parameter_lines.contains("config")
                                ? spec.parameter_lines.at("config")
                                : 0;
    std::string texts;
    for (const auto& name : config_names) {
      try {
        BaseConfig base = load_base_config(spec, name);
        texts += name + "\n" + base.text + "\n";
        configs_.emplace(name, std::move(base.config));
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(sweep_key(spec, config_line, config_key) + ": " + e.what());
      }
    }
    // The configs' content is part of the sweep: --resume refuses a sweep whose configs changed.
    fingerprint_ = fnv1a_hex(texts);
    std::vector<std::string> keys;
    for (const auto& point : expand_points(spec)) {
      try {
        keys.push_back(plant_key(resolve(point.parameters)));
      } catch (const std::invalid_argument&) {
        // An invalid point becomes a row with its message when it is evaluated.
      }
    }
    return keys;
  }

  ExperimentDescriptor descriptor_;
  std::map<std::string, CaseStudyConfig> configs_;  // by the name the sweep gives
  std::map<std::string, KeyLocation> locations_;    // parameter -> its line in the sweep file
  std::string fingerprint_;
  RunPlantCache plants_;  // last: built from the above
};

}  // namespace

ExperimentDescriptor run_experiment_descriptor() {
  return {"run", run_default_parameters(), run_metric_names(), run_default_metric_names()};
}

std::unique_ptr<PointEvaluator> make_run_evaluator(const SweepSpec& spec) {
  return std::make_unique<RunEvaluator>(spec);
}

}  // namespace qshape::experiments
