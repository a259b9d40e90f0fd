#pragma once
// The ratio table of sdplib_bench: per problem, the time, status and peak memory of each solver,
// the ratios qshape / other and their geometric means, written as PREFIX.csv and PREFIX.json.
#include <limits>
#include <map>
#include <ostream>
#include <string>

namespace qshape::bench {

// One solver on one problem. Times and memory are NaN when not measured (the solver did not run,
// timed out or could not be started).
struct SdplibEntry {
  // qshape: its SolverStatus name; CSDP/SDPA: the solver's own (external_sdp_solver.hpp);
  // a child that did not exit: "timed_out", "signalled" or "spawn_failed".
  std::string status;
  double cpu_s = std::numeric_limits<double>::quiet_NaN();
  double wall_s = std::numeric_limits<double>::quiet_NaN();
  double max_rss_mb = std::numeric_limits<double>::quiet_NaN();  // children only; MiB (2^20 B)
  int iterations = -1;
};

// The solvers of the table, as keys of SdplibResults.
inline constexpr const char* kQshape = "qshape";                 // solve() in this process
inline constexpr const char* kQshapeProcess = "qshape_process";  // `qshape solve --json FILE`
inline constexpr const char* kCsdp = "csdp";
inline constexpr const char* kSdpa = "sdpa";

// problem -> solver -> entry. A problem appears when any of its rows ran.
using SdplibResults = std::map<std::string, std::map<std::string, SdplibEntry>>;

// Writes PREFIX.csv and PREFIX.json and prints the geometric means and the file names to `log`.
// CSV columns: problem, qshape_status, qshape_s, csdp_s, sdpa_s, ratio_vs_csdp, ratio_vs_sdpa,
// then csdp_status, csdp_rss_mb, sdpa_status, sdpa_rss_mb, qshape_process_status,
// qshape_process_s, qshape_process_wall_s, qshape_rss_mb, process_ratio_vs_csdp; an empty field
// where nothing was measured. Throws std::runtime_error naming a file that cannot be written.
void write_sdplib_table(const SdplibResults& results, const std::string& prefix, std::ostream& log);

}  // namespace qshape::bench
