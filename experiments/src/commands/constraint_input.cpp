#include "commands/constraint_input.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <stdexcept>

namespace qshape::cli {
namespace {

using filters::FrequencyBound;

// A whole field as a finite double (a NaN or infinite bound has no meaning).
double parse_number(const std::string& text, const std::string& what) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    throw std::invalid_argument(what + ": '" + text + "' is not a number");
  }
  while (used < text.size() && std::isspace(static_cast<unsigned char>(text[used]))) ++used;
  if (used != text.size()) throw std::invalid_argument(what + ": '" + text + "' is not a number");
  if (!std::isfinite(v))
    throw std::invalid_argument(what + ": '" + text + "' is not a finite number");
  return v;
}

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
    if (comma2 != std::string::npos) {  // kind,hz,db: the text form KIND:HZ:DB
      std::string text = t;
      std::replace(text.begin(), text.end(), ',', ':');
      if (out.empty() &&
          is_header(trim(t.substr(comma + 1, comma2 - comma - 1)), trim(t.substr(comma2 + 1))))
        continue;
      try {
        out.push_back(filters::parse_frequency_bound(text));
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(where + ": " + e.what());
      }
      sources.push_back("--constraints " + where);
      continue;
    }
    const std::string a = trim(t.substr(0, comma)), b = trim(t.substr(comma + 1));
    if (out.empty() && is_header(a, b)) continue;
    out.push_back(
        filters::QPointBound{parse_number(a, where + ": hz"), parse_number(b, where + ": db")});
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
