#include "engine/eval/svg_figure.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace intentscope::eval {
namespace {

constexpr double kWidth = 640, kHeight = 420;
constexpr double kLeft = 70, kRight = 170, kTop = 40, kBottom = 60;  // margins; legend on the right

std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string Header(double w, double h, const std::string& title) {
  return fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"DejaVu Sans, sans-serif\" font-size=\"12\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"{2}\" y=\"22\" text-anchor=\"middle\" font-size=\"14\" font-weight=\"bold\">{3}</text>\n",
      w, h, w / 2, Escape(title));
}

// Maps data to pixels inside the plot area.
struct Frame {
  double x0, x1, y0, y1;
  double px(double x) const { return kLeft + (x - x0) / (x1 - x0) * (kWidth - kLeft - kRight); }
  double py(double y) const { return kHeight - kBottom - (y - y0) / (y1 - y0) * (kHeight - kTop - kBottom); }
};

std::string NiceNumber(double v) {
  if (std::abs(v) < 1e-12) return "0";
  return fmt::format("{:g}", std::round(v * 1e6) / 1e6);
}

std::string Axes(const Frame& f, const std::string& x_label, const std::string& y_label, bool x_ticks) {
  std::string s;
  const double left = kLeft, right = kWidth - kRight, top = kTop, bottom = kHeight - kBottom;
  s += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#444\"/>\n", left,
                   top, right - left, bottom - top);
  for (int i = 0; i <= 5; ++i) {
    const double y = f.y0 + (f.y1 - f.y0) * i / 5;
    s += fmt::format("<line x1=\"{0}\" x2=\"{1}\" y1=\"{2:.1f}\" y2=\"{2:.1f}\" stroke=\"#ddd\"/>"
                     "<text x=\"{3}\" y=\"{4:.1f}\" text-anchor=\"end\">{5}</text>\n",
                     left, right, f.py(y), left - 6, f.py(y) + 4, NiceNumber(y));
    if (x_ticks) {
      const double x = f.x0 + (f.x1 - f.x0) * i / 5;
      s += fmt::format("<text x=\"{:.1f}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", f.px(x), bottom + 16,
                       NiceNumber(x));
    }
  }
  s += fmt::format("<text x=\"{:.1f}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", (left + right) / 2,
                   kHeight - 18, Escape(x_label));
  s += fmt::format("<text transform=\"translate(18,{:.1f}) rotate(-90)\" text-anchor=\"middle\">{}</text>\n",
                   (top + bottom) / 2, Escape(y_label));
  return s;
}

std::string LegendEntry(int i, const std::string& label, const std::string& color, bool dashed) {
  const double x = kWidth - kRight + 12, y = kTop + 10 + 18 * i;
  return fmt::format(
      "<line x1=\"{0}\" x2=\"{1}\" y1=\"{2}\" y2=\"{2}\" stroke=\"{3}\" stroke-width=\"2.5\"{4}/>"
      "<text x=\"{5}\" y=\"{6}\">{7}</text>\n",
      x, x + 22, y, color, dashed ? " stroke-dasharray=\"5,3\"" : "", x + 28, y + 4, Escape(label));
}

double Quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace

std::string PaletteColor(int index) {
  static constexpr const char* kPalette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                             "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  return kPalette[index % 10];
}

std::string RenderSvg(const LineChart& c) {
  const Frame f{c.x_min, c.x_max, c.y_min, c.y_max};
  std::string s = Header(kWidth, kHeight, c.title) + Axes(f, c.x_label, c.y_label, true);
  for (double x : c.vertical_lines)
    s += fmt::format("<line x1=\"{0:.1f}\" x2=\"{0:.1f}\" y1=\"{1}\" y2=\"{2}\" stroke=\"#999\" "
                     "stroke-dasharray=\"3,3\"/>\n",
                     f.px(x), kTop, kHeight - kBottom);
  for (std::size_t i = 0; i < c.series.size(); ++i) {
    const Series& se = c.series[i];
    std::string path;
    bool pen_down = false;
    for (std::size_t k = 0; k < se.x.size() && k < se.y.size(); ++k) {
      if (!std::isfinite(se.y[k])) {
        pen_down = false;
        continue;
      }
      path += fmt::format("{}{:.1f},{:.1f} ", pen_down ? "L" : "M", f.px(se.x[k]), f.py(se.y[k]));
      pen_down = true;
    }
    s += fmt::format("<path d=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\"{}/>\n", path, se.color,
                     se.dashed ? " stroke-dasharray=\"5,3\"" : "");
    s += LegendEntry(static_cast<int>(i), se.label, se.color, se.dashed);
  }
  return s + "</svg>\n";
}

