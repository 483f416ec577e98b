// File → Import Recording… (issue 21): the real HOT3D excerpt imported from
// the window opens as a study — its gaze, hands and objects replay — and
// Cancel leaves no study behind. Skips without ../shared.

#include <atomic>
#include <filesystem>
#include <string_view>

#include <QPointer>
#include <QProgressDialog>
#include <QPushButton>
#include <QSignalSpy>
#include <QThread>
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
  auto* loader = window.findChild<StudyLoader*>();
  ASSERT_NE(loader, nullptr);
  QSignalSpy progressed(loader, &StudyLoader::progressed);
  window.openPrepared(dialog.importer(), "the excerpt");
  // (Without a display the 3D view reports that it has no GL context; the import must still open.)
  ASSERT_TRUE(QTest::qWaitFor([&] { return !opened.isEmpty(); }, 60000)) << window.lastError().toStdString();
  // The progress dialog went through the importer's stages, step by step, then the load.
  QStringList stages;
  for (const QList<QVariant>& p : progressed) {
    if (stages.isEmpty() || stages.back() != p[2].toString()) stages << p[2].toString();
    if (p[1].toInt() > 0) {
      EXPECT_LE(p[0].toInt(), p[1].toInt());
    }
  }
  EXPECT_EQ(stages, (QStringList{StudyLoader::stageName("reading"), StudyLoader::stageName("aligning"),
                                 StudyLoader::stageName("deriving"), StudyLoader::stageName("writing"),
                                 StudyLoader::stageName("loading")}));
  ASSERT_NE(window.session()->trial(), nullptr);
  EXPECT_TRUE(testing::WaitForAnalysis(*window.session()));
  const QImage shot = window.grab().toImage();
  EXPECT_GT(testing::GreyVariance(shot, shot.rect()), 100.0) << "not blank";

  // Cancelled up front: nothing is written, the open study stays.
  const fs::path other = out.string() + "-cancelled";
  dialog.setOutput(QString::fromStdString(other.string()));
  std::atomic<bool> stop{true};
  EXPECT_THROW(dialog.importer()({}, &stop), std::runtime_error);
  EXPECT_FALSE(fs::exists(other));

  // Cancel in the progress dialog at the first step: the import stops, nothing is written, the study stays.
  // The importer's first step waits until Cancel is clicked (a busy GUI thread could see the first
  // progress only after a fast import has finished).
  QSignalSpy failed(loader, &StudyLoader::failed);
  const int openedBefore = static_cast<int>(opened.size());
  QPointer<QProgressDialog> shown;
  std::atomic<bool> clicked{false};
  const auto connection = QObject::connect(loader, &StudyLoader::progressed, &window, [&] {
    for (auto* p : window.findChildren<QProgressDialog*>("loadProgress")) {
      if (clicked || !p->labelText().contains("cancelled")) continue;
      shown = p;
      QPushButton* button = p->findChild<QPushButton*>();
      ASSERT_NE(button, nullptr);
      button->click();  // as the researcher does (QProgressDialog::cancel() alone does not emit canceled)
      clicked = true;
    }
  });
  window.openPrepared(
      [run = dialog.importer(), &clicked](const StudyLoader::ProgressReport& report, const std::atomic<bool>* cancel) {
        return run(
            [&](std::size_t done, std::size_t total, std::string_view stage) {
              report(done, total, stage);
              for (int i = 0; i < 2000 && !clicked; ++i) QThread::msleep(10);
            },
            cancel);
      },
      "the excerpt, cancelled");
  ASSERT_TRUE(QTest::qWaitFor([&] { return clicked.load(); }, 20000));
  EXPECT_TRUE(QTest::qWaitFor([&] { return !loader->isBusy() && shown.isNull(); }, 5000))
      << "the progress dialog closes on Cancel";
  QObject::disconnect(connection);
  EXPECT_TRUE(QTest::qWaitFor([&] { return !loader->isBusy(); }, 5000));
  QTest::qWait(1500);  // the worker stops at its next step; nothing it would have delivered arrives
  EXPECT_FALSE(fs::exists(other));
  EXPECT_EQ(opened.size(), openedBefore);
  EXPECT_TRUE(failed.isEmpty()) << "a cancel is not reported as an error";
  EXPECT_EQ(window.session()->directory().toStdString(), fs::absolute(out).string());
  fs::remove_all(out);
}

}  // namespace
}  // namespace intentscope::widgets
