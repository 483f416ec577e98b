// The child process of tests/widgets/label_store_test.cpp, killed with
// SIGKILL by the test (a crash, no destructor runs):
//
//   label_crash_child edit STUDY
//     opens STUDY, makes ApplyCrashEdits, waits for the autosave (every
//     50 ms), prints "autosaved <sidecar>" and idles until killed;
//   label_crash_child save-loop STUDY A.csv B.csv
//     prints "saving", then saves the labels of A.csv and B.csv alternately
//     to STUDY/labels.csv through LabelStore::save, until killed.
//
// Exit code 1 and a message on stderr if anything fails before the kill.

#include <cstdio>
#include <exception>
#include <memory>

#include <QCoreApplication>
#include <QFile>
#include <QStringList>

#include "engine/study/study_io.h"
#include "tests/widgets/label_crash_edits.h"
#include "widgets/labeling/label_document.h"
#include "widgets/labeling/label_store.h"

namespace {

using intentscope::widgets::LabelDocument;
using intentscope::widgets::LabelStore;
namespace study = intentscope::study;

int fail(const QString& message) {
  std::fprintf(stderr, "label_crash_child: %s\n", qPrintable(message));
  return 1;
}

std::filesystem::path toPath(const QString& file) { return QFile::encodeName(file).toStdString(); }

int editAndWait(QCoreApplication& app, const QString& dir) {
  study::LoadedStudy loaded = study::LoadStudy(toPath(dir));
  auto shared = std::make_shared<const study::Study>(std::move(loaded.study));
  LabelDocument doc;
  doc.reset(shared, std::move(loaded.labels));
  LabelStore store(&doc);
  store.setAutosaveInterval(50);
  store.setStudy(dir);
  if (store.recoverable()) return fail("the fresh study already has an autosave");
  QObject::connect(&store, &LabelStore::failed, &app, [&](const QString& message) { app.exit(fail(message)); });
  QObject::connect(&store, &LabelStore::autosaved, &app, [](const QString& sidecar) {
    std::printf("autosaved %s\n", qPrintable(sidecar));
    std::fflush(stdout);
  });
  if (auto error = intentscope::testing::ApplyCrashEdits(doc)) return fail(*error);
  return app.exec();
}

int saveLoop(const QString& dir, const QString& a, const QString& b) {
  study::LoadedStudy loaded = study::LoadStudy(toPath(dir));
  auto shared = std::make_shared<const study::Study>(std::move(loaded.study));
  const study::Labels sets[2] = {study::LoadLabels(toPath(a), *shared), study::LoadLabels(toPath(b), *shared)};
  LabelDocument doc;
  LabelStore store(&doc);
  store.setAutosaveInterval(0);
  store.setStudy(dir);
  std::printf("saving\n");
  std::fflush(stdout);
  for (unsigned long i = 0;; ++i) {
    doc.reset(shared, sets[i % 2]);
    if (auto error = store.save()) return fail(*error);
  }
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  const QStringList args = app.arguments();
  try {
    if (args.size() == 3 && args[1] == "edit") return editAndWait(app, args[2]);
    if (args.size() == 5 && args[1] == "save-loop") return saveLoop(args[2], args[3], args[4]);
  } catch (const std::exception& e) {
    return fail(QString::fromLocal8Bit(e.what()));
  }
  return fail("usage: label_crash_child edit STUDY | save-loop STUDY A.csv B.csv");
}
