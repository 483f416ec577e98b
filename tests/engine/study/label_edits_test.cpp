#include "engine/study/label_edits.h"

#include <gtest/gtest.h>

#include "engine/scene/scene_json.h"
#include "tests/support/shared_data.h"

namespace intentscope::study {
namespace {

// 10 frames at 10 Hz (t = 0 … 0.9 s); the right trigger is pressed on frames 3–6.
Trial SmallTrial() {
  Trial t;
  t.info = {"T1", "P01", BlockType::kRight, 0, "a0", "b0", "red"};
  for (int i = 0; i < 10; ++i) t.time.push_back(0.1 * i);
  t.hands[0].resize(10);
  t.hands[1].resize(10);
  for (int i = 3; i <= 6; ++i) t.hands[1][static_cast<std::size_t>(i)].trigger = true;
  return t;
}

std::vector<Segment> TwoSegments() {
  return {{"T1", Hand::kRight, Phase::kPick, 0.0, 0.3, "a0"}, {"T1", Hand::kRight, Phase::kPlace, 0.3, 0.7, "b3"}};
}

TEST(LabelSnapTest, TriggerEdgesArePressesAndReleasesAtTheChangingFrames) {
  const auto points = TriggerSnapPoints(SmallTrial(), Hand::kRight);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_DOUBLE_EQ(points[0].time, 0.3);
  EXPECT_EQ(points[0].kind, SnapKind::kTriggerPress);
  EXPECT_DOUBLE_EQ(points[1].time, 0.7);
  EXPECT_EQ(points[1].kind, SnapKind::kTriggerRelease);
  EXPECT_TRUE(TriggerSnapPoints(SmallTrial(), Hand::kLeft).empty());
}

TEST(LabelSnapTest, GazeOnTargetIsTheFirstFrameAboveTheThreshold) {
  const std::vector<double> aoi = {0, 0.2, 0.5, 0.51, 0.9, 0.1, 0, 0, 0, 0};
  const auto point = GazeOnTargetPoint(SmallTrial(), aoi);
  ASSERT_TRUE(point);
  EXPECT_DOUBLE_EQ(point->time, 0.3);  // 0.5 itself does not exceed 0.5
  EXPECT_FALSE(GazeOnTargetPoint(SmallTrial(), std::vector<double>(10, 0.5)));
}

TEST(LabelSnapTest, SnapPrefersAnEventWithinTheToleranceElseTheFrameGrid) {
  const Trial trial = SmallTrial();
  const auto events = TriggerSnapPoints(trial, Hand::kRight);
  EXPECT_DOUBLE_EQ(Snap(trial, 0.33, events, 0.05).time, 0.3);
  EXPECT_EQ(Snap(trial, 0.33, events, 0.05).kind, SnapKind::kTriggerPress);
  const SnapPoint grid = Snap(trial, 0.44, events, 0.05);  // no event within 50 ms
  EXPECT_DOUBLE_EQ(grid.time, 0.4);
  EXPECT_EQ(grid.kind, SnapKind::kFrame);
  EXPECT_DOUBLE_EQ(NearestFrameTime(trial, -3.0), 0.0);
  EXPECT_DOUBLE_EQ(NearestFrameTime(trial, 7.0), 0.9);
  EXPECT_DOUBLE_EQ(NearestFrameTime(trial, 0.46), 0.5);
}

TEST(LabelEditsTest, SplitCutsInsideOnlyAndKeepsHandPhaseAndTarget) {
  const auto split = SplitSegment(TwoSegments(), 1, 0.5);
  ASSERT_TRUE(split);
  ASSERT_EQ(split->size(), 3u);
  EXPECT_DOUBLE_EQ((*split)[1].end, 0.5);
  EXPECT_DOUBLE_EQ((*split)[2].start, 0.5);
  EXPECT_DOUBLE_EQ((*split)[2].end, 0.7);
  EXPECT_EQ((*split)[2].target, "b3");
  EXPECT_FALSE(SplitSegment(TwoSegments(), 1, 0.3));  // at a boundary
  EXPECT_FALSE(SplitSegment(TwoSegments(), 1, 0.8));
  EXPECT_FALSE(SplitSegment(TwoSegments(), 5, 0.5));
}

TEST(LabelEditsTest, MergeJoinsWithTheNextSegmentOfTheSameHandElseThePrevious) {
  auto segments = TwoSegments();
  segments.push_back({"T1", Hand::kLeft, Phase::kPick, 0.1, 0.2, "a1"});
  EXPECT_EQ(MergeNeighbour(segments, 0), 1u);
  EXPECT_EQ(MergeNeighbour(segments, 1), 0u);
  EXPECT_FALSE(MergeNeighbour(segments, 2));  // the only left-hand segment
  const auto merged = MergeSegment(segments, 1);
  ASSERT_TRUE(merged);
  ASSERT_EQ(merged->size(), 2u);
  EXPECT_DOUBLE_EQ((*merged)[0].start, 0.0);
  EXPECT_DOUBLE_EQ((*merged)[0].end, 0.7);
  EXPECT_EQ((*merged)[0].phase, Phase::kPlace);  // the selected segment's phase and target
  EXPECT_EQ((*merged)[0].target, "b3");
  EXPECT_FALSE(MergeSegment(segments, 2));
}

TEST(LabelEditsTest, TheSimpleEditsChangeOneFieldOfOneSegment) {
  EXPECT_EQ(DeleteSegment(TwoSegments(), 0)->size(), 1u);
  EXPECT_DOUBLE_EQ((*SetBounds(TwoSegments(), 0, 0.1, 0.2))[0].start, 0.1);
  EXPECT_EQ((*SetTarget(TwoSegments(), 0, "a4"))[0].target, "a4");
  EXPECT_EQ((*TogglePhase(TwoSegments(), 0))[0].phase, Phase::kPlace);
  EXPECT_EQ((*SwapHand(TwoSegments(), 1))[1].hand, Hand::kLeft);
  EXPECT_FALSE(DeleteSegment(TwoSegments(), 2));
}

TEST(LabelEditsTest, ShiftMovesBothBoundariesByWholeFramesAndRunsOnPastTheTrial) {
  const Trial trial = SmallTrial();
  std::vector<Segment> segments = TwoSegments();
  segments[1].start = 0.32;  // off the grid: taken to its nearest frame (0.3) first
  const auto later = ShiftSegment(trial, segments, 1, 2);
  ASSERT_TRUE(later);
  EXPECT_DOUBLE_EQ((*later)[1].start, 0.5);
  EXPECT_DOUBLE_EQ((*later)[1].end, 0.9);
  EXPECT_DOUBLE_EQ((*later)[0].end, 0.3);  // the other segment stays
  // Three frames later the end lies past the last frame (0.9 s), on the grid,
  // for the rules to refuse; it is not clamped.
  const auto past = ShiftSegment(trial, segments, 1, 3);
  ASSERT_TRUE(past);
  EXPECT_NEAR((*past)[1].end, 1.0, 1e-12);
  EXPECT_NEAR((*ShiftSegment(trial, TwoSegments(), 0, -1))[0].start, -0.1, 1e-12);
  EXPECT_FALSE(ShiftSegment(trial, TwoSegments(), 2, 1));
  Trial oneFrame = trial;
  oneFrame.time = {0.0};
  EXPECT_FALSE(ShiftSegment(oneFrame, TwoSegments(), 0, 1));
}

TEST(LabelEditsTest, MoveToKeepsTheLengthAndStartsAtTheNearestFrame) {
  const auto moved = MoveSegmentTo(SmallTrial(), TwoSegments(), 1, 0.44);
  ASSERT_TRUE(moved);
  EXPECT_DOUBLE_EQ((*moved)[1].start, 0.4);
  EXPECT_NEAR((*moved)[1].end, 0.8, 1e-12);
  EXPECT_FALSE(MoveSegmentTo(SmallTrial(), TwoSegments(), 2, 0.4));
}

TEST(LabelEditsTest, TargetCandidatesFollowThePhaseAndIncludeTheOtherGripperForPlace) {
  const scene::Scene scene = scene::LoadScene(intentscope::testing::ResourceDir() / "scenes" / "pick-place-12.json");
  const auto picks = TargetCandidates(scene, Hand::kRight, Phase::kPick);
  ASSERT_EQ(picks.size(), 6u);
  EXPECT_EQ(picks.front(), "a0");
  const auto places = TargetCandidates(scene, Hand::kRight, Phase::kPlace);
  EXPECT_EQ(places.size(), 7u);  // b0…b5 and the left gripper (a hand-over)
  EXPECT_NE(std::find(places.begin(), places.end(), "hand_left"), places.end());
  EXPECT_EQ(std::find(places.begin(), places.end(), "hand_right"), places.end());
}

}  // namespace
}  // namespace intentscope::study
