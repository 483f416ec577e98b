// LabelStore (issue 19, docs/LABELING.md "Saving, autosave and recovery"):
// saving, the read-only study, autosave, recovery after a real crash (a child
// process killed with SIGKILL) and atomic saves under SIGKILL, on copies of
// the closed-form test study (test_study.h).

#include <csignal>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

#include <QAbstractButton>
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QMessageBox>
#include <QProcess>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>
#include <QThread>
#include <QTimer>
#include <QUndoStack>
#include <gtest/gtest.h>

#include "engine/study/study_io.h"
#include "tests/widgets/label_crash_edits.h"
#include "tests/widgets/test_study.h"
#include "widgets/labeling/label_document.h"
#include "widgets/labeling/label_store.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/replay/replay_session.h"

namespace intentscope::widgets {
namespace {

namespace fs = std::filesystem;

QString qs(const fs::path& p) { return QString::fromStdString(p.string()); }

std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Every field at full precision, one segment a line: EXPECT_EQ on two of
/// these compares labels exactly and shows the differing segment.
std::string dump(const study::Labels& labels) {
  std::ostringstream out;
  out.precision(17);
  for (const study::Segment& s : labels)
    out << s.trial << ' ' << ToString(s.hand) << ' ' << study::ToString(s.phase) << ' ' << s.start << ' ' << s.end
        << ' ' << s.target << '\n';
  return out.str();
}

/// Every file of the study except labels.csv and our hidden sidecars, with its bytes.
std::map<std::string, std::string> recordings(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name != study::kLabelsFileName && name.front() != '.')
      files[fs::relative(entry.path(), dir).string()] = readFile(entry.path());
  }
  return files;
}

/// A study on disk, a document holding its labels and a store on it.
class LabelStoreTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { QStandardPaths::setTestModeEnabled(true); }  // AppData under ~/.qttest

  void open(const std::string& name) {
    m_dir = testing::SaveTestStudy(name);
    reopen();
  }
  /// A new document and store on m_dir, as the next launch of the program.
  void reopen() {
    m_store.reset();
    m_doc = std::make_unique<LabelDocument>();
    study::LoadedStudy loaded = study::LoadStudy(m_dir);
    m_saved = loaded.labels;
    m_doc->reset(std::make_shared<const study::Study>(std::move(loaded.study)), std::move(loaded.labels));
    m_store = std::make_unique<LabelStore>(m_doc.get());
    m_store->setStudy(qs(m_dir));
  }
  void TearDown() override {
    m_store.reset();
    if (!m_dir.empty()) {
      ::chmod(m_dir.c_str(), 0755);
      fs::remove_all(m_dir);
      fs::remove_all(extra());
    }
  }
  /// A folder outside the study for the test's own files (removed with the study).
  fs::path extra() const { return m_dir.string() + "-extra"; }
  /// Moves the first segment's end of `trial` to `end` (and the next one's start).
  void moveBoundary(const char* trial, double end) {
    std::vector<study::Segment> segments = m_doc->trialSegments(trial);
    ASSERT_GE(segments.size(), 2u);
    segments[0].end = segments[1].start = end;
    ASSERT_EQ(m_doc->edit(trial, segments, "Move boundary"), std::nullopt);
  }
  fs::path sidecar() const { return m_dir / ".labels.csv.autosave"; }

  fs::path m_dir;
  study::Labels m_saved;  // as loaded from labels.csv
  std::unique_ptr<LabelDocument> m_doc;
  std::unique_ptr<LabelStore> m_store;
};

