#include "commands/qfilter_spec_file.hpp"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <variant>
#include <vector>

#include <toml++/toml.h>

#include "commands/constraint_input.hpp"
#include "config/bound_table.hpp"

namespace qshape::cli {
namespace {

// One scalar key of the file: its option, the member it sets and, for a word, its choices.
struct SpecKey {
  std::string_view key;
  std::string_view option;
  std::variant<double QFilterArguments::*, int QFilterArguments::*, std::string QFilterArguments::*,
               bool QFilterArguments::*>
      member;
  std::initializer_list<std::string_view> choices = {};
};

// The same names and choices as the options in register_qfilter_command.
const SpecKey kSpecKeys[] = {
    {"fs", "--fs", &QFilterArguments::fs},
    {"f0", "--f0", &QFilterArguments::f0},
    {"bw", "--bw", &QFilterArguments::bw},
    {"alpha", "--alpha", &QFilterArguments::alpha},
    {"m", "--m", &QFilterArguments::m},
    {"nk", "--nk", &QFilterArguments::nk},
    {"constraints", "--constraints", &QFilterArguments::constraints_file},
    {"objective", "--objective", &QFilterArguments::objective, {"k", "sensitivity"}},
    {"method", "--method", &QFilterArguments::method, {"optimal", "closed-form"}},
    {"backend", "--backend", &QFilterArguments::backend, {"structured", "generic"}},
    {"direction", "--direction", &QFilterArguments::direction, {"hkm", "nt"}},
    {"export_sdpa", "--export-sdpa", &QFilterArguments::export_sdpa},
    {"export_form", "--export-form", &QFilterArguments::export_form, {"p", "reduced"}},
    {"frequency_response", "--frequency-response", &QFilterArguments::frequency_response},
    {"points", "--points", &QFilterArguments::points},
    {"search_nk", "--search-nk", &QFilterArguments::search_nk},
    {"verify", "--verify", &QFilterArguments::verify, {"auto", "full"}},
    {"json", "--json", &QFilterArguments::json},
    {"verbose", "--verbose", &QFilterArguments::verbose},
};

class SpecFileReader {
 public:
  SpecFileReader(const std::string& source, const OptionGiven& given, QFilterArguments& args)
      : source_(source), given_(given), args_(args) {}

  void read(const toml::table& root) {
    for (auto&& [k, v] : root) {
      const std::string key(k.str());
      if (key == "bound" || key == "constraint" || key == "band") continue;
      const SpecKey* entry = find(key);
      if (entry == nullptr)
        fail(line_of(k.source()), key,
             "unknown key (known keys: " + known() + ", constraint, band, [[bound]])");
      set(*entry, v);
    }
    if (root.contains("bw") && root.contains("alpha"))
      fail(line_of(root.get("alpha")->source()), "alpha", "give exactly one of bw and alpha");
    // The file's bounds: parsed (and so checked) always, used unless the command line has any.
    std::vector<filters::FrequencyBound> bounds;
    std::vector<std::string> sources;
    text_bounds(root, "constraint", false, bounds, sources);
    text_bounds(root, "band", true, bounds, sources);
    table_bounds(root, bounds, sources);
    if (!given_("--constraint") && !given_("--band") && !given_("--constraints")) {
      args_.file_bounds = std::move(bounds);
      args_.file_bound_sources = std::move(sources);
    }
  }

 private:
  static int line_of(const toml::source_region& r) { return static_cast<int>(r.begin.line); }
  [[noreturn]] void fail(int line, const std::string& key, const std::string& what) const {
    throw std::invalid_argument(source_ + ":" + std::to_string(line) + ": " + key + ": " + what);
  }
  std::string where(int line, const std::string& key) const {
    return source_ + ":" + std::to_string(line) + ": " + key;
  }

  static const SpecKey* find(const std::string& key) {
    for (const SpecKey& k : kSpecKeys)
      if (k.key == key) return &k;
    return nullptr;
  }
  static std::string known() {
    std::string out;
    for (const SpecKey& k : kSpecKeys) out += (out.empty() ? "" : ", ") + std::string(k.key);
    return out;
  }

