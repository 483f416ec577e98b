#include "engine/eval/svg_figure.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include <fmt/format.h>

namespace intentscope::eval {
namespace {

// DejaVu Sans 2.37 advance widths of U+0020…U+007E in font units (2048 per
// em), Book and Bold, read from the hmtx and cmap tables of
// /usr/share/fonts/truetype/dejavu/DejaVuSans{,-Bold}.ttf (Debian
// fonts-dejavu-core 2.37) with a 40-line TrueType reader.
constexpr std::array<std::uint16_t, 95> kBookAscii = {
    651,  821,  942,  1716, 1303, 1946, 1597, 563,  799,  799,  1024, 1716, 651,  739,  651,  690,  1303, 1303, 1303,
    1303, 1303, 1303, 1303, 1303, 1303, 1303, 690,  690,  1716, 1716, 1716, 1087, 2048, 1401, 1405, 1430, 1577, 1294,
    1178, 1587, 1540, 604,  604,  1343, 1141, 1767, 1532, 1612, 1235, 1612, 1423, 1300, 1251, 1499, 1401, 2025, 1403,
    1251, 1403, 799,  690,  799,  1716, 1024, 1024, 1255, 1300, 1126, 1300, 1260, 721,  1300, 1298, 569,  569,  1186,
    569,  1995, 1298, 1253, 1300, 1300, 842,  1067, 803,  1298, 1212, 1675, 1212, 1212, 1075, 1303, 690,  1303, 1716};
constexpr std::array<std::uint16_t, 95> kBoldAscii = {
    713,  934,  1067, 1716, 1425, 2052, 1786, 627,  936,  936,  1071, 1716, 778,  850,  778,  748,  1425, 1425, 1425,
    1425, 1425, 1425, 1425, 1425, 1425, 1425, 819,  819,  1716, 1716, 1716, 1188, 2048, 1585, 1561, 1503, 1700, 1399,
    1399, 1681, 1714, 762,  762,  1587, 1305, 2038, 1714, 1741, 1501, 1741, 1577, 1475, 1397, 1663, 1585, 2259, 1579,
    1483, 1485, 936,  748,  936,  1716, 1024, 1024, 1382, 1466, 1214, 1466, 1389, 891,  1466, 1458, 702,  702,  1362,
    702,  2134, 1458, 1407, 1466, 1466, 1010, 1219, 979,  1458, 1335, 1892, 1321, 1335, 1192, 1458, 748,  1458, 1716};
struct OtherAdvance {
  char32_t c;
  std::uint16_t book, bold;
};
constexpr OtherAdvance kOther[] = {
    {0x00a0, 651, 713},   {0x00b1, 1716, 1716}, {0x00b7, 651, 778},   {0x00d7, 1716, 1716}, {0x00df, 1290, 1473},
    {0x00e4, 1255, 1382}, {0x00f6, 1253, 1407}, {0x00fc, 1298, 1458}, {0x0394, 1401, 1585}, {0x03c3, 1298, 1595},
    {0x2009, 409, 409},   {0x2013, 1024, 1024}, {0x2014, 2048, 2048}, {0x2026, 2048, 2048}, {0x2192, 1716, 1716},
    {0x2194, 1716, 1716}, {0x2212, 1716, 1716}, {0x2264, 1716, 1716}, {0x2265, 1716, 1716}};
constexpr double kUnitsPerEm = 2048;
// DejaVu Sans's ascender and descender (hhea: 1901 and −483 units): the
// vertical extent of a line of text around its baseline.
constexpr double kAscent = 0.93, kDescent = 0.24;
// A line of text is centred on y when its baseline is here (half the cap height below y).
constexpr double kCentre = 0.36;
// Baseline to baseline of wrapped lines (the lines' extents do not overlap).
constexpr double kLineStep = kAscent + kDescent + 0.05;
constexpr double kPad = 3;            // canvas edge to the outermost text
constexpr double kTick = 3;           // tick mark length
constexpr double kBoxOpacity = 0.45;  // box fill, so the dots on it stay visible
constexpr double kGroupGap = 0.35;    // between groups of bars, in categories' widths

char32_t NextCodePoint(std::string_view s, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(k < s.size() ? s[k] : 0); };
  const unsigned char b = byte(i);
  int extra = b < 0x80 ? 0 : b >= 0xf0 ? 3 : b >= 0xe0 ? 2 : b >= 0xc0 ? 1 : 0;
  char32_t c = extra == 0 ? b : extra == 1 ? (b & 0x1f) : extra == 2 ? (b & 0x0f) : (b & 0x07);
  ++i;
  for (; extra > 0 && i < s.size(); --extra, ++i) c = (c << 6) | (byte(i) & 0x3f);
  return c;
}

std::string Escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Greedy line breaking at spaces; a word wider than `width` stands alone.
std::vector<std::string> Wrap(const std::string& text, double width, double size, bool bold = false) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    const std::string joined = line.empty() ? word : line + " " + word;
    if (!line.empty() && TextWidth(joined, size, bold) > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = joined;
    }
    start = end + 1;
  }
  if (!line.empty() || lines.empty()) lines.push_back(line);
  return lines;
}

