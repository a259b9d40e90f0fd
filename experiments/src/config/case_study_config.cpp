#include "config/case_study_config.hpp"

#include <cmath>
#include <fstream>
#include <functional>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <toml++/toml.h>

#include "config/bound_table.hpp"
#include "config/builtin_config.hpp"
#include "config/toml_number.hpp"

namespace qshape::experiments {
namespace {

constexpr std::string_view kBuiltinName = "paper.toml (built-in)";

// Reads one document into a CaseStudyConfig. Each table lists its known keys; a key not listed is
// an error, and with `require_all` (the built-in default) a listed key that is absent is one too.
class ConfigReader {
 public:
  ConfigReader(std::string source, bool require_all, CaseStudyConfig& config)
      : source_(std::move(source)), require_all_(require_all), config_(config) {}

  void read(const toml::table& root) {
    check_keys(root, "",
               {"plant", "q1", "q2", "constraints", "weights", "disturbance", "simulation",
                "figure6", "output", "ieej"});
    if (const toml::table* t = table(root, "plant")) read_plant(*t);
    if (const toml::table* t = table(root, "q1")) read_channel(*t, "q1", config_.q1);
    if (const toml::table* t = table(root, "q2")) read_channel(*t, "q2", config_.q2);
    if (const toml::table* t = table(root, "constraints")) read_constraints(*t);
    if (const toml::table* t = table(root, "weights")) read_weights(*t);
    if (const toml::table* t = table(root, "disturbance")) read_disturbance(*t);
    if (const toml::table* t = table(root, "simulation")) read_simulation(*t);
    if (const toml::table* t = table(root, "figure6")) read_figure6(*t);
    if (const toml::table* t = table(root, "output")) read_output(*t);
    // [ieej] is optional even in the built-in file (its defaults are in IeejConfig).
    if (const toml::node* n = root.get("ieej")) {
      if (!n->is_table()) fail(line_of(*n), "ieej", "expected a table");
      read_ieej(*n->as_table());
    }
  }

 private:
  [[noreturn]] void fail(int line, const std::string& key, const std::string& what) const {
    throw std::invalid_argument(source_ + ":" + std::to_string(line) + ": key '" + key +
                                "': " + what);
  }
  static int line_of(const toml::node& n) { return static_cast<int>(n.source().begin.line); }
  static std::string join(const std::string& prefix, std::string_view key) {
    return prefix.empty() ? std::string(key) : prefix + "." + std::string(key);
  }
  void record(const std::string& key, const toml::node& n) {
    config_.locations[key] = KeyLocation{source_, line_of(n)};
  }

  void check_keys(const toml::table& t, const std::string& prefix,
                  std::initializer_list<std::string_view> known) const {
    for (auto&& [k, v] : t) {
      bool found = false;
      for (std::string_view name : known) found = found || (k.str() == name);
      if (found) continue;
      std::string list;
      for (std::string_view name : known) list += (list.empty() ? "" : ", ") + std::string(name);
      fail(static_cast<int>(k.source().begin.line), join(prefix, k.str()),
           "unknown key (known keys" + std::string(prefix.empty() ? "" : " in [" + prefix + "]") +
               ": " + list + ")");
    }
  }

  // The sub-table `name` of `parent`, or nullptr when absent (an error under require_all).
  const toml::table* table(const toml::table& parent, std::string_view name,
                           const std::string& prefix = "") const {
    const toml::node* n = parent.get(name);
    if (n == nullptr) {
      if (require_all_) missing(parent, join(prefix, name));
      return nullptr;
    }
    if (!n->is_table()) fail(line_of(*n), join(prefix, name), "expected a table");
    return n->as_table();
  }

  [[noreturn]] void missing(const toml::table& parent, const std::string& key) const {
    fail(line_of(parent), key, "missing (the built-in config must set every key)");
  }

  // The node of `key`, or nullptr when absent (an error under require_all).
  const toml::node* node(const toml::table& t, const std::string& prefix, std::string_view key) {
    const toml::node* n = t.get(key);
    if (n == nullptr && require_all_) missing(t, join(prefix, key));
    return n;
  }

  double as_number(const toml::node& n, const std::string& key, const std::string& expected) const {
    const std::optional<double> number = toml_number(n);
    if (!number) fail(line_of(n), key, "expected " + expected);
    const double v = *number;
    if (!std::isfinite(v))
      fail(line_of(n), key, "expected " + expected + " (got a non-finite value)");
    return v;
  }

