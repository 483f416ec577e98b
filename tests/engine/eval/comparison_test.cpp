// Compare (issue 20): two evaluations joined sample by sample, classes by
// name; a model compared with itself changes nothing, a model trained on
// less data changes samples that can be counted; the figures are the
// report's figure code, the CSV is what a chart draws.

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include <gtest/gtest.h>

#include "engine/eval/comparison.h"
#include "engine/eval/report.h"
#include "engine/eval/segment_training.h"
#include "engine/scene/scene_json.h"
#include "engine/sim/simulate.h"
#include "engine/study/labels.h"
#include "tests/engine/eval/svg_test_support.h"
#include "tests/support/shared_data.h"

namespace intentscope::eval {
namespace {

ComparisonSide Side(std::vector<std::string> classes, std::vector<std::string> trials,
                    std::vector<SampleOutcome> samples) {
  ComparisonSide s;
  s.class_labels = std::move(classes);
  s.trial_ids = std::move(trials);
  s.samples = std::move(samples);
  return s;
}

TEST(ComparisonTest, JoinsSamplesByTrialHandAndFrameAndClassesByName) {
  // b lists its classes and trials in another order: the join must not care.
  ComparisonSide a = Side({"a0", "a1", "b0"}, {"T1", "T2"},
                          {{0, Hand::kRight, 5, 0.05, 0, 0, 1.0},    // right, stays right
                           {0, Hand::kRight, 6, 0.06, 0, 1, 2.0},    // wrong → right in b (fixed)
                           {1, Hand::kLeft, 3, 0.03, 2, 2, 3.0},     // right → none in b (broken)
                           {1, Hand::kLeft, 4, 0.04, 2, -1, 0.0}});  // only in a
  a.class_f1 = {0.5, std::nullopt, 0.8};
  ComparisonSide b = Side({"b0", "a0", "a1"}, {"T2", "T1"},
                          {{1, Hand::kRight, 5, 0.05, 1, 1, 1.5},
                           {1, Hand::kRight, 6, 0.06, 1, 1, 2.5},
                           {0, Hand::kLeft, 3, 0.03, 0, -1, 0.0},
                           {0, Hand::kRight, 3, 0.03, 0, 0, 0.0}});  // other hand: only in b
  b.class_f1 = {0.6, 0.75, std::nullopt};
  const Comparison c = Compare(std::move(a), std::move(b));
  EXPECT_EQ(c.common_samples, 3);
  ASSERT_EQ(c.changed.size(), 2u);
  EXPECT_EQ(c.fixed, 1);
  EXPECT_EQ(c.broken, 1);
  EXPECT_EQ(c.trial_ids, (std::vector<std::string>{"T1", "T2"}));
  ASSERT_EQ(c.classes.size(), 3u);
  EXPECT_EQ(c.classes[0].label, "a0");
  EXPECT_DOUBLE_EQ(*c.classes[0].f1_delta(), 0.75 - 0.5);
  EXPECT_FALSE(c.classes[1].f1_delta());  // a has no F1 for a1
  EXPECT_DOUBLE_EQ(*c.classes[2].f1_delta(), 0.6 - 0.8);
  const ChangedSample& fixed = c.changed[0];
  EXPECT_EQ(c.trial_ids[static_cast<std::size_t>(fixed.trial)], "T1");
  EXPECT_EQ(fixed.frame, 6);
  EXPECT_EQ(c.classes[static_cast<std::size_t>(fixed.predicted_a)].label, "a1");
  EXPECT_EQ(c.classes[static_cast<std::size_t>(fixed.predicted_b)].label, "a0");
  EXPECT_TRUE(fixed.fixed());
  EXPECT_EQ(c.changed[1].predicted_b, -1);
  EXPECT_TRUE(c.changed[1].broken());
}

TEST(ComparisonTest, TwoModelsOnOneStudyDifferWhereTheirTrainingDiffers) {
  sim::SimulationOptions options;
  options.scene = scene::LoadScene(intentscope::testing::ResourceDir() / "scenes" / "pick-place-12.json");
  options.participants = 2;
  options.seed = 11;
  const study::Study simulated = sim::SimulateStudy(options);
  auto data = BuildEvaluationData(simulated, study::DefaultLabels(simulated));
  ASSERT_TRUE(data);
  const auto all = [](const EvaluationData&, const SegmentFrames&) { return true; };
  const auto one = [](const EvaluationData& d, const SegmentFrames& s) { return ParticipantOf(d, s) == "P01"; };
  const intent::IntentionModel full = TrainOnSegments(*data, {}, all);
  const intent::IntentionModel small = TrainOnSegments(*data, {}, one);

  const ComparisonSide same_a = SideFromModel(*data, full, "full");
  const Comparison same = Compare(same_a, SideFromModel(*data, full, "full again"));
  EXPECT_TRUE(same.changed.empty());
  EXPECT_EQ(same.common_samples, static_cast<int>(same_a.samples.size()));
  for (const ClassComparison& k : same.classes) {
    if (k.f1_delta()) {
      EXPECT_EQ(*k.f1_delta(), 0.0) << k.label;
    }
  }

  const Comparison c = Compare(SideFromModel(*data, small, "P01 only"), SideFromModel(*data, full, "both"));
  // Every labeled frame of every segment is a sample of both.
  int frames = 0;
  for (const SegmentFrames& s : data->segments) frames += s.end - s.first;
  EXPECT_EQ(c.common_samples, frames);
  EXPECT_FALSE(c.changed.empty());
  // The changed samples account for the difference in correct predictions.
  const auto correct = [](const ComparisonSide& s) { return s.confusion_counts.diagonal().sum(); };
  EXPECT_DOUBLE_EQ(correct(c.b) - correct(c.a), c.fixed - c.broken);
  ASSERT_TRUE(c.a.f1 && c.b.f1);
  EXPECT_NE(*c.a.f1, *c.b.f1);
  ASSERT_EQ(c.a.class_colors.size(), c.a.class_labels.size());
  EXPECT_FALSE(c.a.class_colors.front().empty());  // the scene colours its cylinders
  EXPECT_TRUE(c.a.class_colors.back().empty());    // "other hand"

  for (const NamedChart& chart : ComparisonCharts(c)) {
    const testing::ParsedSvg svg = testing::ParseSvg(RenderSvg(chart.chart, chart.style));
    EXPECT_TRUE(svg.ById("x-title") != nullptr) << chart.name;
    EXPECT_TRUE(svg.ById("y-title") != nullptr) << chart.name;
    // Every bar inside the axis (percentages on a 0–1 axis drew each bar at full height).
    if (const auto* bars = std::get_if<BarChart>(&chart.chart)) {
      for (const auto& series : bars->series)
        for (const double v : series.values)
          if (!std::isnan(v)) {
            EXPECT_GE(v, bars->y_min) << chart.name;
            EXPECT_LE(v, bars->y_max) << chart.name;
          }
    }
  }
}

// A side evaluated by cross-validation runs only what the comparison shows,
// at the side's own window and rule; the rest of the run is the caller's.
TEST(ComparisonTest, ASidesRunIsAllFeaturesAcrossUsersAtItsWindowAndRule) {
  EvaluationOptions base;
  base.seed = 7;
  base.user_folds = 3;
  base.hands_validation = true;
  base.training.fit.threads = 1;
  base.training.scoring = intent::Scoring::kLikelihoodRatio;
  const EvaluationOptions side = SideRunOptions(base, 0.3, intent::Scoring::kLikelihood);
  EXPECT_EQ(side.feature_sets, std::vector<intent::FeatureSet>{intent::FeatureSet::kAll});
  EXPECT_TRUE(side.users_validation);
  EXPECT_FALSE(side.hands_validation);
  EXPECT_TRUE(side.window_sweep_s.empty());
  EXPECT_TRUE(side.keep_samples);
  EXPECT_EQ(side.training.window_s, 0.3);
  EXPECT_EQ(side.training.scoring, intent::Scoring::kLikelihood);
  EXPECT_EQ(side.seed, 7u);
  EXPECT_EQ(side.user_folds, 3);
  EXPECT_EQ(side.training.fit.threads, 1u);
}

TEST(ChartCsvTest, WritesWhatTheChartDrawsOneValueARow) {
  LineChart line;
  line.series = {{"F1, users", {0.15, 0.3}, {40, NAN}, "#000000"}};
  EXPECT_EQ(ChartToCsv(line), "series,x,y\n\"F1, users\",0.15,40\n\"F1, users\",0.3,\n");
  BarChart bars;
  bars.categories = {{"users", "AOI + GS"}, {"hands", "AOI + GS"}};
  bars.series = {{"ratio", "#000000", {61.5, NAN}}};
  EXPECT_EQ(ChartToCsv(bars), "group,category,series,value\nAOI + GS,users,ratio,61.5\n");
  Heatmap map;
  map.row_labels = {"a0"};
  map.col_labels = {"a0", "say \"b\""};
  map.values = Eigen::MatrixXd{{0.25, 0.75}};
  EXPECT_EQ(ChartToCsv(map), "row,column,value\na0,a0,0.25\na0,\"say \"\"b\"\"\",0.75\n");
  BoxPlot box;
  box.groups = {{"a1", {80, 90.5}, "#000000"}};
  EXPECT_EQ(ChartToCsv(box), "group,value\na1,80\na1,90.5\n");
}

// WCAG contrast of "#rrggbb" on white.
double ContrastOnWhite(const std::string& hex) {
  const auto lin = [](int c) {
    const double v = c / 255.0;
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  };
  int rgb[3];
  for (int k = 0; k < 3; ++k) rgb[k] = std::stoi(hex.substr(1 + 2 * static_cast<std::size_t>(k), 2), nullptr, 16);
  const double l = 0.2126 * lin(rgb[0]) + 0.7152 * lin(rgb[1]) + 0.0722 * lin(rgb[2]);
  return 1.05 / (l + 0.05);
}

TEST(HeatmapColorsTest, ClassNamesCarryTheSceneColoursLegibly) {
  Heatmap map;
  map.row_labels = {"a0", "a1"};
  map.col_labels = {"a0", "a1"};
  map.row_colors = map.col_colors = {"#f0e442", "#0072b2"};  // yellow, blue
  map.values = Eigen::MatrixXd{{1, 0}, {0.5, 0.5}};
  const testing::ParsedSvg svg = testing::ParseSvg(RenderSvg(map));
  int swatches = 0, labels = 0;
  for (const testing::Element& e : svg.elements) {
    if (e.tag == "rect" && (e.Attr("fill") == "#f0e442" || e.Attr("fill") == "#0072b2")) ++swatches;
    if (e.tag == "text" && (e.text == "a0" || e.text == "a1")) {
      ++labels;
      ASSERT_TRUE(e.Attr("fill")) << e.text;
      EXPECT_GE(ContrastOnWhite(*e.Attr("fill")), 4.5) << e.text << " " << *e.Attr("fill");
      if (e.text == "a1") {
        EXPECT_EQ(*e.Attr("fill"), "#0072b2");  // dark enough already: kept
      }
    }
  }
  EXPECT_EQ(swatches, 4);  // one beside each row and column label
  EXPECT_EQ(labels, 4);
}

}  // namespace
}  // namespace intentscope::eval
