#pragma once
// A parameter sweep, read from a small TOML file (`qshape sweep SWEEP.toml`):
//
//     name = "fig6"
//     base = "qfilter"            # the experiment each point runs: "qfilter" or "run"
//     combine = "product"         # "product" (Cartesian, last axis fastest) or "zip"
//     metrics = ["gamma", "depth_db"]
//     [parameters]                # fixed parameters of the base experiment
//     nk = 32
//     [axes]                      # each axis is a list or a range of one parameter
//     f0_hz = { from = 300, to = 4000, step = 100 }   # inclusive
//     m = [1, 2]
//     bw_hz = { from = 100, to = 1000, count = 10, scale = "log" }
//
// Errors throw std::invalid_argument as "FILE:LINE: key 'axes.f0_hz': what to change".
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace qshape::experiments {

enum class AxisCombination { product, zip };

struct SweepAxis {
  std::string name;                    // a parameter of the base experiment
  std::vector<nlohmann::json> values;  // at least one
  int line = 0;                        // where it was defined, for later messages
};

// What a base experiment accepts: parameter names with their defaults, and the metrics it can
// record. The sweep loader checks axes, parameters and metrics against it.
struct ExperimentDescriptor {
  std::string base;                   // "qfilter", "run"
  nlohmann::json default_parameters;  // object: name -> default value
  std::vector<std::string> metrics;
  std::vector<std::string> default_metrics;
};

struct SweepSpec {
  std::string name;
  std::string base;
  AxisCombination combine = AxisCombination::product;
  nlohmann::json parameters = nlohmann::json::object();  // defaults overlaid by [parameters]
  std::map<std::string, int> parameter_lines;            // [parameters] key -> its line
  std::vector<SweepAxis> axes;
  std::vector<std::string> metrics;
  std::string source;               // file name used in messages
  std::filesystem::path directory;  // directory of the sweep file (relative config paths)
  // FNV-1a hash of the canonical sweep content: shards of the same sweep share it.
  std::string content_hash;
};

// The descriptor of a base experiment by name; std::invalid_argument for an unknown name.
using DescriptorLookup = ExperimentDescriptor (*)(std::string_view base);

SweepSpec parse_sweep_spec(std::string_view text, std::string_view source_name,
                           DescriptorLookup lookup);
SweepSpec load_sweep_spec(const std::filesystem::path& path, DescriptorLookup lookup);

// 64-bit FNV-1a of the text, as 16 lower-case hex digits.
std::string fnv1a_hex(std::string_view text);

}  // namespace qshape::experiments
