// The segment track (issue 19) driven as a researcher drives it: real mouse
// and key events on the shown window of the test study (test_study.h: in
// P01-right-00 the right hand picks over [0, 1] s, presses the trigger at
// 1 s and places until the end; its default labels are that pick and place).

#include <filesystem>
#include <fstream>
#include <sstream>

#include <QApplication>
#include <QDoubleSpinBox>
#include <QMenu>
#include <QMouseEvent>
#include <QStatusBar>
#include <QTableWidget>
#include <QTest>
#include <QUndoStack>
#include <gtest/gtest.h>

#include "engine/study/study_io.h"
#include "tests/widgets/gui_test_support.h"
#include "tests/widgets/test_study.h"
#include "widgets/labeling/label_document.h"
#include "widgets/labeling/segment_track.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/mainwindow/shortcuts_dialog.h"
#include "widgets/playback/playback_clock.h"
#include "widgets/replay/replay_session.h"
#include "widgets/timeline/segment_model.h"
#include "widgets/timeline/timeline_panel.h"

namespace intentscope::widgets {
namespace {

constexpr double kFrame = 1.0 / testing::kTestFrameRate;

class SegmentTrackTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::SaveTestStudy("track");
    MainWindow::Options options;
    options.restoreSession = false;
    options.errorDialogs = false;
    options.trainDemoModel = false;
    window_ = std::make_unique<MainWindow>(options);
    window_->resize(1400, 900);
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    ASSERT_TRUE(window_->openStudyNow(QString::fromStdString(dir_.string()))) << window_->lastError().toStdString();
    ASSERT_TRUE(testing::WaitForAnalysis(*window_->session()));
    window_->activateWindow();
    (void)QTest::qWaitForWindowActive(window_.get(), 2000);
    QTest::qWait(30);  // the plots' layout settles, the track aligns with it
    track_ = window_->segmentTrack();
  }
  void TearDown() override {
    window_.reset();
    std::filesystem::remove_all(dir_);
  }

