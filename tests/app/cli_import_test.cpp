// End-to-end: intentscope-cli import hot3d on the HOT3D excerpt in ../shared
// (skipped where it is absent) and import mapped on a small CSV log with one
// error, as a user runs them; a model trained on a simulated study scores the
// imported recording (the 8-vector is scene-independent, issue 21).

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/run_command.h"
#include "tests/support/shared_data.h"

namespace intentscope {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::RunCommand;

const std::string kCli = INTENTSCOPE_CLI;
constexpr const char* kSample = "datasets/hot3d_sample/Aria/P0003_c701bd11";

fs::path Temp(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / fmt::format("intentscope-cli-import-{}-{}", name, ::getpid());
  fs::remove_all(p);
  return p;
}

TEST(CliImportTest, Hot3dExcerptImportsPrintsItsSummaryAndOpens) {
  INTENTSCOPE_REQUIRE_SHARED(kSample);
  const fs::path out = Temp("hot3d");
  const std::string src = (testing::SharedDir() / kSample).string();
  const auto r = RunCommand(
      fmt::format("{} import hot3d '{}' --out '{}' --object-box coffee_pot=0.16,0.16,0.22", kCli, src, out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("P0003_c701bd11 gaze: 11 rows, 11 used; nothing dropped"));
  EXPECT_THAT(r.output, HasSubstr("P0003_c701bd11 hand left: 68 rows, 68 used"));
  EXPECT_THAT(r.output, HasSubstr("object coffee_pot: pickable, box from option"));
  EXPECT_THAT(r.output, HasSubstr("object mug_white: skipped, box from none"));
  EXPECT_THAT(r.output, HasSubstr("grasp P0003_c701bd11: the left hand holds coffee_pot"));
  EXPECT_THAT(r.output, HasSubstr("clock offset 56833060906627 ns"));
  EXPECT_THAT(r.output, HasSubstr("place intentions are not estimated"));
  EXPECT_THAT(r.output, HasSubstr("wrote " + out.string()));
  const auto info = RunCommand(fmt::format("{} info '{}'", kCli, out.string()));
  ASSERT_EQ(info.exit_code, 0) << info.output;
  EXPECT_THAT(info.output, HasSubstr("1 participants, 1 trials, 133 frames at 120 Hz"));
  EXPECT_THAT(info.output, HasSubstr("(1 pickable, 0 placeable)"));
  // Features run on it (the 8-vector is scene-independent).
  const auto features = RunCommand(fmt::format("{} features '{}' --out '{}/f.csv'", kCli, out.string(), out.string()));
  EXPECT_EQ(features.exit_code, 0) << features.output;
  // A second import over it is refused without --overwrite, done with it.
  const auto again = RunCommand(fmt::format("{} import hot3d '{}' --out '{}'", kCli, src, out.string()));
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_THAT(again.output, HasSubstr("exists; choose another folder or allow overwriting"));
  EXPECT_EQ(RunCommand(fmt::format("{} import hot3d '{}' --out '{}' --overwrite", kCli, src, out.string())).exit_code,
            0);
  fs::remove_all(out);
}

// The demo's recipe on a one-participant simulated study (six trials per
// block, so that training takes half a second), applied to the excerpt: its
// objects are not the demo's, yet every frame of both hands gets a finite
// score for the coffee pot (the only pickable) and for the other hand.
TEST(CliImportTest, PredictWithAModelTrainedOnASimulatedStudyScoresTheImportedHot3dStudy) {
  INTENTSCOPE_REQUIRE_SHARED(kSample);
  const fs::path dir = Temp("predict");
  fs::create_directories(dir);
  const std::string sim = (dir / "sim").string(), model = (dir / "model.json").string();
  const std::string study = (dir / "hot3d").string(), pred = (dir / "pred.csv").string();
  auto r =
      RunCommand(fmt::format("{} simulate --out '{}' --participants 1 --trials-per-block 6 --threads 2", kCli, sim));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = RunCommand(fmt::format("{} train '{}' --out '{}' --no-cache --threads 2", kCli, sim, model));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = RunCommand(fmt::format("{} import hot3d '{}' --out '{}' --object-box coffee_pot=0.16,0.16,0.22", kCli,
                             (testing::SharedDir() / kSample).string(), study));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = RunCommand(fmt::format("{} predict '{}' --model '{}' --out '{}'", kCli, study, model, pred));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("wrote " + pred + " (1 trials)"));
  std::ifstream in(pred);
  std::string header;
  ASSERT_TRUE(std::getline(in, header));
  EXPECT_THAT(header, ::testing::StartsWith("trial,time,hand,score_coffee_pot,score_other_hand,prediction,phase"));
  int rows = 0, left = 0, right = 0;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream cs(line);
    for (std::string cell; std::getline(cs, cell, ',');) cells.push_back(cell);
    ASSERT_GE(cells.size(), 5u) << line;
    EXPECT_EQ(cells[0], "P0003_c701bd11");
    left += cells[2] == "left";
    right += cells[2] == "right";
    for (int c : {3, 4}) EXPECT_TRUE(std::isfinite(std::stod(cells[c]))) << line;
    ++rows;
  }
  // 133 frames (1.1 s at 120 Hz), one row per hand.
  EXPECT_EQ(rows, 2 * 133);
  EXPECT_EQ(left, 133);
  EXPECT_EQ(right, 133);
  fs::remove_all(dir);
}