TEST_F(LabelStoreTest, SaveWritesTheLabelsOnlyAndRemovesTheSidecar) {
  open("label-store-save");
  const auto before = recordings(m_dir);
  moveBoundary(testing::kFirstTestTrial, 0.8);
  ASSERT_EQ(m_store->autosaveNow(), std::nullopt);
  ASSERT_TRUE(fs::exists(sidecar()));
  ASSERT_TRUE(m_doc->isModified());

  QSignalSpy saved(m_store.get(), &LabelStore::saved);
  ASSERT_EQ(m_store->save(), std::nullopt);
  EXPECT_FALSE(m_doc->isModified());
  EXPECT_FALSE(fs::exists(sidecar()));
  ASSERT_EQ(saved.count(), 1);
  EXPECT_EQ(saved.at(0).at(0).toString(), qs(m_dir / "labels.csv"));
  EXPECT_EQ(dump(study::LoadLabels(m_dir / "labels.csv", *m_doc->study())), dump(m_doc->labels()));
  EXPECT_EQ(recordings(m_dir), before) << "a recording was written";
  EXPECT_TRUE(m_store->isWritable());
}

TEST_F(LabelStoreTest, AVersionFileGetsItsFolderAndItsOwnSidecar) {
  open("label-store-version");
  m_store->setStudy(qs(m_dir), "labels/v1.csv");
  EXPECT_EQ(m_store->labelsFile(), qs(m_dir / "labels" / "v1.csv"));
  moveBoundary(testing::kFirstTestTrial, 0.8);
  ASSERT_EQ(m_store->save(), std::nullopt);
  EXPECT_EQ(readFile(m_dir / "labels" / "v1.csv").empty(), false);
  moveBoundary(testing::kFirstTestTrial, 0.7);
  ASSERT_EQ(m_store->autosaveNow(), std::nullopt);
  EXPECT_TRUE(fs::exists(m_dir / "labels" / ".v1.csv.autosave"));
  EXPECT_FALSE(fs::exists(sidecar())) << "labels.csv has no unsaved changes";
}

TEST_F(LabelStoreTest, AReadOnlyStudySavesToAChosenPath) {
  open("label-store-readonly");
  moveBoundary(testing::kFirstTestTrial, 0.8);
  ASSERT_EQ(::chmod(m_dir.c_str(), 0555), 0);
  if (::geteuid() == 0) {
    std::printf(
        "[ NOTE     ] running as root, which chmod 0555 does not stop from writing: "
        "isWritable() and the refused save are not checked here\n");
  } else {
    EXPECT_FALSE(m_store->isWritable());
    QSignalSpy failed(m_store.get(), &LabelStore::failed);
    const std::optional<QString> error = m_store->save();
    ASSERT_TRUE(error.has_value());
    EXPECT_TRUE(error->contains(qs(m_dir / "labels.csv"))) << error->toStdString();
    EXPECT_EQ(failed.count(), 1);
    EXPECT_TRUE(m_doc->isModified());
    // The autosave goes to the application's data folder instead.
    const QString autosave = m_store->autosavePath();
    EXPECT_TRUE(autosave.startsWith(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)))
        << autosave.toStdString();
    ASSERT_EQ(m_store->autosaveNow(), std::nullopt);
    EXPECT_TRUE(QFile::exists(autosave));
  }

  const fs::path elsewhere = extra();
  fs::create_directories(elsewhere);
  const fs::path chosen = elsewhere / "my-labels.csv";
  const QString autosave = m_store->autosavePath();
  ASSERT_EQ(m_store->saveTo(qs(chosen)), std::nullopt);
  EXPECT_EQ(m_store->labelsFile(), qs(chosen));
  EXPECT_FALSE(m_doc->isModified());
  EXPECT_FALSE(QFile::exists(autosave)) << "the sidecar of the old file is removed";
  EXPECT_EQ(dump(study::LoadLabels(chosen, *m_doc->study())), dump(m_doc->labels()));
  // From now on the store edits the chosen file.
  moveBoundary(testing::kFirstTestTrial, 0.7);
  ASSERT_EQ(m_store->save(), std::nullopt);
  EXPECT_EQ(dump(study::LoadLabels(chosen, *m_doc->study())), dump(m_doc->labels()));
  EXPECT_EQ(m_store->autosavePath(), qs(elsewhere / ".my-labels.csv.autosave"));
}