  /// The labels as a labels.csv would hold them (SaveLabels' bytes).
  std::string LabelsBytes() const {
    const auto file = dir_ / "check.csv";
    study::SaveLabels(window_->session()->labels(), file);
    std::ifstream in(file, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
  }

  QPoint At(double t, Hand hand) const {
    return {track_->xOfTime(t), track_->laneTop(hand) + SegmentTrack::kLaneHeight / 2};
  }
  std::size_t IndexOf(Hand hand, study::Phase phase) const {
    const auto& segments = track_->segments();
    for (std::size_t i = 0; i < segments.size(); ++i)
      if (segments[i].hand == hand && segments[i].phase == phase) return i;
    ADD_FAILURE() << "no such segment";
    return 0;
  }
  const study::Segment& Segment(Hand hand, study::Phase phase) const {
    return track_->segments()[IndexOf(hand, phase)];
  }

  /// A drag with the left button from `from` to `to` in a few moves, with
  /// `modifiers` held during the moves and the release.
  void Drag(QPoint from, QPoint to, Qt::KeyboardModifiers modifiers = {},
            std::optional<study::SnapPoint>* shownSnap = nullptr) {
    QTest::mousePress(track_, Qt::LeftButton, modifiers, from);
    for (int i = 1; i <= 4; ++i) {
      const QPoint p = from + (to - from) * i / 4;
      QMouseEvent move(QEvent::MouseMove, p, track_->mapToGlobal(p), Qt::NoButton, Qt::LeftButton, modifiers);
      QApplication::sendEvent(track_, &move);
    }
    if (shownSnap != nullptr) *shownSnap = track_->activeSnap();
    QTest::mouseRelease(track_, Qt::LeftButton, modifiers, to);
  }

  // A key goes where X11 sends it: to the widget with the keyboard focus
  // (the window itself only when nothing has it).
  void Key(int key, Qt::KeyboardModifiers modifiers = {}) {
    QWidget* focus = QApplication::focusWidget();
    QTest::keyClick(focus ? focus : window_.get(), Qt::Key(key), modifiers);
  }

  std::filesystem::path dir_;
  std::unique_ptr<MainWindow> window_;
  SegmentTrack* track_ = nullptr;
};

TEST_F(SegmentTrackTest, ShowsTheTrialsSegmentsOnTheTimelinesTimeAxis) {
  ASSERT_EQ(track_->segments().size(), 2u);
  const auto* plot = window_->timelines()->plot(TimelinePanel::kLikelihood);
  const QPoint plotX = plot->viewport()->mapTo(window_.get(), plot->positionOfTime(1.0));
  const QPoint trackX = track_->mapTo(window_.get(), QPoint(track_->xOfTime(1.0), 0));
  EXPECT_NEAR(trackX.x(), plotX.x(), 1) << "the track and the plots share one time axis";
  const QRect pick = track_->segmentRect(IndexOf(Hand::kRight, study::Phase::kPick));
  EXPECT_GE(pick.top(), track_->laneTop(Hand::kRight));
}

TEST_F(SegmentTrackTest, MouseAndKeyEditsThenUndoAllRestoreTheLabelsAndRedoAllTheEdits) {
  const std::string original = LabelsBytes();
  QUndoStack* undo = window_->session()->labelDocument()->undoStack();
  ASSERT_EQ(undo->count(), 0);

  // 1. The place's start dragged to ~1.3 s with Shift: frames only.
  Drag(At(1.0, Hand::kRight) + QPoint(2, 0), At(1.3, Hand::kRight), Qt::ShiftModifier);
  const double movedStart = Segment(Hand::kRight, study::Phase::kPlace).start;
  EXPECT_NEAR(movedStart, 1.3, 0.02);
  EXPECT_NEAR(std::remainder(movedStart, kFrame), 0.0, 1e-9) << "on the frame grid";
  // 2. Dragged back to 3 px after the press: snaps to the trigger press (1 s), shown while dragging.
  std::optional<study::SnapPoint> shown;
  Drag(At(movedStart, Hand::kRight) + QPoint(1, 0), At(1.0, Hand::kRight) + QPoint(3, 0), {}, &shown);
  ASSERT_TRUE(shown);
  EXPECT_EQ(shown->kind, study::SnapKind::kTriggerPress);
  EXPECT_NEAR(Segment(Hand::kRight, study::Phase::kPlace).start, 1.0, 1e-9);
  // 3. The same drag with Shift held lands beside it, on a frame.
  Drag(At(1.0, Hand::kRight) + QPoint(2, 0), At(1.0, Hand::kRight) + QPoint(6, 0), Qt::ShiftModifier, &shown);
  ASSERT_TRUE(shown);
  EXPECT_EQ(shown->kind, study::SnapKind::kFrame);
  const double unsnapped = Segment(Hand::kRight, study::Phase::kPlace).start;
  EXPECT_GT(unsnapped, 1.0 + kFrame / 2);
  // 4. A new segment dragged on the empty left lane: a pick of the trial's target.
  Drag(At(0.2, Hand::kLeft), At(0.6, Hand::kLeft), Qt::ShiftModifier);
  ASSERT_EQ(track_->segments().size(), 3u);
  const study::Segment created = Segment(Hand::kLeft, study::Phase::kPick);
  EXPECT_NEAR(created.start, 0.2, 0.02);
  EXPECT_NEAR(created.end, 0.6, 0.02);
  // 5. Relabel with T: the popup lists the left hand's pick candidates; Down + Enter picks the next one.
  Key(Qt::Key_T);
  QMenu* menu = track_->targetMenu();
  ASSERT_TRUE(QTest::qWaitFor([&] { return menu->isVisible(); }, 2000));
  EXPECT_EQ(menu->actions().size(), 6);  // a0 … a5
  const QString before = QString::fromStdString(created.target);
  QTest::keyClick(menu, Qt::Key_Down);
  QTest::keyClick(menu, Qt::Key_Return);
  ASSERT_TRUE(QTest::qWaitFor([&] { return !menu->isVisible(); }, 2000));
  const std::string relabeled = Segment(Hand::kLeft, study::Phase::kPick).target;
  EXPECT_NE(relabeled, created.target);
  // 6. Split at the cursor (S), merge again (M).
  window_->seek(0.4);
  Key(Qt::Key_S);
  ASSERT_EQ(track_->segments().size(), 4u);
  Key(Qt::Key_M);
  ASSERT_EQ(track_->segments().size(), 3u);
  EXPECT_NEAR(Segment(Hand::kLeft, study::Phase::kPick).end, created.end, 1e-9);
  // 7. Delete it.
  Key(Qt::Key_Delete);
  ASSERT_EQ(track_->segments().size(), 2u);
  EXPECT_EQ(window_->session()->segments()->rowCount(), 2) << "the plots' bands follow the track";

  const std::string edited = LabelsBytes();
  EXPECT_NE(edited, original);
  EXPECT_EQ(undo->count(), 8);  // 3 drags, create, relabel, split, merge, delete: one command each
  for (int i = 0; i < undo->count(); ++i) Key(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(LabelsBytes(), original) << "undo all";
  for (int i = 0; i < undo->count(); ++i) Key(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(LabelsBytes(), edited) << "redo all";
}

// A relabel by mouse and keys whose every boundary ends on a snap target or
// a cursor time, so the result can be written down: the file after the
// edits, after undoing all and after redoing all is the one expected here.
TEST_F(SegmentTrackTest, EditsUndoAllAndRedoAllGiveTheExpectedLabelsFile) {
  const std::string original = LabelsBytes();
  // The other trials' rows stay as they are; P01-right-00's are written out.
  std::string others;
  std::istringstream lines(original);
  std::string header, line;
  std::getline(lines, header);
  while (std::getline(lines, line))
    if (line.rfind("P01-right-00,", 0) != 0) others += line + "\n";
  ASSERT_EQ(original, header + "\n" + std::string("P01-right-00,right,pick,0,1,a3\n") +
                          "P01-right-00,right,place,1,2,b4\n" + others)
      << "the test study's default labels";

  // The place's start dragged away (frames only), then back onto the trigger press.
  Drag(At(1.0, Hand::kRight) + QPoint(2, 0), At(1.3, Hand::kRight), Qt::ShiftModifier);
  Drag(At(Segment(Hand::kRight, study::Phase::kPlace).start, Hand::kRight) + QPoint(1, 0),
       At(1.0, Hand::kRight) + QPoint(3, 0));
  // A pick drawn on the left lane, its ends put on the cursor at 0.25 s and 0.75 s.
  Drag(At(0.2, Hand::kLeft), At(0.6, Hand::kLeft), Qt::ShiftModifier);
  window_->seek(0.25);
  Key(Qt::Key_I, Qt::ShiftModifier);
  window_->seek(0.75);
  Key(Qt::Key_O, Qt::ShiftModifier);
  // Retargeted to the next cylinder, moved 10 frames later, split and merged again.
  Key(Qt::Key_T);
  QMenu* menu = track_->targetMenu();
  ASSERT_TRUE(QTest::qWaitFor([&] { return menu->isVisible(); }, 2000));
  QTest::keyClick(menu, Qt::Key_Down);
  QTest::keyClick(menu, Qt::Key_Return);
  ASSERT_TRUE(QTest::qWaitFor([&] { return !menu->isVisible(); }, 2000));
  Key(Qt::Key_Right, Qt::AltModifier | Qt::ShiftModifier);
  window_->seek(0.5);
  Key(Qt::Key_S);
  Key(Qt::Key_M);

  // A trial's segments in time order; times in the labels file's decimals.
  const std::string expected = header + "\n" + "P01-right-00,right,pick,0,1,a3\n" +
                               "P01-right-00,left,pick,0.333333,0.833333,a4\n" + "P01-right-00,right,place,1,2,b4\n" +
                               others;
  EXPECT_EQ(LabelsBytes(), expected) << "after the edits";
  QUndoStack* undo = window_->session()->labelDocument()->undoStack();
  EXPECT_EQ(undo->count(), 9);  // 2 drags, create, 2 ends to the cursor, retarget, move, split, merge
  for (int i = 0; i < undo->count(); ++i) Key(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(LabelsBytes(), original) << "undo all";
  for (int i = 0; i < undo->count(); ++i) Key(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(LabelsBytes(), expected) << "redo all";
}

TEST_F(SegmentTrackTest, AnEditThatBreaksARuleIsRefusedWithTheRuleInTheStatusBar) {
  const std::string original = LabelsBytes();
  // The pick's end dragged into the place: they would overlap.
  Drag(At(1.0, Hand::kRight) - QPoint(2, 0), At(1.5, Hand::kRight), Qt::ShiftModifier);
  EXPECT_EQ(LabelsBytes(), original);
  EXPECT_TRUE(window_->statusBar()->currentMessage().contains("no overlap"))
      << window_->statusBar()->currentMessage().toStdString();
  // Pick → place keeps the cylinder as target, which no place may have.
  track_->selectNext();
  Key(Qt::Key_P);
  EXPECT_EQ(LabelsBytes(), original);
  EXPECT_TRUE(window_->statusBar()->currentMessage().contains("target fits phase"))
      << window_->statusBar()->currentMessage().toStdString();
  // Split with the cursor outside the selected segment.
  window_->seek(1.5);
  track_->selectNext();  // wraps to the pick
  ASSERT_EQ(track_->segments()[*track_->selectedIndex()].phase, study::Phase::kPick);
  Key(Qt::Key_S);
  EXPECT_EQ(LabelsBytes(), original);
  EXPECT_TRUE(window_->statusBar()->currentMessage().contains("not inside"));
  EXPECT_EQ(window_->session()->labelDocument()->undoStack()->count(), 0) << "nothing half-applied";
}

// Keyboard first: right after a study opens, and after the replay speed was
// typed, the label keys edit labels — no widget keeps them (the speed box
// once had the focus at start-up and took H, Delete and Ctrl+Z as text).
TEST_F(SegmentTrackTest, LabelKeysWorkRightAfterOpeningAndAfterTypingTheSpeed) {
  QUndoStack* undo = window_->session()->labelDocument()->undoStack();
  Key(Qt::Key_Tab);
  ASSERT_TRUE(track_->selectedIndex()) << "Tab after opening selects a segment";
  Key(Qt::Key_H);
  EXPECT_EQ(undo->count(), 1) << "H after opening moves the segment to the other hand";
  auto* speed = window_->findChild<QDoubleSpinBox*>("speedBox");
  ASSERT_NE(speed, nullptr);
  QTest::mouseClick(speed, Qt::LeftButton, {}, speed->rect().center());
  QTest::keyClick(speed, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(speed, "2");
  QTest::keyClick(speed, Qt::Key_Return);
  EXPECT_DOUBLE_EQ(speed->value(), 2.0);
  Key(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(undo->index(), 0) << "Ctrl+Z after typing the speed undoes the label edit";
  EXPECT_DOUBLE_EQ(speed->value(), 2.0) << "and leaves the speed as typed";
}

// A whole segment moves from the keyboard too: a frame or ten at a time, or
// to the cursor, its length kept; past the trial's edge the rules refuse it.
TEST_F(SegmentTrackTest, AltArrowsAndAltIMoveTheWholeSegment) {
  Key(Qt::Key_Tab);  // the right hand's pick, [0, 1] s
  Key(Qt::Key_Left, Qt::AltModifier);
  EXPECT_TRUE(window_->statusBar()->currentMessage().contains("refused"))
      << window_->statusBar()->currentMessage().toStdString();
  EXPECT_EQ(Segment(Hand::kRight, study::Phase::kPick).start, 0.0);
  Key(Qt::Key_H);  // to the left hand, where nothing borders it
  Key(Qt::Key_Right, Qt::AltModifier);
  EXPECT_NEAR(Segment(Hand::kLeft, study::Phase::kPick).start, kFrame, 1e-9);
  EXPECT_NEAR(Segment(Hand::kLeft, study::Phase::kPick).end, 1.0 + kFrame, 1e-9);
  Key(Qt::Key_Right, Qt::AltModifier | Qt::ShiftModifier);
  EXPECT_NEAR(Segment(Hand::kLeft, study::Phase::kPick).start, 11 * kFrame, 1e-9);
  window_->seek(0.5);
  Key(Qt::Key_I, Qt::AltModifier);
  EXPECT_NEAR(Segment(Hand::kLeft, study::Phase::kPick).start, 0.5, kFrame / 2);
  EXPECT_NEAR(Segment(Hand::kLeft, study::Phase::kPick).end, 1.5, kFrame / 2);
  EXPECT_EQ(window_->session()->labelDocument()->undoStack()->count(), 4) << "each move is one command";
}

TEST_F(SegmentTrackTest, TabCyclesThroughTheSegmentsInTimeOrderAndMarkInOutCreatesOne) {
  Key(Qt::Key_Tab);
  ASSERT_TRUE(track_->selectedIndex());
  EXPECT_EQ(track_->segments()[*track_->selectedIndex()].phase, study::Phase::kPick);
  Key(Qt::Key_Tab);
  EXPECT_EQ(track_->segments()[*track_->selectedIndex()].phase, study::Phase::kPlace);
  Key(Qt::Key_Backtab, Qt::ShiftModifier);
  EXPECT_EQ(track_->segments()[*track_->selectedIndex()].phase, study::Phase::kPick);
  // Moving the selected pick to the left hand (H), then marking in/out on that lane.
  Key(Qt::Key_H);
  EXPECT_EQ(Segment(Hand::kLeft, study::Phase::kPick).end, 1.0);
  window_->seek(1.2);
  Key(Qt::Key_I);
  window_->seek(1.6);
  Key(Qt::Key_O);
  const study::Segment& place = Segment(Hand::kLeft, study::Phase::kPlace);
  EXPECT_NEAR(place.start, 1.2, kFrame);
  EXPECT_NEAR(place.end, 1.6, kFrame);
  // Shift+O moves the selected (new) segment's end to the cursor.
  window_->seek(1.8);
  Key(Qt::Key_O, Qt::ShiftModifier);
  EXPECT_NEAR(Segment(Hand::kLeft, study::Phase::kPlace).end, 1.8, kFrame);
}

TEST_F(SegmentTrackTest, KeyboardShortcutsListEveryLabelEdit) {
  const QList<ShortcutRow> rows = windowShortcuts(window_.get());
  QStringList labels;
  for (const ShortcutRow& row : rows)
    if (row.menu == "Labels") labels << row.command + " = " + row.shortcut;
  for (const char* expected :
       {"Next Segment = Tab", "Split at Cursor = S", "Merge with Neighbour = M", "Change Target = T",
        "Delete Segment = Del, Backspace", "Move to Other Hand = H", "Switch Pick / Place = P"})
    EXPECT_TRUE(labels.contains(expected)) << expected << " not in " << labels.join("; ").toStdString();
  bool undo = false;
  for (const ShortcutRow& row : rows) undo = undo || (row.menu == "Edit" && row.shortcut.contains("Ctrl+Z"));
  EXPECT_TRUE(undo);
}

}  // namespace
}  // namespace intentscope::widgets
