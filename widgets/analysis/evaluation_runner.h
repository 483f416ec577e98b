#pragma once

#include <atomic>
#include <filesystem>
#include <memory>

#include <QObject>
#include <QString>

#include "engine/eval/evaluation.h"
#include "engine/features/feature_cache.h"
#include "engine/features/study_features.h"
#include "widgets/common/background_job.h"
#include "widgets/intent/feature_table_memory.h"

namespace intentscope::widgets {

/// What Analysis → Evaluate Study… asks for: the engine's options (their
/// defaults are the CLI's) and the features' AOI geometry.
struct EvaluationSettings {
  eval::EvaluationOptions evaluation;
  features::StudyFeaturesOptions features;
  /// The CLI's feature cache (features::DefaultFeatureCacheDir()); empty: none.
  std::filesystem::path featureCacheDir = features::DefaultFeatureCacheDir();
};

/// Runs eval::EvaluateStudy — what `intentscope-cli evaluate` runs — on the
/// open study and its labels as edited, off the GUI thread, keeping every
/// sample of the main run (for the confusion matrix's drill-down). One run at
/// a time; cancel() stops it at the next trial, fold, segment or EM
/// iteration, and nothing of it is delivered.
class EvaluationRunner : public QObject {
  Q_OBJECT

 public:
  explicit EvaluationRunner(QObject* parent = nullptr);
  ~EvaluationRunner() override;

  /// The session's feature tables (ModelTrainer::tableMemory()): a run uses
  /// and keeps them when the settings' features match, so the training
  /// after an evaluation (or the evaluation after a training) reads nothing.
  void setTableMemory(std::shared_ptr<FeatureTableMemory> memory) { m_memory = std::move(memory); }

  void run(std::shared_ptr<const study::Study> study, study::Labels labels, EvaluationSettings settings);
  void cancel();
  /// A stage of the run in the window's language (eval::Describe's words).
  static QString describe(const eval::EvaluationStage& stage);
  bool isBusy() const { return m_job.isBusy(); }
  /// Whether a worker thread is still running (a cancelled one ends at its next check).
  bool hasRunningWorker() const;

 signals:
  /// Permille done (0–1000) and the stage ("computing features: 12 of 36 trials",
  /// "all / users: fold 2 of 5 tested (users-2)", …).
  void progress(int permille, const QString& stage);
  void finished(std::shared_ptr<const intentscope::eval::Report> report);
  void failed(const QString& message);
  void cancelled();

 private:
  std::shared_ptr<FeatureTableMemory> m_memory;
  BackgroundJob m_job{this};  // last: cancels and joins its worker first
};

}  // namespace intentscope::widgets
