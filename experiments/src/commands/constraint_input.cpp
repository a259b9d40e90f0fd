#include "commands/constraint_input.hpp"

#include <cctype>
#include <cmath>
#include <fstream>
#include <stdexcept>

namespace qshape::cli {
namespace {

using filters::MagnitudeConstraint;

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

MagnitudeConstraint parse_constraint_option(const std::string& text) {
  const auto colon = text.find(':');
  if (colon == std::string::npos)
    throw std::invalid_argument("--constraint '" + text + "': expected HZ:DB, e.g. 0:-50");
  const std::string what = "--constraint '" + text + "'";
  return {parse_number(trim(text.substr(0, colon)), what + " (hz)"),
          parse_number(trim(text.substr(colon + 1)), what + " (db)")};
}

std::vector<MagnitudeConstraint> parse_constraints_csv(std::istream& in, const std::string& source,
                                                       std::vector<std::string>& sources) {
  std::vector<MagnitudeConstraint> out;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string where = source + ":" + std::to_string(number);
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const auto comma = t.find(',');
    if (comma == std::string::npos || t.find(',', comma + 1) != std::string::npos)
      throw std::invalid_argument(where + ": expected two fields 'hz,db', got '" + t + "'");
    const std::string a = trim(t.substr(0, comma)), b = trim(t.substr(comma + 1));
    if (out.empty() && is_header(a, b)) continue;
    out.push_back({parse_number(a, where + ": hz"), parse_number(b, where + ": db")});
    sources.push_back("--constraints " + where);
  }
  if (out.empty()) throw std::invalid_argument("--constraints " + source + ": no constraints");
  return out;
}

std::vector<MagnitudeConstraint> read_constraints_csv(const std::string& path,
                                                      std::vector<std::string>& sources) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("--constraints " + path + ": cannot open the file");
  return parse_constraints_csv(in, path, sources);
}

}  // namespace qshape::cli