  void number(const toml::table& t, const std::string& prefix, std::string_view key,
              const std::function<bool(double)>& ok, const std::string& expected, double& out) {
    const toml::node* n = node(t, prefix, key);
    if (n == nullptr) return;
    const std::string full = join(prefix, key);
    const double v = as_number(*n, full, expected);
    if (!ok(v)) fail(line_of(*n), full, "expected " + expected + ", got " + format(v));
    out = v;
    record(full, *n);
  }

  void integer(const toml::table& t, const std::string& prefix, std::string_view key,
               std::int64_t lo, std::int64_t hi, int& out) {
    std::int64_t v = 0;
    if (read_integer(t, prefix, key, lo, hi, v)) out = static_cast<int>(v);
  }

  bool read_integer(const toml::table& t, const std::string& prefix, std::string_view key,
                    std::int64_t lo, std::int64_t hi, std::int64_t& out) {
    const toml::node* n = node(t, prefix, key);
    if (n == nullptr) return false;
    const std::string full = join(prefix, key);
    const std::string expected =
        "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    if (!n->is_integer()) fail(line_of(*n), full, "expected " + expected);
    const std::int64_t v = n->as_integer()->get();
    if (v < lo || v > hi)
      fail(line_of(*n), full, "expected " + expected + ", got " + std::to_string(v));
    out = v;
    record(full, *n);
    return true;
  }

  void boolean(const toml::table& t, const std::string& prefix, std::string_view key, bool& out) {
    const toml::node* n = node(t, prefix, key);
    if (n == nullptr) return;
    const std::string full = join(prefix, key);
    if (!n->is_boolean()) fail(line_of(*n), full, "expected true or false");
    out = n->as_boolean()->get();
    record(full, *n);
  }

  const toml::array* array(const toml::table& t, const std::string& prefix, std::string_view key,
                           const std::string& expected) {
    const toml::node* n = node(t, prefix, key);
    if (n == nullptr) return nullptr;
    if (!n->is_array()) fail(line_of(*n), join(prefix, key), "expected " + expected);
    record(join(prefix, key), *n);
    return n->as_array();
  }

  void number_list(const toml::table& t, const std::string& prefix, std::string_view key,
                   const std::function<bool(double)>& ok, const std::string& expected,
                   std::vector<double>& out) {
    const std::string full = join(prefix, key);
    const toml::array* a = array(t, prefix, key, "an array of " + expected);
    if (a == nullptr) return;
    std::vector<double> values;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node& e = *a->get(i);
      const std::string item = full + "[" + std::to_string(i) + "]";
      const double v = as_number(e, item, expected);
      if (!ok(v)) fail(line_of(e), item, "expected " + expected + ", got " + format(v));
      values.push_back(v);
    }
    out = std::move(values);
  }

  static std::string format(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }

  static bool positive(double v) { return v > 0.0; }
  static bool non_negative(double v) { return v >= 0.0; }
  static bool any(double) { return true; }

  void read_plant(const toml::table& t) {
    check_keys(t, "plant", {"model", "sample_rate_hz", "m1", "m2"});
    if (const toml::node* n = node(t, "plant", "model")) {
      const std::string model = n->is_string() ? n->as_string()->get() : std::string();
      if (model == "paper") {
        config_.plant = PlantModel::paper;
      } else if (model == "ieej_benchmark") {
        config_.plant = PlantModel::ieej_benchmark;
      } else {
        fail(line_of(*n), "plant.model",
             "expected \"paper\" (the reconstructed DSCC 2012 plant) or \"ieej_benchmark\" (the "
             "IEEJ dual-stage benchmark)");
      }
      record("plant.model", *n);
    }
    number(t, "plant", "sample_rate_hz", positive, "a positive number (Hz)",
           config_.sample_rate_hz);
    integer(t, "plant", "m1", 0, 16, config_.m1);
    integer(t, "plant", "m2", 0, 16, config_.m2);
  }

  void read_channel(const toml::table& t, const std::string& name, QChannelConfig& q) {
    check_keys(t, name, {"enabled", "center_hz", "bandwidth_hz", "n_k"});
    boolean(t, name, "enabled", q.enabled);
    const toml::node* centre = t.get("center_hz");
    if (centre != nullptr && centre->is_string()) {
      if (centre->as_string()->get() != "auto")
        fail(line_of(*centre), name + ".center_hz", "expected a positive number (Hz) or \"auto\"");
      q.auto_center = true;
      record(name + ".center_hz", *centre);
    } else {
      number(t, name, "center_hz", positive, "a positive number (Hz)", q.center_hz);
      if (centre != nullptr) q.auto_center = false;
    }
    number(t, name, "bandwidth_hz", positive, "a positive number (Hz)", q.bandwidth_hz);
    integer(t, name, "n_k", 0, 512, q.n_k);
  }

