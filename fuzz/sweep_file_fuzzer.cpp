// libFuzzer target for the sweep files of `qshape sweep`, read with the real base experiments'
// descriptors ("qfilter", "run"). Contract (fuzz_contract.hpp): an accepted sweep holds finite
// numbers only, has at most 10^6 points and expands to exactly that many; the values of a "run"
// sweep pass check_run_parameter or are refused by it with std::invalid_argument naming the
// parameter (as the run evaluator does before anything runs); a rejected sweep throws
// std::invalid_argument naming "FILE:LINE: ".
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "fuzz_contract.hpp"
#include "sweep/point_evaluator.hpp"
#include "sweep/run_parameters.hpp"
#include "sweep/sweep_points.hpp"
#include "sweep/sweep_spec.hpp"

namespace {

using qshape::fuzz::violation;
using namespace qshape::experiments;

constexpr std::string_view kSource = "fuzz-sweep.toml";

void require_finite(const nlohmann::json& value) {
  if (value.is_number_float()) qshape::fuzz::require_finite(value.get<double>(), value.dump());
  if (value.is_array() || value.is_object())
    for (const auto& element : value) require_finite(element);
}

void check_run_value(const std::string& name, const nlohmann::json& value) {
  try {
    check_run_parameter(name, value);
  } catch (const std::invalid_argument& e) {
    if (std::string_view(e.what()).rfind("parameter '" + name + "'", 0) != 0)
      violation("run parameter message does not name the parameter", e.what());
  }
}

void check_accepted(const SweepSpec& spec) {
  require_finite(spec.parameters);
  std::size_t points = spec.axes.empty() ? 1 : spec.axes.front().values.size();
  for (std::size_t a = 0; a < spec.axes.size(); ++a) {
    const SweepAxis& axis = spec.axes[a];
    if (axis.values.empty()) violation("accepted", "an empty axis");
    if (axis.line < 1) violation("accepted", "an axis without its line");
    for (const auto& v : axis.values) require_finite(v);
    if (spec.combine == AxisCombination::product && a > 0) points *= axis.values.size();
    if (points > 1'000'000) violation("accepted", "more than 10^6 points");
  }
  // Expanding is linear in the points; keep each run short.
  if (points <= 10'000 && expand_points(spec).size() != points)
    violation("expand_points", "not one point per combination");
  if (spec.base == "run") {
    for (const auto& [name, value] : spec.parameters.items()) check_run_value(name, value);
    for (const auto& axis : spec.axes)
      for (const auto& v : axis.values) check_run_value(axis.name, v);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const SweepSpec spec = parse_sweep_spec(text, kSource, &describe_experiment);
    check_accepted(spec);
  } catch (const std::invalid_argument& e) {
    if (!qshape::fuzz::names_line(e.what(), kSource))
      violation("message names no FILE:LINE", e.what());
  } catch (const std::exception& e) {
    violation("not std::invalid_argument", e.what());
  } catch (...) {
    violation("not std::invalid_argument", "a non-standard exception");
  }
  return 0;
}
