#pragma once
// The fields of `qshape qfilter`, set by its options (qfilter_command.cpp) and by a --spec TOML
// file (qfilter_spec_file.hpp). Defaults are the command line's.
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "qshape/filters/qdesign/frequency_bound.hpp"

namespace qshape::cli {

struct QFilterArguments {
  // NaN / -1: not given (required, on the command line or in --spec).
  double fs = std::numeric_limits<double>::quiet_NaN();
  double f0 = std::numeric_limits<double>::quiet_NaN();
  double bw = std::numeric_limits<double>::quiet_NaN();
  double alpha = std::numeric_limits<double>::quiet_NaN();
  int m = -1;
  int nk = -1;
  std::vector<std::string> constraints;  // --constraint "[KIND:]HZ:DB"
  std::vector<std::string> bands;        // --band "ON:F1-F2:DB"
  std::string constraints_file;
  std::string spec_file;  // --spec FILE.toml
  // Bounds read from the --spec file (used when the command line gives none) and where each
  // was written ("spec.toml:12: bound[2]").
  std::vector<filters::FrequencyBound> file_bounds;
  std::vector<std::string> file_bound_sources;
  // Filled by make_spec: where each constraint of the spec came from, for error messages.
  std::vector<std::string> constraint_sources;
  std::string objective = "k";
  std::string method = "optimal";
  std::string backend = "structured";  // structured (reduced form) or generic (P form)
  std::string direction;               // hkm, nt, or empty: QFilterDirection::automatic
  std::string export_sdpa;
  std::string export_form = "p";  // p or reduced
  std::string verify = "auto";    // auto or full (VerificationLevel)
  std::string frequency_response;
  int points = 2000;
  int search_nk = -1;  // >= 0: on infeasibility, search the smallest feasible nk up to this
  bool json = false;
  bool verbose = false;  // the engine's iteration log on stderr from the start
  // Option -> where the --spec file set it ("--fs" -> "spec.toml:3: fs"), so that a message
  // about a value names the file and line instead of the option.
  std::map<std::string, std::string> origins;
};

}  // namespace qshape::cli
