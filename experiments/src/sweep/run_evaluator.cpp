#include "sweep/run_evaluator.hpp"

#include <fstream>
#include <initializer_list>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "case_study/case_study.hpp"
#include "case_study/case_study_errors.hpp"
#include "case_study/ieej_computation.hpp"
#include "qshape/filters/plants/ieej_benchmark.hpp"
#include "sweep/run_ieej_design_cache.hpp"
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

// The point's config and, for the IEEJ benchmark, the case it evaluates (the `plant` parameter).
struct ResolvedPoint {
  CaseStudyConfig config;
  std::string ieej_case;
};

// The shared computations the points need, one key per point (run_plant_cache.hpp,
// run_ieej_design_cache.hpp).
struct PointKeys {
  std::vector<std::string> plants;        // paper plant points
  std::vector<std::string> ieej_designs;  // IEEJ benchmark points
};

// The IEEJ benchmark data a config reads (ieej.data_file, "" = the installed file): part of what
// the points depend on besides their parameters.
std::string ieej_data_text(const CaseStudyConfig& config) {
  const std::filesystem::path path = config.ieej.data_file.empty()
                                         ? filters::plants::ieej_benchmark_path()
                                         : std::filesystem::path(config.ieej.data_file);
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::invalid_argument(config.locate("ieej.data_file") + ": cannot read '" +
                                path.string() + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class RunEvaluator final : public PointEvaluator {
 public:
  explicit RunEvaluator(const SweepSpec& spec)
      : descriptor_(run_experiment_descriptor()),
        keys_(check_and_load(spec)),
        plants_(keys_.plants),
        ieej_designs_(keys_.ieej_designs) {}

  const ExperimentDescriptor& descriptor() const override { return descriptor_; }
  std::string fingerprint() const override { return fingerprint_; }

  PointOutcome evaluate(const nlohmann::json& p,
                        const std::vector<std::string>& metrics) const override {
    const ResolvedPoint point = resolve(p);  // bad parameters: std::invalid_argument
    const CaseStudyConfig& config = point.config;
    PointOutcome outcome;
    try {
      if (config.plant == PlantModel::ieej_benchmark) {
        evaluate_ieej(p, point, metrics, outcome);
        return outcome;
      }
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

  // One case of the IEEJ benchmark against the design on ieej.nominal_case (shared by the points
  // with the same parameters but the case): steps 5-6 of the case study for that case.
  void evaluate_ieej(const nlohmann::json& p, const ResolvedPoint& point,
                     const std::vector<std::string>& metrics, PointOutcome& outcome) const {
    const CaseStudyConfig& config = point.config;
    const auto nominal = ieej_designs_.design_for(ieej_design_key(p), config);
    const IeejModels& models = nominal->models;
    std::size_t k = 0;
    while (k < models.cases.size() && models.cases[k].info.name != point.ieej_case) ++k;
    if (k == models.cases.size())
      throw std::invalid_argument(
          fmt::format("{}parameter 'plant': no case '{}' in the benchmark "
                      "data {}",
                      plant_where(), point.ieej_case, models.data_file));
    const IeejCaseAnalysis analysis =
        analyze_ieej_case(config, models, models.cases[k], nominal->design, nominal->grid);
    const IeejCaseResult result = simulate_ieej_case(config, *nominal, k, analysis);
    const nlohmann::json all = run_metrics(*nominal, analysis, result.row);
    for (const auto& name : metrics) outcome.metrics[name] = all.value(name, nlohmann::json());
    if (!result.row.stable) {
      const IeejLoopPoles& poles = result.row.ddob_poles;
      outcome.status = "unstable";
      outcome.message = fmt::format(
          "the loop of case {} with the DDOBs designed on {} is unstable (verdict {}, spectral "
          "radius {:g} without the observer copies' poles at z = 1, {} poles on or outside the "
          "unit circle); its PES with DDOBs is not simulated",
          point.ieej_case, config.ieej.nominal_case, filters::to_string(poles.verdict),
          poles.spectral_radius_without_copies, poles.poles_on_or_outside);
      return;
    }
    q_status_of({&nominal->design.q1, &nominal->design.q2}, outcome);
  }

  // "FILE:LINE: " of the plant parameter in the sweep file, when known.
  std::string plant_where() const {
    const auto it = locations_.find("plant");
    return it == locations_.end() ? std::string()
                                  : fmt::format("{}:{}: ", it->second.source, it->second.line);
  }

  // almost_optimal when a Q design met only the solver's reduced tolerances.
  static void q_status_of(std::initializer_list<const std::optional<filters::QFilterDesign>*> qs,
                          PointOutcome& outcome) {
    int channel = 0;
    for (const auto* q : qs) {
      ++channel;
      if (*q && (*q)->status != filters::QFilterStatus::optimal) {
        outcome.status = std::string(filters::to_string((*q)->status));
        outcome.message +=
            (outcome.message.empty() ? "" : "; ") + fmt::format("q{}: ", channel) + (*q)->message;
      }
    }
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
    q_status_of({&c.q1, &c.q2}, outcome);
  }

  ResolvedPoint resolve(const nlohmann::json& p) const {
    const auto& name = p.at("config");
    check_run_parameter("config", name);
    const auto it = configs_.find(name.get<std::string>());
    if (it == configs_.end())
      throw std::invalid_argument("parameter 'config': '" + name.get<std::string>() +
                                  "' is not a config of this sweep");
    ResolvedPoint point{it->second, {}};
    // A plant case of the other plant model is rejected here, naming 'plant'.
    apply_run_parameters(p, locations_, point.config);
    const CaseStudyConfig& config = point.config;
    if (config.plant == PlantModel::ieej_benchmark) {
      // A point is one case of the benchmark (a row of `qshape run`'s table of the cases).
      const auto plant = p.find("plant");
      if (plant == p.end() || plant->is_null())
        throw std::invalid_argument(fmt::format(
            "parameter 'plant': the run config '{}' runs the IEEJ benchmark ({}), and a point "
            "evaluates one of its cases: set 'plant' (an axis or a parameter) to a case, e.g. "
            "\"{}\"",
            name.get<std::string>(), config.locate("plant.model"), config.ieej.nominal_case));
      point.ieej_case = plant->get<std::string>();
    }
    return point;
  }

  // Checks the sweep's values, loads its configs and returns the keys its points need.
  PointKeys check_and_load(const SweepSpec& spec) {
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
        if (base.config.plant == PlantModel::ieej_benchmark) texts += ieej_data_text(base.config);
        configs_.emplace(name, std::move(base.config));
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(sweep_key(spec, config_line, config_key) + ": " + e.what());
      }
    }
    // The configs' content is part of the sweep: --resume refuses a sweep whose configs changed.
    fingerprint_ = fnv1a_hex(texts);
    PointKeys keys;
    for (const auto& point : expand_points(spec)) {
      try {
        const CaseStudyConfig config = resolve(point.parameters).config;
        if (config.plant == PlantModel::ieej_benchmark)
          keys.ieej_designs.push_back(ieej_design_key(point.parameters));
        else
          keys.plants.push_back(plant_key(config));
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
  PointKeys keys_;                   // built from the above
  RunPlantCache plants_;             // from keys_
  RunIeejDesignCache ieej_designs_;  // from keys_
};

}  // namespace

std::unique_ptr<PointEvaluator> make_run_evaluator(const SweepSpec& spec) {
  return std::make_unique<RunEvaluator>(spec);
}

}  // namespace qshape::experiments
