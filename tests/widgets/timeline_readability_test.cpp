// The timelines readable at a glance (issue 18): every legend entry shown at
// the default window sizes, line styles the legend shows, nice ticks, plot
// areas lined up to the pixel, a score axis around the threshold with what
// is clipped marked, segment names clear of the curves, in English and German.

#include <cmath>

#include <QGraphicsRectItem>
#include <QGraphicsScene>
#include <QGraphicsTextItem>
#include <QImage>
#include <QLineSeries>
#include <QRegularExpression>
#include <gtest/gtest.h>

#include "tests/support/gui_test.h"
#include "tests/widgets/gui_test_support.h"
#include "tests/widgets/simulated_study.h"
#include "tests/widgets/test_study.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/timeline/feature_curves_model.h"
#include "widgets/timeline/likelihood_model.h"
#include "widgets/timeline/segment_model.h"
#include "widgets/timeline/timeline_legend.h"
#include "widgets/timeline/timeline_panel.h"
#include "widgets/timeline/timeline_ticks.h"

// gtest names the window size in failures as "1400x860", not as bytes.
inline void PrintTo(const QSize& size, std::ostream* os) { *os << size.width() << "x" << size.height(); }

namespace intentscope::widgets {
namespace {

// ---------------------------------------------------------------- ticks

TEST(TimelineTicksTest, StepsAreOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(niceCeil(0.37), 0.5);
  EXPECT_DOUBLE_EQ(niceCeil(1.0), 1.0);
  EXPECT_DOUBLE_EQ(niceCeil(1.2), 2.0);
  EXPECT_DOUBLE_EQ(niceCeil(37.0), 50.0);
  EXPECT_DOUBLE_EQ(niceCeil(100.0), 100.0);
  EXPECT_DOUBLE_EQ(niceCeil(4074.9), 5000.0);
  EXPECT_DOUBLE_EQ(niceStep(3.65, 6), 1.0);  // 0, 1, 2, 3 s
  EXPECT_DOUBLE_EQ(niceStep(3.65, 8), 0.5);
  EXPECT_DOUBLE_EQ(niceStep(200.0, 4), 50.0);
}

TEST(TimelineTicksTest, TicksAreMultiplesOfTheStepFromTheAnchor) {
  EXPECT_EQ(tickValues(0.0, 3.65, 1.0), (QList<double>{0, 1, 2, 3}));
  EXPECT_EQ(tickValues(-100.0, 100.0, 50.0), (QList<double>{-100, -50, 0, 50, 100}));
  EXPECT_EQ(tickValues(-0.05, 1.05, 0.5), (QList<double>{0, 0.5, 1}));
  EXPECT_EQ(tickValues(-8.0, 12.0, 10.0, 2.0), (QList<double>{-8, 2, 12}));
  EXPECT_TRUE(tickValues(1.0, 0.0, 1.0).isEmpty());
}

TEST(TimelineTicksTest, LabelsHaveTheDecimalsTheStepNeedsInTheLocalesNotation) {
  const QLocale c(QLocale::English, QLocale::UnitedStates), de(QLocale::German, QLocale::Germany);
  EXPECT_EQ(tickLabel(2.0, 1.0, c), "2");
  EXPECT_EQ(tickLabel(2.9999999999, 1.0, c), "3");
  EXPECT_EQ(tickLabel(1.0, 0.5, c), "1.0");
  EXPECT_EQ(tickLabel(0.5, 0.5, de), "0,5");
  EXPECT_EQ(tickLabel(-1e-12, 0.5, c), "0.0");  // never "-0.0"
  EXPECT_EQ(tickLabel(0.25, 0.05, c), "0.25");
  EXPECT_EQ(tickLabel(-100.0, 50.0, c), "-100");
}

// ---------------------------------------------------------------- helpers

/// Whether `step` is 1, 2 or 5 × 10^k.
bool IsNice(double step) {
  if (!(step > 0.0)) return false;
  const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-12));
  return std::abs(mantissa - 1.0) < 1e-9 || std::abs(mantissa - 2.0) < 1e-9 || std::abs(mantissa - 5.0) < 1e-9;
}

