// End-to-end test of `intentscope-cli info DIR` on a study written with
// SaveStudy: the printed counts and medians are checked against values
// computed here from what was written.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/scene/scene_json.h"
#include "engine/study/study_io.h"
#include "tests/support/run_command.h"
#include "tests/support/shared_data.h"

namespace intentscope {
namespace {

namespace fs = std::filesystem;
using ::testing::ContainsRegex;
using ::testing::HasSubstr;
using testing::RunCommand;

const std::string kCli = INTENTSCOPE_CLI;

// P01 has 3 right-hand and 2 left-hand trials, P02 one handover trial; trial
// k of a block has 60 + 12·k frames at 120 Hz.
study::Study MakeStudy() {
  study::Study s;
  s.name = "cli-info";
  s.scene = scene::LoadScene(testing::ResourceDir() / "scenes" / "pick-place-12.json");
  auto add = [&](study::Participant& p, study::BlockType type, int n) {
    study::Block b;
    b.type = type;
    for (int k = 0; k < n; ++k) {
      study::Trial t;
      t.info = {
          p.id + "-" + std::string(study::ToString(type)) + "-" + std::to_string(k), p.id, type, k, "a1", "b3", "blue"};
      const int frames = 60 + 12 * k;
      for (int i = 0; i < frames; ++i) t.time.push_back(i / 120.0);
      t.gaze.resize(frames, study::GazeSample{{0, -0.3, 0.45}, {0, 1, 0}, true});
      t.head.resize(frames);
      for (auto& h : t.hands) h.resize(frames);
      b.trials.push_back(std::move(t));
    }
    p.blocks.push_back(std::move(b));
  };
  study::Participant p1{"P01", {}}, p2{"P02", {}};
  add(p1, study::BlockType::kRight, 3);
  add(p1, study::BlockType::kLeft, 2);
  add(p2, study::BlockType::kHandoverLeftToRight, 1);
  s.participants = {p1, p2};
  return s;
}

class CliInfoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("intentscope-cli-info-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(CliInfoTest, PrintsCountsAndMedianDurationsFromTheLabels) {
  const study::Study s = MakeStudy();
  // P01 picks last 0.2, 0.3, 0.6, 0.5 s (median 0.4); places 0.2, 0.4, 0.45 (median 0.4).
  // P02 has one place of 0.25 s and no pick. (Where a pick and a place
  // overlap in time they are of different hands: one hand's may not.)
  const study::Labels labels = {
      {"P01-right-0", Hand::kRight, study::Phase::kPick, 0.0, 0.2, "a1"},
      {"P01-right-0", Hand::kRight, study::Phase::kPlace, 0.2, 0.4, "b3"},
      {"P01-right-1", Hand::kRight, study::Phase::kPick, 0.0, 0.3, "a1"},
      {"P01-right-2", Hand::kRight, study::Phase::kPick, 0.05, 0.65, "a1"},
      {"P01-right-2", Hand::kLeft, study::Phase::kPlace, 0.1, 0.5, "b3"},
      {"P01-left-1", Hand::kLeft, study::Phase::kPick, 0.0, 0.5, "a1"},
      {"P01-left-1", Hand::kRight, study::Phase::kPlace, 0.1, 0.55, "b3"},
      {"P02-handover_lr-0", Hand::kRight, study::Phase::kPlace, 0.2, 0.45, "b3"},
  };
  study::SaveStudy(s, labels, dir_);

  const auto r = RunCommand(kCli + " info " + dir_.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // 60+72+84 + 60+72 + 60 = 408 frames.
  EXPECT_THAT(r.output, HasSubstr("2 participants, 6 trials, 408 frames at 120 Hz (3.4 s)"));
  EXPECT_THAT(r.output, HasSubstr("frames per trial: min 60, median 66, max 84"));
  EXPECT_THAT(r.output, ContainsRegex("right +3\n"));
  EXPECT_THAT(r.output, ContainsRegex("left +2\n"));
  EXPECT_THAT(r.output, ContainsRegex("handover_rl +0\n"));
  EXPECT_THAT(r.output, ContainsRegex("handover_lr +1\n"));
  EXPECT_THAT(r.output, HasSubstr("labels: 8 segments"));
  EXPECT_THAT(r.output, ContainsRegex("P01 +5 +348 +0\\.400 +0\\.400\n"));
  EXPECT_THAT(r.output, ContainsRegex("P02 +1 +60 +- +0\\.250\n"));
}

TEST_F(CliInfoTest, RefusesAStudyThatFeaturesWouldFailOnWhereTheCauseIs) {
  // A cell of 1e308 passed `info` and failed later in `features` with
  // "<hobby spline> (d1): expected a non-zero direction".
  const study::Study s = MakeStudy();
  study::SaveStudy(s, study::DefaultLabels(s), dir_);
  const fs::path hands = dir_ / "trials" / "P01-right-0" / "hands.csv";
  std::ifstream in(hands);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  const std::string rest((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  std::vector<std::string> cells;
  for (std::size_t start = 0, comma;; start = comma + 1) {
    comma = row.find(',', start);
    cells.push_back(row.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
  }
  cells[12] = "1e308";  // right_x
  std::string edited;
  for (std::size_t i = 0; i < cells.size(); ++i) edited += (i ? "," : "") + cells[i];
  std::ofstream(hands) << header << "\n" << edited << "\n" << rest;
  const auto r = RunCommand(kCli + " info " + dir_.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("hands.csv:2:13 (right_x): 1e308 is outside the plausible range"));
}

TEST_F(CliInfoTest, WithoutLabelsFileUsesTheTriggerDefaults) {
  study::Study s = MakeStudy();
  // P02's trial: the left hand presses at frame 30 (pick 0.25 s), the right
  // hand presses at 36 and releases at 54 (place 0.15 s).
  study::Trial& t = s.participants[1].blocks[0].trials[0];
  for (int i = 30; i < 40; ++i) t.hands[Index(Hand::kLeft)][i].trigger = true;
  for (int i = 36; i < 54; ++i) t.hands[Index(Hand::kRight)][i].trigger = true;
  study::SaveStudy(s, {}, dir_);
  fs::remove(dir_ / study::kLabelsFileName);
  const auto r = RunCommand(kCli + " info " + dir_.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("labels: 2 segments"));
  EXPECT_THAT(r.output, ContainsRegex("P02 +1 +60 +0\\.250 +0\\.150\n"));
  EXPECT_THAT(r.output, ContainsRegex("P01 +5 +348 +- +-\n"));
}

TEST_F(CliInfoTest, BadStudyFailsNamingFileLineAndColumn) {
  study::SaveStudy(MakeStudy(), {}, dir_);
  const fs::path head = dir_ / "trials" / "P01-left-1" / "head.csv";
  std::ofstream(head, std::ios::trunc) << "t,x,y,z,qw,qx,qy,qz\n0,0,0,0,1,0,0,0\n0.1,0,oops,0,1,0,0,0\n";
  const auto r = RunCommand(kCli + " info " + dir_.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.output, HasSubstr(head.string() + ":3:3 (y): expected a number, got 'oops'"));
}

}  // namespace
}  // namespace intentscope
