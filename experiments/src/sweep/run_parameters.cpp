#include "sweep/run_parameters.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "sweep/bound_parameter.hpp"

namespace qshape::experiments {
namespace {

enum class ValueKind { number, integer, boolean, text, bounds };

struct RunParameter {
  const char* name;
  const char* config_key;  // the run-config key it overrides (for locations); "" for none
  ValueKind kind;
  double min = -std::numeric_limits<double>::infinity();  // inclusive, unless min_exclusive
  double max = std::numeric_limits<double>::infinity();   // inclusive
  bool min_exclusive = false;
  void (*set)(CaseStudyConfig&, const nlohmann::json&) = nullptr;
};

[[noreturn]] void bad(std::string_view name, const std::string& what) {
  throw std::invalid_argument(fmt::format("parameter '{}': {}", name, what));
}

// A whole number, given as a TOML integer or a whole float below 2^53.
std::int64_t whole_number(std::string_view name, const nlohmann::json& v) {
  if (v.is_number_unsigned()) {
    if (v.get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX))
      bad(name, "expected a whole number below 2^63");
    return static_cast<std::int64_t>(v.get<std::uint64_t>());
  }
  if (v.is_number_integer()) return v.get<std::int64_t>();
  if (v.is_number_float()) {
    const double d = v.get<double>();
    if (d == std::floor(d) && std::abs(d) < 9007199254740992.0) return static_cast<std::int64_t>(d);
  }
  bad(name, "expected a whole number");
}

// The plant cases the `plant` parameter names: "paper", the paper's reconstructed dual-stage
// plant, and the nine cases of the IEEJ benchmark (filters/data/ieej_hdd_benchmark.json, as
// experiments/configs/ieej-benchmark.toml lists them; ieej-cases.toml sweeps them).
constexpr std::string_view kPaperCase = "paper";
constexpr std::string_view kIeejCases[] = {"LT",   "RT",   "HT",   "LT+5", "RT+5",
                                           "HT+5", "LT-5", "RT-5", "HT-5"};

std::string ieej_case_list() {
  std::string out;
  for (const auto c : kIeejCases) out += fmt::format("{}\"{}\"", out.empty() ? "" : ", ", c);
  return out;
}

// The plant model a case belongs to; an unknown name is an error naming the parameter.
PlantModel plant_model_of_case(std::string_view name) {
  if (name == kPaperCase) return PlantModel::paper;
  for (const auto c : kIeejCases)
    if (c == name) return PlantModel::ieej_benchmark;
  bad("plant", fmt::format("unknown plant case '{}' (known: \"paper\", the IEEJ benchmark's {})",
                           name, ieej_case_list()));
}

// A plant case selects a case of the config's plant model, it does not change the model: "paper"
// needs plant.model = "paper", an IEEJ case plant.model = "ieej_benchmark" and, when the config
// lists ieej.cases, one of them. The case itself is read by the evaluator (run_evaluator.cpp).
void check_plant_case(const CaseStudyConfig& c, std::string_view name) {
  const PlantModel model = plant_model_of_case(name);
  if (model == PlantModel::paper && c.plant != PlantModel::paper)
    bad("plant", fmt::format("\"paper\" is the paper's plant, but the run config runs the IEEJ "
                             "benchmark ({} = \"ieej_benchmark\"); use one of its cases: {}",
                             c.locate("plant.model"), ieej_case_list()));
  if (model == PlantModel::ieej_benchmark && c.plant != PlantModel::ieej_benchmark)
    bad("plant", fmt::format("'{}' is a case of the IEEJ benchmark, but the run config runs the "
                             "paper's plant ({} = \"paper\"); use \"paper\" or a config with "
                             "plant.model = \"ieej_benchmark\" (experiments/configs/"
                             "ieej-benchmark.toml)",
                             name, c.locate("plant.model")));
  if (model == PlantModel::ieej_benchmark && !c.ieej.cases.empty() &&
      std::find(c.ieej.cases.begin(), c.ieej.cases.end(), name) == c.ieej.cases.end())
    bad("plant", fmt::format("case '{}' is not among the cases of the run config ({})", name,
                             c.locate("ieej.cases")));
}

int as_int(const nlohmann::json& v) {
  return static_cast<int>(whole_number("", v));
}

const std::vector<RunParameter>& run_parameter_table() {
  using C = CaseStudyConfig;
  using J = nlohmann::json;
  constexpr double inf = std::numeric_limits<double>::infinity();
  static const std::vector<RunParameter> table = {
      // Checked against the config only: the case is not a config field (run_evaluator.cpp).
      {"plant", "", ValueKind::text, -inf, inf, false,
       [](C& c, const J& v) { check_plant_case(c, v.get<std::string>()); }},
      {"m1", "plant.m1", ValueKind::integer, 0, 16, false,
       [](C& c, const J& v) { c.m1 = as_int(v); }},
      {"m2", "plant.m2", ValueKind::integer, 0, 16, false,
       [](C& c, const J& v) { c.m2 = as_int(v); }},
      {"q1_enabled", "q1.enabled", ValueKind::boolean, -inf, inf, false,
       [](C& c, const J& v) { c.q1.enabled = v.get<bool>(); }},
      {"q1_center_hz", "q1.center_hz", ValueKind::number, 0, inf, true,
       [](C& c, const J& v) { c.q1.center_hz = v.get<double>(); }},
      {"q1_bandwidth_hz", "q1.bandwidth_hz", ValueKind::number, 0, inf, true,
       [](C& c, const J& v) { c.q1.bandwidth_hz = v.get<double>(); }},
      {"q1_n_k", "q1.n_k", ValueKind::integer, 0, 512, false,
       [](C& c, const J& v) { c.q1.n_k = as_int(v); }},
      {"q2_enabled", "q2.enabled", ValueKind::boolean, -inf, inf, false,
       [](C& c, const J& v) { c.q2.enabled = v.get<bool>(); }},
      {"q2_center_hz", "q2.center_hz", ValueKind::number, 0, inf, true,
       [](C& c, const J& v) { c.q2.center_hz = v.get<double>(); }},
      {"q2_bandwidth_hz", "q2.bandwidth_hz", ValueKind::number, 0, inf, true,
       [](C& c, const J& v) { c.q2.bandwidth_hz = v.get<double>(); }},
      {"q2_n_k", "q2.n_k", ValueKind::integer, 0, 512, false,
       [](C& c, const J& v) { c.q2.n_k = as_int(v); }},
      {"dc_db", "constraints.dc_db", ValueKind::number, -inf, inf, false,
       [](C& c, const J& v) { c.dc_db = v.get<double>(); }},
      {"nyquist_db", "constraints.nyquist_db", ValueKind::number, -inf, inf, false,
       [](C& c, const J& v) { c.nyquist_db = v.get<double>(); }},
      {"other_center_db", "constraints.other_center_db", ValueKind::number, -inf, inf, false,
       [](C& c, const J& v) { c.other_center_db = v.get<double>(); }},
      {"constraints", "constraints.extra", ValueKind::bounds, -inf, inf, false,
       [](C& c, const J& v) {
         c.extra_bounds = frequency_bounds_of("constraints", v);
         forget_extra_bound_locations(c);  // its entries are in the sweep file now
       }},
      {"seed", "disturbance.seed", ValueKind::integer, 0, 9.2e18, false,
       [](C& c, const J& v) {
         c.disturbance.seed = static_cast<std::uint64_t>(whole_number("seed", v));
       }},
      {"samples", "simulation.samples", ValueKind::integer, 16, 1e8, false,
       [](C& c, const J& v) { c.samples = as_int(v); }},
      {"frequency_points", "output.frequency_points", ValueKind::integer, 16, 1e6, false,
       [](C& c, const J& v) { c.frequency_points = as_int(v); }},
  };
  return table;
}

const RunParameter* find_parameter(std::string_view name) {
  for (const auto& p : run_parameter_table())
    if (name == p.name) return &p;
  return nullptr;
}

std::string range_text(const RunParameter& p) {
  if (p.min_exclusive && p.max == std::numeric_limits<double>::infinity()) return "positive";
  if (std::isinf(p.min) && std::isinf(p.max)) return "";
  return fmt::format("in [{:g}, {:g}]", p.min, p.max);
}

void check_value(const RunParameter& p, const nlohmann::json& value) {
  switch (p.kind) {
    case ValueKind::boolean:
      if (!value.is_boolean()) bad(p.name, "expected true or false");
      return;
    case ValueKind::text:
      if (!value.is_string()) bad(p.name, "expected a string");
      plant_model_of_case(value.get<std::string>());  // names an unknown plant case
      return;
    case ValueKind::bounds:
      frequency_bounds_of(p.name, value);
      return;
    case ValueKind::number:
    case ValueKind::integer: {
      if (!value.is_number()) bad(p.name, "expected a number");
      const double v = p.kind == ValueKind::integer
                           ? static_cast<double>(whole_number(p.name, value))
                           : value.get<double>();
      const std::string kind = p.kind == ValueKind::integer ? "a whole number" : "a number";
      if (!std::isfinite(v) || v > p.max || v < p.min || (p.min_exclusive && v == p.min))
        bad(p.name, fmt::format("expected {} {}, got {}", kind, range_text(p), value.dump()));
      return;
    }
  }
}

}  // namespace