/// Every tick a multiple of one nice step from `anchor`, labelled with no more decimals than it needs.
void ExpectNiceTicks(const QList<double>& ticks, const QStringList& labels, double anchor, const char* axis) {
  SCOPED_TRACE(axis);
  ASSERT_GE(ticks.size(), 2);
  ASSERT_EQ(ticks.size(), labels.size());
  const double step = ticks[1] - ticks[0];
  EXPECT_TRUE(IsNice(step)) << step;
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  const QRegularExpression number(decimals == 0 ? QStringLiteral("^-?\\d+$")
                                                : QStringLiteral("^-?\\d+[.,]\\d{%1}$").arg(decimals));
  for (qsizetype i = 0; i < ticks.size(); ++i) {
    const double k = (ticks[i] - anchor) / step;
    EXPECT_NEAR(k, std::round(k), 1e-9) << ticks[i];
    if (i > 0) {
      EXPECT_NEAR(ticks[i] - ticks[i - 1], step, 1e-9 * step);
    }
    QString label = labels[i];
    label.remove(QStringLiteral("≥ ")).remove(QStringLiteral("≤ "));
    EXPECT_TRUE(number.match(label).hasMatch()) << labels[i].toStdString() << " (step " << step << ")";
  }
}

/// Runs of "ink" (pixels unlike the background) along row `y` of `image` from x0 to x1.
int InkRuns(const QImage& image, const QColor& background, int y, int x0, int x1) {
  int runs = 0;
  bool inside = false;
  for (int x = x0; x <= x1; ++x) {
    bool ink = false;
    for (int dy : {0, 1}) {
      const QColor c = image.pixelColor(x, y + dy);
      ink |= std::max({std::abs(c.red() - background.red()), std::abs(c.green() - background.green()),
                       std::abs(c.blue() - background.blue())}) > 60;
    }
    if (ink && !inside) ++runs;
    inside = ink;
  }
  return runs;
}

TimelineSeries Curve(const QString& name, const QColor& color, const QList<QPointF>& points,
                     Qt::PenStyle style = Qt::SolidLine, TimelineSeries::Kind kind = TimelineSeries::Kind::kOther) {
  TimelineSeries series;
  series.name = name;
  series.color = color;
  series.points = points;
  series.style = style;
  series.kind = kind;
  return series;
}

int SeriesIndex(const TimelinePlot& plot, const QString& name) {
  const QList<QLineSeries*> series = plot.lineSeries();
  for (qsizetype i = 0; i < series.size(); ++i)
    if (series[i]->name() == name) return static_cast<int>(i);
  ADD_FAILURE() << "no curve " << name.toStdString();
  return -1;
}

/// Waits until the panel's plots are laid out with their final insets.
bool Settled(TimelinePanel& panel) {
  return QTest::qWaitFor(
      [&] {
        for (TimelinePlot* plot : panel.plots())
          if (plot->isLayoutPending()) return false;
        return true;
      },
      5000);
}

/// A window of `size` on the tiny simulated study (the paper's scene: 14
/// AOIs, 13 candidates per hand), a pick-and-place trial scored by its model.
std::unique_ptr<MainWindow> OpenScoredWindow(QSize size) {
  MainWindow::Options options;
  options.restoreSession = false;
  auto window = std::make_unique<MainWindow>(options);
  window->resize(size);
  window->show();
  EXPECT_TRUE(QTest::qWaitForWindowExposed(window.get()));
  const testing::SimulatedStudy& sim = testing::TinySimulatedStudy();
  EXPECT_TRUE(window->openStudyNow(QString::fromStdString(sim.directory.string())));
  EXPECT_TRUE(window->selectTrial("P01-right-01"));
  EXPECT_TRUE(window->loadModel(QString::fromStdString(sim.modelFile.string()))) << window->lastError().toStdString();
  EXPECT_TRUE(testing::WaitForAnalysis(*window->session()));
  EXPECT_TRUE(Settled(*window->timelines()));
  QTest::qWait(20);
  return window;
}

// ------------------------------------------------------ at the window sizes

class TimelineWindowTest : public ::testing::TestWithParam<QSize> {};

