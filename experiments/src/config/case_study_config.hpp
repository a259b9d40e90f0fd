#pragma once
// The experiment configuration of the case study (`qshape run`), read from TOML with strict
// validation. Every knob of the run is a field here; experiments/configs/paper.toml holds the
// paper's values and is compiled in as the default.
//
// Loading a user file overlays it on the built-in paper.toml: a variant only states the keys it
// changes. Errors throw std::invalid_argument as "FILE:LINE: key 'table.key': what is expected".
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "qshape/filters/qdesign/frequency_bound.hpp"
#include "qshape/filters/signal/disturbance.hpp"

namespace qshape::experiments {

enum class PlantModel {
  paper,           // the reconstructed dual-stage plant of DSCC 2012 Sec. 5 (plants issue)
  ieej_benchmark,  // the public IEEJ dual-stage benchmark, 9 cases ([ieej] table)
};

struct QChannelConfig {
  bool enabled = true;
  double center_hz = 0.0;     // band-pass centre f0
  bool auto_center = false;   // center_hz = "auto": chosen at the baseline PES peak (ieej only)
  double bandwidth_hz = 0.0;  // passband; notch alpha = 1 - pi bw / fs
  int n_k = 0;                // order of the FIR factor K (n_k + 1 taps)
};

enum class FigureFormat { png, svg };

// [ieej]: the IEEJ benchmark case (plant.model = "ieej_benchmark"). The table is optional: a key
// not set keeps the default below (experiments/configs/ieej-benchmark.toml sets them all).
struct IeejConfig {
  std::string data_file;            // benchmark JSON; "" = the installed ieej_hdd_benchmark.json
  std::string nominal_case = "RT";  // the case the DDOBs are designed on
  std::vector<std::string> cases;   // cases run; empty = all nine in the benchmark's order
  // Band rule: q_i.center_hz = "auto" puts the centre at the highest bin of the baseline PES
  // spectrum (Welch, nominal case) within the channel's search range [low, high] Hz.
  double vcm_search_low_hz = 100.0;
  double vcm_search_high_hz = 3000.0;
  double pzt_search_low_hz = 3000.0;
  double pzt_search_high_hz = 8000.0;
  // Nominal-model fits (as tests/plants/ieej_benchmark_test.cpp): VCM z^-1 N/D 2/4 with the two
  // rigid-body poles fixed, PZT z^-1 N/D 8/8, each over [10 Hz, band].
  double vcm_fit_band_hz = 3000.0;
  double pzt_fit_band_hz = 8000.0;
  int substeps = 10;               // plant steps per multirate-filter sample (benchmark: Ts/20)
  std::int64_t seed_offset = 0;    // added to every benchmark noise seed (0: its own records)
  double track_pitch_nm = 52.697;  // 482 kTPI, for the benchmark's "% of track" metric
};

// Where each key was set: the file (user file or the built-in paper.toml) and its line.
struct KeyLocation {
  std::string source;
  int line = 0;
};

struct CaseStudyConfig {
  // [plant]
  PlantModel plant = PlantModel::paper;
  double sample_rate_hz = 0.0;
  int m1 = 0;
  int m2 = 0;
  // [q1], [q2]
  QChannelConfig q1;
  QChannelConfig q2;
  // [constraints]
  double dc_db = 0.0;
  double nyquist_db = 0.0;
  double other_center_db = 0.0;  // |Q_i| bound at the other channel's centre
  // constraints.extra: bounds of every kind, as text ("KIND:HZ:DB", "KIND:F1-F2:DB") or as
  // tables { on, hz | band_hz, db } (config/bound_table.hpp; the older { [kind,] hz, db } too).
  std::vector<filters::FrequencyBound> extra_bounds;
  // [weights]
  double weight_scale = 0.0;
  double weight_floor = 0.0;
  // [disturbance] and [[disturbance.peak]]
  filters::DisturbanceProfile disturbance;
  // [simulation]
  int samples = 0;         // analysed PES record length
  int settle_samples = 0;  // simulated before the record (loop transient), not analysed
  int welch_segment_length = 0;
  double welch_overlap = 0.0;
  // [figure6]
  std::vector<double> fig6_vcm_centers_hz;
  std::vector<double> fig6_ma_centers_hz;
  // [output]
  bool figures = true;
  std::vector<FigureFormat> formats;
  int frequency_points = 0;
  double frequency_min_hz = 0.0;
  int time_trace_samples = 0;
  // [ieej]
  IeejConfig ieej;

  // Key -> where it was set ("q1.n_k" -> {"paper.toml", 17}).
  std::map<std::string, KeyLocation> locations;

  double sample_time() const { return 1.0 / sample_rate_hz; }
  // "FILE:LINE: key 'KEY'" for messages about a key found valid here but rejected later (an
  // infeasible Q specification, an unstable design). Falls back to "key 'KEY'".
  std::string locate(std::string_view key) const;
  // Cross-field checks (frequencies below Nyquist, Welch segment no longer than the record, ...),
  // run by the loaders; throws std::invalid_argument with locate(key).
  void validate() const;

 private:
  // The keys that belong to one plant model only (part of validate()).
  void validate_model_keys() const;
};

// The built-in default: experiments/configs/paper.toml as compiled in (every key required).
CaseStudyConfig default_case_study_config();
// Parse TOML text and overlay it on the built-in default. `source_name` is used in messages.
CaseStudyConfig parse_case_study_config(std::string_view text, std::string_view source_name);
// Read and parse a file (std::invalid_argument naming the path when it cannot be read).
CaseStudyConfig load_case_study_config(const std::filesystem::path& path);

// Drops the locations of the entries of constraints.extra ("constraints.extra[1]" and its fields),
// for a caller that replaces the list (a sweep's `constraints`).
void forget_extra_bound_locations(CaseStudyConfig& config);

// The built-in paper.toml text.
std::string_view builtin_paper_toml();

}  // namespace qshape::experiments
