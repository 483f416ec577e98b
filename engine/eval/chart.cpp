#include "engine/eval/chart.h"

#include <cmath>

#include <fmt/format.h>

#include "engine/common/csv_cell.h"

namespace intentscope::eval {
namespace {

std::string Quoted(const std::string& cell) { return CsvCell(cell); }

// Shortest text that reads back as the same double; a gap stays empty.
std::string Number(double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); }

std::string Csv(const LineChart& c) {
  std::string out = "series,x,y\n";
  for (const Series& s : c.series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      out += fmt::format("{},{},{}\n", Quoted(s.label), Number(s.x[i]), Number(s.y[i]));
  return out;
}

std::string Csv(const BoxPlot& b) {
  std::string out = "group,value\n";
  for (const BoxGroup& g : b.groups)
    for (double v : g.values) out += fmt::format("{},{}\n", Quoted(g.label), Number(v));
  return out;
}

std::string Csv(const BarChart& b) {
  std::string out = "group,category,series,value\n";
  for (const BarSeries& s : b.series)
    for (std::size_t k = 0; k < b.categories.size() && k < s.values.size(); ++k) {
      if (!std::isfinite(s.values[k])) continue;  // no bar drawn there
      out += fmt::format("{},{},{},{}\n", Quoted(b.categories[k].group), Quoted(b.categories[k].label), Quoted(s.label),
                         Number(s.values[k]));
    }
  return out;
}

std::string Csv(const Heatmap& m) {
  std::string out = "row,column,value\n";
  for (Eigen::Index r = 0; r < m.values.rows(); ++r)
    for (Eigen::Index k = 0; k < m.values.cols(); ++k) {
      const auto label = [](const std::vector<std::string>& labels, Eigen::Index i) {
        return static_cast<std::size_t>(i) < labels.size() ? labels[static_cast<std::size_t>(i)] : std::to_string(i);
      };
      out += fmt::format("{},{},{}\n", Quoted(label(m.row_labels, r)), Quoted(label(m.col_labels, k)),
                         Number(m.values(r, k)));
    }
  return out;
}

}  // namespace

std::string RenderSvg(const Chart& chart, const FigureStyle& style) {
  return std::visit([&](const auto& c) { return RenderSvg(c, style); }, chart);
}

std::string ChartToCsv(const Chart& chart) {
  return std::visit([](const auto& c) { return Csv(c); }, chart);
}

const std::string& ChartTitle(const Chart& chart) {
  return std::visit([](const auto& c) -> const std::string& { return c.title; }, chart);
}

}  // namespace intentscope::eval