TEST_P(TimelineWindowTest, EveryLegendEntryIsShownWholeAndApart) {
  auto window = OpenScoredWindow(GetParam());
  ASSERT_EQ(window->size(), GetParam());
  TimelinePanel* panel = window->timelines();
  const int expected[TimelinePanel::kPlotCount] = {14, 13, 1,
                                                   13 + 1};  // AOI; TPA (own gripper out); GS; scores + threshold
  for (int p = 0; p < TimelinePanel::kPlotCount; ++p) {
    const auto which = static_cast<TimelinePanel::Plot>(p);
    TimelineLegend* legend = panel->legend(which);
    SCOPED_TRACE(legend->objectName().toStdString());
    ASSERT_TRUE(legend->isVisible());
    EXPECT_EQ(legend->entryCount(), expected[p]);
    EXPECT_EQ(legend->entryCount(), panel->plot(which)->legendEntries().size());
    const QRect inWindow(legend->mapTo(window.get(), QPoint(0, 0)), legend->size());
    EXPECT_TRUE(window->rect().contains(inWindow)) << "legend outside the window";
    const QRegion visible = legend->visibleRegion();
    for (int i = 0; i < legend->entryCount(); ++i) {
      const QRect r = legend->entryRect(i);
      ASSERT_FALSE(r.isEmpty()) << legend->entryText(i).toStdString();
      EXPECT_TRUE(legend->rect().contains(r)) << legend->entryText(i).toStdString() << " cut off";
      EXPECT_TRUE(QRegion(r).subtracted(visible).isEmpty()) << legend->entryText(i).toStdString() << " hidden";
      for (int j = 0; j < i; ++j)
        EXPECT_FALSE(r.intersects(legend->entryRect(j)))
            << legend->entryText(i).toStdString() << " over " << legend->entryText(j).toStdString();
    }
  }
}

TEST_P(TimelineWindowTest, ThePlotAreasLineUpToThePixel) {
  auto window = OpenScoredWindow(GetParam());
  const QList<TimelinePlot*> plots = window->timelines()->plots();
  const auto edges = [&](TimelinePlot* plot) {
    const QRectF area = plot->plotAreaInViewport();
    const QPointF offset = plot->viewport()->mapTo(window.get(), QPointF(0, 0));
    return std::pair(area.left() + offset.x(), area.right() + offset.x());
  };
  const auto [left, right] = edges(plots.front());
  EXPECT_GT(right - left, 150.0);
  for (TimelinePlot* plot : plots) {
    SCOPED_TRACE(plot->objectName().toStdString());
    EXPECT_NEAR(edges(plot).first, left, 0.01);
    EXPECT_NEAR(edges(plot).second, right, 0.01);
    EXPECT_EQ(plot->timeTicks(), plots.front()->timeTicks());
  }
}

TEST_P(TimelineWindowTest, TicksAreNiceOnEveryAxis) {
  auto window = OpenScoredWindow(GetParam());
  for (TimelinePlot* plot : window->timelines()->plots()) {
    SCOPED_TRACE(plot->objectName().toStdString());
    ExpectNiceTicks(plot->timeTicks(), plot->timeTickLabels(), 0.0, "time");
    EXPECT_EQ(plot->timeTicks().front(), 0.0);
    ExpectNiceTicks(plot->valueTicks(), plot->valueTickLabels(), plot->threshold().value_or(0.0), "value");
  }
  const QList<double> aoi = window->timelines()->plot(TimelinePanel::kAoi)->valueTicks();
  EXPECT_EQ(aoi.front(), 0.0);
  EXPECT_EQ(aoi.back(), 1.0);
}

TEST_P(TimelineWindowTest, TheScoreAxisSpansTheThresholdAndMarksWhatIsClipped) {
  auto window = OpenScoredWindow(GetParam());
  TimelinePlot* plot = window->timelines()->plot(TimelinePanel::kLikelihood);
  const LikelihoodModel& scores = *window->session()->likelihoods();
  ASSERT_FALSE(scores.isEmpty());
  const double threshold = scores.threshold(), low = plot->valueLow(), high = plot->valueHigh();
  EXPECT_DOUBLE_EQ(high - threshold, threshold - low);
  EXPECT_LE(high - threshold, TimelinePanel::kMaxScoreHalfRange);
  EXPECT_GE(high - threshold, TimelinePanel::kMinScoreHalfRange);
  // The model's scores reach far beyond (a log-likelihood ratio of −10⁴ and less).
  double lowest = 0.0;
  for (const std::vector<double>& curve : scores.scores())
    for (double s : curve)
      if (std::isfinite(s)) lowest = std::min(lowest, s);
  ASSERT_LT(lowest, low);
  ASSERT_FALSE(plot->clipStretches().isEmpty());
  EXPECT_TRUE(plot->valueTickLabels().front().startsWith(QStringLiteral("≤ ")))
      << plot->valueTickLabels().front().toStdString();
  for (QLineSeries* series : plot->lineSeries())
    for (const QPointF& p : series->points()) {
      ASSERT_GE(p.y(), low) << series->name().toStdString();
      ASSERT_LE(p.y(), high) << series->name().toStdString();
    }
}