TEST_F(LabelStoreTest, AutosavesOnlyAfterAnEdit) {
  open("label-store-autosave");
  QSignalSpy autosaved(m_store.get(), &LabelStore::autosaved);
  m_store->setAutosaveInterval(20);
  QTest::qWait(200);
  EXPECT_EQ(autosaved.count(), 0);
  EXPECT_FALSE(fs::exists(sidecar())) << "no edit, no sidecar";

  moveBoundary(testing::kFirstTestTrial, 0.8);
  ASSERT_TRUE(QTest::qWaitFor([&] { return autosaved.count() > 0; }, 5000));
  EXPECT_EQ(autosaved.at(0).at(0).toString(), qs(sidecar()));
  EXPECT_EQ(dump(study::LoadLabels(sidecar(), *m_doc->study())), dump(m_doc->labels()));
  QTest::qWait(200);
  EXPECT_EQ(autosaved.count(), 1) << "nothing changed since the autosave";

  // Undo back to the saved labels: a crash would lose nothing, the sidecar goes.
  m_doc->undoStack()->undo();
  ASSERT_FALSE(m_doc->isModified());
  EXPECT_TRUE(QTest::qWaitFor([&] { return !fs::exists(sidecar()); }, 5000));
}

#ifndef INTENTSCOPE_LABEL_CRASH_CHILD
#error "INTENTSCOPE_LABEL_CRASH_CHILD: the child program (tests/widgets/CMakeLists.txt)"
#endif

/// Starts the child with `args` and waits for its first line.
QString startChild(QProcess& child, const QStringList& args) {
  child.start(QStringLiteral(INTENTSCOPE_LABEL_CRASH_CHILD), args);
  if (!child.waitForStarted(10000)) return "not started: " + child.errorString();
  while (!child.canReadLine())
    if (!child.waitForReadyRead(30000)) return "no line: " + QString::fromLocal8Bit(child.readAllStandardError());
  return QString::fromLocal8Bit(child.readLine()).trimmed();
}

void killChild(QProcess& child) {
  ASSERT_EQ(child.state(), QProcess::Running) << child.readAllStandardError().toStdString();
  ASSERT_EQ(::kill(static_cast<pid_t>(child.processId()), SIGKILL), 0);
  ASSERT_TRUE(child.waitForFinished(10000));
  EXPECT_EQ(child.exitStatus(), QProcess::CrashExit);
}

TEST_F(LabelStoreTest, RecoversTheEditsOfAKilledSession) {
  open("label-store-crash");
  QProcess child;
  const QString line = startChild(child, {"edit", qs(m_dir)});
  ASSERT_EQ(line, "autosaved " + qs(sidecar()));
  killChild(child);

  // What the child's document held: the same edits on the saved labels.
  LabelDocument expected;
  expected.reset(m_doc->study(), m_saved);
  ASSERT_EQ(testing::ApplyCrashEdits(expected), std::nullopt);
  ASSERT_NE(dump(expected.labels()), dump(m_saved));

  reopen();  // the next launch
  std::optional<LabelStore::Recovery> recovery = m_store->recoverable();
  ASSERT_TRUE(recovery.has_value());
  EXPECT_EQ(recovery->error, QString());
  EXPECT_EQ(recovery->sidecar, qs(sidecar()));
  EXPECT_EQ(dump(recovery->labels), dump(expected.labels()));
  EXPECT_EQ(dump(m_doc->labels()), dump(m_saved)) << "recoverable() applies nothing";

  ASSERT_EQ(m_store->restore(), std::nullopt);
  EXPECT_EQ(dump(m_doc->labels()), dump(expected.labels()));
  EXPECT_TRUE(m_doc->isModified());
  m_doc->undoStack()->undo();
  EXPECT_EQ(dump(m_doc->labels()), dump(m_saved)) << "the restore is undoable";
  m_doc->undoStack()->redo();

  ASSERT_EQ(m_store->save(), std::nullopt);
  EXPECT_FALSE(fs::exists(sidecar()));
  EXPECT_FALSE(m_doc->isModified());
  EXPECT_EQ(dump(study::LoadLabels(m_dir / "labels.csv", *m_doc->study())), dump(expected.labels()));
  reopen();
  EXPECT_FALSE(m_store->recoverable().has_value());
}