std::string FormatNumber(double v, int decimals) {
  if (std::abs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0;
  const std::string digits = fmt::format("{:.{}f}", std::abs(v), std::max(decimals, 0));
  return v < 0 ? "\u2212" + digits : digits;  // a true minus sign, as typeset
}

enum class Anchor { kStart, kMiddle, kEnd };

// The SVG body and its drawing primitives (coordinates in pt).
class Canvas {
 public:
  void Text(double x, double y, double size, std::string_view text, Anchor anchor, bool bold = false,
            bool vertical = false, std::string_view fill = {}, std::string_view id = {}) {
    static constexpr const char* kAnchor[] = {"start", "middle", "end"};
    std::string attrs = fmt::format(" font-size=\"{}\"", size);
    if (anchor != Anchor::kStart) attrs += fmt::format(" text-anchor=\"{}\"", kAnchor[static_cast<int>(anchor)]);
    if (bold) attrs += " font-weight=\"bold\"";
    if (!fill.empty()) attrs += fmt::format(" fill=\"{}\"", fill);
    if (!id.empty()) attrs += fmt::format(" id=\"{}\"", id);
    if (vertical)  // reads bottom to top; (x, y) is the anchor on the baseline
      body_ += fmt::format("<text x=\"0\" y=\"0\" transform=\"translate({:.2f},{:.2f}) rotate(-90)\"{}>{}</text>\n", x,
                           y, attrs, Escape(text));
    else
      body_ += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\"{}>{}</text>\n", x, y, attrs, Escape(text));
  }
  void Line(double x1, double y1, double x2, double y2, std::string_view color, double width,
            std::string_view dash = {}) {
    body_ += fmt::format(
        "<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"{}\" "
        "stroke-width=\"{}\"{}/>\n",
        x1, y1, x2, y2, color, width, DashAttr(dash));
  }
  void Rect(double x, double y, double w, double h, std::string_view fill, std::string_view stroke = {},
            double stroke_width = 0.5, std::string_view id = {}, double fill_opacity = 1) {
    std::string attrs = fmt::format(" fill=\"{}\"", fill);
    if (fill_opacity < 1) attrs += fmt::format(" fill-opacity=\"{}\"", fill_opacity);
    if (!stroke.empty()) attrs += fmt::format(" stroke=\"{}\" stroke-width=\"{}\"", stroke, stroke_width);
    if (!id.empty()) attrs += fmt::format(" id=\"{}\"", id);
    body_ += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\"{}/>\n", x, y,
                         std::max(w, 0.0), std::max(h, 0.0), attrs);
  }
  void Circle(double cx, double cy, double r, std::string_view fill, std::string_view id = {}, double fill_opacity = 1,
              std::string_view stroke = {}) {
    body_ += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{}\" fill=\"{}\"{}{}{}/>\n", cx, cy, r, fill,
                         fill_opacity < 1 ? fmt::format(" fill-opacity=\"{}\"", fill_opacity) : std::string(),
                         stroke.empty() ? std::string() : fmt::format(" stroke=\"{}\" stroke-width=\"0.4\"", stroke),
                         id.empty() ? std::string() : fmt::format(" id=\"{}\"", id));
  }
  void Path(const std::string& d, std::string_view color, double width, std::string_view dash = {}) {
    body_ += fmt::format(
        "<path d=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{}\" "
        "stroke-linejoin=\"round\"{}/>\n",
        d, color, width, DashAttr(dash));
  }
  void Raw(const std::string& svg) { body_ += svg; }
  void MarkerAt(Marker m, double x, double y, std::string_view color, std::string_view id = {}) {
    if (m == Marker::kCircle) Circle(x, y, 1.8, color, id);
    if (m == Marker::kSquare) Rect(x - 1.6, y - 1.6, 3.2, 3.2, color, {}, 0, id);
  }

  // The document: white background, `width` × `height` pt shown as inches.
  std::string Document(double width, double height, const std::string& title) const {
    return fmt::format(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.2\" baseProfile=\"tiny\" width=\"{0:.3f}in\" "
        "height=\"{1:.3f}in\" viewBox=\"0 0 {2:.2f} {3:.2f}\" font-family=\"{4}, sans-serif\">\n"
        "<title>{5}</title>\n"
        "<rect x=\"0\" y=\"0\" width=\"{2:.2f}\" height=\"{3:.2f}\" fill=\"#ffffff\"/>\n{6}</svg>\n",
        width / 72, height / 72, width, height, kFigureFont, Escape(title), body_);
  }

 private:
  static std::string DashAttr(std::string_view dash) {
    return dash.empty() ? std::string() : fmt::format(" stroke-dasharray=\"{}\"", dash);
  }
  std::string body_;
};

// --- Title, subtitle and legend: the block above the plot ----------------

struct LegendEntry {
  enum class Kind { kLine, kPatch, kDot, kBox };
  Kind kind = Kind::kPatch;
  std::string label;
  std::string color;
  bool dashed = false;
  Marker marker = Marker::kNone;
  double fill_opacity = 1;  // of a patch
};

double KeyWidth(LegendEntry::Kind kind) {
  switch (kind) {
    case LegendEntry::Kind::kLine:
      return 16;
    case LegendEntry::Kind::kPatch:
      return 7;
    case LegendEntry::Kind::kDot:
      return 4;
    case LegendEntry::Kind::kBox:
      return 9;
  }
  return 7;
}

constexpr double kKeyGap = 3, kEntryGap = 9;

void DrawKey(Canvas& c, const LegendEntry& e, double x, double cy) {
  using Kind = LegendEntry::Kind;
  switch (e.kind) {
    case Kind::kLine:
      c.Line(x, cy, x + 16, cy, e.color, 1.2, e.dashed ? "3.5,2" : "");
      c.MarkerAt(e.marker, x + 8, cy, e.color);
      break;
    case Kind::kPatch:
      c.Rect(x, cy - 3.5, 7, 7, e.color, "#333333", 0.4, {}, e.fill_opacity);
      break;
    case Kind::kDot:
      c.Circle(x + 2, cy, 1.4, e.color, {}, 1, "#222222");
      break;
    case Kind::kBox:
      c.Line(x + 4.5, cy - 4.2, x + 4.5, cy - 2, "#333333", 0.5);
      c.Line(x + 4.5, cy + 2, x + 4.5, cy + 4.2, "#333333", 0.5);
      c.Rect(x + 1, cy - 2, 7, 4, "#ffffff", "#333333", 0.5);
      c.Line(x + 1, cy, x + 8, cy, "#000000", 1);
      break;
  }
}

