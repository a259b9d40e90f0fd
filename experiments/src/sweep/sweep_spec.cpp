#include "sweep/sweep_spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "config/bound_table.hpp"

namespace qshape::experiments {
namespace {

[[noreturn]] void fail(std::string_view source, const toml::source_region& where,
                       std::string_view key, std::string_view what) {
  throw std::invalid_argument(
      fmt::format("{}:{}: key '{}': {}", source, where.begin.line, key, what));
}

// A TOML value as JSON. With `bounds` (the parameter `constraints`), a table in a list is a bound
// table (config/bound_table.hpp) and becomes its text "KIND:HZ:DB" / "KIND:F1-F2:DB", which the
// bases read with parse_frequency_bound (sweep/bound_parameter.hpp).
nlohmann::json to_json(const toml::node& node, std::string_view source, std::string_view key,
                       bool bounds = false) {
  if (auto v = node.as_integer()) return v->get();
  if (auto v = node.as_floating_point()) {
    if (!std::isfinite(v->get())) fail(source, node.source(), key, "must be a finite number");
    return v->get();
  }
  if (auto v = node.as_boolean()) return v->get();
  if (auto v = node.as_string()) return v->get();
  if (auto arr = node.as_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (std::size_t i = 0; i < arr->size(); ++i) {
      const toml::node& element = *arr->get(i);
      if (bounds && element.is_table()) {
        const std::string item = fmt::format("{}[{}]", key, i);
        try {
          out.push_back(filters::to_string(read_bound_table(*element.as_table(), item)));
        } catch (const BoundTableError& e) {
          throw std::invalid_argument(
              fmt::format("{}:{}: key '{}': {}", source, e.line(), e.key(), e.reason()));
        }
        continue;
      }
      out.push_back(to_json(element, source, key, bounds));
    }
    return out;
  }
  fail(source, node.source(), key,
       bounds ? "expected a list of bounds ([hz, db], \"KIND:HZ:DB\" or " + bound_table_form() + ")"
              : std::string("expected a number, string, boolean or array"));
}

// The parameter whose values are lists of frequency bounds (both bases).
bool is_bounds_parameter(std::string_view name) {
  return name == "constraints";
}

double number(const toml::node& node, std::string_view source, std::string_view key) {
  if (!node.is_number()) fail(source, node.source(), key, "expected a number");
  const double v = *node.value<double>();
  if (!std::isfinite(v)) fail(source, node.source(), key, "must be a finite number");
  return v;
}

// True when the JSON value has the same kind as the default (numbers mix freely).
bool same_kind(const nlohmann::json& value, const nlohmann::json& reference) {
  if (reference.is_number()) return value.is_number();
  if (reference.is_null()) return true;
  return value.type() == reference.type();
}

constexpr std::size_t kMaxValues = 1000000;  // per axis, and points per sweep

std::vector<nlohmann::json> range_values(const toml::table& range, std::string_view source,
                                         const std::string& key) {
  static const std::set<std::string> allowed = {"from", "to", "step", "count", "scale"};
  for (const auto& [k, v] : range) {
    if (!allowed.contains(std::string(k.str())))
      fail(source, v.source(), key + "." + std::string(k.str()),
           "unknown range key (use from, to and step or count, optionally scale)");
  }
  if (!range.contains("from") || !range.contains("to"))
    fail(source, range.source(), key, "a range needs 'from' and 'to'");
  const double from = number(*range.get("from"), source, key + ".from");
  const double to = number(*range.get("to"), source, key + ".to");
  const bool integral = range.get("from")->is_integer() && range.get("to")->is_integer() &&
                        (!range.contains("step") || range.get("step")->is_integer());
  std::string scale = "linear";
  if (const auto* s = range.get("scale")) {
    if (!s->is_string())
      fail(source, s->source(), key + ".scale", "expected \"linear\" or \"log\"");
    scale = *s->value<std::string>();
    if (scale != "linear" && scale != "log")
      fail(source, s->source(), key + ".scale", "expected \"linear\" or \"log\"");
  }
  std::vector<nlohmann::json> values;
  if (range.contains("step") == range.contains("count"))
    fail(source, range.source(), key, "give exactly one of 'step' and 'count'");
  if (const auto* st = range.get("step")) {
    const double step = number(*st, source, key + ".step");
    if (scale == "log") fail(source, st->source(), key + ".step", "a log range takes 'count'");
    if (step <= 0.0) fail(source, st->source(), key + ".step", "must be positive");
    if (to < from) fail(source, range.source(), key, "empty range: 'to' is below 'from'");
    if (integral) {
      // Exact in 64-bit integers: the distance to 'to' in unsigned arithmetic cannot overflow.
      const long long first = *range.get("from")->value<long long>();
      const long long end = *range.get("to")->value<long long>();
      if (end < first) fail(source, range.source(), key, "empty range: 'to' is below 'from'");
      const auto last = static_cast<unsigned long long>(end);
      const auto stride = static_cast<unsigned long long>(*st->value<long long>());
      for (auto v = static_cast<unsigned long long>(first);; v += stride) {
        if (values.size() == kMaxValues)
          fail(source, st->source(), key + ".step", "more than 10^6 values");
        values.emplace_back(static_cast<long long>(v));
        if (last - v < stride) break;
      }
      return values;
    }
    // Compared as a double first: the count of a huge span overflows any integer.
    const double n = std::floor((to - from) / step * (1 + 1e-12)) + 1;
    if (!(n <= static_cast<double>(kMaxValues)))
      fail(source, st->source(), key + ".step", "more than 10^6 values");
    for (long long i = 0; i < static_cast<long long>(n); ++i)
      values.emplace_back(from + static_cast<double>(i) * step);
  } else {
    const auto* c = range.get("count");
    if (!c->is_integer()) fail(source, c->source(), key + ".count", "expected a whole number");
    const auto count = *c->value<long long>();
    if (count < 1) fail(source, c->source(), key + ".count", "empty range: count must be >= 1");
    if (count > static_cast<long long>(kMaxValues))
      fail(source, c->source(), key + ".count", "more than 10^6 values");
    if (scale == "log" && (from <= 0.0 || to <= 0.0))
      fail(source, range.source(), key, "a log range needs positive 'from' and 'to'");
    for (long long i = 0; i < count; ++i) {
      const double t = count == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(count - 1);
      values.emplace_back(scale == "log" ? from * std::pow(to / from, t) : from + t * (to - from));
    }
  }
  // A span beyond the largest double (to - from, to / from) gives infinite or NaN values.
  for (const auto& v : values)
    if (!std::isfinite(v.get<double>()))
      fail(source, range.source(), key, "the range overflows: its values are not all finite");
  return values;
}

}  // namespace

std::string fnv1a_hex(std::string_view text) {
  std::uint64_t h = 14695981039346656037ULL;
  for (unsigned char ch : text) {
    h ^= ch;
    h *= 1099511628211ULL;
  }
  return fmt::format("{:016x}", h);
}

SweepSpec parse_sweep_spec(std::string_view text, std::string_view source_name,
                           DescriptorLookup lookup) {
  const std::string source(source_name);
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw std::invalid_argument(
        fmt::format("{}:{}: {}", source, e.source().begin.line, e.description()));
  }
  static const std::set<std::string> top_keys = {"name",    "base",       "combine",
                                                 "metrics", "parameters", "axes"};
  for (const auto& [k, v] : root) {
    if (!top_keys.contains(std::string(k.str())))
      fail(source, v.source(), k.str(),
           "unknown key (expected name, base, combine, metrics, [parameters], [axes])");
  }
  SweepSpec spec;
  spec.source = source;
  const auto* base_node = root.get("base");
  if (base_node == nullptr || !base_node->is_string())
    fail(source, base_node ? base_node->source() : root.source(), "base",
         "required: the base experiment, \"qfilter\" or \"run\"");
  spec.base = *base_node->value<std::string>();
  ExperimentDescriptor descriptor;
  try {
    descriptor = lookup(spec.base);
  } catch (const std::invalid_argument& e) {
    fail(source, base_node->source(), "base", e.what());
  }
  spec.parameters = descriptor.default_parameters;
  spec.name = "sweep";
  if (const auto* n = root.get("name")) {
    if (!n->is_string()) fail(source, n->source(), "name", "expected a string");
    spec.name = *n->value<std::string>();
  }
  if (const auto* c = root.get("combine")) {
    const auto value = c->value<std::string>();
    if (value == "product")
      spec.combine = AxisCombination::product;
    else if (value == "zip")
      spec.combine = AxisCombination::zip;
    else
      fail(source, c->source(), "combine", "expected \"product\" or \"zip\"");
  }
  // Parameters: every key must be one the base experiment knows, with a value of its kind.
  if (const auto* p = root.get("parameters")) {
    if (!p->is_table()) fail(source, p->source(), "parameters", "expected a table");
    for (const auto& [k, v] : *p->as_table()) {
      const std::string key(k.str());
      if (!descriptor.default_parameters.contains(key))
        fail(source, v.source(), "parameters." + key,
             "unknown parameter of base '" + spec.base + "'");
      auto value = to_json(v, source, "parameters." + key, is_bounds_parameter(key));
      if (!same_kind(value, descriptor.default_parameters[key]))
        fail(source, v.source(), "parameters." + key,
             "wrong type (expected " + std::string(descriptor.default_parameters[key].type_name()) +
                 ")");
      spec.parameters[key] = std::move(value);
      spec.parameter_lines[key] = static_cast<int>(v.source().begin.line);
    }
  }
  if (const auto* a = root.get("axes")) {
    if (!a->is_table()) fail(source, a->source(), "axes", "expected a table");
    for (const auto& [k, v] : *a->as_table()) {
      const std::string name(k.str());
      const std::string key = "axes." + name;
      if (!descriptor.default_parameters.contains(name))
        fail(source, v.source(), key, "unknown axis: not a parameter of base '" + spec.base + "'");
      SweepAxis axis{name, {}, static_cast<int>(v.source().begin.line)};
      if (const auto* arr = v.as_array()) {
        // A bound table in an axis value is named by both indices: axes.constraints[1][0].
        for (std::size_t j = 0; j < arr->size(); ++j)
          axis.values.push_back(
              is_bounds_parameter(name)
                  ? to_json(*arr->get(j), source, fmt::format("{}[{}]", key, j), true)
                  : to_json(*arr->get(j), source, key));
      } else if (const auto* tbl = v.as_table()) {
        axis.values = range_values(*tbl, source, key);
      } else {
        fail(source, v.source(), key, "expected a list of values or a range table");
      }
      if (axis.values.empty()) fail(source, v.source(), key, "empty axis: give at least one value");
      for (const auto& value : axis.values) {
        if (!same_kind(value, descriptor.default_parameters[name]))
          fail(source, v.source(), key,
               "wrong value type (expected " +
                   std::string(descriptor.default_parameters[name].type_name()) + ")");
      }
      spec.axes.push_back(std::move(axis));
    }
  }
  // toml++ keeps table keys sorted; the sweep order is the order of the file.
  std::stable_sort(spec.axes.begin(), spec.axes.end(),
                   [](const SweepAxis& a, const SweepAxis& b) { return a.line < b.line; });
  // Every point is held in memory (expand_points): a product beyond 10^6 points is refused.
  if (spec.combine == AxisCombination::product) {
    std::size_t points = 1;
    for (const auto& axis : spec.axes) {
      points *= axis.values.size();  // each factor <= 10^6 and the product stays <= 10^6 here
      if (points > kMaxValues)
        throw std::invalid_argument(
            fmt::format("{}:{}: key 'axes.{}': the product of the axes has more than 10^6 points",
                        source, axis.line, axis.name));
    }
  }
  if (spec.combine == AxisCombination::zip) {
    for (const auto& axis : spec.axes) {
      if (axis.values.size() != spec.axes.front().values.size())
        throw std::invalid_argument(fmt::format(
            "{}:{}: key 'axes.{}': zipped axes need equal lengths ({} vs {} of axes.{})", source,
            axis.line, axis.name, axis.values.size(), spec.axes.front().values.size(),
            spec.axes.front().name));
    }
  }
  if (const auto* m = root.get("metrics")) {
    const auto* arr = m->as_array();
    if (arr == nullptr) fail(source, m->source(), "metrics", "expected a list of metric names");
    for (const auto& element : *arr) {
      const auto name = element.value<std::string>();
      if (!name) fail(source, element.source(), "metrics", "expected metric names (strings)");
      if (std::find(descriptor.metrics.begin(), descriptor.metrics.end(), *name) ==
          descriptor.metrics.end())
        fail(source, element.source(), "metrics",
             "unknown metric '" + *name + "' for base '" + spec.base + "'");
      spec.metrics.push_back(*name);
    }
  } else {
    spec.metrics = descriptor.default_metrics;
  }
  nlohmann::json canonical = {{"base", spec.base},
                              {"combine", spec.combine == AxisCombination::zip ? "zip" : "product"},
                              {"parameters", spec.parameters},
                              {"metrics", spec.metrics}};
  for (const auto& axis : spec.axes) canonical["axes"].push_back({{axis.name, axis.values}});
  spec.content_hash = fnv1a_hex(canonical.dump());
  return spec;
}

SweepSpec load_sweep_spec(const std::filesystem::path& path, DescriptorLookup lookup) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("sweep file '" + path.string() + "': cannot be read");
  std::stringstream buffer;
  buffer << in.rdbuf();
  SweepSpec spec = parse_sweep_spec(buffer.str(), path.string(), lookup);
  spec.directory = path.parent_path();
  return spec;
}

}  // namespace qshape::experiments
