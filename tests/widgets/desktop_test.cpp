// The conventions of a Linux desktop program (issue 23): `intentscope DIR`
// as a file manager or the desktop entry starts it, a GNU-style --help and
// --version, exit statuses, and File → Open Recent.

#include <unistd.h>

#include <filesystem>

#include <QAction>
#include <QMenu>
#include <QSettings>
#include <QSignalSpy>
#include <QUrl>
#include <gtest/gtest.h>

#include "engine/common/version.h"
#include "tests/support/gui_test.h"
#include "tests/support/run_command.h"
#include "tests/widgets/gui_test_support.h"
#include "tests/widgets/test_study.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/replay/replay_session.h"

namespace intentscope::widgets {
namespace {

namespace fs = std::filesystem;

class DesktopTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { dir_ = new fs::path(testing::SaveTestStudy("desktop")); }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  /// The program in the C locale with private settings; `streams` "2>&1"
  /// for both, "2>/dev/null" for stdout only.
  static testing::CommandResult Run(const std::string& arguments, const std::string& streams = "2>&1") {
    return testing::RunCommand("(env LANG=C LC_ALL= LANGUAGE= XDG_CONFIG_HOME=" +
                               (fs::temp_directory_path() / "intentscope-desktop-cfg").string() + " " +
                               INTENTSCOPE_GUI_EXECUTABLE + " " + arguments + " " + streams + ")");
  }
  static std::string Png(const std::string& name) {
    return (fs::temp_directory_path() / ("intentscope-desktop-" + name + "-" + std::to_string(::getpid()) + ".png"))
        .string();
  }
  static fs::path* dir_;
};
fs::path* DesktopTest::dir_ = nullptr;

// The trial exists only in that study: selecting it proves the folder opened.
TEST_F(DesktopTest, AFolderArgumentOpensTheStudyAsOpenDoes) {
  INTENTSCOPE_REQUIRE_GL();
  for (const std::string& argument :
       {dir_->string(), QUrl::fromLocalFile(QString::fromStdString(dir_->string())).toString().toStdString()}) {
    const std::string png = Png("positional");
    fs::remove(png);
    const testing::CommandResult result = Run(argument + " --trial P01-left-00 --screenshot " + png);
    EXPECT_EQ(result.exit_code, 0) << argument << ": " << result.output;
    EXPECT_TRUE(fs::exists(png)) << argument;
    fs::remove(png);
  }
}

TEST_F(DesktopTest, AMissingFolderArgumentFailsNamingIt) {
  const std::string png = Png("missing");
  const testing::CommandResult result = Run("/nonexistent/study-folder --screenshot " + png);
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("/nonexistent/study-folder"), std::string::npos) << result.output;
  EXPECT_FALSE(fs::exists(png));
}

// A usage error says what is wrong and where to read more, GNU style, and
// exits 1 before any window opens.
TEST_F(DesktopTest, ABadCommandLineSaysWhatAndPointsToHelp) {
  for (const auto& [arguments, says] :
       {std::pair<std::string, std::string>{dir_->string() + " --open " + dir_->string(),
                                            "give the study as DIR or with --open, not both"},
        {dir_->string() + " " + dir_->string(), "one study folder at most"},
        {"--no-such-option", "Unknown option 'no-such-option'"},
        {"--trial", "Missing value after '--trial'"}}) {
    const testing::CommandResult result = Run(arguments);
    EXPECT_EQ(result.exit_code, 1) << arguments << ": " << result.output;
    EXPECT_NE(result.output.find("intentscope: " + says), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("Try 'intentscope --help' for more information."), std::string::npos) << result.output;
  }
}

// GNU --help: a usage line first, then every option with its short and
// long forms, the folder argument and the exit statuses, on stdout, exit 0.
TEST_F(DesktopTest, HelpFollowsGnuConventions) {
  for (const char* option : {"--help", "-h"}) {
    const testing::CommandResult result = Run(option, "2>/dev/null");
    EXPECT_EQ(result.exit_code, 0) << result.output;
    EXPECT_EQ(result.output.rfind("Usage: intentscope [options] [DIR]\n", 0), 0u) << result.output;
    for (const char* line :
         {"  -h, --help ", "  -v, --version ", "  -o, --open <dir> ", "  -t, --trial <id> ", "  -m, --model <file> ",
          "  --screenshot <png> ", "  DIR ", "Exit status:\n  0  success\n"})
      EXPECT_NE(result.output.find(line), std::string::npos) << line << " not in\n" << result.output;
  }
}