TEST_P(TimelineWindowTest, SegmentNamesLieAboveEveryCurve) {
  auto window = OpenScoredWindow(GetParam());
  for (TimelinePlot* plot : window->timelines()->plots()) {
    SCOPED_TRACE(plot->objectName().toStdString());
    EXPECT_EQ(plot->segmentLabels().size(), plot->segmentCount());  // wide enough for every name here
    const QRectF curves = plot->curveAreaInViewport(), area = plot->plotAreaInViewport();
    for (const QRect& r : plot->segmentLabelRects()) {
      EXPECT_LE(r.bottom(), curves.top()) << "a name reaches into the curves";
      EXPECT_GE(r.top(), area.top());
    }
  }
}

// Without a model the score plot says how to get one, on a panel of its own
// at the top of the plot: no threshold line or cursor strikes the words
// through and no segment name covers them (seen at the first-launch size).
TEST_P(TimelineWindowTest, TheNoModelNoteIsReadableAboveEveryLine) {
  MainWindow::Options options;
  options.restoreSession = false;
  MainWindow window(options);
  window.resize(GetParam());
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ASSERT_TRUE(window.openStudyNow(QString::fromStdString(testing::TinySimulatedStudy().directory.string())));
  ASSERT_TRUE(testing::WaitForAnalysis(*window.session()));
  ASSERT_TRUE(Settled(*window.timelines()));
  window.seek(0.6);  // the cursor inside the plot
  QTest::qWait(20);
  TimelinePlot* plot = window.timelines()->plot(TimelinePanel::kLikelihood);
  ASSERT_FALSE(plot->placeholder().isEmpty());
  const QRectF note = plot->placeholderRectInViewport();
  ASSERT_FALSE(note.isEmpty());
  const QRectF area = plot->plotAreaInViewport();
  EXPECT_TRUE(area.adjusted(-1, -1, 1, 1).contains(note));
  for (const QRect& r : plot->segmentLabelRects()) EXPECT_FALSE(note.intersects(r)) << "a segment name covers it";
  // Stacking order at the note: the text, then its panel, then the rest.
  const QList<QGraphicsItem*> items = plot->scene()->items(plot->mapToScene(note.toAlignedRect()));
  ASSERT_GE(items.size(), 2);
  EXPECT_NE(qgraphicsitem_cast<QGraphicsTextItem*>(items[0]), nullptr);
  const auto* panel = qgraphicsitem_cast<QGraphicsRectItem*>(items[1]);
  ASSERT_NE(panel, nullptr);
  EXPECT_GT(panel->brush().color().alpha(), 200);
}

INSTANTIATE_TEST_SUITE_P(DefaultSizes, TimelineWindowTest, ::testing::Values(QSize(1600, 1000), QSize(1400, 860)),
                         [](const ::testing::TestParamInfo<QSize>& size) {
                           return std::to_string(size.param.width()) + "x" + std::to_string(size.param.height());
                         });

// ---------------------------------------------------------------- styles