  void read_constraints(const toml::table& t) {
    check_keys(t, "constraints", {"dc_db", "nyquist_db", "other_center_db", "extra"});
    number(t, "constraints", "other_center_db", any, "a number (dB)", config_.other_center_db);
    number(t, "constraints", "dc_db", any, "a number (dB)", config_.dc_db);
    number(t, "constraints", "nyquist_db", any, "a number (dB)", config_.nyquist_db);
    extra_bounds(t);
  }

  // constraints.extra: each entry the text of parse_frequency_bound ("sensitivity:3000:-6",
  // "q:500:-20", "500:-20", "q-band:11000-13200:-50") or a bound table (config/bound_table.hpp:
  // { on, hz | band_hz, db }, or the older { [kind,] hz, db }), read by the reader shared with
  // `qshape qfilter --spec` and the sweep files.
  void extra_bounds(const toml::table& t) {
    const std::string expected = "\"[KIND:]HZ:DB\", \"KIND:F1-F2:DB\" or " + bound_table_form() +
                                 " (KIND one of " + filters::frequency_bound_kinds() +
                                 "; default q)";
    const toml::array* a = array(t, "constraints", "extra", "an array of " + expected);
    if (a == nullptr) return;
    forget_extra_bound_locations(config_);  // of the list this one replaces
    std::vector<filters::FrequencyBound> bounds;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node& e = *a->get(i);
      const std::string item = "constraints.extra[" + std::to_string(i) + "]";
      record(item, e);
      if (e.is_table()) {
        try {
          bounds.push_back(read_bound_table(*e.as_table(), item));
        } catch (const BoundTableError& error) {
          fail(error.line(), error.key(), error.reason());
        }
        continue;
      }
      if (!e.is_string()) fail(line_of(e), item, "expected " + expected);
      try {
        bounds.push_back(filters::parse_frequency_bound(e.as_string()->get()));
      } catch (const std::invalid_argument& error) {
        fail(line_of(e), item, error.what() + (" (expected " + expected + ")"));
      }
    }
    config_.extra_bounds = std::move(bounds);
  }

  void read_weights(const toml::table& t) {
    check_keys(t, "weights", {"scale", "floor"});
    number(t, "weights", "scale", positive, "a positive number", config_.weight_scale);
    number(t, "weights", "floor", non_negative, "a number >= 0", config_.weight_floor);
  }

