#pragma once

// A figure as data: one of the four chart kinds of svg_figure.h, drawn at any
// size (a figure exported at 85 mm is laid out again at 85 mm, its type sizes
// kept, not scaled) and written as the CSV of exactly what it draws — so an
// exported figure can carry its numbers beside it.

#include <string>
#include <variant>
#include <vector>

#include "engine/eval/svg_figure.h"

namespace intentscope::eval {

using Chart = std::variant<LineChart, BoxPlot, BarChart, Heatmap>;

/// A chart with its file stem ("confusion_matrix") and its default size.
struct NamedChart {
  std::string name;
  Chart chart;
  FigureStyle style;
};

std::string RenderSvg(const Chart& chart, const FigureStyle& style = {});

/// The chart's data in long form, one drawn value per row, RFC 4180 quoting,
/// a header naming the columns — line chart: series,x,y; box plot:
/// group,value; bar chart: group,category,series,value; heat map:
/// row,column,value. Non-finite values (gaps) are written as empty cells.
std::string ChartToCsv(const Chart& chart);

/// The chart's title (what a figure list shows).
const std::string& ChartTitle(const Chart& chart);

}  // namespace intentscope::eval
