// libFuzzer target for the frequency bounds of `qshape qfilter`. The first byte picks the input:
// even, the CSV of --constraints; 1 mod 4, one --constraint value (KIND:HZ:DB, KIND:F1-F2:DB);
// 3 mod 4, one --band ON:F1-F2:DB value. Contract (fuzz_contract.hpp):
// accepted bounds are finite, each CSV bound with its "--constraints FILE:LINE" source; a
// rejected input throws std::invalid_argument naming "FILE:LINE: " (or the file, for a file
// without bounds) or the option.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "commands/constraint_input.hpp"
#include "fuzz_contract.hpp"

namespace {

using qshape::fuzz::require_finite;
using qshape::fuzz::violation;

constexpr std::string_view kSource = "fuzz-bounds.csv";

void check_bound(const qshape::filters::FrequencyBound& b) {
  std::visit(
      [](const auto& c) {
        if constexpr (requires { c.hz; }) {
          require_finite(c.hz, "hz");
        } else {
          require_finite(c.low_hz, "low_hz");
          require_finite(c.high_hz, "high_hz");
        }
        require_finite(c.limit_db, "db");
      },
      b);
}

void run_csv(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> sources;
  try {
    const auto bounds = qshape::cli::parse_constraints_csv(in, std::string(kSource), sources);
    if (bounds.empty() || sources.size() != bounds.size())
      violation("accepted", "no bounds, or bounds without their sources");
    for (const auto& c : bounds) check_bound(c);
    for (const auto& s : sources)
      if (s.rfind("--constraints ", 0) != 0 ||
          !qshape::fuzz::names_line(s.substr(14) + ": ", kSource))
        violation("a source without FILE:LINE", s);
  } catch (const std::invalid_argument& e) {
    const std::string_view m = e.what();
    if (!qshape::fuzz::names_line(m, kSource) &&
        m != "--constraints " + std::string(kSource) + ": no constraints")
      violation("message names no FILE:LINE", m);
  }
}

// A command-line argument ends at its first NUL.
void run_option(std::string text, bool band) {
  text.resize(std::min(text.size(), text.find('\0')));
  try {
    check_bound(band ? qshape::cli::parse_band_option(text)
                     : qshape::cli::parse_constraint_option(text));
  } catch (const std::invalid_argument& e) {
    const std::string option = band ? "--band '" : "--constraint '";
    if (std::string_view(e.what()).rfind(option + text + "'", 0) != 0)
      violation("message does not name the option", e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    if (data[0] % 2 == 0)
      run_csv(text);
    else
      run_option(text, data[0] % 4 == 3);
  } catch (const std::exception& e) {
    violation("not std::invalid_argument", e.what());
  } catch (...) {
    violation("not std::invalid_argument", "a non-standard exception");
  }
  return 0;
}
