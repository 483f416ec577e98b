#include "engine/study/label_rules.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "engine/common/input_error.h"
#include "engine/scene/scene_json.h"
#include "engine/sim/simulate.h"
#include "tests/support/shared_data.h"

namespace intentscope::study {
namespace {

// One participant, one right-hand block with trials T1, T2 of 10 frames at
// 10 Hz (t = 0 … 0.9 s), in the paper's scene (a0…a5 pickable, b0…b5
// placeable, hand_left / hand_right grippers, table).
Study SmallStudy() {
  Study s;
  s.name = "small";
  s.scene = scene::LoadScene(intentscope::testing::ResourceDir() / "scenes" / "pick-place-12.json");
  s.frame_rate = 10.0;
  Participant p;
  p.id = "P01";
  Block b;
  for (const char* id : {"T1", "T2"}) {
    Trial t;
    t.info = {id, "P01", BlockType::kRight, 0, "a0", "b0", "red"};
    for (int i = 0; i < 10; ++i) t.time.push_back(0.1 * i);
    t.gaze.resize(10);
    t.head.resize(10);
    t.hands[0].resize(10);
    t.hands[1].resize(10);
    b.trials.push_back(std::move(t));
  }
  p.blocks.push_back(std::move(b));
  s.participants.push_back(std::move(p));
  return s;
}

Segment Seg(const char* trial, Hand hand, Phase phase, double start, double end, const char* target) {
  return {trial, hand, phase, start, end, target};
}

// Good labels: pick then place of the right hand in T1, a hand-over place of
// the left hand to the right gripper in T2.
Labels GoodLabels() {
  return {Seg("T1", Hand::kRight, Phase::kPick, 0.0, 0.4, "a0"), Seg("T1", Hand::kRight, Phase::kPlace, 0.4, 0.9, "b3"),
          Seg("T2", Hand::kLeft, Phase::kPick, 0.0, 0.3, "a1"),
          Seg("T2", Hand::kLeft, Phase::kPlace, 0.3, 0.9, "hand_right"),
          Seg("T2", Hand::kRight, Phase::kPick, 0.3, 0.6, "a1")};
}

TEST(CheckLabelsTest, GoodLabelsKeepEveryRuleAndTouchingSegmentsDoNotOverlap) {
  EXPECT_TRUE(CheckLabels(SmallStudy(), GoodLabels()).empty());
}

TEST(CheckLabelsTest, BoundariesWithinHalfAFrameOfTheTrialAreInside) {
  Labels l = {Seg("T1", Hand::kRight, Phase::kPick, -0.049, 0.949, "a0")};
  EXPECT_TRUE(CheckLabels(SmallStudy(), l).empty());
  l[0].start = -0.051;
  ASSERT_EQ(CheckLabels(SmallStudy(), l).size(), 1u);
  l[0].start = 0.0;
  l[0].end = 0.951;
  ASSERT_EQ(CheckLabels(SmallStudy(), l).size(), 1u);
}

struct BrokenCase {
  const char* name;
  Segment segment;  // appended to GoodLabels() as index 5
  LabelRule rule;
  const char* detail_part;
};

class BrokenRuleTest : public ::testing::TestWithParam<BrokenCase> {};

TEST_P(BrokenRuleTest, EachRuleBrokenOnceIsReportedOnceOnThatSegment) {
  Labels labels = GoodLabels();
  labels.push_back(GetParam().segment);
  const auto v = CheckLabels(SmallStudy(), labels);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].index, 5u);
  EXPECT_EQ(v[0].rule, GetParam().rule);
  EXPECT_EQ(v[0].trial, GetParam().segment.trial);
  EXPECT_EQ(v[0].hand, GetParam().segment.hand);
  EXPECT_NE(v[0].detail.find(GetParam().detail_part), std::string::npos) << v[0].detail;
}

