// The labels' files in the window (issue 19): Ctrl+S writes labels.csv and
// nothing else, the title marks unsaved changes, a reopened study shows
// exactly what was saved, label versions are saved, listed in the study
// dock and edited in place, unsaved changes are asked about, and an
// autosave left behind is restored on the next open.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

#include <QAbstractButton>
#include <QComboBox>
#include <QSignalSpy>
#include <QMessageBox>
#include <QTest>
#include <QTimer>
#include <QUndoStack>
#include <gtest/gtest.h>

#include "engine/common/sha256.h"
#include "engine/intent/intention_model.h"
#include "engine/study/label_versions.h"
#include "widgets/intent/model_trainer.h"
#include "widgets/mainwindow/model_controller.h"
#include "engine/study/study_io.h"
#include "tests/widgets/gui_test_support.h"
#include "tests/widgets/test_study.h"
#include "widgets/labeling/label_document.h"
#include "widgets/labeling/label_store.h"
#include "widgets/labeling/segment_track.h"
#include "widgets/mainwindow/label_controller.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/replay/replay_session.h"
#include "widgets/study/study_browser.h"

namespace intentscope::widgets {
namespace {

namespace fs = std::filesystem;

std::string ReadFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The recordings: every file but the labels, versions and hidden sidecars.
std::map<std::string, std::string> Recordings(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const fs::path rel = fs::relative(entry.path(), dir);
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name != study::kLabelsFileName && name.front() != '.' &&
        *rel.begin() != study::kLabelVersionsDir)
      files[rel.string()] = ReadFile(entry.path());
  }
  return files;
}

class LabelFilesTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::SaveTestStudy("label-files"); }
  void TearDown() override {
    window_.reset();
    fs::remove_all(dir_);
  }

  MainWindow* Open(bool dialogs = false,
                   MainWindow::Options::LabelRecovery recovery = MainWindow::Options::LabelRecovery::kKeep) {
    window_.reset();
    MainWindow::Options options;
    options.restoreSession = false;
    options.errorDialogs = dialogs;
    options.trainDemoModel = false;
    options.labelRecovery = recovery;
    options.labelAutosaveMs = 40;
    options.modelDirectory = QString::fromStdString((dir_ / "models").string());
    window_ = std::make_unique<MainWindow>(options);
    window_->resize(1400, 900);
    window_->show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    EXPECT_TRUE(window_->openStudyNow(QString::fromStdString(dir_.string())));
    EXPECT_TRUE(testing::WaitForAnalysis(*window_->session()));
    window_->activateWindow();
    (void)QTest::qWaitForWindowActive(window_.get(), 2000);
    return window_.get();
  }
  LabelDocument* Document() const { return window_->session()->labelDocument(); }
  /// One edit through the track: the selected first segment moved to the other hand.
  void Edit() {
    window_->segmentTrack()->selectNext();
    QTest::keyClick(window_.get(), Qt::Key_H);
    ASSERT_TRUE(Document()->isModified());
  }

  fs::path dir_;
  std::unique_ptr<MainWindow> window_;
};

TEST_F(LabelFilesTest, CtrlSSavesTheLabelsOnlyAndTheTitleShowsUnsavedChanges) {
  Open();
  const auto recordings = Recordings(dir_);
  EXPECT_TRUE(window_->windowTitle().contains("[*]"));
  EXPECT_FALSE(window_->isWindowModified());
  Edit();
  EXPECT_TRUE(window_->isWindowModified());
  QTest::keyClick(window_.get(), Qt::Key_S, Qt::ControlModifier);
  EXPECT_FALSE(window_->isWindowModified());
  EXPECT_EQ(ReadFile(dir_ / study::kLabelsFileName), study::LabelsToCsv(Document()->labels()));
  EXPECT_EQ(Recordings(dir_), recordings) << "no recording was written";
  const std::string saved = ReadFile(dir_ / study::kLabelsFileName);

  // Reopened, the study shows exactly what was saved.
  Open();
  EXPECT_EQ(study::LabelsToCsv(Document()->labels()), saved);
  EXPECT_FALSE(window_->isWindowModified());
}

