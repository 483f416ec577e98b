// The `intentscope --open DIR --trial ID --time S --screenshot FILE.png` mode,
// run as a separate process the way docs and scripts use it.

#include <unistd.h>

#include <QImage>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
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
  /// `environment`: extra VAR=value assignments for the program.
  static testing::CommandResult Run(const std::string& arguments, const std::string& environment = "") {
    // A private config dir: batch runs must neither read nor write user settings.
    return testing::RunCommand("XDG_CONFIG_HOME=" + (fs::temp_directory_path() / "intentscope-cli-cfg").string() + " " +
                               environment + " " + INTENTSCOPE_GUI_EXECUTABLE + " " + arguments);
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

// `--open demo` is the demo study, as the CLI's STUDY argument `demo`: with
// XDG_DATA_HOME in a temporary directory the run generates its own demo there
// (≈ 360 MB, a few seconds) and never touches the user's.
TEST_F(CommandLineTest, OpenDemoOpensTheBuiltInDemoStudy) {
  INTENTSCOPE_REQUIRE_GL();
  const fs::path data = fs::temp_directory_path() / ("intentscope-gui-demo-" + std::to_string(::getpid()));
  fs::remove_all(data);
  fs::create_directories(data);
  const fs::path png = data / "demo.png";
  const testing::CommandResult result = Run(
      "--open demo --trial P01-left-03 --size 1400x860 --screenshot " + png.string(), "XDG_DATA_HOME=" + data.string());
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(fs::exists(data / "intentscope" / "demo-study" / ".intentscope-demo"));
  const QImage image(QString::fromStdString(png.string()));
  EXPECT_EQ(image.size(), QSize(1400, 860));
  fs::remove_all(data);
}

TEST_F(CommandLineTest, ABadSizeFailsNamingTheOption) {
  const testing::CommandResult result =
      Run("--open " + dir_->string() + " --size 1400 --screenshot /tmp/intentscope-never-written.png");
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("--size"), std::string::npos) << result.output;
  EXPECT_FALSE(fs::exists("/tmp/intentscope-never-written.png"));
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
      Run("--open " + dir_->string() +
          " --gripper-mesh /nonexistent/hand.dae --screenshot /tmp/intentscope-never-written.png");
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("/nonexistent/hand.dae"), std::string::npos) << result.output;
}

// Without any OpenGL (Qt's offscreen platform, no display) the 3D view has
// no surface at all: the run reports it and exits 1 instead of crashing in
// Qt's QOpenGLWindow on its first expose. Where that platform does get a
// context (EGL without a display), there is nothing to test.
TEST_F(CommandLineTest, WithNoOpenGlContextAtAllItFailsNamingTheProblemAndDoesNotCrash) {
  const fs::path png = fs::temp_directory_path() / ("intentscope-nogl-" + std::to_string(::getpid()) + ".png");
  fs::remove(png);
  const testing::CommandResult result = Run("--open " + dir_->string() + " --screenshot " + png.string(),
                                            "env -u DISPLAY -u WAYLAND_DISPLAY QT_QPA_PLATFORM=offscreen");
  if (result.exit_code == 0 && fs::exists(png)) {
    fs::remove(png);
    GTEST_SKIP() << "Qt's offscreen platform makes OpenGL contexts on this machine";
  }
  EXPECT_EQ(result.exit_code, 1) << result.output;  // a crash would be −1 or 128 + signal
  EXPECT_NE(result.output.find("cannot create a context for the 3D view"), std::string::npos) << result.output;
  EXPECT_FALSE(fs::exists(png));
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

/// GL_VERSION of a default context, e.g. "4.5 (Core Profile) Mesa 22.3.6"; empty if none.
std::string GlVersion() {
  QOffscreenSurface surface;
  surface.create();
  QOpenGLContext context;
  if (!context.create() || !context.makeCurrent(&surface)) return {};
  const auto* version = reinterpret_cast<const char*>(context.functions()->glGetString(GL_VERSION));
  std::string result = version != nullptr ? version : "";
  context.doneCurrent();
  return result;
}

// Both GL hosts (gl_host.h): the native window is the default on llvmpipe
// (Xvfb), the QOpenGLWidget on a GPU; each has its own way to fail.
class CommandLineGlTest : public CommandLineTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(CommandLineGlTest, WithoutOpenGl33ItFailsNamingTheProblemAndDoesNotCrash) {
  INTENTSCOPE_REQUIRE_GL();
  // Mesa caps its contexts at the overridden version; other drivers ignore it.
  if (GlVersion().find("Mesa") == std::string::npos)
    GTEST_SKIP() << "skipped: MESA_GL_VERSION_OVERRIDE needs a Mesa driver, GL_VERSION is \"" << GlVersion() << "\"";
  const fs::path png = fs::temp_directory_path() / ("intentscope-cli-gl-" + std::to_string(::getpid()) + ".png");
  fs::remove(png);
  const testing::CommandResult result =
      Run("--open " + dir_->string() + " --screenshot " + png.string(),
          std::string("MESA_GL_VERSION_OVERRIDE=3.0 INTENTSCOPE_GL_HOST=") + GetParam());
  // 1 is the documented failure; a crash is -1 (a signal) or 128 + the signal from the shell.
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("OpenGL 3.3 core is not available"), std::string::npos) << result.output;
  EXPECT_FALSE(fs::exists(png));
  fs::remove(png);
}

INSTANTIATE_TEST_SUITE_P(Hosts, CommandLineGlTest, ::testing::Values("window", "widget"));

}  // namespace
}  // namespace intentscope::widgets
