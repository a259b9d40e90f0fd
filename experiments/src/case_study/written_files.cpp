#include "case_study/written_files.hpp"

#include <sstream>
#include <stdexcept>

#include "case_study/case_study_errors.hpp"

namespace qshape::experiments {

void emit_figure(const CaseStudyConfig& config, const Figure& figure, const DataTable& table,
                 const std::filesystem::path& out_dir, WrittenFiles& written) {
  if (!config.figures) {
    written.data_files.push_back(write_table(figure.name, table, out_dir).string());
    return;
  }
  for (const auto& file : write_figure(figure, table, config.formats, out_dir)) {
    const std::string ext = file.extension().string();
    if (ext == ".png" || ext == ".svg") {
      written.figures.push_back(file.string());
    } else {
      written.data_files.push_back(file.string());
    }
  }
}

void rethrow_with_outputs(std::string_view stage, const WrittenFiles& written,
                          const std::filesystem::path& out_dir, std::string_view not_written) {
  std::ostringstream note;
  const std::size_t n = written.figures.size() + written.data_files.size();
  if (n == 0) {
    note << " Nothing was written to " << out_dir.string() << ".";
  } else {
    note << " Written to " << out_dir.string() << " before the failure (" << n << " files):";
    for (const auto& f : written.data_files) note << " " << f;
    for (const auto& f : written.figures) note << " " << f;
    note << ". Not written: " << not_written << ".";
  }
  const std::string prefix = stage.empty() ? std::string() : std::string(stage) + ": ";
  try {
    throw;
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(e.what()) + note.str());
  } catch (const CaseStudyNumericalError& e) {
    throw CaseStudyNumericalError(prefix + e.what() + note.str());
  } catch (const std::exception& e) {
    throw std::runtime_error(prefix + e.what() + note.str());
  }
}

}  // namespace qshape::experiments