// Draws the title (bold, wrapped), the subtitle and the legend (rows of
// entries, wrapped), each centred on the canvas; returns the y below them.
double DrawHeader(Canvas& c, const FigureStyle& st, double width, const std::string& title, const std::string& subtitle,
                  const std::vector<LegendEntry>& legend) {
  double y = kPad;
  const double text_width = width - 2 * kPad;
  const auto lines = [&](const std::string& text, double size, bool bold) {
    if (text.empty()) return;
    for (const std::string& line : Wrap(text, text_width, size, bold)) {
      const double baseline = y + kAscent * size;
      c.Text(width / 2, baseline, size, line, Anchor::kMiddle, bold);
      y = baseline + kDescent * size + 0.5;
    }
  };
  lines(title, st.title_pt, true);
  lines(subtitle, st.small_pt, false);
  if (legend.empty()) return y;
  y += 2;
  std::vector<std::vector<const LegendEntry*>> rows(1);
  std::vector<double> row_widths(1, 0);
  for (const LegendEntry& e : legend) {
    const double w = KeyWidth(e.kind) + kKeyGap + TextWidth(e.label, st.small_pt);
    const double with_gap = row_widths.back() > 0 ? row_widths.back() + kEntryGap + w : w;
    if (row_widths.back() > 0 && with_gap > text_width) {
      rows.emplace_back();
      row_widths.push_back(w);
    } else {
      row_widths.back() = with_gap;
    }
    rows.back().push_back(&e);
  }
  const double row_height = 1.4 * st.small_pt;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    double x = (width - row_widths[r]) / 2;
    const double cy = y + row_height / 2;
    for (const LegendEntry* e : rows[r]) {
      DrawKey(c, *e, x, cy);
      x += KeyWidth(e->kind) + kKeyGap;
      c.Text(x, cy + kCentre * st.small_pt, st.small_pt, e->label, Anchor::kStart);
      x += TextWidth(e->label, st.small_pt) + kEntryGap;
    }
    y += row_height;
  }
  return y;
}

// --- Axes ------------------------------------------------------------------

struct Ticks {
  std::vector<double> at;
  int decimals = 0;
  std::vector<std::string> labels;
  double max_label_width = 0;
};

// The finest "nice" step (1, 2, 2.5 or 5 × 10^k) whose ticks are at least
// `min_spacing` apart on an axis `length` pt long, or whose labels (at
// `size`) leave 6 pt between them when `horizontal`.
Ticks NiceTicks(double lo, double hi, double length, double min_spacing, double size, bool horizontal) {
  if (!(hi > lo) || length <= 0) return {};
  const double span = hi - lo;
  for (int e = static_cast<int>(std::floor(std::log10(span))) - 2; e <= static_cast<int>(std::log10(span)) + 1; ++e) {
    for (const double m : {1.0, 2.0, 2.5, 5.0}) {
      const double step = m * std::pow(10.0, e);
      const double spacing = length * step / span;
      if (spacing < min_spacing) continue;
      Ticks t;
      t.decimals = std::max(0, -e) + (m == 2.5 ? 1 : 0);
      for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * span; k += 1) {
        t.at.push_back(k * step);
        t.labels.push_back(FormatNumber(k * step, t.decimals));
        t.max_label_width = std::max(t.max_label_width, TextWidth(t.labels.back(), size));
      }
      if (horizontal && spacing < t.max_label_width + size) continue;
      return t;
    }
  }
  return {};
}

// The plot area and its vertical axis.
struct Plot {
  double left = 0, right = 0, top = 0, bottom = 0;
  double y_lo = 0, y_hi = 1;
  Ticks y_ticks;
  double width() const { return right - left; }
  double height() const { return bottom - top; }
  double py(double y) const {
    const double t = std::clamp((y - y_lo) / (y_hi - y_lo), 0.0, 1.0);
    return bottom - t * height();
  }
};

// Places the plot area between the header (which ends at `header_bottom`)
// and the `bottom_height` pt of x labels and title below it, with the y tick
// labels and the y title on the left and `right_extra` pt on the right.
// `bottom_height` may depend on the plot's width (wrapped category labels).
template <typename BottomHeight>
Plot LayOut(const FigureStyle& st, double width, double header_bottom, double y_lo, double y_hi, bool y_title,
            double right_extra, BottomHeight bottom_height, double& canvas_height) {
  Plot p;
  p.y_lo = y_lo;
  p.y_hi = y_hi;
  // The top tick label is centred on the top of the plot.
  p.top = header_bottom + (kAscent - kCentre) * st.small_pt + 2;
  const double min_y_spacing = 2.2 * st.small_pt;
  double plot_height = 120;
  for (int pass = 0; pass < 2; ++pass) {
    p.y_ticks = NiceTicks(y_lo, y_hi, plot_height, min_y_spacing, st.small_pt, false);
    p.left = kPad + (y_title ? (kAscent + kDescent) * st.text_pt + 3 : 0) + p.y_ticks.max_label_width + 2 + kTick;
    p.right = width - kPad - right_extra;
    const double below = bottom_height(p.left, p.right);
    if (st.height_in > 0) {
      canvas_height = st.height_in * 72;
      plot_height = std::max(40.0, canvas_height - below - p.top);
    } else {
      plot_height = std::clamp(0.6 * p.width(), 80.0, 150.0);
    }
    p.bottom = p.top + plot_height;
    canvas_height = std::max(canvas_height, p.bottom + below);
  }
  return p;
}

