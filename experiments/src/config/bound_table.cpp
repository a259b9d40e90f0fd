#include "config/bound_table.hpp"

#include <cctype>
#include <cmath>
#include <optional>
#include <string_view>

#include "config/toml_number.hpp"

namespace qshape::experiments {
namespace {

int bound_table_line(const toml::node& n) {
  return static_cast<int>(n.source().begin.line);
}

// A finite number (TOML integer or float) at `key`.
double bound_table_number(const toml::node& n, const std::string& key, const char* expected) {
  const std::optional<double> number = toml_number(n);
  if (!number) throw BoundTableError(bound_table_line(n), key, std::string("expected ") + expected);
  const double v = *number;
  if (!std::isfinite(v))
    throw BoundTableError(bound_table_line(n), key,
                          std::string("expected ") + expected + " (got a non-finite value)");
  return v;
}

std::string bound_table_lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The kind named by `on` (q, sensitivity) or by the older `kind` (any parser kind), lower case.
std::string bound_table_kind(const toml::table& t, const std::string& item) {
  const toml::node* on = t.get("on");
  const toml::node* kind = t.get("kind");
  if (on != nullptr && kind != nullptr)
    throw BoundTableError(bound_table_line(*kind), item + ".kind",
                          "give 'on' or the older 'kind', not both");
  if (on != nullptr) {
    const std::string value = on->is_string() ? bound_table_lower(on->as_string()->get()) : "";
    if (value != "q" && value != "sensitivity")
      throw BoundTableError(bound_table_line(*on), item + ".on",
                            "expected \"q\" (|Q|) or \"sensitivity\" (|1 - z^-m Q|)");
    return value;
  }
  if (kind != nullptr) {
    if (!kind->is_string())
      throw BoundTableError(bound_table_line(*kind), item + ".kind",
                            "expected a string, one of " + filters::frequency_bound_kinds());
    const std::string value = kind->as_string()->get();
    if (value.find(':') != std::string::npos)
      throw BoundTableError(
          bound_table_line(*kind), item + ".kind",
          "expected one of " + filters::frequency_bound_kinds() + ", got '" + value + "'");
    return bound_table_lower(value);
  }
  return "q";
}

}  // namespace

std::string bound_table_form() {
  return "{ on = \"q\"|\"sensitivity\", hz = F | band_hz = [F1, F2], db = D }";
}

filters::FrequencyBound read_bound_table(const toml::table& t, const std::string& item) {
  const int table_line = bound_table_line(t);
  for (auto&& [k, v] : t) {
    const std::string_view name = k.str();
    if (name != "on" && name != "kind" && name != "hz" && name != "band_hz" && name != "db")
      throw BoundTableError(static_cast<int>(k.source().begin.line), item + "." + std::string(name),
                            "unknown key (known keys: on, hz, band_hz, db; or the older kind)");
  }
  std::string kind = bound_table_kind(t, item);
  const toml::node* hz = t.get("hz");
  const toml::node* band = t.get("band_hz");
  const toml::node* db = t.get("db");
  if (hz != nullptr && band != nullptr)
    throw BoundTableError(bound_table_line(*band), item + ".band_hz",
                          "give exactly one of hz (a point) and band_hz (a band), not both");
  if (hz == nullptr && band == nullptr)
    throw BoundTableError(table_line, item + ".hz",
                          "missing: give hz = F (a point) or band_hz = [F1, F2] (a band)");
  if (db == nullptr) throw BoundTableError(table_line, item + ".db", "missing");
  const double limit_db = bound_table_number(*db, item + ".db", "a number (dB)");
  using filters::detail::format_bound_number;
  std::string text;
  int line = table_line;
  if (hz != nullptr) {
    line = bound_table_line(*hz);
    const double f = bound_table_number(*hz, item + ".hz", "a frequency >= 0 (Hz)");
    if (f < 0.0)
      throw BoundTableError(line, item + ".hz",
                            "expected a frequency >= 0 (Hz), got " + format_bound_number(f));
    text = kind + ":" + format_bound_number(f) + ":" + format_bound_number(limit_db);
  } else {
    line = bound_table_line(*band);
    const toml::array* a = band->as_array();
    if (a == nullptr || a->size() != 2)
      throw BoundTableError(line, item + ".band_hz", "expected [F1, F2], two frequencies in Hz");
    const double f1 = bound_table_number(*a->get(0), item + ".band_hz[0]", "a frequency (Hz)");
    const double f2 = bound_table_number(*a->get(1), item + ".band_hz[1]", "a frequency (Hz)");
    // A band of `on = "q"` is the kind "q-band"; the older `kind` may already name the band kind.
    if (kind == "q" || kind == "sensitivity") kind += "-band";
    text = kind + ":" + format_bound_number(f1) + "-" + format_bound_number(f2) + ":" +
           format_bound_number(limit_db);
  }
  try {
    return filters::parse_frequency_bound(text);
  } catch (const std::invalid_argument& e) {
    throw BoundTableError(line, item, e.what());
  }
}

}  // namespace qshape::experiments