TEST(TimelineStyleTest, ACylinderAndACoasterOfOneColourDifferInCurveAndLegend) {
  auto window = OpenScoredWindow(QSize(1400, 860));
  TimelinePanel* panel = window->timelines();
  for (auto [which, cylinder, coaster] :
       {std::tuple(TimelinePanel::kAoi, "a1", "b1"), std::tuple(TimelinePanel::kLikelihood, "pick a1", "place b1")}) {
    TimelinePlot* plot = panel->plot(which);
    SCOPED_TRACE(plot->objectName().toStdString());
    const int a = SeriesIndex(*plot, cylinder), b = SeriesIndex(*plot, coaster);
    ASSERT_GE(a, 0);
    ASSERT_GE(b, 0);
    const QPen pa = plot->lineSeries()[a]->pen(), pb = plot->lineSeries()[b]->pen();
    EXPECT_EQ(pa.color(), pb.color());  // the scene gives both the same green
    EXPECT_EQ(pa.style(), Qt::SolidLine);
    EXPECT_NE(pb.style(), Qt::SolidLine);
    // The legend draws each curve's own pen …
    const QList<TimelinePlot::LegendEntry> entries = plot->legendEntries();
    EXPECT_EQ(entries[a].pen, pa);
    EXPECT_EQ(entries[b].pen, pb);
    // … and the picture shows it: one stroke for the cylinder, dashes for the coaster.
    TimelineLegend* legend = panel->legend(which);
    const QImage image = legend->grab().toImage();
    const auto runs = [&](int entry) {
      const QRect r = legend->entryRect(entry);
      return InkRuns(image, legend->palette().color(QPalette::Base), r.center().y(), r.left() + 2, r.left() + 22);
    };
    EXPECT_EQ(runs(a), 1);
    EXPECT_GE(runs(b), 2);
  }
  // The two grippers' curves differ too.
  TimelinePlot* aoi = panel->plot(TimelinePanel::kAoi);
  const QPen left = aoi->lineSeries()[SeriesIndex(*aoi, "hand_left")]->pen();
  const QPen right = aoi->lineSeries()[SeriesIndex(*aoi, "hand_right")]->pen();
  EXPECT_NE(left.color(), right.color());
  EXPECT_NE(left.dashPattern(), right.dashPattern());
}

TEST(TimelineStyleTest, LegendGroupsPickablesPlaceablesAndHands) {
  auto window = OpenScoredWindow(QSize(1400, 860));
  QStringList groups;
  for (const TimelinePlot::LegendEntry& e : window->timelines()->plot(TimelinePanel::kAoi)->legendEntries())
    if (!groups.contains(e.group)) groups.append(e.group);
  EXPECT_EQ(groups, (QStringList{"pickables", "placeables", "hands"}));
  groups.clear();
  for (const TimelinePlot::LegendEntry& e : window->timelines()->plot(TimelinePanel::kLikelihood)->legendEntries())
    if (!groups.contains(e.group)) groups.append(e.group);
  EXPECT_EQ(groups, (QStringList{"pick", "place", "hand-over", QString()}));  // the threshold last, on its own
}

TEST(TimelineStyleTest, LegendClicksToggleCurvesAndKeepTheirEntry) {
  SegmentModel segments;
  LikelihoodModel likelihoods;
  FeatureCurvesModel curves;
  TimelinePanel panel(&segments, &likelihoods, &curves);
  panel.resize(560, 900);
  panel.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
  TimelinePlot* plot = panel.plot(TimelinePanel::kAoi);
  curves.setCurves(FeatureCurvesModel::kAoi,
                   {Curve("one", Qt::red, {{0.0, 0.1}, {1.0, 0.9}}), Curve("two", Qt::blue, {{0.0, 0.9}, {1.0, 0.1}})});
  TimelineLegend* legend = panel.legend(TimelinePanel::kAoi);
  ASSERT_EQ(legend->entryCount(), 2);
  QTest::mouseClick(legend, Qt::LeftButton, {}, legend->entryRect(0).center());
  EXPECT_FALSE(plot->lineSeries()[0]->isVisible());
  EXPECT_TRUE(plot->lineSeries()[1]->isVisible());
  EXPECT_EQ(legend->entryCount(), 2);  // still there to switch it back on, dimmed
  EXPECT_FALSE(plot->legendEntries()[0].shown);
  // New curves (another trial) keep the choice by name.
  curves.setCurves(FeatureCurvesModel::kAoi,
                   {Curve("two", Qt::blue, {{0.0, 0.5}}), Curve("one", Qt::red, {{0.0, 0.5}})});
  EXPECT_TRUE(plot->lineSeries()[0]->isVisible());
  EXPECT_FALSE(plot->lineSeries()[1]->isVisible());
  QTest::mouseClick(legend, Qt::LeftButton, {}, legend->entryRect(1).center());
  EXPECT_TRUE(plot->lineSeries()[1]->isVisible());
  // The likelihood plot without scores: only the threshold, which has its entry.
  EXPECT_EQ(panel.plot(TimelinePanel::kLikelihood)->lineSeries().size(), 0);
  EXPECT_EQ(panel.legend(TimelinePanel::kLikelihood)->entryCount(), 1);
}