// Horizontal grid lines, the y ticks and their labels, and the y title.
void DrawYAxis(Canvas& c, const FigureStyle& st, const Plot& p, const std::string& y_label) {
  for (std::size_t i = 0; i < p.y_ticks.at.size(); ++i) {
    const double y = p.py(p.y_ticks.at[i]);
    c.Line(p.left, y, p.right, y, "#e3e3e3", 0.5);
    c.Line(p.left - kTick, y, p.left, y, "#333333", 0.6);
    c.Text(p.left - kTick - 2, y + kCentre * st.small_pt, st.small_pt, p.y_ticks.labels[i], Anchor::kEnd);
  }
  if (!y_label.empty())
    c.Text(kPad + kAscent * st.text_pt, (p.top + p.bottom) / 2, st.text_pt, y_label, Anchor::kMiddle, false, true, {},
           "y-title");
}

// The left and bottom axis lines (drawn last, over the data).
void DrawFrame(Canvas& c, const Plot& p) {
  c.Line(p.left, p.top, p.left, p.bottom, "#333333", 0.6);
  c.Line(p.left, p.bottom, p.right, p.bottom, "#333333", 0.6);
}

double TextHeight(double size) { return (kAscent + kDescent) * size; }

// The x title centred under the plot, its descender on the canvas's bottom margin.
void DrawXTitle(Canvas& c, const FigureStyle& st, const Plot& p, double canvas_height, const std::string& x_label) {
  if (x_label.empty()) return;
  c.Text((p.left + p.right) / 2, canvas_height - kPad - kDescent * st.text_pt, st.text_pt, x_label, Anchor::kMiddle,
         false, false, {}, "x-title");
}

double Quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

// Category labels under the plot, each centred on its slot: wrapped at
// spaces to the slot's width, or, where a word is wider than a slot, all set
// vertically (reading upwards, ending just under the axis).
struct CategoryLabels {
  bool vertical = false;
  double height = 0;  ///< below the axis, with the tick and the gap
};

CategoryLabels LayOutCategoryLabels(const std::vector<std::string>& labels, double width, double size) {
  CategoryLabels out;
  std::size_t lines = 0;
  double longest = 0;
  for (const std::string& l : labels) {
    if (l.empty()) continue;
    const std::vector<std::string> wrapped = Wrap(l, width, size);
    lines = std::max(lines, wrapped.size());
    for (const std::string& line : wrapped) out.vertical |= TextWidth(line, size) > width;
    longest = std::max(longest, TextWidth(l, size));
  }
  if (lines == 0) return out;
  out.height =
      kTick + 2 + (out.vertical ? longest : TextHeight(size) + static_cast<double>(lines - 1) * kLineStep * size);
  return out;
}

void DrawCategoryLabel(Canvas& c, const CategoryLabels& layout, const std::string& label, double cx, double top,
                       double width, double size) {
  if (layout.vertical) {
    c.Text(cx + kCentre * size, top, size, label, Anchor::kEnd, false, true);
    return;
  }
  double baseline = top + kAscent * size;
  for (const std::string& line : Wrap(label, width, size)) {
    c.Text(cx, baseline, size, line, Anchor::kMiddle);
    baseline += kLineStep * size;
  }
}

// ColorBrewer's 9-class "Blues", white to dark blue: ordered in lightness, so
// it reads in grey-scale print too.
constexpr std::array<std::array<int, 3>, 9> kBlues = {{{247, 251, 255},
                                                       {222, 235, 247},
                                                       {198, 219, 239},
                                                       {158, 202, 225},
                                                       {107, 174, 214},
                                                       {66, 146, 198},
                                                       {33, 113, 181},
                                                       {8, 81, 156},
                                                       {8, 48, 107}}};

std::array<double, 3> BluesRgb(double v) {
  const double pos = std::clamp(v, 0.0, 1.0) * 8;
  const int i = std::min(7, static_cast<int>(std::floor(pos)));
  const double t = pos - i;
  std::array<double, 3> rgb{};
  for (int k = 0; k < 3; ++k) rgb[k] = kBlues[i][k] + t * (kBlues[i + 1][k] - kBlues[i][k]);
  return rgb;
}

// Relative luminance in [0, 1] of an "#rrggbb" colour (linear weights; enough
// to choose black or white text on it).
double Luminance(const std::array<double, 3>& rgb) {
  return (0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2]) / 255;
}
double Luminance(const std::string& hex) {
  if (hex.size() != 7 || hex[0] != '#') return 1;
  std::array<double, 3> rgb{};
  for (int k = 0; k < 3; ++k) rgb[k] = std::stoi(hex.substr(1 + 2 * k, 2), nullptr, 16);
  return Luminance(rgb);
}

std::string Hex(const std::array<double, 3>& rgb) {
  return fmt::format("#{:02x}{:02x}{:02x}", static_cast<int>(std::lround(rgb[0])),
                     static_cast<int>(std::lround(rgb[1])), static_cast<int>(std::lround(rgb[2])));
}

// WCAG 2 relative luminance (sRGB linearized), for the contrast of text.
double WcagLuminance(const std::array<double, 3>& rgb) {
  const auto lin = [](double c) {
    c /= 255;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
  };
  return 0.2126 * lin(rgb[0]) + 0.7152 * lin(rgb[1]) + 0.0722 * lin(rgb[2]);
}

