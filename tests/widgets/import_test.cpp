// File → Import Recording… (issue 21): the real HOT3D excerpt imported from
// the window opens as a study — its gaze, hands and objects replay — and
// Cancel leaves no study behind. Skips without ../shared.

#include <filesystem>

#include <QSignalSpy>
#include <QTest>
#include <gtest/gtest.h>

#include "tests/support/shared_data.h"
#include "tests/widgets/gui_test_support.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/replay/replay_session.h"
#include "widgets/study/import_dialog.h"

namespace intentscope::widgets {
namespace {

namespace fs = std::filesystem;

fs::path Recording() { return intentscope::testing::SharedDir() / "datasets/hot3d_sample/Aria/P0003_c701bd11"; }

TEST(ImportRecordingTest, TheHot3dExcerptImportedFromTheWindowOpensAndReplays) {
  if (!fs::exists(Recording())) GTEST_SKIP() << "no HOT3D excerpt at " << Recording() << " (../shared absent)";
  const fs::path out = fs::temp_directory_path() / ("intentscope-import-gui-" + std::to_string(::getpid()));
  fs::remove_all(out);
  MainWindow::Options options;
  options.restoreSession = false;
  options.errorDialogs = false;
  options.trainDemoModel = false;
  MainWindow window(options);
  window.resize(1400, 860);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));

  ImportDialog dialog;
  dialog.setSource(QString::fromStdString(Recording().string()));
  dialog.setOutput(QString::fromStdString(out.string()));
  EXPECT_EQ(dialog.format(), ImportDialog::Format::kHot3d);
  QSignalSpy opened(&window, &MainWindow::studyOpened);
  auto cancel = std::make_shared<std::atomic<bool>>(false);
  window.openPrepared([run = dialog.importer(), cancel] { return run(cancel.get()); }, "the excerpt", cancel);
  // (Without a display the 3D view reports that it has no GL context; the import must still open.)
  ASSERT_TRUE(QTest::qWaitFor([&] { return !opened.isEmpty(); }, 60000)) << window.lastError().toStdString();
  ASSERT_NE(window.session()->trial(), nullptr);
  EXPECT_TRUE(testing::WaitForAnalysis(*window.session()));
  const QImage shot = window.grab().toImage();
  EXPECT_GT(testing::GreyVariance(shot, shot.rect()), 100.0) << "not blank";

  // Cancelled up front: nothing is written, the open study stays.
  const fs::path other = out.string() + "-cancelled";
  dialog.setOutput(QString::fromStdString(other.string()));
  std::atomic<bool> stop{true};
  EXPECT_THROW(dialog.importer()(&stop), std::runtime_error);
  EXPECT_FALSE(fs::exists(other));
  fs::remove_all(out);
}

}  // namespace
}  // namespace intentscope::widgets