  void read_disturbance(const toml::table& t) {
    check_keys(t, "disturbance",
               {"seed", "runout_rms", "runout_corner_hz", "runout_order", "sensor_noise_rms",
                "warmup_samples", "peak"});
    filters::DisturbanceProfile& d = config_.disturbance;
    std::int64_t seed = 0;
    if (read_integer(t, "disturbance", "seed", 0, INT64_MAX, seed))
      d.seed = static_cast<std::uint64_t>(seed);
    number(t, "disturbance", "runout_rms", non_negative, "a number >= 0 (nm)", d.runout_rms);
    number(t, "disturbance", "runout_corner_hz", positive, "a positive number (Hz)",
           d.runout_corner_hz);
    integer(t, "disturbance", "runout_order", 1, 8, d.runout_order);
    number(t, "disturbance", "sensor_noise_rms", non_negative, "a number >= 0 (nm)",
           d.sensor_noise_rms);
    integer(t, "disturbance", "warmup_samples", 0, 10'000'000, d.warmup_samples);
    const toml::array* a =
        array(t, "disturbance", "peak", "an array of tables [[disturbance.peak]]");
    if (a == nullptr) return;
    std::vector<filters::SpectralPeak> peaks;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node& e = *a->get(i);
      const std::string item = "disturbance.peak[" + std::to_string(i) + "]";
      if (!e.is_table()) fail(line_of(e), item, "expected a table [[disturbance.peak]]");
      const toml::table& et = *e.as_table();
      check_keys(et, item, {"center_hz", "bandwidth_hz", "rms"});
      filters::SpectralPeak pk;
      const bool saved = require_all_;
      require_all_ = true;
      number(et, item, "center_hz", positive, "a positive number (Hz)", pk.center_hz);
      number(et, item, "bandwidth_hz", positive, "a positive number (Hz)", pk.bandwidth_hz);
      number(et, item, "rms", non_negative, "a number >= 0 (nm)", pk.rms);
      require_all_ = saved;
      peaks.push_back(pk);
    }
    d.peaks = std::move(peaks);
  }

  void read_simulation(const toml::table& t) {
    check_keys(t, "simulation",
               {"samples", "settle_samples", "welch_segment_length", "welch_overlap"});
    integer(t, "simulation", "samples", 16, 100'000'000, config_.samples);
    integer(t, "simulation", "settle_samples", 0, 100'000'000, config_.settle_samples);
    integer(t, "simulation", "welch_segment_length", 16, 1 << 24, config_.welch_segment_length);
    number(
        t, "simulation", "welch_overlap", [](double v) { return v >= 0.0 && v < 1.0; },
        "a number in [0, 1)", config_.welch_overlap);
  }

  void read_figure6(const toml::table& t) {
    check_keys(t, "figure6", {"vcm_centers_hz", "ma_centers_hz"});
    number_list(t, "figure6", "vcm_centers_hz", positive, "positive numbers (Hz)",
                config_.fig6_vcm_centers_hz);
    number_list(t, "figure6", "ma_centers_hz", positive, "positive numbers (Hz)",
                config_.fig6_ma_centers_hz);
  }

  void read_output(const toml::table& t) {
    check_keys(
        t, "output",
        {"figures", "formats", "frequency_points", "frequency_min_hz", "time_trace_samples"});
    boolean(t, "output", "figures", config_.figures);
    if (const toml::array* a = array(t, "output", "formats", "an array of \"png\" / \"svg\"")) {
      std::vector<FigureFormat> formats;
      for (std::size_t i = 0; i < a->size(); ++i) {
        const toml::node& e = *a->get(i);
        const std::string item = "output.formats[" + std::to_string(i) + "]";
        const std::string value = e.is_string() ? e.as_string()->get() : std::string();
        if (value == "png") {
          formats.push_back(FigureFormat::png);
        } else if (value == "svg") {
          formats.push_back(FigureFormat::svg);
        } else {
          fail(line_of(e), item, "expected \"png\" or \"svg\"");
        }
      }
      config_.formats = std::move(formats);
    }
    integer(t, "output", "frequency_points", 16, 1'000'000, config_.frequency_points);
    number(t, "output", "frequency_min_hz", positive, "a positive number (Hz)",
           config_.frequency_min_hz);
    integer(t, "output", "time_trace_samples", 2, 100'000'000, config_.time_trace_samples);
  }

  // A [low, high] pair of frequencies.
  void frequency_range(const toml::table& t, std::string_view key, double& low, double& high) {
    std::vector<double> range;
    number_list(t, "ieej", key, non_negative, "frequencies >= 0 (Hz)", range);
    if (t.get(key) == nullptr) return;
    const int line = line_of(*t.get(key));
    if (range.size() != 2 || !(range[0] < range[1]))
      fail(line, "ieej." + std::string(key), "expected [low, high] with low < high (Hz)");
    low = range[0];
    high = range[1];
  }

  void read_ieej(const toml::table& t) {
    check_keys(t, "ieej",
               {"data_file", "nominal_case", "cases", "vcm_search_hz", "pzt_search_hz",
                "vcm_fit_band_hz", "pzt_fit_band_hz", "substeps", "seed_offset", "track_pitch_nm"});
    const bool saved = require_all_;
    require_all_ = false;  // every key has a default
    IeejConfig& c = config_.ieej;
    auto text = [&](std::string_view key, std::string& out) {
      const toml::node* n = t.get(key);
      if (n == nullptr) return;
      if (!n->is_string()) fail(line_of(*n), "ieej." + std::string(key), "expected a string");
      out = n->as_string()->get();
      record("ieej." + std::string(key), *n);
    };
    text("data_file", c.data_file);
    text("nominal_case", c.nominal_case);
    if (const toml::array* a = array(t, "ieej", "cases", "an array of case names")) {
      std::vector<std::string> names;
      for (std::size_t i = 0; i < a->size(); ++i) {
        const toml::node& e = *a->get(i);
        if (!e.is_string())
          fail(line_of(e), "ieej.cases[" + std::to_string(i) + "]", "expected a case name");
        names.push_back(e.as_string()->get());
      }
      c.cases = std::move(names);
    }
    frequency_range(t, "vcm_search_hz", c.vcm_search_low_hz, c.vcm_search_high_hz);
    frequency_range(t, "pzt_search_hz", c.pzt_search_low_hz, c.pzt_search_high_hz);
    number(t, "ieej", "vcm_fit_band_hz", positive, "a positive number (Hz)", c.vcm_fit_band_hz);
    number(t, "ieej", "pzt_fit_band_hz", positive, "a positive number (Hz)", c.pzt_fit_band_hz);
    integer(t, "ieej", "substeps", 1, 1000, c.substeps);
    read_integer(t, "ieej", "seed_offset", 0, 1'000'000'000, c.seed_offset);
    number(t, "ieej", "track_pitch_nm", positive, "a positive number (nm)", c.track_pitch_nm);
    require_all_ = saved;
  }

  std::string source_;
  bool require_all_;
  CaseStudyConfig& config_;
};

