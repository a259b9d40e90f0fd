#pragma once
// Figures through gnuplot: a Figure describes panels of line plots over the columns of a
// DataTable; write_figure() writes <name>.csv (the data), <name>.gp (a standalone gnuplot script
// reading that CSV, so `cd DIR && gnuplot NAME.gp` regenerates the figure) and renders
// <name>.png (pngcairo) and/or <name>.svg.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "config/case_study_config.hpp"
#include "plot/data_table.hpp"

namespace qshape::experiments {

enum class LineDash { solid, dashed, dotted, dash_dot };

struct PlotSeries {
  std::string column;  // y column of the table
  std::string label;   // legend entry
  LineDash dash = LineDash::solid;
  double line_width = 2.0;
  std::optional<int> color_index{};  // gnuplot linecolor index; default: the series' position
};

// The axis labels every frequency-response figure shares.
inline const std::string kFrequencyAxisLabel = "Frequency [Hz]";
inline const std::string kMagnitudeAxisLabel = "Magnitude [dB]";

struct PlotAxis {
  std::string label;  // e.g. kFrequencyAxisLabel
  bool log_scale = false;
  std::optional<double> min{};
  std::optional<double> max{};
};

struct PlotPanel {
  std::string title;
  std::string x_column;  // x values shared by the panel's series
  PlotAxis x;
  PlotAxis y;
  std::vector<PlotSeries> series;
  std::string legend_position = "top right";  // gnuplot `set key` position, or "off"
  // Vertical reference lines (e.g. the Q centres), drawn grey and dashed.
  std::vector<double> vertical_markers;
};

struct Figure {
  std::string name;               // base file name, [A-Za-z0-9_-]+
  std::string title;              // overall title (multiplot), may be empty
  std::vector<PlotPanel> panels;  // stacked top to bottom
  int width_px = 960;
  int panel_height_px = 420;
  // Throws std::invalid_argument naming the field ("panels[1].series[0].column", ...) for an
  // invalid name, no panels, a series without a column of `table`, or a log axis over
  // non-positive data.
  void validate(const DataTable& table) const;
};

// The gnuplot script for `figure`, reading "<name>.csv" from the current directory and writing
// the outputs named by the variables out_png / out_svg (defaults "<name>.png", "<name>.svg").
std::string gnuplot_script(const Figure& figure, const std::vector<FigureFormat>& formats);

// Writes the CSV and script atomically and runs gnuplot in `directory` (the images are rendered
// to temporary names and renamed). Returns the written files relative to `directory`, data and
// script first. Throws std::runtime_error with gnuplot's stderr when gnuplot fails or is missing.
std::vector<std::filesystem::path> write_figure(const Figure& figure, const DataTable& table,
                                                const std::vector<FigureFormat>& formats,
                                                const std::filesystem::path& directory);

// Only the CSV (for curves without a figure). Returns the relative file name.
std::filesystem::path write_table(const std::string& name, const DataTable& table,
                                  const std::filesystem::path& directory);

}  // namespace qshape::experiments
