#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <string_view>

#include <QObject>
#include <QString>

#include "engine/study/study_io.h"
#include "widgets/common/background_job.h"

namespace intentscope::widgets {

/// Loads a study directory off the GUI thread (study::LoadStudy). One load at
/// a time; cancel() abandons the running one (its result is dropped — the
/// engine's loader cannot be interrupted, and never leaves a partial study)
/// and sets the cancel flag a Prepare step polls.
class StudyLoader : public QObject {
  Q_OBJECT

 public:
  /// `done` of `total` steps of `stage` (the engine's stage name, e.g.
  /// "reading"; engine/importers/import_result.h); callable from the worker.
  using ProgressReport = std::function<void(std::size_t done, std::size_t total, std::string_view stage)>;
  /// Produces a study directory first (an import, the demo study's
  /// generation); runs on the worker thread before loading, reports its
  /// progress and stops when `cancel` is set. Throws on failure.
  using Prepare = std::function<std::filesystem::path(const ProgressReport& progress, const std::atomic<bool>* cancel)>;

  /// The Prepare step of a study folder that exists: it only names it.
  static Prepare folder(const QString& dir);

  explicit StudyLoader(QObject* parent = nullptr);
  ~StudyLoader() override;

  bool isBusy() const { return m_job.isBusy(); }
  /// Starts loading `dir`; emits loaded or failed on the GUI thread.
  void load(const QString& dir);
  /// Runs `prepare` and loads the directory it returns.
  void loadPrepared(Prepare prepare, const QString& description);
  void cancel() { m_job.cancel(); }

  /// Loads on the calling thread (command-line screenshots, benchmarks).
  /// Throws what study::LoadStudy throws.
  static std::shared_ptr<study::LoadedStudy> loadNow(const QString& dir);
  /// A researcher-readable message for an exception from loading `what`.
  static QString describe(const std::exception& error, const QString& what);
  /// The translated name of an engine stage ("reading" → "Reading the recording").
  static QString stageName(std::string_view stage);

 signals:
  /// Progress of the running job: `total` 0 while its length is unknown (the
  /// load itself); `stage` translated (stageName).
  void progressed(int done, int total, const QString& stage);
  void loaded(const QString& dir, std::shared_ptr<intentscope::study::LoadedStudy> study);
  void failed(const QString& what, const QString& message);

 private:
  BackgroundJob m_job{this};
};

}  // namespace intentscope::widgets