INSTANTIATE_TEST_SUITE_P(
    Rules, BrokenRuleTest,
    ::testing::Values(BrokenCase{"UnknownTrial", Seg("T9", Hand::kLeft, Phase::kPick, 0.0, 0.3, "a1"),
                                 LabelRule::kTrialExists, "no trial 'T9'"},
                      BrokenCase{"EndBeforeStart", Seg("T1", Hand::kLeft, Phase::kPick, 0.5, 0.2, "a1"),
                                 LabelRule::kStartBeforeEnd, "end 0.2 is not after start 0.5"},
                      BrokenCase{"EmptySegment", Seg("T1", Hand::kLeft, Phase::kPick, 0.5, 0.5, "a1"),
                                 LabelRule::kStartBeforeEnd, "not after"},
                      BrokenCase{"BeforeTheTrial", Seg("T1", Hand::kLeft, Phase::kPick, -0.2, 0.3, "a1"),
                                 LabelRule::kInsideTrial, "before the trial's first frame"},
                      BrokenCase{"AfterTheTrial", Seg("T1", Hand::kLeft, Phase::kPick, 0.2, 1.3, "a1"),
                                 LabelRule::kInsideTrial, "after the trial's last frame"},
                      BrokenCase{"UnknownTarget", Seg("T1", Hand::kLeft, Phase::kPick, 0.0, 0.3, "zz"),
                                 LabelRule::kTargetExists, "no object 'zz'"},
                      BrokenCase{"PickOfACoaster", Seg("T1", Hand::kLeft, Phase::kPick, 0.0, 0.3, "b1"),
                                 LabelRule::kTargetFitsPhase, "pickable"},
                      BrokenCase{"PlaceOnACylinder", Seg("T1", Hand::kLeft, Phase::kPlace, 0.0, 0.3, "a1"),
                                 LabelRule::kTargetFitsPhase, "placeable"},
                      BrokenCase{"PlaceIntoTheOwnGripper", Seg("T1", Hand::kLeft, Phase::kPlace, 0.0, 0.3, "hand_left"),
                                 LabelRule::kTargetFitsPhase, "other hand's gripper"},
                      BrokenCase{"PlaceOnTheTable", Seg("T1", Hand::kLeft, Phase::kPlace, 0.0, 0.3, "table"),
                                 LabelRule::kTargetFitsPhase, "placeable"},
                      BrokenCase{"OverlapsThePickOfTheSameHand",
                                 Seg("T1", Hand::kRight, Phase::kPick, 0.35, 0.38, "a2"), LabelRule::kNoOverlap,
                                 "overlaps the pick a0"}),
    [](const auto& test_info) { return std::string(test_info.param.name); });

TEST(CheckLabelsTest, AnOverlapIsReportedOnTheLaterSegmentNamingTheOther) {
  Labels labels = GoodLabels();
  labels.insert(labels.begin(), Seg("T1", Hand::kRight, Phase::kPlace, 0.3, 0.5, "b1"));  // index 0, starts 0.3
  const auto v = CheckLabels(SmallStudy(), labels);
  // It overlaps the pick [0, 0.4] (which starts earlier) and is overlapped by the place [0.4, 0.9].
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].index, 0u);
  EXPECT_EQ(v[0].other, 1u);
  EXPECT_EQ(v[1].index, 2u);
  EXPECT_EQ(v[1].other, 0u);
  for (const auto& x : v) EXPECT_EQ(x.rule, LabelRule::kNoOverlap);
}

TEST(CheckLabelsTest, RuleNames) {
  EXPECT_EQ(ToString(LabelRule::kTrialExists), "trial exists");
  EXPECT_EQ(ToString(LabelRule::kStartBeforeEnd), "start before end");
  EXPECT_EQ(ToString(LabelRule::kInsideTrial), "inside trial");
  EXPECT_EQ(ToString(LabelRule::kTargetExists), "target exists");
  EXPECT_EQ(ToString(LabelRule::kTargetFitsPhase), "target fits phase");
  EXPECT_EQ(ToString(LabelRule::kNoOverlap), "no overlap");
}

TEST(CheckLabelsTest, TheDefaultLabelsOfASimulatedStudyKeepEveryRule) {
  sim::SimulationOptions options;
  options.scene = sim::LoadDefaultScene();
  options.participants = 2;
  options.trials_per_block = 3;
  options.seed = 7;
  options.threads = 2;
  const Study s = sim::SimulateStudy(options);
  const Labels labels = DefaultLabels(s);
  ASSERT_EQ(labels.size(), 2u * 4u * 3u * 2u);
  const auto v = CheckLabels(s, labels);
  EXPECT_TRUE(v.empty()) << v.size() << " violations, first: " << ToString(v[0].rule) << ": " << v[0].detail;
}

