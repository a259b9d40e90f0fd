#include "commands/constraint_input.hpp"

#include <cctype>
#include <fstream>
#include <stdexcept>

namespace qshape::cli {
namespace {

using filters::FrequencyBound;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

bool is_header(std::string a, std::string b) {
  for (auto* s : {&a, &b})
    for (char& c : *s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return a == "hz" && b == "db";
}

}  // namespace

FrequencyBound parse_constraint_option(const std::string& text) {
  try {
    return filters::parse_frequency_bound(text);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("--constraint '" + text + "': " + e.what());
  }
}

FrequencyBound parse_band_option(const std::string& text) {
  const std::string prefix = "--band '" + text + "': ";
  const std::size_t colon = text.find(':');
  std::string on = trim(text.substr(0, colon));
  for (char& c : on) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (colon == std::string::npos || (on != "q" && on != "sensitivity"))
    throw std::invalid_argument(prefix +
                                "expected ON:F1-F2:DB with ON q (|Q|) or sensitivity "
                                "(|1 - z^-m Q|), e.g. q:11000-13200:-50");
  try {
    return filters::parse_frequency_bound(on + "-band" + text.substr(colon));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(prefix + e.what());
  }
}

std::vector<FrequencyBound> parse_constraints_csv(std::istream& in, const std::string& source,
                                                  std::vector<std::string>& sources) {
  std::vector<FrequencyBound> out;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string where = source + ":" + std::to_string(number);
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const auto comma = t.find(',');
    const auto comma2 = comma == std::string::npos ? comma : t.find(',', comma + 1);
    if (comma == std::string::npos ||
        (comma2 != std::string::npos && t.find(',', comma2 + 1) != std::string::npos))
      throw std::invalid_argument(where + ": expected 'hz,db' or 'kind,hz,db', got '" + t + "'");
    // Both row forms go through the one text parser: "kind,hz,db" as KIND:HZ:DB and "hz,db" as
    // q:HZ:DB; a first row "hz,db" or "kind,hz,db" is a header.
    const bool has_kind = comma2 != std::string::npos;
    const std::string hz =
        trim(has_kind ? t.substr(comma + 1, comma2 - comma - 1) : t.substr(0, comma));
    const std::string db = trim(t.substr((has_kind ? comma2 : comma) + 1));
    if (out.empty() && is_header(hz, db)) continue;
    const std::string kind = has_kind ? trim(t.substr(0, comma)) : std::string("q");
    try {
      out.push_back(filters::parse_frequency_bound(kind + ":" + hz + ":" + db));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(where + ": " + e.what());
    }
    sources.push_back("--constraints " + where);
  }
  if (out.empty()) throw std::invalid_argument("--constraints " + source + ": no constraints");
  return out;
}

std::vector<FrequencyBound> read_constraints_csv(const std::string& path,
                                                 std::vector<std::string>& sources) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("--constraints " + path + ": cannot open the file");
  return parse_constraints_csv(in, path, sources);
}

}  // namespace qshape::cli