// The same crash, seen from the window: the next launch on the study asks
// "Restore autosaved labels?" (the real dialog, answered with Restore) and
// shows the killed session's edits, unsaved, the sidecar kept until saved.
TEST_F(LabelStoreTest, TheWindowOffersTheKilledSessionsEditsAndRestoresThem) {
  open("label-store-crash-window");
  QProcess child;
  ASSERT_EQ(startChild(child, {"edit", qs(m_dir)}), "autosaved " + qs(sidecar()));
  killChild(child);
  LabelDocument expected;
  expected.reset(m_doc->study(), m_saved);
  ASSERT_EQ(testing::ApplyCrashEdits(expected), std::nullopt);

  MainWindow::Options options;
  options.restoreSession = false;
  options.errorDialogs = true;  // the researcher is asked
  options.trainDemoModel = false;
  options.modelDirectory = qs(m_dir / "models");
  MainWindow window(options);
  window.resize(1400, 900);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  QString asked;
  QTimer::singleShot(100, [&] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    ASSERT_NE(box, nullptr);
    asked = box->objectName() + ": " + box->text();
    for (QAbstractButton* button : box->buttons())
      if (button->text() == "Restore") button->click();
  });
  ASSERT_TRUE(window.openStudyNow(qs(m_dir)));
  EXPECT_TRUE(asked.startsWith("recoverLabelsDialog: Labels of this study were autosaved")) << asked.toStdString();
  EXPECT_EQ(dump(window.session()->labelDocument()->labels()), dump(expected.labels()));
  EXPECT_TRUE(window.isWindowModified()) << "restored, not yet saved";
  EXPECT_TRUE(fs::exists(sidecar())) << "kept until the labels are saved or discarded";
  EXPECT_EQ(readFile(m_dir / "labels.csv"), study::LabelsToCsv(m_saved)) << "nothing saved by restoring";
}

TEST_F(LabelStoreTest, ASaveKilledAtRandomMomentsLeavesTheOldOrTheNewFile) {
  open("label-store-atomic");
  // Set A: the saved labels (a few hundred bytes). Set B: 1 ms picks every
  // 2 ms over 1.8 s of each trial, ~150 kB, so a torn write of one over the
  // other could not pass for either.
  const study::Study& s = *m_doc->study();
  study::Labels big;
  for (const study::Segment& seg : m_saved) {
    if (seg.phase != study::Phase::kPick || (!big.empty() && big.back().trial == seg.trial)) continue;
    for (int k = 0; k < 900; ++k) {
      study::Segment tiny = seg;
      tiny.start = (2 * k) / 1000.0;  // the doubles nearest the printed ms, as LoadLabels reads them
      tiny.end = (2 * k + 1) / 1000.0;
      big.push_back(tiny);
    }
  }
  const fs::path refs = extra();
  fs::create_directories(refs);
  study::SaveLabels(m_saved, refs / "a.csv");
  study::SaveLabels(big, refs / "b.csv");
  const std::string a = readFile(refs / "a.csv"), b = readFile(refs / "b.csv");
  ASSERT_EQ(dump(study::LoadLabels(refs / "b.csv", s)), dump(big));
  ASSERT_EQ(readFile(m_dir / "labels.csv"), a);
  ASSERT_GT(b.size(), 100000u);

  std::mt19937_64 rng(19);
  std::uniform_int_distribution<int> delayMs(1, 120);
  int old = 0, fresh = 0, leftovers = 0;
  for (int round = 0; round < 20; ++round) {
    QProcess child;
    ASSERT_EQ(startChild(child, {"save-loop", qs(m_dir), qs(refs / "a.csv"), qs(refs / "b.csv")}), "saving");
    QThread::msleep(static_cast<unsigned long>(delayMs(rng)));
    killChild(child);
    const std::string now = readFile(m_dir / "labels.csv");
    ASSERT_TRUE(now == a || now == b) << "round " << round << ": a torn labels.csv of " << now.size() << " bytes";
    ++(now == a ? old : fresh);
    // A kill between mkstemp and rename leaves WriteFileAtomically's
    // temporary behind; counted and removed, never read as labels.
    for (const QString& tmp : QDir(qs(m_dir)).entryList({"labels.csv.tmp-*"}, QDir::Files | QDir::Hidden)) {
      ++leftovers;
      QFile::remove(QDir(qs(m_dir)).filePath(tmp));
    }
  }
  std::printf(
      "[ NOTE     ] 20 kills: labels.csv was set A %d times, set B %d times; "
      "%d temporary files left behind (labels.csv.tmp-*)\n",
      old, fresh, leftovers);
  EXPECT_GT(fresh, 0) << "no kill landed after a save of set B: the loop did not run";
}

