#include "support/sdplib_table.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

namespace qshape::bench {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// A ratio of times: numerator / denominator of two rows (NaN unless both were measured).
struct RatioColumn {
  std::string name;  // the column, e.g. "ratio_vs_csdp"
  std::string numerator;
  std::string denominator;
  std::string count_key;    // the JSON key of the number of problems in its geometric mean
  std::string description;  // for the log line
};

const std::vector<RatioColumn>& ratio_columns() {
  static const std::vector<RatioColumn> columns{
      {"ratio_vs_csdp", kQshape, kCsdp, "problems_compared_vs_csdp", "qshape / csdp"},
      {"ratio_vs_sdpa", kQshape, kSdpa, "problems_compared_vs_sdpa", "qshape / sdpa"},
      {"process_ratio_vs_csdp", kQshapeProcess, kCsdp, "problems_compared_process_vs_csdp",
       "qshape process / csdp"},
  };
  return columns;
}

const SdplibEntry* find(const std::map<std::string, SdplibEntry>& row, const std::string& solver) {
  const auto it = row.find(solver);
  return it == row.end() ? nullptr : &it->second;
}

double cpu_s(const std::map<std::string, SdplibEntry>& row, const std::string& solver) {
  const SdplibEntry* entry = find(row, solver);
  return entry ? entry->cpu_s : kNan;
}

double ratio(const std::map<std::string, SdplibEntry>& row, const RatioColumn& column) {
  return cpu_s(row, column.numerator) / cpu_s(row, column.denominator);
}

nlohmann::json json_number(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

std::string csv_number(double value) {
  if (!std::isfinite(value)) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

// A named field of a row, as a function of the row, for the CSV and the JSON at once.
struct Field {
  std::string name;
  std::string solver;
  enum class Kind { status, cpu_s, wall_s, max_rss_mb } kind;
};

const std::vector<Field>& entry_fields() {
  using K = Field::Kind;
  static const std::vector<Field> fields{
      {"qshape_status", kQshape, K::status},
      {"qshape_s", kQshape, K::cpu_s},
      {"csdp_s", kCsdp, K::cpu_s},
      {"sdpa_s", kSdpa, K::cpu_s},
      // Ratios come here in the CSV (the original column order); new columns follow them.
      {"csdp_status", kCsdp, K::status},
      {"csdp_rss_mb", kCsdp, K::max_rss_mb},
      {"sdpa_status", kSdpa, K::status},
      {"sdpa_rss_mb", kSdpa, K::max_rss_mb},
      {"qshape_process_status", kQshapeProcess, K::status},
      {"qshape_process_s", kQshapeProcess, K::cpu_s},
      {"qshape_process_wall_s", kQshapeProcess, K::wall_s},
      {"qshape_rss_mb", kQshapeProcess, K::max_rss_mb},
  };
  return fields;
}
constexpr std::size_t kFieldsBeforeRatios = 4;

// The field as JSON (null when absent) and as CSV text (empty when absent).
std::pair<nlohmann::json, std::string> field_value(const std::map<std::string, SdplibEntry>& row,
                                                   const Field& field) {
  const SdplibEntry* entry = find(row, field.solver);
  if (!entry) return {nullptr, ""};
  switch (field.kind) {
    case Field::Kind::status:
      return {entry->status, entry->status};
    case Field::Kind::cpu_s:
      return {json_number(entry->cpu_s), csv_number(entry->cpu_s)};
    case Field::Kind::wall_s:
      return {json_number(entry->wall_s), csv_number(entry->wall_s)};
    case Field::Kind::max_rss_mb:
      break;
  }
  return {json_number(entry->max_rss_mb), csv_number(entry->max_rss_mb)};
}

}  // namespace

void write_sdplib_table(const SdplibResults& results, const std::string& prefix,
                        std::ostream& log) {
  const std::string csv_path = prefix + ".csv", json_path = prefix + ".json";
  std::ofstream csv(csv_path);
  if (!csv) throw std::runtime_error(csv_path + ": cannot be written");
  const auto& fields = entry_fields();
  const auto& ratios = ratio_columns();
  csv << "problem";
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i == kFieldsBeforeRatios)
      for (std::size_t r = 0; r < 2; ++r) csv << "," << ratios[r].name;
    csv << "," << fields[i].name;
  }
  for (std::size_t r = 2; r < ratios.size(); ++r) csv << "," << ratios[r].name;
  csv << "\n";

  nlohmann::json rows = nlohmann::json::array();
  std::vector<std::pair<double, int>> log_sums(ratios.size());  // (sum of log ratio, count)
  for (const auto& [problem, row] : results) {
    nlohmann::json json_row{{"problem", problem}};
    std::vector<std::string> csv_ratios;
    for (std::size_t r = 0; r < ratios.size(); ++r) {
      const double value = ratio(row, ratios[r]);
      json_row[ratios[r].name] = json_number(value);
      csv_ratios.push_back(csv_number(value));
      if (std::isfinite(value) && value > 0) {
        log_sums[r].first += std::log(value);
        ++log_sums[r].second;
      }
    }
    csv << problem;
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (i == kFieldsBeforeRatios) csv << "," << csv_ratios[0] << "," << csv_ratios[1];
      auto [json_value, csv_text] = field_value(row, fields[i]);
      json_row[fields[i].name] = std::move(json_value);
      csv << "," << csv_text;
    }
    for (std::size_t r = 2; r < ratios.size(); ++r) csv << "," << csv_ratios[r];
    csv << "\n";
    for (const auto& [solver, entry] : row)  // JSON only: the interior-point iterations
      if (entry.iterations >= 0) json_row[solver + "_iterations"] = entry.iterations;
    rows.push_back(json_row);
  }

  nlohmann::json table{
      {"time", "CPU seconds per solve (see sdplib_bench.cpp)"},
      {"memory", "peak resident set size of the child process, MiB (rusage ru_maxrss)"},
      {"rows", rows}};
  for (std::size_t r = 0; r < ratios.size(); ++r) {
    const auto [sum, count] = log_sums[r];
    if (count == 0) continue;
    const double geomean = std::exp(sum / count);
    table["geometric_mean_" + ratios[r].name] = geomean;
    table[ratios[r].count_key] = count;
    log << "geometric mean time ratio " << ratios[r].description << " = " << geomean << " over "
        << count << " problems" << (r == 0 ? " (target <= 1.0)" : "") << "\n";
  }
  std::ofstream json(json_path);
  if (!json) throw std::runtime_error(json_path + ": cannot be written");
  json << table.dump(2) << "\n";
  log << "wrote " << json_path << " and " << csv_path << "\n";
}

}  // namespace qshape::bench
