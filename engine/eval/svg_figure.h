#pragma once

// The figures of the evaluation report as SVG: line charts, box plots, bar
// charts and a heat map, laid out for a paper — IEEE one column (3.5 in) or
// two columns (7.16 in) wide — with a title, axis titles with units, a legend
// and, for the heat map, a colour bar. This is Intentscope's one figure
// implementation: the CLI writes these SVGs and rasterizes them
// (app/cli/svg_raster.h); the desktop tool's analysis views are to show the
// same SVGs (docs/REPORT.md "Figures" says why this and not Qt Charts).
//
// Geometry: 1 SVG user unit = 1 pt (1/72 in); the root's width and height are
// in inches, so a figure placed at its natural size has the font sizes of
// FigureStyle. Every element lies inside the canvas (clamped where data
// exceed the axis range). Text is set in DejaVu Sans and every layout
// decision measures it with the font's advance widths (TextWidth), so no
// label is cut off or overlaps where DejaVu Sans, or a narrower face
// (Liberation Sans, Helvetica, Arial), renders it.
//
// Hit testing: the data marks carry ids, so a view can find the mark under
// the cursor with QSvgRenderer::boundsOnElement(id): heat-map cells
// "cell-<row>-<col>", bars "bar-<series>-<category>", boxes "box-<group>",
// box-plot values "point-<group>-<k>", line-chart markers
// "marker-<series>-<k>" (indices into the figure's own vectors); the axis
// titles are "x-title" and "y-title", the colour bar "colorbar".

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace intentscope::eval {

inline constexpr double kOneColumnIn = 3.5;   ///< IEEE single-column figure width
inline constexpr double kTwoColumnIn = 7.16;  ///< IEEE double-column figure width
inline constexpr const char* kFigureFont = "DejaVu Sans";

/// Size and type sizes of a figure. All sizes in pt except the canvas (in).
struct FigureStyle {
  double width_in = kOneColumnIn;
  /// 0: the height follows from the content (the plot area 0.6 of its width,
  /// 80–150 pt; a heat map's cells square, as wide as the width allows).
  /// Otherwise the plot area takes what the texts leave; where that is too
  /// little (a plot under 40 pt, heat-map rows narrower than their labels)
  /// the canvas is taller than asked.
  double height_in = 0;
  double title_pt = 9;  ///< bold
  double text_pt = 8;   ///< axis titles, colour-bar title
  double small_pt = 7;  ///< subtitle, tick labels, legend, category labels
  double tiny_pt = 6;   ///< values written on marks (heat-map cells, bars)
};

/// Width in pt of `utf8` set in DejaVu Sans (Book, or Bold) at `size_pt`: the
/// sum of the font's advance widths (DejaVu Sans 2.37; kerning, which only
/// narrows, is ignored). A character outside the table (ASCII, Latin-1 letters,
/// − – — Δ σ → ↔ × ≤ ≥ ± · …) counts 1 em.
double TextWidth(std::string_view utf8, double size_pt, bool bold = false);

enum class Marker { kNone, kCircle, kSquare };

struct Series {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;  ///< same length as x; a non-finite value breaks the line
  std::string color;      ///< "#rrggbb"
  bool dashed = false;
  Marker marker = Marker::kNone;  ///< drawn at every finite point
};

/// A vertical line at a data x, labeled at the bottom of the plot.
struct ReferenceLine {
  double at = 0;
  std::string label;
};

struct LineChart {
  std::string title;
  std::string subtitle;  ///< one line under the title: data set, rule, …
  std::string x_label;   ///< axis titles, with their units ("window Δt [s]")
  std::string y_label;
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
  std::vector<Series> series;  ///< each one legend entry
  std::vector<ReferenceLine> vertical_lines;
};

/// What a colour means (a legend entry drawn as a filled square).
struct LegendKey {
  std::string label;
  std::string color;
};

struct BoxGroup {
  std::string label;
  std::vector<double> values;  ///< e.g. one value per fold
  std::string color;
};

/// Groups with ≥ 3 values are drawn as a box (quartiles, linearly
/// interpolated), a median line and whiskers from the box to the minimum and
/// the maximum; every value is drawn as a dot as well, so a group with one or
/// two values is its dots alone.
struct BoxPlot {
  std::string title;
  std::string subtitle;
  std::string x_label;
  std::string y_label;
  double y_min = 0, y_max = 1;
  std::vector<BoxGroup> groups;           ///< left to right
  std::vector<LegendKey> legend;          ///< what the group colours mean
  std::string value_label = "one value";  ///< legend entry of a dot
};

/// A category on the x axis of a bar chart; consecutive categories with the
/// same non-empty `group` get the group's label under theirs, and a gap from
/// the next group.
struct BarCategory {
  std::string label;
  std::string group;
};

struct BarSeries {
  std::string label;
  std::string color;           ///< fill; "#ffffff" gives an outlined bar
  std::vector<double> values;  ///< one per category; non-finite: no bar there
};

/// Single values as bars: in each category the series with a value stand side
/// by side (centred), in series order, each with its value written above it
/// when it fits.
struct BarChart {
  std::string title;
  std::string subtitle;
  std::string x_label;
  std::string y_label;
  double y_min = 0, y_max = 1;
  std::vector<BarCategory> categories;
  std::vector<BarSeries> series;  ///< each one legend entry
  int value_decimals = 0;         ///< of the values above the bars; −1: none written
};

/// A row-normalized matrix: cells coloured by value on a white-to-blue scale
/// with a colour bar, each cell's value written in percent (none below 0.5 %).
struct Heatmap {
  std::string title;
  std::string subtitle;
  std::string row_title = "true class";
  std::string col_title = "predicted class";
  std::string colorbar_title = "share of the row [%]";
  std::vector<std::string> row_labels;
  std::vector<std::string> col_labels;
  /// Optional "#rrggbb" per row / column (e.g. the scene's object colours): a
  /// swatch of it beside the label, and the label set in it, darkened where
  /// needed to stay legible on white (contrast ≥ 4.5:1, WCAG AA).
  std::vector<std::string> row_colors, col_colors;
  Eigen::MatrixXd values;  ///< rows × cols, in [0, 1] (clamped)
};

std::string RenderSvg(const LineChart& chart, const FigureStyle& style = {});
std::string RenderSvg(const BoxPlot& plot, const FigureStyle& style = {});
std::string RenderSvg(const BarChart& chart, const FigureStyle& style = {});
std::string RenderSvg(const Heatmap& map, const FigureStyle& style = {});

/// The Okabe–Ito palette (8 colours, distinguishable with colour-vision
/// deficiencies), cycled: blue, orange, sky blue, vermillion, green, purple,
/// yellow, black.
std::string PaletteColor(int index);

}  // namespace intentscope::eval
