#include "engine/study/labels.h"

#include <gtest/gtest.h>

namespace intentscope::study {
namespace {

// A trial of `n` frames at 10 Hz where `hand`'s trigger is down on [press, release).
Trial MakeTrial(BlockType block, int n) {
  Trial t;
  t.info = {"T1", "P01", block, 0, "a2", "b4", "red"};
  for (int i = 0; i < n; ++i) t.time.push_back(0.1 * i);
  t.gaze.resize(n);
  t.head.resize(n);
  t.hands[0].resize(n);
  t.hands[1].resize(n);
  return t;
}

void Press(Trial& t, Hand h, int from, int to) {
  for (int i = from; i < to; ++i) t.hands[Index(h)][i].trigger = true;
}

TEST(DefaultLabelsTest, OneHandedTrialGivesPickThenPlace) {
  Trial t = MakeTrial(BlockType::kRight, 40);
  Press(t, Hand::kRight, 12, 30);
  const Labels l = DefaultLabels(t);
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[0].phase, Phase::kPick);
  EXPECT_EQ(l[0].hand, Hand::kRight);
  EXPECT_DOUBLE_EQ(l[0].start, 0.0);
  EXPECT_DOUBLE_EQ(l[0].end, t.time[12]);
  EXPECT_EQ(l[0].target, "a2");
  EXPECT_EQ(l[1].phase, Phase::kPlace);
  EXPECT_DOUBLE_EQ(l[1].start, t.time[12]);
  EXPECT_DOUBLE_EQ(l[1].end, t.time[30]);
  EXPECT_EQ(l[1].target, "b4");
}

TEST(DefaultLabelsTest, HandoverPlaceRunsFromTheReceiversPressToItsRelease) {
  Trial t = MakeTrial(BlockType::kHandoverRightToLeft, 60);
  Press(t, Hand::kRight, 10, 25);  // giver grasps, releases after the receiver grasps
  Press(t, Hand::kLeft, 22, 50);
  const Labels l = DefaultLabels(t);
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[0].hand, Hand::kRight);
  EXPECT_DOUBLE_EQ(l[0].end, t.time[10]);
  EXPECT_EQ(l[1].hand, Hand::kLeft);
  EXPECT_DOUBLE_EQ(l[1].start, t.time[22]);
  EXPECT_DOUBLE_EQ(l[1].end, t.time[50]);
}

TEST(DefaultLabelsTest, MissingEdgesGiveNoSegment) {
  Trial t = MakeTrial(BlockType::kLeft, 20);
  EXPECT_TRUE(DefaultLabels(t).empty()) << "no press: no pick segment";
  Press(t, Hand::kLeft, 5, 20);
  EXPECT_EQ(DefaultLabels(t).size(), 1u) << "press but no release: pick only";
}

}  // namespace
}  // namespace intentscope::study