std::string RenderSvg(const BoxPlot& b) {
  const double n = static_cast<double>(std::max<std::size_t>(b.groups.size(), 1));
  const Frame f{0, n, b.y_min, b.y_max};
  std::string s = Header(kWidth, kHeight, b.title) + Axes(f, "", b.y_label, false);
  for (std::size_t g = 0; g < b.groups.size(); ++g) {
    const BoxGroup& grp = b.groups[g];
    const double cx = f.px(static_cast<double>(g) + 0.5);
    const double half = 0.3 * (f.px(1) - f.px(0));
    s += fmt::format("<text transform=\"translate({:.1f},{}) rotate(-45)\" text-anchor=\"end\">{}</text>\n", cx,
                     kHeight - kBottom + 14, Escape(grp.label));
    if (grp.values.empty()) continue;
    const double q0 = Quantile(grp.values, 0), q1 = Quantile(grp.values, 0.25), q2 = Quantile(grp.values, 0.5),
                 q3 = Quantile(grp.values, 0.75), q4 = Quantile(grp.values, 1);
    s += fmt::format(
        "<line x1=\"{0:.1f}\" x2=\"{0:.1f}\" y1=\"{1:.1f}\" y2=\"{2:.1f}\" stroke=\"#333\"/>"
        "<rect x=\"{3:.1f}\" y=\"{4:.1f}\" width=\"{5:.1f}\" height=\"{6:.1f}\" fill=\"{7}\" fill-opacity=\"0.6\" "
        "stroke=\"#333\"/>"
        "<line x1=\"{3:.1f}\" x2=\"{8:.1f}\" y1=\"{9:.1f}\" y2=\"{9:.1f}\" stroke=\"#000\" stroke-width=\"2\"/>\n",
        cx, f.py(q0), f.py(q4), cx - half, f.py(q3), 2 * half, std::max(1.0, f.py(q1) - f.py(q3)), grp.color,
        cx + half, f.py(q2));
  }
  return s + "</svg>\n";
}

std::string RenderSvg(const Heatmap& m) {
  const auto rows = static_cast<double>(m.values.rows()), cols = static_cast<double>(m.values.cols());
  const double size = std::min((kWidth - 140) / std::max(cols, 1.0), (kHeight + 60 - 120) / std::max(rows, 1.0));
  const double x0 = 90, y0 = 50;
  std::string s = Header(x0 + size * cols + 30, y0 + size * rows + 70, m.title);
  for (Eigen::Index r = 0; r < m.values.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.values.cols(); ++c) {
      const double v = std::clamp(m.values(r, c), 0.0, 1.0);
      const int shade = static_cast<int>(std::lround(255 * (1 - v)));
      const double x = x0 + size * static_cast<double>(c), y = y0 + size * static_cast<double>(r);
      s += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"rgb({},{},255)\" "
                       "stroke=\"#eee\"/>",
                       x, y, size, size, shade, shade);
      if (v >= 0.005)
        s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\" font-size=\"9\" fill=\"{}\">{:.2f}"
                         "</text>",
                         x + size / 2, y + size / 2 + 3, v > 0.5 ? "white" : "black", v);
    }
    s += fmt::format("<text x=\"{}\" y=\"{:.1f}\" text-anchor=\"end\">{}</text>\n", x0 - 6,
                     y0 + size * (static_cast<double>(r) + 0.5) + 4,
                     Escape(m.row_labels.at(static_cast<std::size_t>(r))));
  }
  for (Eigen::Index c = 0; c < m.values.cols(); ++c)
    s += fmt::format("<text transform=\"translate({:.1f},{:.1f}) rotate(-60)\" text-anchor=\"end\">{}</text>\n",
                     x0 + size * (static_cast<double>(c) + 0.5) + 4, y0 + size * rows + 12,
                     Escape(m.col_labels.at(static_cast<std::size_t>(c))));
  return s + "</svg>\n";
}

}  // namespace intentscope::eval
