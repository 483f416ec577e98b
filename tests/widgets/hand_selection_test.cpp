// The hand selector: timelines and the 3D overlay follow the left, right or
// acting hand; the choice is remembered.

#include <QComboBox>
#include <QLineSeries>
#include <gtest/gtest.h>

#include "tests/widgets/gui_test_support.h"
#include "tests/widgets/simulated_study.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/playback/playback_clock.h"
#include "widgets/replay/hand_selector.h"
#include "widgets/replay/trial_features.h"
#include "widgets/sceneview/scene_view.h"
#include "widgets/timeline/segment_model.h"
#include "widgets/timeline/timeline_panel.h"

namespace intentscope::widgets {
namespace {

QString StudyDir() { return QString::fromStdString(testing::TinySimulatedStudy().directory.string()); }

/// Mid-time of the trial's segment of `hand` and `phase`.
double Inside(const SegmentModel& segments, Hand hand, study::Phase phase) {
  for (int row = 0; row < segments.rowCount(); ++row) {
    const study::Segment& s = segments.segment(row);
    if (s.hand == hand && s.phase == phase) return 0.5 * (s.start + s.end);
  }
  ADD_FAILURE() << "no such segment";
  return 0.0;
}

/// What every view shows is `hand`'s: plot titles, GS curve, the selector's
/// "Acting" entry and the 3D view's motion overlay.
void ExpectShowing(MainWindow& window, Hand hand) {
  const QString name = hand == Hand::kLeft ? "left" : "right";
  EXPECT_EQ(window.session()->shownHand(), hand);
  EXPECT_TRUE(window.timelines()->plot(TimelinePanel::kTpa)->chart()->title().contains(name));
  EXPECT_TRUE(window.timelines()->plot(TimelinePanel::kLikelihood)->chart()->title().contains(name));
  const QList<QLineSeries*> gs = window.timelines()->plot(TimelinePanel::kGs)->lineSeries();
  ASSERT_EQ(gs.size(), 1);
  EXPECT_EQ(gs.front()->name(), "GS " + name);
  const TrialFeatures* features = window.session()->features();
  ASSERT_NE(features, nullptr);
  const MotionOverlay expected = features->overlayAt(hand, window.sceneView()->frame());
  const MotionOverlay& shown = window.sceneView()->motionOverlay();
  EXPECT_EQ(shown.predictedHand, expected.predictedHand);
  ASSERT_EQ(shown.targets.size(), expected.targets.size());
  for (std::size_t k = 0; k < shown.targets.size(); ++k) EXPECT_EQ(shown.targets[k].tpa, expected.targets[k].tpa);
}

TEST(HandSelectionTest, ActingFollowsTheLabeledSegmentUnderTheCursor) {
  MainWindow::Options options;
  options.restoreSession = false;
  MainWindow window(options);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ASSERT_TRUE(window.openStudyNow(StudyDir()));
  // Hand-over right → left: the right hand picks, the left hand places.
  ASSERT_TRUE(window.selectTrial("P01-handover_rl-00"));
  ASSERT_TRUE(testing::WaitForAnalysis(*window.session()));
  EXPECT_EQ(window.handSelector()->selection(), HandSelection::kActing);
  const SegmentModel& segments = *window.session()->segments();
  window.seek(Inside(segments, Hand::kRight, study::Phase::kPick));
  ExpectShowing(window, Hand::kRight);
  EXPECT_EQ(window.handSelector()->comboBox()->itemText(0), "Acting (right)");
  window.seek(Inside(segments, Hand::kLeft, study::Phase::kPlace));
  ExpectShowing(window, Hand::kLeft);
  EXPECT_EQ(window.handSelector()->comboBox()->itemText(0), "Acting (left)");
  // A fixed choice ignores the segments.
  window.handSelector()->comboBox()->setCurrentIndex(2);  // Right
  EXPECT_EQ(window.session()->handSelection(), HandSelection::kRight);
  ExpectShowing(window, Hand::kRight);
  window.handSelector()->comboBox()->setCurrentIndex(1);  // Left
  window.seek(Inside(segments, Hand::kRight, study::Phase::kPick));
  ExpectShowing(window, Hand::kLeft);
}

TEST(HandSelectionTest, TheChoiceIsRemembered) {
  {
    AppSettings seeded;  // not a first launch: no demo study
    seeded.recentStudies = {StudyDir()};
    seeded.lastStudy = StudyDir();
    seeded.save();
  }
  MainWindow::Options persistent;
  persistent.restoreSession = true;
  {
    MainWindow first(persistent);
    first.show();
    first.handSelector()->comboBox()->setCurrentIndex(1);  // Left
    first.close();
  }
  MainWindow second(persistent);
  EXPECT_EQ(second.handSelector()->selection(), HandSelection::kLeft);
  EXPECT_EQ(second.session()->handSelection(), HandSelection::kLeft);
  second.close();
  QSettings().clear();
}

}  // namespace
}  // namespace intentscope::widgets
