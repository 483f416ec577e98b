// The feature plots have a model, as the log-likelihoods do (issue 22):
// ReplaySession fills FeatureCurvesModel from the trial's features, so the
// timelines show them without MainWindow handing curves over.

#include <memory>
#include <vector>

#include <QTest>
#include <gtest/gtest.h>

#include "tests/widgets/gui_test_support.h"
#include "tests/widgets/simulated_study.h"
#include "widgets/replay/feature_series.h"
#include "widgets/replay/replay_session.h"
#include "widgets/replay/trial_features.h"
#include "widgets/timeline/feature_curves_model.h"
#include "widgets/timeline/likelihood_model.h"
#include "widgets/timeline/segment_model.h"
#include "widgets/timeline/timeline_panel.h"

namespace intentscope::widgets {
namespace {

QStringList Names(const QList<TimelineSeries>& curves) {
  QStringList names;
  for (const TimelineSeries& s : curves) names.append(s.name);
  return names;
}

TEST(FeatureCurvesTest, TheSessionFillsTheModelAndThePanelDrawsIt) {
  const testing::SimulatedStudy& tiny = testing::TinySimulatedStudy();
  ReplaySession session;
  TimelinePanel panel(session.segments(), session.likelihoods(), session.featureCurves());
  FeatureCurvesModel& curves = *session.featureCurves();
  session.setStudy(QString::fromStdString(tiny.directory.string()), std::make_shared<study::LoadedStudy>(tiny.loaded));
  EXPECT_TRUE(curves.curves(FeatureCurvesModel::kAoi).isEmpty());

  const study::Trial& trial = *session.study()->FindTrial("P01-right-00");
  ASSERT_TRUE(session.selectTrial("P01-right-00"));
  if (session.isAnalysisPending()) {
    EXPECT_TRUE(curves.curves(FeatureCurvesModel::kTpa).isEmpty());
    EXPECT_TRUE(curves.status().contains("P01-right-00")) << curves.status().toStdString();
    EXPECT_EQ(panel.plot(TimelinePanel::kTpa)->lineSeries().size(), 0);
  }
  ASSERT_TRUE(testing::WaitForAnalysis(session));
  const TrialFeatures& features = *session.features();
  const scene::Scene& scene = session.study()->scene;
  const Hand first = session.shownHand();
  EXPECT_EQ(Names(curves.curves(FeatureCurvesModel::kAoi)), Names(aoiSeries(features, trial, scene)));
  EXPECT_EQ(Names(curves.curves(FeatureCurvesModel::kTpa)), Names(tpaSeries(features, first, trial, scene)));
  EXPECT_EQ(curves.curves(FeatureCurvesModel::kGs).front().points, gsSeries(features, first, trial).front().points);
  EXPECT_TRUE(curves.status().isEmpty());
  EXPECT_EQ(panel.plot(TimelinePanel::kAoi)->lineSeries().size(), curves.curves(FeatureCurvesModel::kAoi).size());

  // Another hand: its TPA and GS; the AOI curves (both hands') are left alone.
  std::vector<FeatureCurvesModel::Plot> changed;
  QObject::connect(&curves, &FeatureCurvesModel::changed, [&](FeatureCurvesModel::Plot p) { changed.push_back(p); });
  const Hand other = first == Hand::kLeft ? Hand::kRight : Hand::kLeft;
  session.setHandSelection(other == Hand::kLeft ? HandSelection::kLeft : HandSelection::kRight);
  ASSERT_EQ(session.shownHand(), other);
  EXPECT_EQ(Names(curves.curves(FeatureCurvesModel::kTpa)), Names(tpaSeries(features, other, trial, scene)));
  EXPECT_EQ(curves.curves(FeatureCurvesModel::kGs).front().points, gsSeries(features, other, trial).front().points);
  EXPECT_EQ(changed, (std::vector<FeatureCurvesModel::Plot>{FeatureCurvesModel::kTpa, FeatureCurvesModel::kGs}));
}

}  // namespace
}  // namespace intentscope::widgets
