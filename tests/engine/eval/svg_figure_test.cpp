// The report's figures (engine/eval/svg_figure.h) are fit for a paper: at
// one- and two-column width every element and every text's extent lie inside
// the canvas, no two texts overlap, the axis titles and the heat map's colour
// bar are there, and single values are drawn as bars or points, not boxes.

#include "engine/eval/svg_figure.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "tests/engine/eval/svg_test_support.h"

namespace intentscope::eval {
namespace {

using testing::Box;
using testing::Element;
using testing::Extent;
using testing::ParsedSvg;
using testing::ParseSvg;

std::string Describe(const Element& e) {
  std::string s = "<" + e.tag;
  for (const auto& [k, v] : e.attrs) s += " " + k + "=\"" + v + "\"";
  return s + ">" + e.text;
}

// Everything inside the canvas; no two texts overlapping (0.2 pt tolerance).
void ExpectFitsCanvas(const std::string& svg, double width_in) {
  const ParsedSvg doc = ParseSvg(svg);
  ASSERT_GT(doc.width, 0);
  EXPECT_NEAR(doc.width_in, width_in, 1e-3);
  EXPECT_NEAR(doc.width, 72 * width_in, 0.01);  // 1 user unit = 1 pt
  EXPECT_NEAR(doc.height, 72 * doc.height_in, 0.05);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("inf"), std::string::npos);
  std::vector<std::pair<Box, const Element*>> texts;
  for (const Element& e : doc.elements) {
    const auto box = Extent(e);
    if (!box) continue;
    EXPECT_GE(box->x0, -0.01) << Describe(e);
    EXPECT_GE(box->y0, -0.01) << Describe(e);
    EXPECT_LE(box->x1, doc.width + 0.01) << Describe(e);
    EXPECT_LE(box->y1, doc.height + 0.01) << Describe(e);
    if (e.tag == "text") texts.emplace_back(*box, &e);
  }
  for (std::size_t i = 0; i < texts.size(); ++i)
    for (std::size_t k = i + 1; k < texts.size(); ++k)
      EXPECT_FALSE(texts[i].first.Intersects(texts[k].first, 0.2))
          << Describe(*texts[i].second) << "\n overlaps " << Describe(*texts[k].second);
}

std::string TextOf(const ParsedSvg& doc, const std::string& id) {
  const Element* e = doc.ById(id);
  return e ? e->text : std::string("<no element " + id + ">");
}

bool HasText(const ParsedSvg& doc, const std::string& text) {
  for (const Element* e : doc.Texts())
    if (e->text == text) return true;
  return false;
}

// a0…a5, b0…b5 (appended, not "a" + …: GCC 12's -Wrestrict misfires on that).
std::string ClassLabel(int c) {
  std::string label(c < 6 ? "a" : "b");
  label += std::to_string(c % 6);
  return label;
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kWidths[] = {kOneColumnIn, kTwoColumnIn};

LineChart SampleLineChart() {
  LineChart c;
  c.title = "F1 and predictability vs window size";
  c.subtitle = "users CV (5 folds), all features, likelihood-ratio rule";
  c.x_label = "window Δt [s]";
  c.y_label = "F1, predictability [%]";
  c.x_min = -0.9;
  c.x_max = 1.25;
  c.y_min = 0;
  c.y_max = 100;
  c.vertical_lines = {{0.45, "model's Δt = 0.45 s"}, {1.2, "a label at the right edge"}};
  Series a{"F1", {}, {}, PaletteColor(0), false, Marker::kCircle};
  Series b{"predictability of the predicted samples", {}, {}, PaletteColor(3), true, Marker::kSquare};
  for (int k = 0; k < 12; ++k) {
    a.x.push_back(-0.9 + 0.19 * k);
    a.y.push_back(k == 4 ? kNaN : 50.0 + 4 * k);
    b.x.push_back(-0.9 + 0.19 * k);
    b.y.push_back(k == 0 ? 120.0 : 100.0 - 5 * k);  // one value beyond the axis: clamped
  }
  c.series = {a, b};
  return c;
}

BoxPlot SampleBoxPlot() {
  BoxPlot b;
  b.title = "F1 per class";
  b.subtitle = "users CV (5 folds), all features, likelihood-ratio rule";
  b.x_label = "class (target object)";
  b.y_label = "F1 [%]";
  b.y_max = 100;
  b.legend = {{"cylinder (pick)", PaletteColor(0)}, {"coaster (place)", PaletteColor(1)}};
  b.value_label = "one fold";
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(40, 100);
  for (int g = 0; g < 12; ++g) {
    BoxGroup grp{ClassLabel(g), {}, PaletteColor(g < 6 ? 0 : 1)};
    for (int k = 0; k < 5; ++k) grp.values.push_back(u(rng));
    b.groups.push_back(grp);
  }
  return b;
}

BarChart SampleBarChart() {
  BarChart b;
  b.title = "Ablation: F1 per feature set and validation";
  b.subtitle = "both scoring rules from the same models, beside the paper's Table I (its real VR data)";
  b.x_label = "feature set and validation";
  b.y_label = "F1 [%]";
  b.y_max = 100;
  b.series = {{"likelihood (the paper's rule)", PaletteColor(2), {}},
              {"likelihood-ratio", PaletteColor(0), {}},
              {"paper, Table I", "#ffffff", {}},
              {"fixation baseline (no HMM)", PaletteColor(1), {}}};
  for (const char* set : {"all features", "AOI + GS", "TPA + GS", "AOI + TPA"})
    for (const char* validation : {"users", "hands"}) {
      b.categories.push_back({validation, set});
      b.series[0].values.push_back(67);
      b.series[1].values.push_back(100);  // at the top of the axis: written inside the bar
      b.series[2].values.push_back(38);
      b.series[3].values.push_back(kNaN);
    }
  b.categories.push_back({"", "fixation baseline"});
  for (int s = 0; s < 3; ++s) b.series[static_cast<std::size_t>(s)].values.push_back(kNaN);
  b.series[3].values.push_back(85);
  return b;
}

Heatmap SampleHeatmap() {
  Heatmap m;
  m.title = "Confusion matrix";
  m.subtitle = "users CV (5 folds), all features, likelihood-ratio rule; rows normalized";
  m.colorbar_title = "share of the true class [%]";
  for (int c = 0; c < 12; ++c) m.col_labels.push_back(ClassLabel(c));
  m.col_labels.push_back("other hand");
  m.row_labels.assign(m.col_labels.begin(), m.col_labels.end() - 1);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  m.values = Eigen::MatrixXd::Zero(12, 13);
  for (int r = 0; r < 12; ++r) {
    for (int c = 0; c < 13; ++c) m.values(r, c) = r == c ? 5 : u(rng) < 0.4 ? u(rng) : 0;
    m.values.row(r) /= m.values.row(r).sum();
  }
  m.values(0, 0) = 1.0;
  return m;
}

TEST(TextWidthTest, SumsDejaVuSansAdvanceWidths) {
  // Oracle: the advance widths in DejaVuSans.ttf / DejaVuSans-Bold.ttf (2.37,
  // Debian fonts-dejavu-core), summed per string by a separate TrueType reader.
  EXPECT_NEAR(TextWidth("predicted class", 1), 7.56592, 1e-4);
  EXPECT_NEAR(TextWidth("F1 [%]", 10), 32.5977, 1e-3);
  EXPECT_NEAR(TextWidth("Wg", 1), 1.62354, 1e-4);
  EXPECT_NEAR(TextWidth("\u22120.5", 1), 2.42822, 1e-4);  // minus sign, UTF-8
  EXPECT_NEAR(TextWidth("Δt [s]", 1), 2.69531, 1e-4);
  EXPECT_NEAR(TextWidth("predicted class", 1, true), 8.55957, 1e-4);
  EXPECT_NEAR(TextWidth("Δt [s]", 1, true), 3.10938, 1e-4);
  EXPECT_EQ(TextWidth("", 8), 0);
  EXPECT_NEAR(TextWidth("\u4e2d", 8), 8, 1e-12);  // outside the table: 1 em
}

TEST(SvgFigureTest, LineChartFitsOneAndTwoColumns) {
  for (const double width : kWidths) {
    SCOPED_TRACE(width);
    const std::string svg = RenderSvg(SampleLineChart(), {width});
    ExpectFitsCanvas(svg, width);
    const ParsedSvg doc = ParseSvg(svg);
    EXPECT_EQ(TextOf(doc, "x-title"), "window Δt [s]");
    EXPECT_EQ(TextOf(doc, "y-title"), "F1, predictability [%]");
    EXPECT_TRUE(HasText(doc, "F1")) << "legend";
    EXPECT_TRUE(HasText(doc, "predictability of the predicted samples")) << "legend";
    EXPECT_TRUE(HasText(doc, "\u22120.5") || HasText(doc, "\u22120.4")) << "negative ticks with a minus sign";
    EXPECT_NE(doc.ById("marker-1-0"), nullptr);
    EXPECT_EQ(doc.ById("marker-0-4"), nullptr) << "a non-finite value draws nothing";
  }
}

TEST(SvgFigureTest, BoxPlotFitsAndDrawsWhiskersOutsideTheBox) {
  const BoxPlot plot = SampleBoxPlot();
  for (const double width : kWidths) {
    SCOPED_TRACE(width);
    const std::string svg = RenderSvg(plot, {width});
    ExpectFitsCanvas(svg, width);
    const ParsedSvg doc = ParseSvg(svg);
    EXPECT_EQ(TextOf(doc, "x-title"), "class (target object)");
    EXPECT_EQ(TextOf(doc, "y-title"), "F1 [%]");
    EXPECT_TRUE(HasText(doc, "cylinder (pick)"));
    EXPECT_TRUE(HasText(doc, "one fold"));
    // No vertical line (a whisker) crosses the inside of a box.
    for (std::size_t g = 0; g < plot.groups.size(); ++g) {
      const Element* box = doc.ById("box-" + std::to_string(g));
      ASSERT_NE(box, nullptr);
      const Box b = *Extent(*box);
      for (const Element& e : doc.elements) {
        if (e.tag != "line" || e.Number("x1") != e.Number("x2")) continue;
        const Box l = *Extent(e);
        if (l.x0 <= b.x0 || l.x0 >= b.x1) continue;
        EXPECT_FALSE(l.y0 < b.y1 - 0.01 && l.y1 > b.y0 + 0.01) << Describe(e) << " crosses box " << g;
      }
    }
  }
}

TEST(SvgFigureTest, BoxPlotDrawsGroupsOfFewValuesAsPoints) {
  BoxPlot plot = SampleBoxPlot();
  plot.groups[0].values = {70};
  plot.groups[1].values = {60, 80};
  plot.groups[2].values = {};
  const ParsedSvg doc = ParseSvg(RenderSvg(plot));
  EXPECT_EQ(doc.ById("box-0"), nullptr);
  EXPECT_EQ(doc.ById("box-1"), nullptr);
  EXPECT_EQ(doc.ById("box-2"), nullptr);
  EXPECT_NE(doc.ById("box-3"), nullptr);
  ASSERT_NE(doc.ById("point-0-0"), nullptr);
  EXPECT_EQ(doc.ById("point-0-0")->tag, "circle");
  EXPECT_NE(doc.ById("point-1-1"), nullptr);
  // 70 % sits at 0.7 of the way from the y tick "0" to "100".
  const auto tick_y = [&](const std::string& label) {
    for (const Element* t : doc.Texts())
      if (t->text == label && t->Attr("text-anchor") == "end") return t->Number("y");
    return kNaN;
  };
  const double y0 = tick_y("0"), y100 = tick_y("100");
  EXPECT_NEAR(doc.ById("point-0-0")->Number("cy") - (y0 - 0.36 * 7), 0.7 * (y100 - y0), 0.02);
}

TEST(SvgFigureTest, BarChartDrawsSingleValuesAsBars) {
  const BarChart chart = SampleBarChart();
  for (const double width : kWidths) {
    SCOPED_TRACE(width);
    const std::string svg = RenderSvg(chart, {width});
    ExpectFitsCanvas(svg, width);
    const ParsedSvg doc = ParseSvg(svg);
    EXPECT_EQ(TextOf(doc, "x-title"), "feature set and validation");
    EXPECT_EQ(TextOf(doc, "y-title"), "F1 [%]");
    if (width == kTwoColumnIn) {  // at one column, "all features" wraps
      for (const char* group : {"all features", "AOI + GS", "TPA + GS", "AOI + TPA"})
        EXPECT_TRUE(HasText(doc, group)) << group;
    }
    for (const BarSeries& s : chart.series) EXPECT_TRUE(HasText(doc, s.label)) << "legend: " << s.label;
    for (std::size_t c = 0; c < 8; ++c) {
      for (std::size_t s = 0; s < 3; ++s) {
        const Element* bar = doc.ById("bar-" + std::to_string(s) + "-" + std::to_string(c));
        ASSERT_NE(bar, nullptr);
        EXPECT_EQ(bar->tag, "rect");
      }
      EXPECT_EQ(doc.ById("bar-3-" + std::to_string(c)), nullptr);
    }
    ASSERT_NE(doc.ById("bar-3-8"), nullptr);
    EXPECT_EQ(doc.ById("bar-0-8"), nullptr);
    // Heights in proportion to the values, on one baseline.
    const Element& full = *doc.ById("bar-1-0");
    const Element& paper = *doc.ById("bar-2-0");
    EXPECT_NEAR(paper.Number("height") / full.Number("height"), 0.38, 1e-3);
    EXPECT_NEAR(paper.Number("y") + paper.Number("height"), full.Number("y") + full.Number("height"), 0.02);
    // The single baseline bar stands above its group label (which the canvas
    // edge may push off centre).
    const Element& base = *doc.ById("bar-3-8");
    const double centre = base.Number("x") + base.Number("width") / 2;
    bool labeled = false;
    for (const Element* t : doc.Texts())
      if (t->text == "fixation baseline" || t->text == "fixation")
        labeled = Extent(*t)->x0 < centre && centre < Extent(*t)->x1;
    EXPECT_TRUE(labeled);
  }
}

TEST(SvgFigureTest, HeatmapHasAxisTitlesAndAColourBar) {
  const Heatmap map = SampleHeatmap();
  for (const double width : kWidths) {
    SCOPED_TRACE(width);
    const std::string svg = RenderSvg(map, {width});
    ExpectFitsCanvas(svg, width);
    const ParsedSvg doc = ParseSvg(svg);
    EXPECT_EQ(TextOf(doc, "y-title"), "true class");
    EXPECT_EQ(TextOf(doc, "x-title"), "predicted class");
    const Element* bar = doc.ById("colorbar");
    ASSERT_NE(bar, nullptr);
    EXPECT_EQ(bar->Attr("fill"), "url(#colorbar-scale)");
    EXPECT_NE(svg.find("<linearGradient id=\"colorbar-scale\""), std::string::npos);
    EXPECT_TRUE(HasText(doc, "share of the true class [%]"));
    EXPECT_TRUE(HasText(doc, "0"));
    EXPECT_TRUE(HasText(doc, "100"));
    EXPECT_TRUE(HasText(doc, "other hand"));
    // Cell (0, 0) holds 100 % and is the darkest blue; a zero cell is the lightest.
    EXPECT_EQ(doc.ById("cell-0-0")->Attr("fill"), "#08306b");
    for (int c = 1; c < 13; ++c) {
      if (map.values(0, c) == 0) {
        EXPECT_EQ(doc.ById("cell-0-" + std::to_string(c))->Attr("fill"), "#f7fbff");
      }
    }
    EXPECT_NE(doc.ById("cell-11-12"), nullptr);
  }
}

TEST(SvgFigureTest, FixedHeightKeepsEverythingInside) {
  for (const double width : kWidths) {
    SCOPED_TRACE(width);
    const FigureStyle style{width, 2.2}, tall{width, 3.2};
    // The bar chart's three-line header and two-level labels leave its plot < 40 pt in 2.2 in.
    const FigureStyle bars{width, 2.6};
    for (const auto& [svg, height] :
         std::vector<std::pair<std::string, double>>{{RenderSvg(SampleLineChart(), style), 2.2},
                                                     {RenderSvg(SampleBoxPlot(), style), 2.2},
                                                     {RenderSvg(SampleBarChart(), bars), 2.6},
                                                     {RenderSvg(SampleHeatmap(), tall), 3.2}}) {
      ExpectFitsCanvas(svg, width);
      EXPECT_NEAR(ParseSvg(svg).height_in, height, 1e-3);
    }
    // Too little height for twelve labeled rows: the canvas grows, nothing overlaps.
    const std::string squeezed = RenderSvg(SampleHeatmap(), style);
    ExpectFitsCanvas(squeezed, width);
    EXPECT_GT(ParseSvg(squeezed).height_in, 2.2);
  }
}

TEST(SvgFigureTest, EscapesTextAndUsesOneFont) {
  LineChart c = SampleLineChart();
  c.title = "a < b & \"c\"";
  const std::string svg = RenderSvg(c);
  EXPECT_NE(svg.find("a &lt; b &amp; &quot;c&quot;"), std::string::npos);
  EXPECT_NE(svg.find("font-family=\"DejaVu Sans, sans-serif\""), std::string::npos);
  EXPECT_EQ(svg.find("font-family", svg.find("font-family") + 1), std::string::npos) << "set once, on the root";
  EXPECT_TRUE(HasText(ParseSvg(svg), "a < b & \"c\""));
}

}  // namespace
}  // namespace intentscope::eval
