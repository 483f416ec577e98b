#pragma once

#include <filesystem>
#include <memory>

#include <QObject>
#include <QString>

#include "engine/intent/intention_model.h"
#include "engine/features/feature_cache.h"
#include "engine/intent/training.h"
#include "engine/study/label_versions.h"
#include "engine/study/study.h"
#include "widgets/common/background_job.h"
#include "widgets/intent/feature_table_memory.h"

namespace intentscope::widgets {

/// Trains an intention model on a study off the GUI thread, exactly as
/// `intentscope-cli train STUDY --out FILE` does with its defaults:
/// eval::CachedEvaluationData (the features from the feature cache, or
/// computed in parallel and cached; kept in memory for the next training of
/// the same study) then eval::TrainOnSegments on every labeled segment, then
/// intent::SaveIntentionModel (atomic) into the given file.
///
/// One training at a time; train() while one runs supersedes it. cancel()
/// stops the feature pass at the next trial; the engine's model fit cannot be
/// interrupted, so a cancel during the fit drops its result (nothing is
/// saved) and the worker finishes in the background. The destructor waits
/// for the worker.
class ModelTrainer : public QObject {
  Q_OBJECT

 public:
  explicit ModelTrainer(QObject* parent = nullptr);
  ~ModelTrainer() override;

  /// The training options (tests use fewer EM iterations); default: the CLI's.
  void setOptions(const intent::TrainingOptions& options) { m_options = options; }
  /// Where the feature cache lives (features::LoadOrComputeStudyFeatures);
  /// default the CLI's, features::DefaultFeatureCacheDir(); empty: none.
  void setFeatureCacheDir(const std::filesystem::path& dir) { m_cacheDir = dir; }
  /// How the last training got its features (in memory counts as kHit).
  features::CacheOutcome lastCacheOutcome() const { return m_lastOutcome; }
  /// The tables this trainer keeps for its next training; share it with the
  /// session's evaluation (EvaluationRunner::setTableMemory) so that either
  /// reuses what the other read.
  const std::shared_ptr<FeatureTableMemory>& tableMemory() const { return m_memory; }

  /// Starts training on `study` with `labels`, saving to `file` (its folder
  /// is created). `what` names the study in messages. `labelsProvenance`
  /// says which labels these are (study::LabelsProvenanceOf) and goes into
  /// the model's provenance; the default, all empty, records them as unknown.
  void train(std::shared_ptr<const study::Study> study, study::Labels labels, const QString& file, const QString& what,
             const study::LabelsProvenance& labelsProvenance = {});
  void cancel() { m_job.cancel(); }
  bool isBusy() const { return m_job.isBusy(); }

 signals:
  /// `done` of `total` steps; `stage` says which ("features 12/36", "fitting…").
  void progress(int done, int total, const QString& stage);
  void finished(const QString& file, std::shared_ptr<const intentscope::intent::IntentionModel> model);
  void failed(const QString& message);

 private:
  intent::TrainingOptions m_options;
  std::filesystem::path m_cacheDir = features::DefaultFeatureCacheDir();
  /// The study's feature tables, kept so that a retrain after a relabel
  /// costs only the fits (the study is immutable while open).
  std::shared_ptr<FeatureTableMemory> m_memory = std::make_shared<FeatureTableMemory>();
  features::CacheOutcome m_lastOutcome = features::CacheOutcome::kDisabled;
  BackgroundJob m_job{this};
};

}  // namespace intentscope::widgets