std::filesystem::path WriteTemp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()) + ".csv");
  std::ofstream(path) << text;
  return path;
}

TEST(ReadLabelsUncheckedTest, KeepsWhatTheRulesRejectWithTheLineOfEverySegment) {
  const auto path = WriteTemp("labels-unchecked",
                              "target,trial,hand,phase,start,end\n"
                              "a0,T1,right,pick,0,0.4\n"
                              "zz,T9,left,place,0.8,0.2\n");
  const LabelsFile f = ReadLabelsUnchecked(path);
  std::filesystem::remove(path);
  ASSERT_EQ(f.labels.size(), 2u);
  EXPECT_EQ(f.lines, (std::vector<std::size_t>{2, 3}));
  EXPECT_EQ(f.labels[1].trial, "T9");
  EXPECT_EQ(f.labels[1].target, "zz");
  EXPECT_EQ(f.labels[1].hand, Hand::kLeft);
  EXPECT_EQ(f.labels[1].phase, Phase::kPlace);
  EXPECT_DOUBLE_EQ(f.labels[1].start, 0.8);
  EXPECT_EQ(CheckLabels(SmallStudy(), f.labels).size(), 3u);  // trial, start < end, target
}

TEST(ReadLabelsUncheckedTest, SyntaxErrorsThrowWithLineAndColumn) {
  const auto path = WriteTemp("labels-syntax",
                              "trial,hand,phase,start,end,target\n"
                              "T1,right,pick,0,0.4,a0\n"
                              "T1,middle,pick,0,0.4,a0\n");
  try {
    ReadLabelsUnchecked(path);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3u);
    EXPECT_EQ(e.column(), 2u);
    EXPECT_EQ(e.field(), "hand");
  }
  std::filesystem::remove(path);
}

// Diff: a is the "before", b the "after", at 10 Hz.
TEST(DiffLabelsTest, IdenticalLabelsHaveNoDifference) {
  const LabelsDiff d = DiffLabels(GoodLabels(), GoodLabels(), 10.0);
  EXPECT_TRUE(d.differences.empty());
  EXPECT_EQ(d.unchanged, 5u);
}

TEST(DiffLabelsTest, MovedReportsTheBoundaryShiftsInFrames) {
  Labels b = GoodLabels();
  b[0].end = 0.6;    // pick a0: end +2 frames
  b[1].start = 0.6;  // place b3: start +2 frames
  b[1].end = 0.8;    //           end −1 frame
  const LabelsDiff d = DiffLabels(GoodLabels(), b, 10.0);
  ASSERT_EQ(d.differences.size(), 2u);
  EXPECT_EQ(d.unchanged, 3u);
  EXPECT_EQ(d.differences[0].change, LabelChange::kMoved);
  EXPECT_EQ(d.differences[0].a_index, 0u);
  EXPECT_EQ(d.differences[0].b_index, 0u);
  EXPECT_NEAR(d.differences[0].start_shift_frames, 0.0, 1e-9);
  EXPECT_NEAR(d.differences[0].end_shift_frames, 2.0, 1e-9);
  EXPECT_EQ(d.differences[1].change, LabelChange::kMoved);
  EXPECT_NEAR(d.differences[1].start_shift_frames, 2.0, 1e-9);
  EXPECT_NEAR(d.differences[1].end_shift_frames, -1.0, 1e-9);
}

TEST(DiffLabelsTest, AShiftBelowAMicrosecondIsUnchanged) {
  Labels b = GoodLabels();
  b[0].end += 4e-7;  // the printed precision
  EXPECT_TRUE(DiffLabels(GoodLabels(), b, 120.0).differences.empty());
}

TEST(DiffLabelsTest, AnOverlappingSegmentWithAnotherTargetIsRetargeted) {
  Labels b = GoodLabels();
  b[1].target = "b5";
  b[1].end = 0.7;
  const LabelsDiff d = DiffLabels(GoodLabels(), b, 10.0);
  ASSERT_EQ(d.differences.size(), 1u);
  EXPECT_EQ(d.differences[0].change, LabelChange::kRetargeted);
  EXPECT_EQ(d.differences[0].a_index, 1u);
  EXPECT_EQ(d.differences[0].b_index, 1u);
  EXPECT_NEAR(d.differences[0].end_shift_frames, -2.0, 1e-9);
}

