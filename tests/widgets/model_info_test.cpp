// Model → Model Info… and the status bar say which file the intention model
// is (issue 18). Where Train on This Study saved it is checked in the
// training test (intention_timeline_test.cpp), which trains once for both.

#include <unistd.h>

#include <QAction>
#include <QApplication>
#include <QFileInfo>
#include <QMessageBox>
#include <QStatusBar>
#include <QTest>
#include <gtest/gtest.h>

#include "tests/widgets/gui_test_support.h"
#include "tests/widgets/simulated_study.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/mainwindow/model_controller.h"
#include "widgets/replay/replay_session.h"

namespace intentscope::widgets {
namespace {

// Settings are isolated for the whole executable (main_window_test.cpp).

class ModelInfoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    m_models = std::filesystem::temp_directory_path() / ("intentscope-info-models-" + std::to_string(::getpid()));
    std::filesystem::remove_all(m_models);
  }
  void TearDown() override { std::filesystem::remove_all(m_models); }

  std::unique_ptr<MainWindow> OpenWindow() {
    auto window = testing::OpenTinyStudyWindow(m_models);
    EXPECT_TRUE(testing::WaitForAnalysis(*window->session()));
    return window;
  }

  /// Opens Model → Model Info… and returns its text (closing the dialog).
  static QString ModelInfoDialogText(MainWindow& window) {
    QAction* info = window.findChild<QAction*>("modelInfoAction");
    EXPECT_NE(info, nullptr);
    if (info == nullptr) return {};
    info->trigger();
    auto* dialog = window.findChild<QMessageBox*>("modelInfoDialog");
    EXPECT_NE(dialog, nullptr);
    if (dialog == nullptr) return {};
    const QString text = dialog->text();
    dialog->close();
    QApplication::processEvents();
    return text;
  }

  std::filesystem::path m_models;
};

// `intentscope --model M --open S` loads the model first: opening the study
// must not take its name off the status bar.
TEST_F(ModelInfoTest, AModelLoadedBeforeTheStudyStaysNamedWhenItOpens) {
  const testing::ScopedLocale english(QLocale::c());
  MainWindow::Options options;
  options.restoreSession = false;
  options.modelDirectory = QString::fromStdString(m_models.string());
  MainWindow window(options);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  const QString file = QString::fromStdString(testing::TinySimulatedStudy().modelFile.string());
  ASSERT_TRUE(window.loadModel(file)) << window.lastError().toStdString();
  ASSERT_TRUE(window.openStudyNow(QString::fromStdString(testing::TinySimulatedStudy().directory.string())));
  // Also once the first trial's features, which have a message of their own, are there.
  ASSERT_TRUE(testing::WaitForAnalysis(*window.session()));
  QApplication::processEvents();
  const QString message = window.statusBar()->currentMessage();
  EXPECT_TRUE(message.startsWith("Opened ")) << message.toStdString();
  EXPECT_TRUE(message.contains(QFileInfo(file).absoluteFilePath())) << message.toStdString();
}

TEST_F(ModelInfoTest, WithoutAModelItSaysHowToGetOne) {
  const testing::ScopedLocale english(QLocale::c());
  auto window = OpenWindow();
  ASSERT_EQ(window->session()->model(), nullptr);
  EXPECT_TRUE(ModelInfoDialogText(*window).contains("Train on This Study"));
}

TEST_F(ModelInfoTest, ALoadedModelIsNamedByItsFile) {
  const testing::ScopedLocale english(QLocale::c());
  auto window = OpenWindow();
  const QString file = QString::fromStdString(testing::TinySimulatedStudy().modelFile.string());
  ASSERT_TRUE(window->loadModel(file)) << window->lastError().toStdString();
  EXPECT_TRUE(window->statusBar()->currentMessage().contains(file))
      << window->statusBar()->currentMessage().toStdString();
  const QString text = ModelInfoDialogText(*window);
  EXPECT_TRUE(text.contains(file)) << text.toStdString();
  EXPECT_TRUE(text.contains("loaded from this file")) << text.toStdString();
}

}  // namespace
}  // namespace intentscope::widgets