TEST(CliImportTest, HelpListsEveryOptionWithItsDefault) {
  const auto h = RunCommand(kCli + " import hot3d --help");
  EXPECT_EQ(h.exit_code, 0);
  for (const char* s :
       {"--device TEXT:{dvt-s,dvt-l}=dvt-s", "--clock-offset-ns TEXT=derived", "--frame-rate", "=120",
        "--grasp-distance FLOAT=0.12", "--moving-speed FLOAT=0.005", "--release-distance FLOAT=0.15",
        "--max-pick-duration FLOAT=2", "--place-region", "--object-box", "--world TEXT:{aligned,hot3d}=aligned"})
    EXPECT_THAT(h.output, HasSubstr(s));
  const auto m = RunCommand(kCli + " import mapped --help");
  EXPECT_EQ(m.exit_code, 0);
  for (const char* s : {"--quaternion-tolerance FLOAT=0.001", "--gaze-time-tolerance FLOAT=0.1", "--overwrite"})
    EXPECT_THAT(m.output, HasSubstr(s));
}

TEST(CliImportTest, MappedErrorNamesFileLineAndField) {
  const fs::path dir = Temp("mapped");
  fs::create_directories(dir);
  std::ofstream(dir / "scene.json") << R"({"schema_version": 1, "objects": [
    {"id": "cup", "kind": "pickable", "shape": {"type": "box", "size": [0.1, 0.1, 0.1]}, "position": [0, 0.4, 0.05]}]})";
  std::ofstream(dir / "log.csv") << "t,x,y,z,qx,qy,qz,qw,gx,gy,gz\n"
                                    "0,0,0,1,0,0,0,1,0,1,0\n"
                                    "0.5,0,0,1,0,0,0,1,0,1,0\n"
                                    "0.4,0,0,1,0,0,0,1,0,1,0\n";
  std::ofstream(dir / "mapping.json")
      << R"({"format": "intentscope-mapping", "schema_version": 1, "scene": "scene.json",
    "defaults": {"quaternion_order": "xyzw"},
    "streams": {"gaze": {"file": "log.csv", "time": "t", "direction": ["gx", "gy", "gz"]},
                "head": {"file": "log.csv", "time": "t", "position": ["x", "y", "z"], "quaternion": ["qx", "qy", "qz", "qw"]}},
    "trials": [{"id": "one"}]})";
  const auto r = RunCommand(
      fmt::format("{} import mapped '{}' --out '{}'", kCli, (dir / "mapping.json").string(), (dir / "study").string()));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.output,
              HasSubstr((dir / "log.csv").string() + ":4:1 (t): time goes backwards: 0.4 s after 0.5 s at line 3"));
  EXPECT_FALSE(fs::exists(dir / "study"));
  // Fixed, it imports and says what it used.
  std::ofstream(dir / "log.csv") << "t,x,y,z,qx,qy,qz,qw,gx,gy,gz\n"
                                    "0,0,0,1,0,0,0,1,0,1,0\n"
                                    "0.5,0,0,1,0,0,0,1,0,1,0\n";
  const auto ok = RunCommand(
      fmt::format("{} import mapped '{}' --out '{}'", kCli, (dir / "mapping.json").string(), (dir / "study").string()));
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_THAT(ok.output, HasSubstr("one head: 2 rows, 2 used; nothing dropped"));
  EXPECT_THAT(ok.output, HasSubstr("the scene has no placeables: place intentions are not estimated"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace intentscope