// `hex` darkened (its hue kept) until text in it has a contrast of at least
// 4.5:1 on white (WCAG AA): a yellow cylinder's name stays readable.
std::string LegibleOnWhite(const std::string& hex) {
  if (hex.size() != 7 || hex[0] != '#') return "#000000";
  std::array<double, 3> rgb{};
  for (int k = 0; k < 3; ++k) rgb[k] = std::stoi(hex.substr(1 + 2 * k, 2), nullptr, 16);
  constexpr double kMaxLuminance = 1.05 / 4.5 - 0.05;
  for (int step = 0; step < 40 && WcagLuminance(rgb) > kMaxLuminance; ++step)
    for (double& c : rgb) c *= 0.92;
  return Hex(rgb);
}

bool AnyColor(const std::vector<std::string>& colors) {
  return std::any_of(colors.begin(), colors.end(), [](const std::string& c) { return !c.empty(); });
}

}  // namespace

double TextWidth(std::string_view utf8, double size_pt, bool bold) {
  double units = 0;
  for (std::size_t i = 0; i < utf8.size();) {
    const char32_t c = NextCodePoint(utf8, i);
    if (c >= 0x20 && c < 0x7f) {
      units += (bold ? kBoldAscii : kBookAscii)[c - 0x20];
      continue;
    }
    double advance = kUnitsPerEm;
    for (const OtherAdvance& o : kOther)
      if (o.c == c) advance = bold ? o.bold : o.book;
    units += advance;
  }
  return units / kUnitsPerEm * size_pt;
}

std::string PaletteColor(int index) {
  static constexpr const char* kPalette[] = {"#0072b2", "#e69f00", "#56b4e9", "#d55e00",
                                             "#009e73", "#cc79a7", "#f0e442", "#000000"};
  return kPalette[((index % 8) + 8) % 8];
}

std::string RenderSvg(const LineChart& chart, const FigureStyle& st) {
  const double width = st.width_in * 72;
  Canvas c;
  std::vector<LegendEntry> legend;
  for (const Series& s : chart.series)
    legend.push_back({LegendEntry::Kind::kLine, s.label, s.color, s.dashed, s.marker});
  const double header = DrawHeader(c, st, width, chart.title, chart.subtitle, legend);
  const double x_span = chart.x_max - chart.x_min;
  // Half the widest x label may stand out right of the plot.
  const double right_extra = TextWidth(FormatNumber(chart.x_max, 2), st.small_pt) / 2;
  const double below =
      kTick + 2 + TextHeight(st.small_pt) + (chart.x_label.empty() ? 0 : 3 + TextHeight(st.text_pt)) + kPad;
  double height = 0;
  const Plot p = LayOut(
      st, width, header, chart.y_min, chart.y_max, !chart.y_label.empty(), right_extra,
      [&](double, double) { return below; }, height);
  const auto px = [&](double x) { return p.left + std::clamp((x - chart.x_min) / x_span, 0.0, 1.0) * p.width(); };
  DrawYAxis(c, st, p, chart.y_label);
  const Ticks xt = NiceTicks(chart.x_min, chart.x_max, p.width(), 0, st.small_pt, true);
  for (std::size_t i = 0; i < xt.at.size(); ++i) {
    const double x = px(xt.at[i]);
    c.Line(x, p.bottom, x, p.bottom + kTick, "#333333", 0.6);
    c.Text(x, p.bottom + kTick + 2 + kAscent * st.small_pt, st.small_pt, xt.labels[i], Anchor::kMiddle);
  }
  // Reference lines, labeled at the bottom right of the line (left where the
  // plot ends first); a label that would overlap an earlier one goes a line up.
  std::vector<std::pair<int, std::pair<double, double>>> placed;  // row, [x0, x1]
  for (const ReferenceLine& r : chart.vertical_lines) {
    const double x = px(r.at);
    c.Line(x, p.top, x, p.bottom, "#888888", 0.7, "2,2");
    if (r.label.empty()) continue;
    const double w = TextWidth(r.label, st.small_pt);
    const bool fits_right = x + 2 + w <= p.right;
    const double x0 = fits_right ? x + 2 : x - 2 - w, x1 = x0 + w;
    int row = 0;
    for (bool clash = true; clash; row += clash) {
      clash = false;
      for (const auto& [other_row, span] : placed)
        clash |= other_row == row && x0 < span.second + 2 && span.first < x1 + 2;
    }
    placed.push_back({row, {x0, x1}});
    c.Text(x0, p.bottom - 3 - kDescent * st.small_pt - row * kLineStep * st.small_pt, st.small_pt, r.label,
           Anchor::kStart, false, false, "#444444");
  }
  for (std::size_t s = 0; s < chart.series.size(); ++s) {
    const Series& se = chart.series[s];
    std::string path;
    bool pen_down = false;
    for (std::size_t k = 0; k < se.x.size() && k < se.y.size(); ++k) {
      if (!std::isfinite(se.x[k]) || !std::isfinite(se.y[k])) {
        pen_down = false;
        continue;
      }
      path += fmt::format("{}{:.2f},{:.2f} ", pen_down ? "L" : "M", px(se.x[k]), p.py(se.y[k]));
      pen_down = true;
    }
    if (!path.empty()) c.Path(path, se.color, 1.2, se.dashed ? "3.5,2" : "");
    for (std::size_t k = 0; k < se.x.size() && k < se.y.size(); ++k)
      if (std::isfinite(se.x[k]) && std::isfinite(se.y[k]))
        c.MarkerAt(se.marker, px(se.x[k]), p.py(se.y[k]), se.color, fmt::format("marker-{}-{}", s, k));
  }
  DrawFrame(c, p);
  DrawXTitle(c, st, p, height, chart.x_label);
  return c.Document(width, height, chart.title);
}

