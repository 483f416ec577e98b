// The `intentscope --open DIR --trial ID --time S --screenshot FILE.png` mode,
// run as a separate process the way docs and scripts use it.

#include <unistd.h>

#include <QImage>
#include <gtest/gtest.h>

#include "tests/support/gui_test.h"
#include "tests/support/run_command.h"
#include "tests/widgets/gui_test_support.h"
#include "tests/widgets/simulated_study.h"
#include "tests/widgets/test_study.h"

namespace intentscope::widgets {
namespace {

namespace fs = std::filesystem;

class CommandLineTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { dir_ = new fs::path(testing::SaveTestStudy("cli")); }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  static testing::CommandResult Run(const std::string& arguments) {
    // A private config dir: batch runs must neither read nor write user settings.
    return testing::RunCommand("XDG_CONFIG_HOME=" + (fs::temp_directory_path() / "intentscope-cli-cfg").string() +
                               " " + INTENTSCOPE_GUI_EXECUTABLE + " " + arguments);
  }
  static fs::path* dir_;
};

fs::path* CommandLineTest::dir_ = nullptr;

TEST_F(CommandLineTest, RendersTheRequestedTrialAndTimeIntoAPng) {
  INTENTSCOPE_REQUIRE_GL();
  const fs::path png = fs::temp_directory_path() / ("intentscope-cli-" + std::to_string(::getpid()) + ".png");
  fs::remove(png);
  const testing::CommandResult result =
      Run("--open " + dir_->string() + " --trial P01-left-00 --time 1.2 --screenshot " + png.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const QImage image(QString::fromStdString(png.string()));
  ASSERT_FALSE(image.isNull());
  EXPECT_EQ(image.size(), QSize(1600, 1000));
  // The middle of the window is the 3D view (docks sit left and right).
  const QRect middle(image.width() * 2 / 5, image.height() / 3, image.width() / 5, image.height() / 3);
  EXPECT_GT(testing::GreyVariance(image, middle), 100.0);
  fs::remove(png);
}

TEST_F(CommandLineTest, AnUnreadableStudyFailsWithTheProblemOnStderr) {
  const testing::CommandResult result =
      Run("--open /nonexistent/study --screenshot /tmp/intentscope-never-written.png");
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("/nonexistent/study"), std::string::npos) << result.output;
  EXPECT_FALSE(fs::exists("/tmp/intentscope-never-written.png"));
}

TEST_F(CommandLineTest, AnUnknownTrialFailsNamingIt) {
  const testing::CommandResult result =
      Run("--open " + dir_->string() + " --trial P99-none --screenshot /tmp/intentscope-never-written.png");
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("P99-none"), std::string::npos) << result.output;
}

TEST_F(CommandLineTest, AMissingGripperMeshFailsNamingTheFile) {
  const testing::CommandResult result =
      Run("--open " + dir_->string() + " --gripper-mesh /nonexistent/hand.dae --screenshot /tmp/intentscope-never-written.png");
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("/nonexistent/hand.dae"), std::string::npos) << result.output;
}

TEST_F(CommandLineTest, ScoresWithTheModelGivenAndRefusesABadOne) {
  INTENTSCOPE_REQUIRE_GL();
  const testing::SimulatedStudy& sim = testing::TinySimulatedStudy();
  const fs::path png = fs::temp_directory_path() / ("intentscope-cli-model-" + std::to_string(::getpid()) + ".png");
  testing::CommandResult result = Run("--open " + sim.directory.string() + " --model " + sim.modelFile.string() +
                                      " --hand left --time 1.0 --screenshot " + png.string());
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(fs::exists(png));
  fs::remove(png);

  result = Run("--open " + dir_->string() + " --model /nonexistent/model.json --screenshot " + png.string());
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("/nonexistent/model.json"), std::string::npos) << result.output;
  EXPECT_FALSE(fs::exists(png));

  result = Run("--open " + dir_->string() + " --hand both --screenshot " + png.string());
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("--hand"), std::string::npos) << result.output;
  EXPECT_FALSE(fs::exists(png));
}

}  // namespace
}  // namespace intentscope::widgets
