#include "sweep/bound_parameter.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace qshape::experiments {
namespace {

filters::FrequencyBound entry_of(const nlohmann::json& c) {
  if (c.is_string()) return filters::parse_frequency_bound(c.get<std::string>());
  if (!c.is_array() || c.size() != 2 || !c[0].is_number() || !c[1].is_number())
    throw std::invalid_argument("not a [hz, db] pair nor a bound text \"KIND:HZ:DB\"");
  const double hz = c[0].get<double>();
  const double db = c[1].get<double>();
  if (!std::isfinite(hz) || !std::isfinite(db) || hz < 0.0)
    throw std::invalid_argument(fmt::format("[{}, {}]: hz >= 0 and db must be finite", hz, db));
  return filters::QPointBound{hz, db};
}

}  // namespace

std::vector<filters::FrequencyBound> frequency_bounds_of(std::string_view name,
                                                         const nlohmann::json& value) {
  const std::string expected = fmt::format(
      "expected extra bounds [[hz, db], ...] (|Q|, hz >= 0), [\"KIND:HZ:DB\", ...], "
      "[\"KIND:F1-F2:DB\", ...] (KIND one of {}) or bound tables "
      "{{ on = \"q\"|\"sensitivity\", hz = F | band_hz = [F1, F2], db = D }}, mixed allowed",
      filters::frequency_bound_kinds());
  if (!value.is_array())
    throw std::invalid_argument(fmt::format("parameter '{}': {}", name, expected));
  std::vector<filters::FrequencyBound> out;
  for (std::size_t i = 0; i < value.size(); ++i) {
    try {
      out.push_back(entry_of(value[i]));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("parameter '{}': {}; entry {} ({}): {}", name,
                                              expected, i, value[i].dump(), e.what()));
    }
  }
  return out;
}

std::string frequency_bounds_text(const std::vector<filters::FrequencyBound>& bounds) {
  std::string out;
  for (const auto& b : bounds) out += (out.empty() ? "" : " ") + filters::to_string(b);
  return out;
}

}  // namespace qshape::experiments