std::string RenderSvg(const BoxPlot& b, const FigureStyle& st) {
  const double width = st.width_in * 72;
  Canvas c;
  std::vector<LegendEntry> legend;
  for (const LegendKey& k : b.legend)
    legend.push_back({LegendEntry::Kind::kPatch, k.label, k.color, false, Marker::kNone, kBoxOpacity});
  if (std::any_of(b.groups.begin(), b.groups.end(), [](const BoxGroup& g) { return g.values.size() >= 3; }))
    legend.push_back({LegendEntry::Kind::kBox, "median, quartiles, min–max", "#333333"});
  legend.push_back({LegendEntry::Kind::kDot, b.value_label, "#ffffff"});
  const double header = DrawHeader(c, st, width, b.title, b.subtitle, legend);
  const double n = static_cast<double>(std::max<std::size_t>(b.groups.size(), 1));
  std::vector<std::string> labels;
  for (const BoxGroup& g : b.groups) labels.push_back(g.label);
  double height = 0;
  const auto below = [&](double left, double right) {
    return LayOutCategoryLabels(labels, (right - left) / n - 1, st.small_pt).height +
           (b.x_label.empty() ? 0 : 3 + TextHeight(st.text_pt)) + kPad;
  };
  const Plot p = LayOut(st, width, header, b.y_min, b.y_max, !b.y_label.empty(), 0, below, height);
  DrawYAxis(c, st, p, b.y_label);
  const double slot = p.width() / n;
  const double half = std::min(0.28 * slot, 9.0);
  const CategoryLabels category_labels = LayOutCategoryLabels(labels, slot - 1, st.small_pt);
  for (std::size_t g = 0; g < b.groups.size(); ++g) {
    const BoxGroup& grp = b.groups[g];
    const double cx = p.left + slot * (static_cast<double>(g) + 0.5);
    DrawCategoryLabel(c, category_labels, grp.label, cx, p.bottom + kTick + 2, slot - 1, st.small_pt);
    if (grp.values.empty()) continue;
    if (grp.values.size() >= 3) {
      const double q0 = p.py(Quantile(grp.values, 0)), q1 = p.py(Quantile(grp.values, 0.25)),
                   q2 = p.py(Quantile(grp.values, 0.5)), q3 = p.py(Quantile(grp.values, 0.75)),
                   q4 = p.py(Quantile(grp.values, 1));
      // Whiskers from the box to the extremes (never through the box), capped.
      c.Line(cx, q1, cx, q0, "#333333", 0.6);
      c.Line(cx, q3, cx, q4, "#333333", 0.6);
      c.Line(cx - half / 2, q0, cx + half / 2, q0, "#333333", 0.6);
      c.Line(cx - half / 2, q4, cx + half / 2, q4, "#333333", 0.6);
      c.Rect(cx - half, q3, 2 * half, q1 - q3, grp.color, "#333333", 0.6, fmt::format("box-{}", g), kBoxOpacity);
      c.Line(cx - half, q2, cx + half, q2, "#000000", 1.2);
    }
    // Every value as a dot, spread across the box so equal values stay apart.
    const double m = static_cast<double>(grp.values.size());
    for (std::size_t k = 0; k < grp.values.size(); ++k) {
      const double dx = m > 1 ? ((static_cast<double>(k) + 0.5) / m - 0.5) * 1.2 * half : 0;
      c.Circle(cx + dx, p.py(grp.values[k]), grp.values.size() >= 3 ? 1.2 : 1.7, grp.color,
               fmt::format("point-{}-{}", g, k), 1, "#222222");
    }
  }
  DrawFrame(c, p);
  DrawXTitle(c, st, p, height, b.x_label);
  return c.Document(width, height, b.title);
}

