#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include "tests/support/run_command.h"
#include "tests/support/shared_data.h"

namespace intentscope {
namespace {

using ::testing::HasSubstr;
using testing::RunCommand;

const std::string kCli = INTENTSCOPE_CLI;

TEST(CliTest, VersionPrintsTheEngineVersion) {
  const auto r = RunCommand(kCli + " --version");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("intentscope-cli 0."));
}

TEST(CliTest, HelpListsSubcommands) {
  const auto r = RunCommand(kCli + " --help");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("scene"));
}

TEST(CliTest, NoSubcommandIsAnError) {
  const auto r = RunCommand(kCli);
  EXPECT_NE(r.exit_code, 0) << r.output;
}

TEST(CliTest, SceneListsThePaperScene) {
  const auto path = (testing::ResourceDir() / "scenes" / "pick-place-12.json").string();
  const auto r = RunCommand(kCli + " scene " + path);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("15 objects (6 pickable, 6 placeable)"));
  EXPECT_THAT(r.output, HasSubstr("hand_right"));
}

TEST(CliTest, BadSceneFileFailsWithItsName) {
  const auto r = RunCommand(kCli + " scene /nonexistent/scene.json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.output, HasSubstr("/nonexistent/scene.json"));
}

}  // namespace
}  // namespace intentscope
