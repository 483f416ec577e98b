#pragma once

// Plain SVG figures for the evaluation report: line charts, box plots and a
// heat map. SVG is text, so the engine can write figures without a GUI
// toolkit; the CLI rasterizes them to PNG (app/cli), the GUI shows the same
// numbers with Qt Charts.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace intentscope::eval {

struct Series {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;   ///< same length as x; non-finite values break the line
  std::string color;       ///< "#rrggbb"
  bool dashed = false;
};

struct LineChart {
  std::string title;
  std::string x_label;
  std::string y_label;
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
  std::vector<Series> series;
  std::vector<double> vertical_lines;  ///< e.g. the chosen window size
};

struct BoxGroup {
  std::string label;
  std::vector<double> values;  ///< one value per fold
  std::string color;
};

struct BoxPlot {
  std::string title;
  std::string y_label;
  double y_min = 0, y_max = 1;
  std::vector<BoxGroup> groups;  ///< drawn left to right
};

struct Heatmap {
  std::string title;
  std::vector<std::string> row_labels;  ///< truth
  std::vector<std::string> col_labels;  ///< prediction
  Eigen::MatrixXd values;               ///< in [0, 1], rows × cols
};

std::string RenderSvg(const LineChart& chart);
std::string RenderSvg(const BoxPlot& plot);
std::string RenderSvg(const Heatmap& map);

/// A categorical palette (10 colours, cycled).
std::string PaletteColor(int index);

}  // namespace intentscope::eval