std::string RenderSvg(const BarChart& b, const FigureStyle& st) {
  const double width = st.width_in * 72;
  Canvas c;
  std::vector<LegendEntry> legend;
  for (const BarSeries& s : b.series) legend.push_back({LegendEntry::Kind::kPatch, s.label, s.color});
  const double header = DrawHeader(c, st, width, b.title, b.subtitle, legend);

  // Category positions in units of one category's width, kGroupGap units between groups.
  const std::size_t n = b.categories.size();
  std::vector<double> centre(n);
  double units = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0 && b.categories[i].group != b.categories[i - 1].group) units += kGroupGap;
    centre[i] = units + 0.5;
    units += 1;
  }
  units = std::max(units, 1.0);
  // Runs of equal non-empty groups: [first, last].
  std::vector<std::pair<std::size_t, std::size_t>> groups;
  for (std::size_t i = 0; i < n; ++i) {
    if (b.categories[i].group.empty()) continue;
    if (!groups.empty() && groups.back().second + 1 == i &&
        b.categories[groups.back().first].group == b.categories[i].group)
      groups.back().second = i;
    else
      groups.emplace_back(i, i);
  }
  std::vector<std::string> labels;
  for (const BarCategory& cat : b.categories) labels.push_back(cat.label);
  const auto group_labels_height = [&](double unit) {
    std::size_t lines = 0;
    for (const auto& [first, last] : groups)
      lines = std::max(
          lines, Wrap(b.categories[first].group, (centre[last] - centre[first] + 1) * unit - 2, st.small_pt).size());
    return lines == 0 ? 0.0 : 3 + TextHeight(st.small_pt) + static_cast<double>(lines - 1) * kLineStep * st.small_pt;
  };
  double height = 0;
  const auto below = [&](double left, double right) {
    const double unit = (right - left) / units;
    double h = LayOutCategoryLabels(labels, unit - 1, st.small_pt).height;
    if (h == 0) h = kTick + 2;
    return h + group_labels_height(unit) + (b.x_label.empty() ? 0 : 3 + TextHeight(st.text_pt)) + kPad;
  };
  // Room above the plot for the value of a bar that reaches its top.
  const double value_room = b.value_decimals >= 0 ? TextHeight(st.tiny_pt) + 1.5 : 0;
  const Plot p = LayOut(st, width, header + value_room, b.y_min, b.y_max, !b.y_label.empty(), 0, below, height);
  DrawYAxis(c, st, p, b.y_label);
  const double unit = p.width() / units;
  std::size_t most_bars = 1;
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t bars = 0;
    for (const BarSeries& s : b.series) bars += i < s.values.size() && std::isfinite(s.values[i]);
    most_bars = std::max(most_bars, bars);
  }
  const double bar_width = 0.86 * unit / static_cast<double>(most_bars);
  const double base = p.py(std::clamp(0.0, b.y_min, b.y_max));
  const double label_top = p.bottom + kTick + 2;
  const CategoryLabels category_labels = LayOutCategoryLabels(labels, unit - 1, st.small_pt);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::size_t> present;
    for (std::size_t s = 0; s < b.series.size(); ++s)
      if (i < b.series[s].values.size() && std::isfinite(b.series[s].values[i])) present.push_back(s);
    const double cx = p.left + centre[i] * unit;
    double x = cx - bar_width * static_cast<double>(present.size()) / 2;
    for (std::size_t s : present) {
      const BarSeries& se = b.series[s];
      const double v = se.values[i], y = p.py(v);
      c.Rect(x, std::min(y, base), bar_width, std::abs(base - y), se.color, "#333333", 0.4,
             fmt::format("bar-{}-{}", s, i));
      if (b.value_decimals >= 0) {
        const std::string text = FormatNumber(v, b.value_decimals);
        if (TextWidth(text, st.tiny_pt) <= bar_width - 0.5) {
          // Above the bar, or inside its top where the plot ends above it.
          if (y - 1.5 - kAscent * st.tiny_pt >= p.top - value_room)
            c.Text(x + bar_width / 2, y - 1.5, st.tiny_pt, text, Anchor::kMiddle);
          else if (base - y > TextHeight(st.tiny_pt) + 2)
            c.Text(x + bar_width / 2, y + 1.5 + kAscent * st.tiny_pt, st.tiny_pt, text, Anchor::kMiddle, false, false,
                   Luminance(se.color) < 0.5 ? "#ffffff" : "#000000");
        }
      }
      x += bar_width;
    }
    if (!b.categories[i].label.empty())
      DrawCategoryLabel(c, category_labels, b.categories[i].label, cx, label_top, unit - 1, st.small_pt);
  }
  const double category_height = category_labels.height;
  const double group_top = p.bottom + (category_height > 0 ? category_height : kTick + 2) + 3;
  for (const auto& [first, last] : groups) {
    const double x0 = p.left + (centre[first] - 0.5) * unit, x1 = p.left + (centre[last] + 0.5) * unit;
    if (category_height > 0) c.Line(x0 + 2, group_top - 1.5, x1 - 2, group_top - 1.5, "#999999", 0.5);
    // Kept inside the canvas where a word is wider than the group's span.
    double widest = 0;
    for (const std::string& line : Wrap(b.categories[first].group, x1 - x0 - 2, st.small_pt))
      widest = std::max(widest, TextWidth(line, st.small_pt));
    const double cx = std::clamp((x0 + x1) / 2, kPad + widest / 2, width - kPad - widest / 2);
    DrawCategoryLabel(c, {}, b.categories[first].group, cx, group_top, x1 - x0 - 2, st.small_pt);
  }
  DrawFrame(c, p);
  DrawXTitle(c, st, p, height, b.x_label);
  return c.Document(width, height, b.title);
}