  // A scalar key: checked for its type (and choices) even when the command line overrides it.
  void set(const SpecKey& entry, const toml::node& v) {
    const int line = line_of(v.source());
    const std::string key(entry.key);
    // --bw and --alpha are alternatives: either on the command line overrides both keys.
    const bool overridden = given_(entry.option) || ((key == "bw" || key == "alpha") &&
                                                     (given_("--bw") || given_("--alpha")));
    std::visit(
        [&](auto member) {
          using T = std::remove_reference_t<decltype(args_.*member)>;
          T value{};
          if constexpr (std::is_same_v<T, double>) {
            if (!v.is_number()) fail(line, key, "expected a number");
            value = *v.value<double>();
            if (!std::isfinite(value)) fail(line, key, "expected a finite number");
          } else if constexpr (std::is_same_v<T, int>) {
            const auto i = v.as_integer();
            const std::int64_t lowest = key == "search_nk" ? -1 : 0;
            if (i == nullptr || i->get() < lowest || i->get() > 1'000'000'000)
              fail(line, key,
                   "expected an integer in [" + std::to_string(lowest) + ", 1000000000]");
            value = static_cast<int>(i->get());
          } else if constexpr (std::is_same_v<T, bool>) {
            if (!v.is_boolean()) fail(line, key, "expected true or false");
            value = v.as_boolean()->get();
          } else {
            if (!v.is_string()) fail(line, key, "expected a string");
            value = v.as_string()->get();
            bool ok = entry.choices.size() == 0;
            std::string list;
            for (std::string_view c : entry.choices) {
              ok = ok || value == c;
              list += (list.empty() ? "\"" : ", \"") + std::string(c) + "\"";
            }
            if (!ok) fail(line, key, "expected one of " + list + ", got \"" + value + "\"");
          }
          if (overridden) return;
          args_.*member = value;
          args_.origins[std::string(entry.option)] = where(line, key);
        },
        entry.member);
  }

  // `constraint` / `band`: arrays of the options' texts.
  void text_bounds(const toml::table& root, const std::string& key, bool band,
                   std::vector<filters::FrequencyBound>& bounds,
                   std::vector<std::string>& sources) const {
    const toml::node* n = root.get(key);
    if (n == nullptr) return;
    const toml::array* a = n->as_array();
    if (a == nullptr)
      fail(line_of(n->source()), key,
           band ? "expected an array of \"ON:F1-F2:DB\"" : "expected an array of \"[KIND:]HZ:DB\"");
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node& e = *a->get(i);
      const std::string item = key + "[" + std::to_string(i) + "]";
      if (!e.is_string()) fail(line_of(e.source()), item, "expected a string");
      try {
        const std::string text = e.as_string()->get();
        bounds.push_back(band ? parse_band_option(text) : parse_constraint_option(text));
      } catch (const std::invalid_argument& error) {
        fail(line_of(e.source()), item, error.what());
      }
      sources.push_back(where(line_of(e.source()), item));
    }
  }

  // [[bound]] tables (config/bound_table.hpp, shared with the configs and the sweep files).
  void table_bounds(const toml::table& root, std::vector<filters::FrequencyBound>& bounds,
                    std::vector<std::string>& sources) const {
    const toml::node* n = root.get("bound");
    if (n == nullptr) return;
    const toml::array* a = n->as_array();
    if (a == nullptr) fail(line_of(n->source()), "bound", "expected [[bound]] tables");
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node& e = *a->get(i);
      const std::string item = "bound[" + std::to_string(i) + "]";
      if (!e.is_table())
        fail(line_of(e.source()), item, "expected a table " + experiments::bound_table_form());
      try {
        bounds.push_back(experiments::read_bound_table(*e.as_table(), item));
      } catch (const experiments::BoundTableError& error) {
        fail(error.line(), error.key(), error.reason());
      }
      sources.push_back(where(line_of(e.source()), item));
    }
  }

  const std::string& source_;
  const OptionGiven& given_;
  QFilterArguments& args_;
};

}  // namespace

void apply_qfilter_spec(std::string_view text, const std::string& source, const OptionGiven& given,
                        QFilterArguments& args) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw std::invalid_argument(source + ":" + std::to_string(e.source().begin.line) +
                                ": TOML syntax error: " + std::string(e.description()));
  }
  SpecFileReader(source, given, args).read(root);
}

void apply_qfilter_spec_file(const OptionGiven& given, QFilterArguments& args) {
  std::ifstream in(args.spec_file, std::ios::binary);
  if (!in) throw std::invalid_argument("--spec " + args.spec_file + ": cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  apply_qfilter_spec(text.str(), args.spec_file, given, args);
}

}  // namespace qshape::cli