nlohmann::json run_default_parameters() {
  nlohmann::json out = {{"config", std::string(kBuiltinPaperConfig)}};
  for (const auto& p : run_parameter_table()) out[p.name] = nullptr;
  return out;
}

void check_run_parameter(const std::string& name, const nlohmann::json& value) {
  if (name == "config") {
    if (!value.is_string() || value.get<std::string>().empty())
      bad(name, "expected \"builtin:paper\" or the path of a run config");
    return;
  }
  const RunParameter* p = find_parameter(name);
  if (p == nullptr) bad(name, "unknown parameter of base 'run'");
  if (!value.is_null()) check_value(*p, value);
}

void apply_run_parameters(const nlohmann::json& parameters,
                          const std::map<std::string, KeyLocation>& where,
                          CaseStudyConfig& config) {
  for (const auto& [name, value] : parameters.items()) check_run_parameter(name, value);
  for (const auto& p : run_parameter_table()) {
    const auto it = parameters.find(p.name);
    if (it == parameters.end() || it->is_null()) continue;
    const auto w = where.find(p.name);
    try {
      p.set(config, *it);
    } catch (const std::invalid_argument& e) {  // a value that does not fit the config
      if (w == where.end()) throw;
      throw std::invalid_argument(
          fmt::format("{}:{}: {}", w->second.source, w->second.line, e.what()));
    }
    if (std::string_view(p.config_key).empty()) continue;
    // Later messages about this key point at the sweep file, not at the config's line.
    if (w != where.end())
      config.locations[p.config_key] = w->second;
    else
      config.locations.erase(p.config_key);
  }
  config.validate();
}

}  // namespace qshape::experiments