TEST_F(LabelStoreTest, ACorruptSidecarIsReportedNeverApplied) {
  open("label-store-corrupt");
  {
    std::ofstream out(sidecar(), std::ios::binary);
    out << "\x7f"
           "ELF garbage\n\xff\xfe,,,\n";
  }
  reopen();
  std::optional<LabelStore::Recovery> recovery = m_store->recoverable();
  ASSERT_TRUE(recovery.has_value());
  EXPECT_TRUE(recovery->error.contains(qs(sidecar()))) << recovery->error.toStdString();
  EXPECT_TRUE(recovery->labels.empty());
  EXPECT_TRUE(m_store->restore().has_value());
  EXPECT_EQ(dump(m_doc->labels()), dump(m_saved));
  EXPECT_FALSE(m_doc->isModified());
  EXPECT_TRUE(fs::exists(sidecar())) << "kept for the user to decide";

  // Until the user decides, an autosave does not overwrite it.
  moveBoundary(testing::kFirstTestTrial, 0.8);
  ASSERT_EQ(m_store->autosaveNow(), std::nullopt);
  EXPECT_EQ(readFile(sidecar()).substr(0, 4),
            "\x7f"
            "ELF");
  m_store->discardRecovery();
  EXPECT_FALSE(fs::exists(sidecar()));
  ASSERT_EQ(m_store->autosaveNow(), std::nullopt);
  EXPECT_TRUE(fs::exists(sidecar())) << "autosave resumes once the recovery is resolved";
}

TEST_F(LabelStoreTest, ASidecarOfAnotherStudyIsInvalid) {
  open("label-store-invalid");
  {
    std::ofstream out(sidecar());
    out << "trial,hand,phase,start,end,target\nP09-right-00,right,pick,0,1,a0\n";
  }
  reopen();
  std::optional<LabelStore::Recovery> recovery = m_store->recoverable();
  ASSERT_TRUE(recovery.has_value());
  EXPECT_TRUE(recovery->error.contains(qs(sidecar()) + ":2:1")) << recovery->error.toStdString();
  EXPECT_TRUE(recovery->error.contains("P09-right-00")) << recovery->error.toStdString();
  EXPECT_EQ(dump(m_doc->labels()), dump(m_saved));
}

TEST_F(LabelStoreTest, ASidecarEqualToTheSavedLabelsIsNothingToRecover) {
  open("label-store-equal");
  fs::copy_file(m_dir / "labels.csv", sidecar());
  reopen();
  EXPECT_FALSE(m_store->recoverable().has_value());
  EXPECT_FALSE(fs::exists(sidecar()));
}

}  // namespace
}  // namespace intentscope::widgets