// --help and --version need no display: help2man, a terminal over ssh and a
// headless build machine run them with no X server (they aborted there).
TEST_F(DesktopTest, HelpAndVersionNeedNoDisplay) {
  for (const char* option : {"--help", "--version"}) {
    const testing::CommandResult result =
        testing::RunCommand(std::string("(env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM LANG=C ") +
                            INTENTSCOPE_GUI_EXECUTABLE + " " + option + " 2>&1)");
    EXPECT_EQ(result.exit_code, 0) << option << ": " << result.output;
    EXPECT_NE(result.output.find("intentscope"), std::string::npos) << result.output;
    EXPECT_EQ(result.output.find("could not connect to display"), std::string::npos) << result.output;
  }
}

TEST_F(DesktopTest, VersionPrintsTheNameAndVersion) {
  const testing::CommandResult result = Run("--version", "2>/dev/null");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_EQ(result.output, "intentscope " + std::string(EngineVersion()) + "\n");
}

QMenu* recentMenu(MainWindow& window) {
  auto* menu = window.findChild<QMenu*>(QStringLiteral("recentMenu"));
  if (menu != nullptr) emit menu->aboutToShow();  // what opening it does: rebuild the list
  return menu;
}

// File → Open Recent lists the remembered studies, newest first, a missing
// folder greyed and marked; choosing one opens it and moves it to the top;
// Clear Recent empties the list, and all of it is kept in the settings.
TEST_F(DesktopTest, OpenRecentListsOpensAndClearsTheRememberedStudies) {
  const fs::path other = testing::SaveTestStudy("desktop-other");
  const QString first = QString::fromStdString(dir_->string()), second = QString::fromStdString(other.string());
  const QString gone = QStringLiteral("/nonexistent/old-study");
  QSettings().clear();
  QSettings().setValue("study/recent", QStringList{second, gone, first});
  {
    MainWindow::Options options;
    options.reopenLastStudy = false;
    options.errorDialogs = false;
    options.trainDemoModel = false;
    MainWindow window(options);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    QList<QAction*> studies = recentMenu(window)->findChildren<QAction*>(QStringLiteral("recentStudyAction"));
    ASSERT_EQ(studies.size(), 3);
    EXPECT_EQ(studies[0]->text(), second);
    EXPECT_TRUE(studies[0]->isEnabled());
    EXPECT_EQ(studies[1]->text(), gone + " (not found)");
    EXPECT_FALSE(studies[1]->isEnabled());
    EXPECT_EQ(studies[2]->text(), first);

    QSignalSpy opened(&window, &MainWindow::studyOpened);
    studies[2]->trigger();
    ASSERT_TRUE(opened.wait(30000));
    EXPECT_EQ(window.session()->directory(), first);
    studies = recentMenu(window)->findChildren<QAction*>(QStringLiteral("recentStudyAction"));
    ASSERT_EQ(studies.size(), 3);
    EXPECT_EQ(studies[0]->text(), first);
    EXPECT_EQ(studies[1]->text(), second);
    window.close();
  }
  EXPECT_EQ(QSettings().value("study/recent").toStringList(), (QStringList{first, second, gone}));
  {
    MainWindow::Options options;
    options.reopenLastStudy = false;
    options.errorDialogs = false;
    options.trainDemoModel = false;
    MainWindow window(options);
    QAction* clear = recentMenu(window)->findChild<QAction*>(QStringLiteral("clearRecentAction"));
    ASSERT_NE(clear, nullptr);
    EXPECT_TRUE(clear->isEnabled());
    clear->trigger();
    QMenu* menu = recentMenu(window);
    EXPECT_TRUE(menu->findChildren<QAction*>(QStringLiteral("recentStudyAction")).isEmpty());
    EXPECT_EQ(menu->actions().value(0)->text(), QStringLiteral("(none)"));
    EXPECT_FALSE(menu->findChild<QAction*>(QStringLiteral("clearRecentAction"))->isEnabled());
    window.close();
  }
  EXPECT_TRUE(QSettings().value("study/recent").toStringList().isEmpty());
  QSettings().clear();
  fs::remove_all(other);
}

}  // namespace
}  // namespace intentscope::widgets