// ------------------------------------------------------------ the panel alone

class TimelinePanelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    m_panel = std::make_unique<TimelinePanel>(&m_segments, &m_likelihoods, &m_curves);
    m_panel->resize(560, 900);
    m_panel->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(m_panel.get()));
  }
  /// Scores at t = 0, 0.1, …, 1.0 s.
  void SetScores(const std::vector<double>& a0, const std::vector<double>& b0) {
    std::vector<double> times;
    for (int i = 0; i <= 10; ++i) times.push_back(0.1 * i);
    m_likelihoods.setScores({"pick a0", "place b0"}, times, {a0, b0}, std::vector<int>(times.size(), -1));
    ASSERT_TRUE(Settled(*m_panel));
  }
  TimelinePlot* scores() const { return m_panel->plot(TimelinePanel::kLikelihood); }

  SegmentModel m_segments;
  LikelihoodModel m_likelihoods;
  FeatureCurvesModel m_curves;
  std::unique_ptr<TimelinePanel> m_panel;
};

TEST_F(TimelinePanelTest, ScoresFarFromTheThresholdAreClippedAtPlusMinus100AndMarked) {
  SetScores({-3, -1, 2, 5, 250, 300, 250, 5, 0, -1, -2}, {-1e6, -1e6, -1e6, -5, -4, -3, -2, -1, -1, -1, -1});
  EXPECT_EQ(scores()->valueLow(), -100.0);
  EXPECT_EQ(scores()->valueHigh(), 100.0);
  const QList<ClipStretch> clips = scores()->clipStretches();
  ASSERT_EQ(clips.size(), 2);
  EXPECT_TRUE(clips[0].above);
  EXPECT_NEAR(clips[0].start, 0.4, 1e-12);
  EXPECT_NEAR(clips[0].end, 0.6, 1e-12);
  EXPECT_FALSE(clips[1].above);
  EXPECT_NEAR(clips[1].start, 0.0, 1e-12);
  EXPECT_NEAR(clips[1].end, 0.2, 1e-12);
  EXPECT_TRUE(scores()->valueTickLabels().back().startsWith(QStringLiteral("≥ ")));
  EXPECT_TRUE(scores()->valueTickLabels().front().startsWith(QStringLiteral("≤ ")));
  EXPECT_EQ(scores()->lineSeries()[0]->at(5).y(), 100.0);  // drawn at the edge
  EXPECT_EQ(scores()->lineSeries()[1]->at(0).y(), -100.0);
  EXPECT_EQ(scores()->lineSeries()[0]->at(3).y(), 5.0);  // the rest as it is
}

TEST_F(TimelinePanelTest, ScoresNearTheThresholdGetASmallSymmetricRangeAndNoMarks) {
  m_likelihoods.setThreshold(2.0);
  SetScores({-3, -1, 2, 5, 9, 8, 7, 5, 0, -1, -2}, {-5, -4, -3, -2, -1, 0, 1, 2, 3, 4, 5});
  EXPECT_EQ(scores()->valueLow(), 2.0 - 10.0);
  EXPECT_EQ(scores()->valueHigh(), 2.0 + 10.0);
  EXPECT_TRUE(scores()->clipStretches().isEmpty());
  for (const QString& label : scores()->valueTickLabels()) EXPECT_FALSE(label.contains(QStringLiteral("≥")));
  EXPECT_TRUE(scores()->valueTicks().contains(2.0));  // ticks count from the threshold
}

