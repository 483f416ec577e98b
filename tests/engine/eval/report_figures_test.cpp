// The report's figures (eval::ReportFigures) on a report shaped like the demo
// study's: every figure fits its paper width, has its axis titles, and the
// ablation shows both scoring rules beside the paper's Table I as bars.

#include <cmath>
#include <limits>
#include <map>
#include <random>

#include <gtest/gtest.h>

#include "engine/eval/report.h"
#include "engine/eval/svg_figure.h"
#include "tests/engine/eval/svg_test_support.h"

namespace intentscope::eval {
namespace {

using testing::Element;
using testing::Extent;
using testing::ParsedSvg;
using testing::ParseSvg;

// a0…a5, b0…b5 (appended, not "a" + …: GCC 12's -Wrestrict misfires on that).
std::string ClassLabel(int c) {
  std::string label(c < 6 ? "a" : "b");
  label += std::to_string(c % 6);
  return label;
}

Report SampleReport() {
  std::mt19937_64 rng(2022);
  std::uniform_real_distribution<double> u(0.3, 1.0);
  Report r;
  r.study = "sample";
  r.scoring = intent::Scoring::kLikelihoodRatio;
  r.window_s = 0.45;
  for (int c = 0; c < 12; ++c) r.class_labels.push_back(ClassLabel(c));
  r.class_labels.push_back("other hand");
  for (int c = 0; c < 13; ++c) {
    ClassScores s{r.class_labels[static_cast<std::size_t>(c)], {}, {}};
    if (c < 12)
      for (int f = 0; f < 5; ++f) {
        s.f1_per_fold.push_back(u(rng));
        s.predictability_per_fold.push_back(u(rng));
      }
    r.per_class.push_back(s);
  }
  r.confusion = Eigen::MatrixXd::Zero(13, 13);
  for (int c = 0; c < 12; ++c) {
    r.confusion(c, c) = 0.8;
    r.confusion(c, (c + 1) % 13) = 0.2;
  }
  r.confusion_counts = 100 * r.confusion;
  for (double w : {0.15, 0.3, 0.45, 0.6, 0.75, 0.9, 1.05, 1.2}) r.window_sweep.push_back({w, u(rng), u(rng)});
  for (int k = 9; k >= 0; --k) {
    r.earliness_pick.push_back({-0.1 * k, 100, u(rng), u(rng)});
    r.earliness_place.push_back({-0.1 * k, k == 9 ? 0 : 100, u(rng), u(rng)});  // one offset without samples
  }
  const BaselineComparison baseline{0.854, 0.609, {}};
  for (const intent::Scoring rule : {intent::Scoring::kLikelihood, intent::Scoring::kLikelihoodRatio}) {
    RuleResults& results = r.rules[static_cast<std::size_t>(RuleIndex(rule))];
    results.scoring = rule;
    results.baseline = baseline;
    for (const intent::FeatureSet set : intent::kAllFeatureSets)
      for (const char* validation : {"users", "hands"}) {
        AblationRow row;
        row.features = set;
        row.validation = validation;
        // Distinct per rule, so the test can tell the two apart.
        row.f1 = rule == intent::Scoring::kLikelihood ? 0.50 : 0.75;
        row.predictability = rule == intent::Scoring::kLikelihood ? 0.60 : 0.70;
        results.ablation.push_back(row);
      }
  }
  return r;
}

std::map<std::string, std::string> FiguresByName(const Report& r) {
  std::map<std::string, std::string> out;
  for (const Figure& f : ReportFigures(r)) out[f.name] = f.svg;
  return out;
}

TEST(ReportFiguresTest, EveryFigureFitsItsPaperWidthWithAxisTitles) {
  const auto figures = FiguresByName(SampleReport());
  struct Expected {
    double width_in;
    const char* x_title;
    const char* y_title;
  };
  const std::map<std::string, Expected> expected = {
      {"per_class_f1", {kOneColumnIn, "class (target object)", "F1 [%]"}},
      {"per_class_predictability", {kOneColumnIn, "class (target object)", "predictability [%]"}},
      {"confusion_matrix", {kOneColumnIn, "predicted class", "true class"}},
      {"window_size", {kOneColumnIn, "window Δt [s]", "F1, predictability [%]"}},
      {"earliness_pick", {kOneColumnIn, "time relative to the segment end [s]", "accuracy, predictability [%]"}},
      {"earliness_place", {kOneColumnIn, "time relative to the segment end [s]", "accuracy, predictability [%]"}},
      {"ablation_f1", {kTwoColumnIn, "feature set and validation", "F1 [%]"}},
      {"ablation_predictability", {kTwoColumnIn, "feature set and validation", "predictability [%]"}}};
  ASSERT_EQ(figures.size(), expected.size());
  for (const auto& [name, e] : expected) {
    SCOPED_TRACE(name);
    ASSERT_EQ(figures.count(name), 1u);
    const ParsedSvg doc = ParseSvg(figures.at(name));
    EXPECT_NEAR(doc.width_in, e.width_in, 1e-3);
    EXPECT_GT(doc.height_in, 1.5);
    EXPECT_LT(doc.height_in, 4.5);
    ASSERT_NE(doc.ById("x-title"), nullptr);
    ASSERT_NE(doc.ById("y-title"), nullptr);
    EXPECT_EQ(doc.ById("x-title")->text, e.x_title);
    EXPECT_EQ(doc.ById("y-title")->text, e.y_title);
    EXPECT_EQ(figures.at(name).find("nan"), std::string::npos);
    for (const Element& el : doc.elements) {
      const auto box = Extent(el);
      if (!box) continue;
      EXPECT_TRUE(box->x0 >= -0.01 && box->y0 >= -0.01 && box->x1 <= doc.width + 0.01 && box->y1 <= doc.height + 0.01)
          << el.tag << " " << el.text << " [" << box->x0 << ", " << box->x1 << "] × [" << box->y0 << ", " << box->y1
          << "] outside " << doc.width << " × " << doc.height;
    }
  }
  EXPECT_NE(ParseSvg(figures.at("confusion_matrix")).ById("colorbar"), nullptr);
}

TEST(ReportFiguresTest, AblationShowsBothRulesBesideThePaper) {
  const Report r = SampleReport();
  const ParsedSvg doc = ParseSvg(FiguresByName(r).at("ablation_f1"));
  const auto has = [&](const std::string& text) {
    for (const Element* t : doc.Texts())
      if (t->text == text) return true;
    return false;
  };
  EXPECT_TRUE(has("likelihood (the paper's rule)"));
  EXPECT_TRUE(has("likelihood-ratio"));
  EXPECT_TRUE(has("paper, Table I"));
  EXPECT_TRUE(has("fixation baseline (no HMM)"));
  // Categories: all/users, all/hands, aoi+gs/users, …; series: likelihood,
  // ratio, paper, baseline. The bars' heights are the values: the paper's
  // F1(all, users) = 0.82 and F1(tpa+gs, users) = 0.38 (Table I).
  const auto height = [&](int series, int category) {
    const Element* bar = doc.ById("bar-" + std::to_string(series) + "-" + std::to_string(category));
    return bar ? bar->Number("height") : std::numeric_limits<double>::quiet_NaN();
  };
  EXPECT_NEAR(height(2, 4) / height(2, 0), 0.38 / 0.82, 1e-3);
  EXPECT_NEAR(height(0, 0) / height(2, 0), 0.50 / 0.82, 1e-3);
  EXPECT_NEAR(height(1, 0) / height(2, 0), 0.75 / 0.82, 1e-3);
  EXPECT_NEAR(height(3, 8) / height(2, 0), 0.854 / 0.82, 1e-3);
  EXPECT_TRUE(has("82"));  // the paper's value written above its bar
  for (int c = 0; c < 8; ++c) EXPECT_TRUE(std::isnan(height(3, c)));
  // No box-plot marks for single values.
  EXPECT_EQ(doc.ById("box-0"), nullptr);
}

TEST(ReportFiguresTest, PerClassFiguresHaveOneGroupPerTrueClass) {
  const ParsedSvg doc = ParseSvg(FiguresByName(SampleReport()).at("per_class_f1"));
  EXPECT_NE(doc.ById("box-11"), nullptr);
  EXPECT_EQ(doc.ById("box-12"), nullptr) << "\"other hand\" is never a true class";
  EXPECT_NE(doc.ById("point-11-4"), nullptr);
}

}  // namespace
}  // namespace intentscope::eval
