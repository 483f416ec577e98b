// End-to-end: intentscope-cli import hot3d on the HOT3D excerpt in ../shared
// (skipped where it is absent) and import mapped on a small CSV log with one
// error, as a user runs them.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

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