CaseStudyConfig parse_onto(CaseStudyConfig config, std::string_view text, std::string_view source,
                           bool require_all) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw std::invalid_argument(std::string(source) + ":" + std::to_string(e.source().begin.line) +
                                ": TOML syntax error: " + std::string(e.description()));
  }
  ConfigReader(std::string(source), require_all, config).read(root);
  config.validate();
  return config;
}

}  // namespace

void forget_extra_bound_locations(CaseStudyConfig& config) {
  std::erase_if(config.locations,
                [](const auto& kv) { return kv.first.rfind("constraints.extra[", 0) == 0; });
}

std::string CaseStudyConfig::locate(std::string_view key) const {
  auto it = locations.find(std::string(key));
  // A field of an element ("constraints.extra[1].hz") is on the line of its element, when that
  // was recorded, else on the line of the list ("figure6.vcm_centers_hz[2]").
  if (const auto close = key.find(']'); it == locations.end() && close != key.npos)
    it = locations.find(std::string(key.substr(0, close + 1)));
  if (const auto bracket = key.find('['); it == locations.end() && bracket != key.npos)
    it = locations.find(std::string(key.substr(0, bracket)));
  if (it == locations.end()) return "key '" + std::string(key) + "'";
  return it->second.source + ":" + std::to_string(it->second.line) + ": key '" + std::string(key) +
         "'";
}

void CaseStudyConfig::validate() const {
  auto fail = [this](std::string_view key, const std::string& what) {
    throw std::invalid_argument(locate(key) + ": " + what);
  };
  const double nyquist = 0.5 * sample_rate_hz;
  const std::string below =
      "expected a frequency below Nyquist (" + std::to_string(nyquist) + " Hz)";
  auto check_channel = [&](const QChannelConfig& q, const std::string& name, int m,
                           const std::string& m_key) {
    if (!q.auto_center && q.center_hz >= nyquist) fail(name + ".center_hz", below);
    // The notch pole radius alpha = 1 - pi bw / fs must lie in [0, 1).
    if (q.bandwidth_hz > sample_rate_hz / std::numbers::pi)
      fail(name + ".bandwidth_hz", "expected at most fs/pi (alpha = 1 - pi bw/fs >= 0)");
    if (q.n_k + 1 < m)
      fail(name + ".n_k", "expected n_k + 1 >= " + m_key + " = " + std::to_string(m) +
                              " (causality (15) needs at least m taps)");
  };
  check_channel(q1, "q1", m1, "plant.m1");
  check_channel(q2, "q2", m2, "plant.m2");
  validate_model_keys();
  for (std::size_t i = 0; i < extra_bounds.size(); ++i) {
    const std::string item = "constraints.extra[" + std::to_string(i) + "]";
    try {
      filters::validate_bound(extra_bounds[i], sample_rate_hz, item);
    } catch (const std::invalid_argument& e) {
      // validate_bound says "ITEM.FIELD: why": that key, at the line of its entry.
      const std::string_view what = e.what();
      const std::size_t colon = what.find(": ");
      if (what.rfind(item, 0) == 0 && colon != std::string_view::npos)
        fail(what.substr(0, colon), std::string(what.substr(colon + 2)));
      fail(item, std::string(what));
    }
  }
  for (std::size_t i = 0; i < disturbance.peaks.size(); ++i) {
    const std::string item = "disturbance.peak[" + std::to_string(i) + "]";
    if (disturbance.peaks[i].center_hz >= nyquist) fail(item + ".center_hz", below);
    if (disturbance.peaks[i].bandwidth_hz > sample_rate_hz / std::numbers::pi)
      fail(item + ".bandwidth_hz", "expected at most fs/pi");
  }
  if (disturbance.runout_corner_hz >= nyquist) fail("disturbance.runout_corner_hz", below);
  for (std::size_t i = 0; i < fig6_vcm_centers_hz.size(); ++i)
    if (fig6_vcm_centers_hz[i] >= nyquist)
      fail("figure6.vcm_centers_hz[" + std::to_string(i) + "]", below);
  for (std::size_t i = 0; i < fig6_ma_centers_hz.size(); ++i)
    if (fig6_ma_centers_hz[i] >= nyquist)
      fail("figure6.ma_centers_hz[" + std::to_string(i) + "]", below);
  if (frequency_min_hz >= nyquist) fail("output.frequency_min_hz", below);
  if (welch_segment_length > samples)
    fail("simulation.welch_segment_length",
         "expected at most simulation.samples = " + std::to_string(samples));
  if (time_trace_samples > samples)
    fail("output.time_trace_samples",
         "expected at most simulation.samples = " + std::to_string(samples));
  if (figures && formats.empty())
    fail("output.formats", "expected at least one format when figures = true");
}