TEST(DiffLabelsTest, AnotherTargetWithoutOverlapIsRemovedAndAdded) {
  Labels a = {Seg("T1", Hand::kRight, Phase::kPick, 0.0, 0.3, "a0")};
  Labels b = {Seg("T1", Hand::kRight, Phase::kPick, 0.5, 0.9, "a1")};
  const LabelsDiff d = DiffLabels(a, b, 10.0);
  ASSERT_EQ(d.differences.size(), 2u);
  EXPECT_EQ(d.differences[0].change, LabelChange::kRemoved);
  EXPECT_EQ(d.differences[0].a_index, 0u);
  EXPECT_EQ(d.differences[1].change, LabelChange::kAdded);
  EXPECT_EQ(d.differences[1].b_index, 0u);
}

TEST(DiffLabelsTest, AddedAndRemovedSegmentsAndOtherKeysNeverMatch) {
  Labels a = GoodLabels();
  Labels b = GoodLabels();
  b.erase(b.begin() + 4);                                               // removed: T2 right pick
  b.push_back(Seg("T2", Hand::kRight, Phase::kPlace, 0.3, 0.6, "b1"));  // added: another phase, same span
  b.push_back(Seg("T1", Hand::kLeft, Phase::kPick, 0.0, 0.4, "a0"));    // added: another hand
  const LabelsDiff d = DiffLabels(a, b, 10.0);
  ASSERT_EQ(d.differences.size(), 3u);
  EXPECT_EQ(d.unchanged, 4u);
  EXPECT_EQ(d.differences[0].change, LabelChange::kRemoved);
  EXPECT_EQ(d.differences[0].a_index, 4u);
  EXPECT_EQ(d.differences[1].change, LabelChange::kAdded);
  EXPECT_EQ(d.differences[1].b_index, 4u);
  EXPECT_EQ(d.differences[2].change, LabelChange::kAdded);
  EXPECT_EQ(d.differences[2].b_index, 5u);
}

TEST(DiffLabelsTest, SameTargetPairsBeforeRetargetsAndTheLargestOverlapWins) {
  // a: two picks of the right hand in T1; b: the a0 one moved, the a1 one
  // retargeted to a2, which overlaps the moved a0 more than a1 does.
  Labels a = {Seg("T1", Hand::kRight, Phase::kPick, 0.0, 0.3, "a0"),
              Seg("T1", Hand::kRight, Phase::kPick, 0.5, 0.9, "a1")};
  Labels b = {Seg("T1", Hand::kRight, Phase::kPick, 0.6, 0.9, "a2"),
              Seg("T1", Hand::kRight, Phase::kPick, 0.1, 0.4, "a0")};
  const LabelsDiff d = DiffLabels(a, b, 10.0);
  ASSERT_EQ(d.differences.size(), 2u);
  EXPECT_EQ(d.differences[0].change, LabelChange::kMoved);
  EXPECT_EQ(d.differences[0].b_index, 1u);
  EXPECT_NEAR(d.differences[0].start_shift_frames, 1.0, 1e-9);
  EXPECT_NEAR(d.differences[0].end_shift_frames, 1.0, 1e-9);
  EXPECT_EQ(d.differences[1].change, LabelChange::kRetargeted);
  EXPECT_EQ(d.differences[1].a_index, 1u);
  EXPECT_EQ(d.differences[1].b_index, 0u);
  EXPECT_NEAR(d.differences[1].start_shift_frames, 1.0, 1e-9);
}

TEST(DiffLabelsTest, ASameTargetSegmentMovedPastItsOldSpanIsStillMoved) {
  Labels a = {Seg("T1", Hand::kRight, Phase::kPick, 0.0, 0.2, "a0")};
  Labels b = {Seg("T1", Hand::kRight, Phase::kPick, 0.5, 0.8, "a0")};
  const LabelsDiff d = DiffLabels(a, b, 10.0);
  ASSERT_EQ(d.differences.size(), 1u);
  EXPECT_EQ(d.differences[0].change, LabelChange::kMoved);
  EXPECT_NEAR(d.differences[0].start_shift_frames, 5.0, 1e-9);
  EXPECT_NEAR(d.differences[0].end_shift_frames, 6.0, 1e-9);
}

}  // namespace
}  // namespace intentscope::study
