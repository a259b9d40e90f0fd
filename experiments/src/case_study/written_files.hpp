#pragma once
// What a case study has written so far, so that a failure can say which files exist (nothing
// is written half-way without saying so). Shared by the paper and the IEEJ case.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "config/case_study_config.hpp"
#include "plot/gnuplot_figure.hpp"

namespace qshape::experiments {

struct WrittenFiles {
  std::vector<std::string> figures;     // images, relative to the output directory
  std::vector<std::string> data_files;  // CSV and gnuplot scripts
};

// Writes a figure in config.formats (or only its table when config.figures is off) and records
// the files.
void emit_figure(const CaseStudyConfig& config, const Figure& figure, const DataTable& table,
                 const std::filesystem::path& out_dir, WrittenFiles& written);

// Re-throws the current exception, keeping its kind (invalid_argument, CaseStudyNumericalError,
// else runtime_error), with the list of files already written and what was not; `stage`, when
// not empty, prefixes the numerical and runtime messages.
[[noreturn]] void rethrow_with_outputs(std::string_view stage, const WrittenFiles& written,
                                       const std::filesystem::path& out_dir,
                                       std::string_view not_written);

}  // namespace qshape::experiments
