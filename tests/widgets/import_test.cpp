// File → Import Recording… (issue 21): the real HOT3D excerpt imported from
// the window opens as a study — its gaze, hands and objects replay — and
// Cancel leaves no study behind; the dialog's HOT3D options are the engine's
// (parsed as the CLI parses its flags, refused with its message, kept in
// QSettings); the study dock shows the import's summary, that the labels are
// derived, and that place intentions are not estimated without place
// regions. Tests with the excerpt skip without ../shared.

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string_view>

#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPointer>
#include <QProgressDialog>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QThread>
#include <QToolButton>
#include <QTest>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/importers/import_result.h"
#include "engine/importers/option_text.h"
#include "tests/support/shared_data.h"
#include "tests/widgets/gui_test_support.h"
#include "tests/widgets/test_study.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/replay/replay_session.h"
#include "widgets/study/import_dialog.h"
#include "widgets/study/study_browser.h"

namespace intentscope::widgets {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

constexpr const char* kSample = "datasets/hot3d_sample/Aria/P0003_c701bd11";
fs::path Recording() { return intentscope::testing::SharedDir() / kSample; }

template <typename T>
T* Field(const ImportDialog& dialog, const char* name) {
  T* field = dialog.findChild<T*>(name);
  EXPECT_NE(field, nullptr) << name;
  return field;
}

// The dialog's last choices are a user's: each test starts without them and leaves none.
struct CleanImportSettings {
  CleanImportSettings() { QSettings().remove(ImportDialog::kSettingsGroup); }
  ~CleanImportSettings() { QSettings().remove(ImportDialog::kSettingsGroup); }
};

MainWindow::Options WindowOptions() {
  MainWindow::Options options;
  options.restoreSession = false;
  options.errorDialogs = false;
  options.trainDemoModel = false;
  return options;
}

// Runs the dialog's import in `window` and waits until the study opened.
::testing::AssertionResult ImportInto(MainWindow& window, const ImportDialog& dialog) {
  QSignalSpy opened(&window, &MainWindow::studyOpened);
  window.openPrepared(dialog.importer(), "the excerpt");
  if (!QTest::qWaitFor([&] { return !opened.isEmpty(); }, 60000))
    return ::testing::AssertionFailure() << "not opened: " << window.lastError().toStdString();
  return ::testing::AssertionSuccess();
}

TEST(ImportDialogTest, Hot3dOptionsAreTheEnginesParsedAsTheCliParsesThemAndPersist) {
  const CleanImportSettings clean;
  {
    ImportDialog dialog;
    EXPECT_EQ(dialog.format(), ImportDialog::Format::kHot3d);
    // The defaults are the engine's.
    const importers::Hot3dOptions defaults = dialog.hot3dOptions();
    EXPECT_FALSE(defaults.clock_offset_ns.has_value());
    EXPECT_EQ(defaults.gaze, importers::GazeModel::kAuto);
    EXPECT_TRUE(defaults.object_boxes.empty());
    EXPECT_TRUE(defaults.place_regions.empty());

    Field<QPlainTextEdit>(dialog, "importObjectBoxesEdit")
        ->setPlainText("coffee_pot=0.16,0.16,0.22\n\n  mug_white=0.1,0.1,0.12  \n");
    Field<QPlainTextEdit>(dialog, "importPlaceRegionsEdit")->setPlainText("tray=0.1,-0.2,0.3,0.4,0.5,0.06");
    Field<QLineEdit>(dialog, "importDefaultBoxEdit")->setText("0.05,0.05,0.05");
    Field<QLineEdit>(dialog, "importPickableEdit")->setText("coffee_pot, mug_white");
    QComboBox* gaze = Field<QComboBox>(dialog, "importGazeBox");
    gaze->setCurrentIndex(gaze->findData(static_cast<int>(importers::GazeModel::kGeneral)));
    QComboBox* world = Field<QComboBox>(dialog, "importWorldBox");
    world->setCurrentIndex(world->findData(static_cast<int>(importers::WorldFrame::kHot3d)));
    Field<QCheckBox>(dialog, "importClockDerivedCheck")->setChecked(false);
    EXPECT_TRUE(Field<QLineEdit>(dialog, "importClockOffsetEdit")->isEnabled());
    Field<QLineEdit>(dialog, "importClockOffsetEdit")->setText("56833060906627");

    const importers::Hot3dOptions o = dialog.hot3dOptions();
    ASSERT_EQ(o.object_boxes.size(), 2u);
    EXPECT_EQ(o.object_boxes.at("coffee_pot"), Eigen::Vector3d(0.16, 0.16, 0.22));
    EXPECT_EQ(o.object_boxes.at("mug_white"), Eigen::Vector3d(0.1, 0.1, 0.12))
        << "a line is trimmed, blank lines skipped";
    ASSERT_EQ(o.place_regions.size(), 1u);
    const importers::PlaceRegion cli = importers::ParsePlaceRegion("tray=0.1,-0.2,0.3,0.4,0.5,0.06", "--place-region");
    EXPECT_EQ(o.place_regions[0].id, cli.id);
    EXPECT_EQ(o.place_regions[0].pose.position, cli.pose.position);
    EXPECT_EQ(o.place_regions[0].size, cli.size);
    EXPECT_EQ(o.default_object_box, Eigen::Vector3d(0.05, 0.05, 0.05));
    EXPECT_EQ(o.pickable, (std::vector<std::string>{"coffee_pot", "mug_white"}));
    EXPECT_EQ(o.gaze, importers::GazeModel::kGeneral);
    EXPECT_EQ(o.world, importers::WorldFrame::kHot3d);
    EXPECT_EQ(o.clock_offset_ns, 56833060906627);

    dialog.setSource("/data/hot3d/P0003_c701bd11");
    dialog.setOutput("/tmp/somewhere");
    QSignalSpy accepted(&dialog, &QDialog::accepted);
    dialog.accept();
    EXPECT_EQ(accepted.size(), 1);
    EXPECT_EQ(dialog.errorText(), "");
  }
  // The next dialog starts from the last choices.
  ImportDialog again;
  EXPECT_EQ(again.source(), "/data/hot3d/P0003_c701bd11");
  EXPECT_THAT(again.output().toStdString(), HasSubstr("imports/P0003_c701bd11")) << "suggested, not the last folder";
  const importers::Hot3dOptions o = again.hot3dOptions();
  EXPECT_EQ(o.object_boxes.size(), 2u);
  EXPECT_EQ(o.place_regions.size(), 1u);
  EXPECT_EQ(o.gaze, importers::GazeModel::kGeneral);
  EXPECT_EQ(o.world, importers::WorldFrame::kHot3d);
  EXPECT_EQ(o.clock_offset_ns, 56833060906627);
  EXPECT_EQ(o.pickable.size(), 2u);
  EXPECT_FALSE(again.overwrite()) << "replacing a study is never remembered";
  // A suggested folder follows a new source; a typed one stays.
  again.setSource("/data/hot3d/P0001_aaaa");
  EXPECT_THAT(again.output().toStdString(), HasSubstr("imports/P0001_aaaa"));
  again.setOutput("/tmp/mine");
  again.setSource("/data/hot3d/P0002_bbbb");
  EXPECT_EQ(again.output(), "/tmp/mine");
}

TEST(ImportDialogTest, InvalidInputIsRefusedWithTheEnginesMessage) {
  const CleanImportSettings clean;
  ImportDialog dialog;
  dialog.setSource("/data/hot3d/P0003_c701bd11");
  dialog.setOutput("/tmp/somewhere");
  QSignalSpy accepted(&dialog, &QDialog::accepted);
  QPlainTextEdit* boxes = Field<QPlainTextEdit>(dialog, "importObjectBoxesEdit");
  const auto refused = [&](const std::string& message) {
    dialog.accept();
    EXPECT_EQ(accepted.size(), 0) << "accepted with " << message;
    EXPECT_EQ(dialog.errorText().toStdString(), message);
  };
  boxes->setPlainText("coffee_pot=0.16,0.16,0.22\ncoffee_pot=0.16,x,0.22");
  refused("Object boxes, line 2: 'x' is not a number (in '0.16,x,0.22')");
  boxes->setPlainText("0.16,0.16,0.22");
  refused("Object boxes, line 1: expected NAME=…, got '0.16,0.16,0.22'");
  // What the engine checks of the values themselves, in its words (CheckHot3dOptions).
  boxes->setPlainText("coffee_pot=0.16,0,0.22");
  refused("<options> (object_boxes): box of 'coffee_pot': expected three sizes > 0 m");
  boxes->clear();
  Field<QPlainTextEdit>(dialog, "importPlaceRegionsEdit")->setPlainText("tray=0,0,0,0.3,0.3");
  refused("Place regions, line 1: expected 6 comma-separated numbers, got '0,0,0,0.3,0.3'");
  Field<QPlainTextEdit>(dialog, "importPlaceRegionsEdit")->clear();
  Field<QCheckBox>(dialog, "importClockDerivedCheck")->setChecked(false);
  Field<QLineEdit>(dialog, "importClockOffsetEdit")->setText("12.5");
  refused("Clock offset: expected an integer or 'derived', got '12.5'");
  Field<QCheckBox>(dialog, "importClockDerivedCheck")->setChecked(true);
  dialog.setSource("");
  refused("Choose the recording folder or the mapping file to import.");
  EXPECT_FALSE(QSettings().contains(ImportDialog::kSettingsGroup + "/objectBoxes")) << "nothing refused is kept";
  // The mapped format has no HOT3D options: what is in their fields does not stop it.
  boxes->setPlainText("not a box");
  dialog.setSource("/data/mapping.json");
  QComboBox* format = Field<QComboBox>(dialog, "importFormatBox");
  format->setCurrentIndex(format->findData(static_cast<int>(ImportDialog::Format::kMapped)));
  EXPECT_FALSE(Field<QWidget>(dialog, "importHot3dOptions")->isEnabled());
  dialog.accept();
  EXPECT_EQ(accepted.size(), 1);
  EXPECT_EQ(dialog.errorText(), "");
}

// The study dock after File → Import Recording… of the excerpt with a box for
// the coffee pot (the held object, which has no mesh): what the import used
// and dropped, that its labels are derived, that place intentions are not
// estimated; then with a place region they are.
TEST(ImportRecordingTest, TheStudyDockShowsTheImportSummaryDerivedLabelsAndMissingPlaceIntentions) {
  INTENTSCOPE_REQUIRE_SHARED(kSample);
  const CleanImportSettings clean;
  const fs::path out = fs::temp_directory_path() / ("intentscope-import-dock-" + std::to_string(::getpid()));
  fs::remove_all(out);
  MainWindow window(WindowOptions());
  window.resize(1400, 860);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  StudyBrowser* dock = window.studyBrowser();
  EXPECT_FALSE(dock->importInfo()->isVisibleTo(dock)) << "no study, no import";

  ImportDialog dialog;
  dialog.setSource(QString::fromStdString(Recording().string()));
  dialog.setOutput(QString::fromStdString(out.string()));
  Field<QPlainTextEdit>(dialog, "importObjectBoxesEdit")->setPlainText("coffee_pot=0.16,0.16,0.22");
  ASSERT_TRUE(ImportInto(window, dialog));
  const QString summary = dock->findChild<QLabel*>("studySummary")->text();
  EXPECT_THAT(summary.toStdString(),
              HasSubstr("No placeable object in the scene: place intentions are not estimated."));
  EXPECT_TRUE(dock->importInfo()->isVisibleTo(dock));
  EXPECT_THAT(dock->importInfo()->text().toStdString(), HasSubstr("Imported from a HOT3D / Project Aria recording."));
  EXPECT_THAT(dock->importInfo()->text().toStdString(), HasSubstr("<b>Its labels are derived</b>"));
  EXPECT_THAT(dock->importInfo()->text().toStdString(), ::testing::Not(HasSubstr("changed since the import")));
  EXPECT_THAT(dock->importInfo()->toolTip().toStdString(), HasSubstr("wrist within 0.12 m")) << "the rule";
  // The summary, unfolded as the study opens: the lines the CLI prints (import.json's).
  EXPECT_TRUE(dock->importSummaryToggle()->isChecked());
  EXPECT_TRUE(dock->importSummary()->isVisibleTo(dock));
  const auto record = importers::ReadImportRecord(out);
  ASSERT_TRUE(record.has_value());
  QStringList lines;
  for (const std::string& line : record->summary) lines << QString::fromStdString(line);
  EXPECT_EQ(dock->importSummary()->toPlainText(), lines.join('\n'));
  const std::string shown = dock->importSummary()->toPlainText().toStdString();
  EXPECT_THAT(shown, HasSubstr("P0003_c701bd11 gaze: 11 rows, 11 used; nothing dropped"));
  EXPECT_THAT(shown, HasSubstr("object coffee_pot: pickable, box from option"));
  EXPECT_THAT(shown, HasSubstr("object mug_white: skipped, box from none"));
  EXPECT_THAT(shown, HasSubstr("no place regions: the scene has no placeables, place intentions are not estimated"));
  EXPECT_THAT(dock->importSummaryToggle()->text().toStdString(),
              ::testing::StartsWith("Import summary (" + std::to_string(lines.size()) + " line"));
  // Folded with one click.
  dock->importSummaryToggle()->click();
  EXPECT_FALSE(dock->importSummary()->isVisibleTo(dock));

  // A study that was not imported shows none of it.
  const fs::path plain = testing::SaveTestStudy("import-dock-plain");
  ASSERT_TRUE(window.openStudyNow(QString::fromStdString(plain.string())));
  EXPECT_FALSE(dock->importInfo()->isVisibleTo(dock));
  EXPECT_FALSE(dock->importSummaryToggle()->isVisibleTo(dock));
  EXPECT_FALSE(dock->importSummary()->isVisibleTo(dock));

  // Reopened after a label was added: the summary is back, and labels.csv is no longer the derived set.
  std::ofstream(out / "labels.csv", std::ios::app) << "P0003_c701bd11,right,pick,0,0.5,coffee_pot\n";
  ASSERT_TRUE(window.openStudyNow(QString::fromStdString(out.string())));
  EXPECT_TRUE(dock->importSummary()->isVisibleTo(dock));
  EXPECT_THAT(dock->importInfo()->text().toStdString(), HasSubstr("labels.csv has been changed since the import."));

  // Imported again with a place region: the region is a placeable, place intentions are estimated.
  Field<QPlainTextEdit>(dialog, "importPlaceRegionsEdit")->setPlainText("tray=0,0,0,0.3,0.3,0.05");
  Field<QCheckBox>(dialog, "importOverwriteCheck")->setChecked(true);
  dock->hide();  // as with the Study dock tabbed away or closed while the import runs
  ASSERT_TRUE(ImportInto(window, dialog));
  dock->show();
  EXPECT_THAT(dock->findChild<QLabel*>("studySummary")->text().toStdString(),
              ::testing::Not(HasSubstr("place intentions are not estimated")));
  EXPECT_THAT(dock->importSummary()->toPlainText().toStdString(), HasSubstr("object tray: placeable, box from region"));
  EXPECT_TRUE(dock->importSummary()->isVisibleTo(dock)) << "unfolded again for the new import";
  fs::remove_all(out);
  fs::remove_all(plain);
}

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
