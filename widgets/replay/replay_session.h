#pragma once

#include <memory>

#include <QObject>
#include <QString>

#include "engine/study/study_io.h"
#include "widgets/replay/trial_aoi.h"
#include "widgets/replay/trial_motion.h"

namespace intentscope::widgets {

class LikelihoodModel;
class PlaybackClock;
class SegmentModel;

/// What is open: the study, its labels, the trial being replayed and the
/// replay's clock, plus the per-concern models the views read (segments,
/// log-likelihoods). MainWindow connects the views to it; it holds no widget.
class ReplaySession : public QObject {
  Q_OBJECT

 public:
  explicit ReplaySession(QObject* parent = nullptr);
  ~ReplaySession() override;

  /// Replaces the open study (from `dir`); selects no trial.
  void setStudy(const QString& dir, std::shared_ptr<study::LoadedStudy> loaded);
  /// Selects the trial with `id`; false (and nothing changes) if there is none.
  bool selectTrial(const QString& id);

  QString directory() const { return m_directory; }
  std::shared_ptr<const study::Study> study() const { return m_study; }
  const study::Labels& labels() const { return m_labels; }
  const study::Trial* trial() const { return m_trial; }
  /// The hand whose features the timelines show: the block's picking hand.
  Hand actingHand() const;

  /// The acting hand's TPA features and their geometry over the current trial
  /// (empty without a trial, or if the extractor rejected the trial).
  const TrialMotion& motion() const { return m_motion; }
  /// Why motion() is empty for the current trial, if it failed.
  QString motionError() const { return m_motionError; }
  /// The gaze AOI features over the current trial (empty without a trial, or
  /// if the renderer rejected it; aoiError() says why).
  const TrialAoi& aoi() const { return m_aoi; }
  QString aoiError() const { return m_aoiError; }

  PlaybackClock* clock() const { return m_clock; }
  SegmentModel* segments() const { return m_segments; }
  LikelihoodModel* likelihoods() const { return m_likelihoods; }

 signals:
  void studyChanged();
  void trialChanged(const intentscope::study::Trial* trial);

 private:
  QString m_directory;
  std::shared_ptr<const study::Study> m_study;
  study::Labels m_labels;
  const study::Trial* m_trial = nullptr;
  TrialMotion m_motion;
  QString m_motionError;
  TrialAoi m_aoi;
  QString m_aoiError;
  PlaybackClock* m_clock;
  SegmentModel* m_segments;
  LikelihoodModel* m_likelihoods;
};

}  // namespace intentscope::widgets
