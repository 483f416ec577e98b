#pragma once

#include <list>
#include <memory>
#include <optional>

#include <QObject>
#include <QString>

#include "engine/intent/intention_model.h"
#include "engine/study/study.h"
#include "widgets/common/background_job.h"

namespace intentscope::widgets {

class TrialFeatures;
class TrialScores;

/// What the timelines and the 3D overlay show of one trial: its features and,
/// with a model, that model's scores.
struct TrialAnalysis {
  std::shared_ptr<const TrialFeatures> features;
  std::shared_ptr<const TrialScores> scores;  ///< null without a model, or when scoring failed
  QString scoreError;                         ///< why `scores` is null although there is a model
};

/// Computes trials' analyses off the GUI thread and keeps the most recently
/// used ones, so that returning to a trial is instant. One request runs at a
/// time: a new request cancels the one in flight (selecting trial after
/// trial only computes the last). Features depend on the model only through
/// its AOI geometry (IntentionModel::aoi_shapes), so a new model with the
/// same geometry rescores cached features instead of recomputing them.
class TrialAnalysisCache : public QObject {
  Q_OBJECT

 public:
  static constexpr std::size_t kCapacity = 8;  ///< trials kept (≈ 2 MB each for a 4 s trial)

  explicit TrialAnalysisCache(QObject* parent = nullptr);
  /// Cancels the running computation and waits for it.
  ~TrialAnalysisCache() override;

  /// Forgets every trial (the workers keep `study` alive while they run).
  void setStudy(std::shared_ptr<const study::Study> study);
  /// The model that scores are computed with (null: none).
  void setModel(std::shared_ptr<const intent::IntentionModel> model);

  /// The analysis of `trial` (a trial of the study set above) if it is cached
  /// and scored with the current model. Otherwise starts computing it and
  /// returns nothing; ready() or failed() follows on the GUI thread.
  std::optional<TrialAnalysis> request(const study::Trial* trial);
  /// The cached features of `trial` whatever model scored them (null if none).
  std::shared_ptr<const TrialFeatures> cachedFeatures(const study::Trial* trial) const;
  bool isBusy() const { return m_job.isBusy(); }

 signals:
  void ready(const intentscope::study::Trial* trial, const intentscope::widgets::TrialAnalysis& analysis);
  void failed(const intentscope::study::Trial* trial, const QString& message);

 private:
  struct Entry {
    const study::Trial* trial = nullptr;
    TrialAnalysis analysis;
    std::shared_ptr<const intent::IntentionModel> scoredWith;
  };

  void finish(const study::Trial* trial, std::optional<TrialAnalysis> analysis,
              std::shared_ptr<const intent::IntentionModel> model, const QString& error);
  void remember(Entry entry);

  std::shared_ptr<const study::Study> m_study;
  std::shared_ptr<const intent::IntentionModel> m_model;
  std::list<Entry> m_entries;  ///< most recently used first
  BackgroundJob m_job{this};
};

}  // namespace intentscope::widgets