std::string RenderSvg(const Heatmap& m, const FigureStyle& st) {
  const double width = st.width_in * 72;
  Canvas c;
  const double header = DrawHeader(c, st, width, m.title, m.subtitle, {});
  const auto rows = static_cast<double>(m.values.rows()), cols = static_cast<double>(m.values.cols());
  double row_label_width = 0;
  for (const std::string& l : m.row_labels) row_label_width = std::max(row_label_width, TextWidth(l, st.small_pt));
  // Scene colours: a swatch between each label and the matrix.
  const double swatch = 0.75 * st.small_pt, swatch_gap = 2;
  const double row_swatch = AnyColor(m.row_colors) ? swatch + swatch_gap : 0;
  const double col_swatch = AnyColor(m.col_colors) ? swatch + swatch_gap : 0;
  const auto color_of = [](const std::vector<std::string>& colors, Eigen::Index i) {
    return static_cast<std::size_t>(i) < colors.size() ? colors[static_cast<std::size_t>(i)] : std::string();
  };
  const double left = kPad + (m.row_title.empty() ? 0 : TextHeight(st.text_pt) + 3) + row_label_width + 3 + row_swatch;
  const double bar_gap = 8, bar_width = 7;
  const double right = kPad + (m.colorbar_title.empty() ? 0 : TextHeight(st.text_pt) + 3) +
                       TextWidth("100", st.small_pt) + 2 + kTick + bar_width + bar_gap;
  const double top = header + 4;
  double cell = (width - left - right) / std::max(cols, 1.0);
  // Column labels: horizontal where every one fits its cell, else vertical.
  double col_label_width = 0;
  for (const std::string& l : m.col_labels) col_label_width = std::max(col_label_width, TextWidth(l, st.small_pt));
  const auto below = [&](double cell_size) {
    const bool vertical = col_label_width > cell_size - 1;
    return 3 + col_swatch + (vertical ? col_label_width : TextHeight(st.small_pt)) +
           (m.col_title.empty() ? 0 : 3 + TextHeight(st.text_pt)) + kPad;
  };
  double height = top + cell * rows + below(cell);
  if (st.height_in > 0) {
    height = st.height_in * 72;
    for (int pass = 0; pass < 2; ++pass)
      cell = std::min((width - left - right) / std::max(cols, 1.0), (height - top - below(cell)) / std::max(rows, 1.0));
    // Never so small that the row labels overlap or the colour bar is shorter
    // than its title: then the canvas grows instead.
    const double min_cell =
        std::max(TextHeight(st.small_pt) + 0.3, TextWidth(m.colorbar_title, st.text_pt) / std::max(rows, 1.0));
    cell = std::max(cell, min_cell);
    height = std::max(height, top + cell * rows + below(cell));
  }
  const bool vertical_cols = col_label_width > cell - 1;
  const double matrix_right = left + cell * cols, matrix_bottom = top + cell * rows;
  const std::string value_text_max = "100";
  const bool write_values = TextWidth(value_text_max, st.tiny_pt) <= cell - 1.5 && TextHeight(st.tiny_pt) <= cell - 1;
  for (Eigen::Index r = 0; r < m.values.rows(); ++r) {
    for (Eigen::Index k = 0; k < m.values.cols(); ++k) {
      const double v = std::isfinite(m.values(r, k)) ? std::clamp(m.values(r, k), 0.0, 1.0) : 0.0;
      const auto rgb = BluesRgb(v);
      const double x = left + cell * static_cast<double>(k), y = top + cell * static_cast<double>(r);
      c.Rect(x, y, cell, cell, Hex(rgb), "#ffffff", 0.4, fmt::format("cell-{}-{}", r, k));
      const long percent = std::lround(100 * v);
      if (write_values && percent >= 1) {
        c.Text(x + cell / 2, y + cell / 2 + kCentre * st.tiny_pt, st.tiny_pt, fmt::format("{}", percent),
               Anchor::kMiddle, false, false, Luminance(rgb) < 0.5 ? "#ffffff" : "#000000");
      }
    }
    const std::string color = color_of(m.row_colors, r);
    const double cy = top + cell * (static_cast<double>(r) + 0.5);
    if (!color.empty()) c.Rect(left - 3 - swatch, cy - swatch / 2, swatch, swatch, color, "#333333", 0.3);
    if (static_cast<std::size_t>(r) < m.row_labels.size())
      c.Text(left - 3 - row_swatch, cy + kCentre * st.small_pt, st.small_pt, m.row_labels[static_cast<std::size_t>(r)],
             Anchor::kEnd, false, false, color.empty() ? std::string() : LegibleOnWhite(color));
  }
  c.Rect(left, top, matrix_right - left, matrix_bottom - top, "none", "#333333", 0.6);
  for (Eigen::Index k = 0; k < m.values.cols() && static_cast<std::size_t>(k) < m.col_labels.size(); ++k) {
    const double cx = left + cell * (static_cast<double>(k) + 0.5);
    const std::string& label = m.col_labels[static_cast<std::size_t>(k)];
    const std::string color = color_of(m.col_colors, k);
    if (!color.empty()) c.Rect(cx - swatch / 2, matrix_bottom + 3, swatch, swatch, color, "#333333", 0.3);
    const std::string ink = color.empty() ? std::string() : LegibleOnWhite(color);
    const double label_top = matrix_bottom + 3 + col_swatch;
    if (vertical_cols)
      c.Text(cx + kCentre * st.small_pt, label_top, st.small_pt, label, Anchor::kEnd, false, true, ink);
    else
      c.Text(cx, label_top + kAscent * st.small_pt, st.small_pt, label, Anchor::kMiddle, false, false, ink);
  }
  if (!m.row_title.empty())
    c.Text(kPad + kAscent * st.text_pt, (top + matrix_bottom) / 2, st.text_pt, m.row_title, Anchor::kMiddle, false,
           true, {}, "y-title");
  if (!m.col_title.empty())
    c.Text((left + matrix_right) / 2, height - kPad - kDescent * st.text_pt, st.text_pt, m.col_title, Anchor::kMiddle,
           false, false, {}, "x-title");
  // The colour bar: the same scale as the cells, 0 % at the bottom.
  const double bx = matrix_right + bar_gap;
  const Ticks bar_ticks = NiceTicks(0, 100, matrix_bottom - top, 2.2 * st.small_pt, st.small_pt, false);
  std::string gradient = "<defs><linearGradient id=\"colorbar-scale\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">";
  for (std::size_t i = 0; i < kBlues.size(); ++i)
    gradient += fmt::format(
        "<stop offset=\"{:.4f}\" stop-color=\"{}\"/>", static_cast<double>(i) / 8,
        Hex({static_cast<double>(kBlues[i][0]), static_cast<double>(kBlues[i][1]), static_cast<double>(kBlues[i][2])}));
  c.Raw(gradient + "</linearGradient></defs>\n");
  c.Rect(bx, top, bar_width, matrix_bottom - top, "url(#colorbar-scale)", "#333333", 0.5, "colorbar");
  for (std::size_t i = 0; i < bar_ticks.at.size(); ++i) {
    const double y = matrix_bottom - bar_ticks.at[i] / 100 * (matrix_bottom - top);
    c.Line(bx + bar_width, y, bx + bar_width + kTick, y, "#333333", 0.6);
    c.Text(bx + bar_width + kTick + 2, y + kCentre * st.small_pt, st.small_pt, bar_ticks.labels[i], Anchor::kStart);
  }
  if (!m.colorbar_title.empty())
    c.Text(width - kPad - kDescent * st.text_pt, (top + matrix_bottom) / 2, st.text_pt, m.colorbar_title,
           Anchor::kMiddle, false, true);
  return c.Document(width, height, m.title);
}

}  // namespace intentscope::eval
