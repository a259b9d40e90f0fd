#include "sweep/sweep_output.hpp"

#include <algorithm>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "plot/atomic_file.hpp"
#include "sweep/bound_parameter.hpp"

namespace qshape::experiments {
namespace {

std::string csv_cell(const nlohmann::json& value) {
  if (value.is_null()) return "";
  if (value.is_number_float()) return fmt::format("{:.17g}", value.get<double>());
  if (value.is_number() || value.is_boolean()) return value.dump();
  std::string text = value.is_string() ? value.get<std::string>() : value.dump();
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char ch : text) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return quoted + "\"";
}

// An axis cell; the bounds of `constraints` (both bases) in their text form, "q:3000:-20
// sensitivity:500:-6", which reads back entry by entry with parse_frequency_bound.
std::string axis_cell(const std::string& axis, const nlohmann::json& value) {
  if (axis == "constraints" && value.is_array()) {
    try {
      return csv_cell(frequency_bounds_text(frequency_bounds_of(axis, value)));
    } catch (const std::invalid_argument&) {
      // A value the point rejected: as written.
    }
  }
  return csv_cell(value);
}

void for_each_json_line(const std::filesystem::path& path,
                        const std::function<void(const nlohmann::json&, int)>& visit) {
  std::ifstream in(path);
  if (!in) return;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    // A kill can leave a torn last line: skip what does not parse.
    auto j = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (!j.is_discarded()) visit(j, number);
  }
}

}  // namespace

nlohmann::json SweepRow::to_json() const {
  return {{"index", index}, {"hash", hash},       {"status", status},
          {"axes", axes},   {"metrics", metrics}, {"message", message}};
}

SweepRow SweepRow::from_json(const nlohmann::json& j) {
  try {
    SweepRow row;
    row.index = j.at("index").get<long long>();
    row.hash = j.at("hash").get<std::string>();
    row.status = j.at("status").get<std::string>();
    row.message = j.value("message", std::string());
    row.axes = j.at("axes");
    row.metrics = j.at("metrics");
    return row;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("sweep row: ") + e.what());
  }
}

nlohmann::json SweepManifest::to_json() const {
  return {{"name", name},
          {"base", base},
          {"content_hash", content_hash},
          {"total_points", total_points},
          {"shard", shard.to_string()},
          {"axes", axes},
          {"metrics", metrics}};
}

SweepManifest SweepManifest::from_json(const nlohmann::json& j, const std::string& source) {
  try {
    SweepManifest m;
    m.name = j.at("name").get<std::string>();
    m.base = j.at("base").get<std::string>();
    m.content_hash = j.at("content_hash").get<std::string>();
    m.total_points = j.at("total_points").get<long long>();
    m.shard = parse_shard(j.at("shard").get<std::string>());
    m.axes = j.at("axes").get<std::vector<std::string>>();
    m.metrics = j.at("metrics").get<std::vector<std::string>>();
    return m;
  } catch (const std::exception& e) {
    throw std::invalid_argument(source + ": not a sweep manifest: " + e.what());
  }
}

SweepManifest make_manifest(const SweepSpec& spec, long long total_points, const Shard& shard) {
  SweepManifest m;
  m.name = spec.name;
  m.base = spec.base;
  m.content_hash = spec.content_hash;
  m.total_points = total_points;
  m.shard = shard;
  for (const auto& axis : spec.axes) m.axes.push_back(axis.name);
  m.metrics = spec.metrics;
  return m;
}

SweepManifest read_manifest(const std::filesystem::path& directory) {
  const auto path = directory / "sweep.json";
  std::ifstream in(path);
  if (!in)
    throw std::invalid_argument(path.string() + ": no sweep manifest (not a sweep directory)");
  auto j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) throw std::invalid_argument(path.string() + ": malformed JSON");
  return SweepManifest::from_json(j, path.string());
}

std::map<std::string, SweepRow> read_finished_rows(const std::filesystem::path& directory) {
  std::map<std::string, SweepRow> rows;
  for (const char* name : {"points.jsonl", "progress.jsonl"}) {
    for_each_json_line(directory / name, [&](const nlohmann::json& j, int) {
      try {
        auto row = SweepRow::from_json(j);
        rows[row.hash] = std::move(row);
      } catch (const std::invalid_argument&) {
        // A torn or foreign line is not a finished point.
      }
    });
  }
  return rows;
}