void CaseStudyConfig::validate_model_keys() const {
  auto fail = [this](std::string_view key, const std::string& what) {
    throw std::invalid_argument(locate(key) + ": " + what);
  };
  // Keys a user file set (the built-in defaults of the other model do not count).
  auto user_keys_with_prefix = [this](std::string_view prefix) {
    std::vector<std::string> keys;
    for (const auto& [key, where] : locations)
      if (key.rfind(prefix, 0) == 0 && where.source != kBuiltinName) keys.push_back(key);
    return keys;
  };
  if (plant == PlantModel::paper) {
    for (const QChannelConfig* q : {&q1, &q2})
      if (q->auto_center)
        fail(q == &q1 ? "q1.center_hz" : "q2.center_hz",
             "\"auto\" needs plant.model = \"ieej_benchmark\" (set a centre in Hz)");
    for (const std::string& key : user_keys_with_prefix("ieej."))
      fail(key, "only used with plant.model = \"ieej_benchmark\"");
    return;
  }
  // The IEEJ benchmark brings its own disturbances and has no Fig. 6.
  for (const char* prefix : {"disturbance.", "figure6."})
    for (const std::string& key : user_keys_with_prefix(prefix))
      fail(key,
           "not used with plant.model = \"ieej_benchmark\" (the benchmark defines its own "
           "disturbances; see [ieej])");
  const double nyquist = 0.5 * sample_rate_hz;
  // A default of [ieej] (set in no file) is out of range because of the sample rate.
  auto fail_below_nyquist = [&](const std::string& key, double high) {
    if (locations.contains(key)) fail(key, "expected frequencies below Nyquist");
    fail("plant.sample_rate_hz", "Nyquist (" + std::to_string(nyquist) +
                                     " Hz) is not above the default " + key + " (up to " +
                                     std::to_string(high) + " Hz): set " + key + " in [ieej]");
  };
  if (!(ieej.vcm_search_high_hz < nyquist))
    fail_below_nyquist("ieej.vcm_search_hz", ieej.vcm_search_high_hz);
  if (!(ieej.pzt_search_high_hz < nyquist))
    fail_below_nyquist("ieej.pzt_search_hz", ieej.pzt_search_high_hz);
  if (!(ieej.vcm_fit_band_hz < nyquist))
    fail_below_nyquist("ieej.vcm_fit_band_hz", ieej.vcm_fit_band_hz);
  if (!(ieej.pzt_fit_band_hz < nyquist))
    fail_below_nyquist("ieej.pzt_fit_band_hz", ieej.pzt_fit_band_hz);
  if (ieej.nominal_case.empty()) fail("ieej.nominal_case", "expected a case name");
}

std::string_view builtin_paper_toml() {
  return generated::kPaperToml;
}

CaseStudyConfig default_case_study_config() {
  // Parsed once: every user config is overlaid on a copy.
  static const CaseStudyConfig builtin =
      parse_onto(CaseStudyConfig{}, builtin_paper_toml(), kBuiltinName, true);
  return builtin;
}

CaseStudyConfig parse_case_study_config(std::string_view text, std::string_view source_name) {
  return parse_onto(default_case_study_config(), text, source_name, false);
}

CaseStudyConfig load_case_study_config(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("config: cannot read '" + path.string() + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_case_study_config(text.str(), path.string());
}

}  // namespace qshape::experiments
