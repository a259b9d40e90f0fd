// The text parser of the frequency bounds: "KIND:HZ:DB" through the table of kinds below, a bare
// "HZ:DB" meaning "q:HZ:DB". Standard library only, so the constraints fuzzer links it alone.
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "qshape/filters/qdesign/frequency_bound.hpp"

namespace qshape::filters {
namespace {

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return "";
  return std::string(s.substr(b, s.find_last_not_of(" \t\r") - b + 1));
}

// A whole field as a finite double (a NaN or infinite bound has no meaning).
double parse_number(const std::string& text, const std::string& what) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    throw std::invalid_argument(what + ": '" + text + "' is not a number");
  }
  if (used != text.size()) throw std::invalid_argument(what + ": '" + text + "' is not a number");
  if (!std::isfinite(v))
    throw std::invalid_argument(what + ": '" + text + "' is not a finite number");
  return v;
}

// The parser table: one line per kind.
struct KindEntry {
  std::string_view name;
  FrequencyBound (*parse)(const std::vector<std::string>& fields);
};
template <class K>
FrequencyBound parse_as(const std::vector<std::string>& fields) {
  return K::from_fields(fields);
}
constexpr KindEntry kKinds[] = {
    {QPointBound::kind, &parse_as<QPointBound>},
    {SensitivityPointBound::kind, &parse_as<SensitivityPointBound>},
    {QBandBound::kind, &parse_as<QBandBound>},
    {SensitivityBandBound::kind, &parse_as<SensitivityBandBound>},
};

bool starts_with_letter(const std::string& s) {
  return !s.empty() && std::isalpha(static_cast<unsigned char>(s[0])) && s != "inf" && s != "nan" &&
         s.rfind("inf", 0) != 0 && s.rfind("nan", 0) != 0;
}

}  // namespace

FrequencyBound parse_frequency_bound(std::string_view text) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t colon = text.find(':', start);
    fields.push_back(trim(text.substr(start, colon - start)));
    if (colon == std::string_view::npos) break;
    start = colon + 1;
  }
  if (!fields.empty() && starts_with_letter(fields[0])) {
    std::string name = fields[0];
    for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (const KindEntry& k : kKinds)
      if (k.name == name)
        return k.parse(std::vector<std::string>(fields.begin() + 1, fields.end()));
    throw std::invalid_argument("unknown bound kind '" + fields[0] +
                                "' (known: " + frequency_bound_kinds() + ")");
  }
  return QPointBound::from_fields(fields);  // bare HZ:DB
}

std::string frequency_bound_kinds() {
  std::string out;
  for (const KindEntry& k : kKinds) out += (out.empty() ? "" : ", ") + std::string(k.name);
  return out;
}

namespace detail {

void parse_point_fields(const std::vector<std::string>& fields, std::string_view what, double& hz,
                        double& db) {
  if (fields.size() != 2)
    throw std::invalid_argument("expected " + std::string(what) + "HZ:DB, e.g. " +
                                std::string(what) + "3000:-20");
  hz = parse_number(fields[0], "hz");
  db = parse_number(fields[1], "db");
}

void parse_band_fields(const std::vector<std::string>& fields, std::string_view what,
                       double& low_hz, double& high_hz, double& db) {
  const std::string form =
      std::string(what) + "F1-F2:DB, e.g. " + std::string(what) + "11000-13200:-50";
  if (fields.size() != 2) throw std::invalid_argument("expected " + form);
  // The '-' between the edges: the first one after a digit or '.' (not a sign, not in "1e-3").
  const std::string& band = fields[0];
  std::size_t dash = std::string::npos;
  for (std::size_t i = 1; i < band.size(); ++i)
    if (band[i] == '-' &&
        (std::isdigit(static_cast<unsigned char>(band[i - 1])) || band[i - 1] == '.')) {
      dash = i;
      break;
    }
  if (dash == std::string::npos)
    throw std::invalid_argument("band: '" + band + "' is not F1-F2 (expected " + form + ")");
  low_hz = parse_number(trim(band.substr(0, dash)), "band low edge");
  high_hz = parse_number(trim(band.substr(dash + 1)), "band high edge");
  db = parse_number(fields[1], "db");
}

}  // namespace detail
}  // namespace qshape::filters
