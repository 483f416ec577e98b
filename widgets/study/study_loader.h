#pragma once

#include <functional>
#include <memory>

#include <QObject>
#include <QString>

#include "engine/study/study_io.h"
#include "widgets/common/background_job.h"

namespace intentscope::widgets {

/// Loads a study directory off the GUI thread (study::LoadStudy). One load at
/// a time; cancel() abandons the running one (its result is dropped — the
/// engine's loader cannot be interrupted, and never leaves a partial study).
class StudyLoader : public QObject {
  Q_OBJECT

 public:
  /// Produces a study directory first (e.g. generating the demo study); runs
  /// on the worker thread before loading. Throws on failure.
  using Prepare = std::function<std::filesystem::path()>;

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

 signals:
  void loaded(const QString& dir, std::shared_ptr<intentscope::study::LoadedStudy> study);
  void failed(const QString& what, const QString& message);

 private:
  BackgroundJob m_job{this};
};

}  // namespace intentscope::widgets