TEST_F(TimelinePanelTest, ScoreCurvesTakeTheirTargetsColourAndStyle) {
  m_curves.setCurves(FeatureCurvesModel::kAoi,
                     {Curve("a0", QColor("#d62728"), {{0.0, 0.5}}, Qt::SolidLine, TimelineSeries::Kind::kPickable),
                      Curve("b0", QColor("#d62728"), {{0.0, 0.5}}, Qt::DashLine, TimelineSeries::Kind::kPlaceable)});
  SetScores({0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
  const QList<TimelinePlot::LegendEntry> entries = scores()->legendEntries();
  ASSERT_EQ(entries.size(), 3);
  EXPECT_EQ(entries[0].pen.color(), QColor("#d62728"));
  EXPECT_EQ(entries[0].pen.style(), Qt::SolidLine);
  EXPECT_EQ(entries[1].pen.color(), QColor("#d62728"));
  EXPECT_NE(entries[1].pen.style(), Qt::SolidLine);
  EXPECT_EQ(entries[0].group, "pick");
  EXPECT_EQ(entries[0].text, "a0");
  EXPECT_EQ(entries[0].toolTip, "pick a0");
  EXPECT_EQ(entries[1].group, "place");
}

TEST_F(TimelinePanelTest, SegmentNamesStayInTheirStripAboveCurvesAtTheTop) {
  m_segments.setTrial({{"T", Hand::kRight, study::Phase::kPick, 0.0, 0.5, "a1"},
                       {"T", Hand::kRight, study::Phase::kPlace, 0.5, 1.0, "b1"}},
                      "T");
  const QList<TimelineSeries> top = {Curve("a1", Qt::green, {{0.0, 1.0}, {1.0, 1.0}})};
  m_curves.setCurves(FeatureCurvesModel::kAoi, top);
  m_curves.setCurves(FeatureCurvesModel::kGs, top);
  SetScores({500, 500, 500, 500, 500, 500, 500, 500, 500, 500, 500}, {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
  for (TimelinePlot* plot : m_panel->plots()) {
    SCOPED_TRACE(plot->objectName().toStdString());
    EXPECT_EQ(plot->segmentLabels(), (QStringList{"pick a1 R", "place b1 R"}));
    const QRectF curves = plot->curveAreaInViewport();
    for (const QRect& r : plot->segmentLabelRects()) EXPECT_LE(r.bottom(), curves.top());
  }
}

TEST(TimelinePlotTest, ATrialOfThreeAndAHalfSecondsIsTickedInWholeSeconds) {
  TimelinePlot plot(QStringLiteral("plot"));
  plot.resize(360, 200);
  plot.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&plot));
  plot.setTimeRange(0.0, 3.65);
  QTest::qWait(10);
  EXPECT_EQ(plot.timeTickLabels(), (QStringList{"0", "1", "2", "3"}));
  plot.setValueRange(-0.05, 1.05, "GS");
  EXPECT_EQ(plot.valueTicks().front(), 0.0);  // not -0.05 … 1.05
  EXPECT_EQ(plot.valueTicks().back(), 1.0);
}

// ---------------------------------------------------------------- German

TEST(TimelineGermanTest, SegmentNamesLegendHeadingsTheGsCurveAndNumbersAreGerman) {
  const testing::ScopedLocale german(QLocale(QLocale::German, QLocale::Germany));
  const std::filesystem::path dir = testing::SaveTestStudy("timelines-de");
  {
    MainWindow::Options options;
    options.restoreSession = false;
    MainWindow window(options);
    window.resize(1400, 860);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    ASSERT_TRUE(window.openStudyNow(QString::fromStdString(dir.string()))) << window.lastError().toStdString();
    ASSERT_TRUE(testing::WaitForAnalysis(*window.session()));
    ASSERT_TRUE(Settled(*window.timelines()));
    TimelinePanel* panel = window.timelines();
    const QStringList names = panel->plot(TimelinePanel::kAoi)->segmentLabels();
    ASSERT_EQ(names.size(), 2);
    EXPECT_TRUE(names[0].startsWith(QStringLiteral("Greifen "))) << names[0].toStdString();
    EXPECT_TRUE(names[1].startsWith(QStringLiteral("Ablegen "))) << names[1].toStdString();
    const QList<QLineSeries*> gs = panel->plot(TimelinePanel::kGs)->lineSeries();
    ASSERT_EQ(gs.size(), 1);
    EXPECT_EQ(gs.front()->name(), QStringLiteral("GS rechts"));
    QStringList groups;
    for (const TimelinePlot::LegendEntry& e : panel->plot(TimelinePanel::kAoi)->legendEntries())
      if (!groups.contains(e.group)) groups.append(e.group);
    EXPECT_EQ(groups, (QStringList{"Greifobjekte", "Ablageorte", "Hände"}));
    for (const QString& label : panel->plot(TimelinePanel::kGs)->valueTickLabels())
      EXPECT_FALSE(label.contains(QLatin1Char('.'))) << label.toStdString();
    EXPECT_TRUE(panel->plot(TimelinePanel::kGs)->valueTickLabels().contains(QStringLiteral("0,5")));
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace intentscope::widgets