TEST_F(LabelFilesTest, AVersionIsSavedListedInTheDockAndEditedFromThenOn) {
  Open();
  const std::string original = ReadFile(dir_ / study::kLabelsFileName);
  Edit();
  ASSERT_TRUE(window_->labelController()->saveAsVersion("relabel-1"));
  EXPECT_FALSE(window_->isWindowModified());
  EXPECT_EQ(ReadFile(dir_ / study::kLabelsFileName), original) << "labels.csv untouched";
  const auto versions = study::ListLabelVersions(dir_);
  ASSERT_EQ(versions.size(), 1u);
  EXPECT_EQ(versions[0].name, "relabel-1");
  EXPECT_EQ(versions[0].based_on, "labels.csv");
  QComboBox* box = window_->studyBrowser()->versionBox();
  ASSERT_EQ(box->count(), 2);
  EXPECT_EQ(box->currentText(), "relabel-1");

  // The next save goes to the version's file.
  Edit();
  QTest::keyClick(window_.get(), Qt::Key_S, Qt::ControlModifier);
  EXPECT_EQ(ReadFile(dir_ / "labels" / "relabel-1.csv"), study::LabelsToCsv(Document()->labels()));
  EXPECT_EQ(ReadFile(dir_ / study::kLabelsFileName), original);
  const std::string version = ReadFile(dir_ / "labels" / "relabel-1.csv");

  // Choosing labels.csv in the dock shows it again, and the version back.
  box->setFocus();
  QTest::keyClick(box, Qt::Key_Up);  // a combo box activates an item on arrow keys
  EXPECT_EQ(window_->labelController()->activeVersion(), "");
  EXPECT_EQ(study::LabelsToCsv(Document()->labels()), original);
  EXPECT_TRUE(window_->labelController()->useVersion("relabel-1"));
  EXPECT_EQ(study::LabelsToCsv(Document()->labels()), version);
  EXPECT_EQ(Document()->undoStack()->count(), 0) << "another version starts a new history";
}

TEST_F(LabelFilesTest, ClosingWithUnsavedChangesAsksAndCancelKeepsTheWindow) {
  Open(/*dialogs=*/true);
  Edit();
  const auto answer = [](QMessageBox::StandardButton button) {
    QTimer::singleShot(50, [button] {
      auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
      ASSERT_NE(box, nullptr);
      EXPECT_EQ(box->objectName(), "unsavedLabelsDialog");
      box->button(button)->click();
    });
  };
  answer(QMessageBox::Cancel);
  EXPECT_FALSE(window_->close());
  EXPECT_TRUE(window_->isVisible());
  answer(QMessageBox::Save);
  EXPECT_TRUE(window_->close());
  EXPECT_EQ(ReadFile(dir_ / study::kLabelsFileName), study::LabelsToCsv(Document()->labels()));
}

TEST_F(LabelFilesTest, AnAutosaveLeftBehindIsRestoredOnTheNextOpen) {
  Open();
  Edit();
  const std::string edited = study::LabelsToCsv(Document()->labels());
  LabelStore* store = window_->labelController()->store();
  const fs::path sidecar = store->autosavePath().toStdString();
  ASSERT_TRUE(QTest::qWaitFor([&] { return fs::exists(sidecar); }, 5000)) << "autosaved every 40 ms";
  // A crash leaves the sidecar behind; a normal close removes it, so keep a copy.
  const std::string bytes = ReadFile(sidecar);
  window_.reset();
  std::ofstream(sidecar, std::ios::binary) << bytes;

  Open(false, MainWindow::Options::LabelRecovery::kRestore);
  EXPECT_EQ(study::LabelsToCsv(Document()->labels()), edited);
  EXPECT_TRUE(window_->isWindowModified()) << "restored, not yet saved";
  QTest::keyClick(window_.get(), Qt::Key_S, Qt::ControlModifier);
  EXPECT_FALSE(fs::exists(sidecar)) << "removed once saved";
  EXPECT_EQ(ReadFile(dir_ / study::kLabelsFileName), edited);
}

TEST_F(LabelFilesTest, AModelTrainedInTheWindowRecordsTheLabelVersionAndItsSha256) {
  Open();
  ASSERT_TRUE(window_->labelController()->saveAsVersion("v1"));
  const auto train = [&] {
    intent::TrainingOptions quick;
    quick.fit.n_iter = 2;
    window_->models()->trainer()->setOptions(quick);
    QSignalSpy finished(window_->models()->trainer(), &ModelTrainer::finished);
    window_->models()->trainOnStudy();
    EXPECT_TRUE(finished.wait(60000)) << window_->lastError().toStdString();
    return intent::LoadIntentionModel(finished.front().at(0).toString().toStdString()).provenance.labels;
  };
  const study::LabelsProvenance saved = train();
  EXPECT_EQ(saved.version, "v1");
  EXPECT_EQ(saved.file, "labels/v1.csv");
  EXPECT_EQ(saved.sha256, Sha256OfFile(dir_ / "labels" / "v1.csv"));
  EXPECT_FALSE(saved.unsaved);
  EXPECT_TRUE(window_->models()->modelInfo().contains("Labels: v1 (labels/v1.csv)"))
      << window_->models()->modelInfo().toStdString();

  // Trained on unsaved edits: the hash is of the labels as edited, and says so.
  Edit();
  const study::LabelsProvenance edited = train();
  EXPECT_EQ(edited.version, "v1");
  EXPECT_TRUE(edited.unsaved);
  EXPECT_EQ(edited.sha256, Sha256Hex(study::LabelsToCsv(Document()->labels())));
  EXPECT_NE(edited.sha256, saved.sha256);
}

}  // namespace
}  // namespace intentscope::widgets