void write_result_files(const std::filesystem::path& directory, const SweepManifest& manifest,
                        std::vector<SweepRow> rows) {
  std::sort(rows.begin(), rows.end(),
            [](const SweepRow& a, const SweepRow& b) { return a.index < b.index; });
  std::string jsonl;
  for (const auto& row : rows) jsonl += row.to_json().dump() + "\n";
  std::string csv = "index,hash,status";
  for (const auto& axis : manifest.axes) csv += "," + csv_cell(axis);
  for (const auto& metric : manifest.metrics) csv += "," + csv_cell(metric);
  csv += ",message\n";
  for (const auto& row : rows) {
    csv += std::to_string(row.index) + "," + row.hash + "," + csv_cell(row.status);
    for (const auto& axis : manifest.axes)
      csv += "," + axis_cell(axis, row.axes.contains(axis) ? row.axes[axis] : nlohmann::json());
    for (const auto& metric : manifest.metrics)
      csv += "," + csv_cell(row.metrics.contains(metric) ? row.metrics[metric] : nlohmann::json());
    csv += "," + csv_cell(row.message) + "\n";
  }
  write_file_atomically(directory / "points.jsonl", jsonl);
  write_file_atomically(directory / "points.csv", csv);
}

std::vector<SweepRow> read_result_rows(const std::filesystem::path& directory) {
  const auto path = directory / "points.jsonl";
  if (!std::filesystem::exists(path))
    throw std::invalid_argument(path.string() + ": missing (is the sweep complete?)");
  std::vector<SweepRow> rows;
  for_each_json_line(path, [&](const nlohmann::json& j, int line) {
    try {
      rows.push_back(SweepRow::from_json(j));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("{}:{}: {}", path.string(), line, e.what()));
    }
  });
  std::sort(rows.begin(), rows.end(),
            [](const SweepRow& a, const SweepRow& b) { return a.index < b.index; });
  return rows;
}

void merge_sweeps(const std::vector<std::filesystem::path>& shard_directories,
                  const std::filesystem::path& out) {
  if (shard_directories.empty()) throw std::invalid_argument("sweep merge: no directories given");
  const SweepManifest first = read_manifest(shard_directories.front());
  std::set<int> shards_seen;
  std::map<long long, SweepRow> rows;
  for (const auto& dir : shard_directories) {
    const SweepManifest m = read_manifest(dir);
    if (m.content_hash != first.content_hash)
      throw std::invalid_argument(dir.string() + ": belongs to another sweep (hash " +
                                  m.content_hash + ", expected " + first.content_hash + ")");
    if (m.shard.count != first.shard.count)
      throw std::invalid_argument(dir.string() + ": shard " + m.shard.to_string() +
                                  " does not match the shard count of " +
                                  shard_directories.front().string());
    if (!shards_seen.insert(m.shard.index).second)
      throw std::invalid_argument(dir.string() + ": shard " + m.shard.to_string() + " given twice");
    for (auto& row : read_result_rows(dir)) {
      const long long index = row.index;
      if (!rows.emplace(index, std::move(row)).second)
        throw std::invalid_argument(dir.string() + ": point " + std::to_string(index) +
                                    " appears in two shards");
    }
  }
  if (static_cast<int>(shards_seen.size()) != first.shard.count)
    throw std::invalid_argument(
        fmt::format("sweep merge: {} of {} shards given", shards_seen.size(), first.shard.count));
  if (static_cast<long long>(rows.size()) != first.total_points)
    throw std::invalid_argument(
        fmt::format("sweep merge: {} of {} points present", rows.size(), first.total_points));
  std::filesystem::create_directories(out);
  SweepManifest merged = first;
  merged.shard = Shard{};
  write_file_atomically(out / "sweep.json", merged.to_json().dump(2) + "\n");
  std::vector<SweepRow> all;
  for (auto& [index, row] : rows) all.push_back(std::move(row));
  write_result_files(out, merged, std::move(all));
}

}  // namespace qshape::experiments
