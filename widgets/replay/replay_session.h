#pragma once

#include <memory>

#include <QObject>
#include <QString>

#include "engine/intent/intention_model.h"
#include "engine/study/study_io.h"
#include "widgets/replay/hand_selection.h"
#include "widgets/replay/trial_analysis_cache.h"

namespace intentscope::widgets {

class FeatureCurvesModel;
class LabelDocument;
class LikelihoodModel;
class PlaybackClock;
class SegmentModel;
class TrialFeatures;
class TrialScores;

/// What is open: the study, its labels (being edited: LabelDocument), the trial being replayed and the
/// replay's clock, the intention model, the hand being shown, plus the
/// per-concern models the views read (segments, feature curves, log-likelihoods). The
/// current trial's features and scores are computed off the GUI thread
/// (TrialAnalysisCache); until they arrive analysisState() is kComputing.
/// MainWindow connects the views to it; it holds no widget.
class ReplaySession : public QObject {
  Q_OBJECT

 public:
  enum class AnalysisState { kNone, kComputing, kReady, kFailed };

  explicit ReplaySession(QObject* parent = nullptr);
  ~ReplaySession() override;

  /// Replaces the open study (from `dir`); selects no trial.
  void setStudy(const QString& dir, std::shared_ptr<study::LoadedStudy> loaded);
  /// Selects the trial with `id` and starts computing its features (unless
  /// cached); false (and nothing changes) if there is none.
  bool selectTrial(const QString& id);

  QString directory() const { return m_directory; }
  std::shared_ptr<const study::Study> study() const { return m_study; }
  /// The labels as edited (the document's), which the segments and training use.
  const study::Labels& labels() const;
  LabelDocument* labelDocument() const { return m_labelDocument; }
  const study::Trial* trial() const { return m_trial; }

  AnalysisState analysisState() const { return m_state; }
  bool isAnalysisPending() const { return m_state == AnalysisState::kComputing; }
  /// Why the features (kFailed) or the scores (kReady without scores()) are missing.
  QString analysisError() const { return m_analysisError; }
  /// The current trial's features and scores; null while computing (the
  /// features stay while only the scores are recomputed for a new model), on
  /// failure, and (scores) without a model.
  const TrialFeatures* features() const { return m_analysis.features.get(); }
  const TrialScores* scores() const { return m_analysis.scores.get(); }

  void setHandSelection(HandSelection selection);
  HandSelection handSelection() const { return m_handSelection; }
  /// The hand the timelines and the 3D overlay show at the clock's time.
  Hand shownHand() const { return m_shownHand; }

  /// The model the likelihood timeline scores with (null: none); `source`
  /// names it for the researcher (its file).
  void setModel(std::shared_ptr<const intent::IntentionModel> model, const QString& source);
  std::shared_ptr<const intent::IntentionModel> model() const { return m_model; }
  QString modelSource() const { return m_modelSource; }
  /// Why there is no model yet (e.g. "training…"), shown in the empty plot.
  void setModelStatus(const QString& text);

  PlaybackClock* clock() const { return m_clock; }
  SegmentModel* segments() const { return m_segments; }
  /// The current trial's AOI, TPA and GS curves (of the shown hand), or why there are none.
  FeatureCurvesModel* featureCurves() const { return m_featureCurves; }
  LikelihoodModel* likelihoods() const { return m_likelihoods; }
  TrialAnalysisCache* analysisCache() const { return m_cache; }

 signals:
  void studyChanged();
  void trialChanged(const intentscope::study::Trial* trial);
  /// The current trial's features or scores arrived, failed or started computing.
  void analysisChanged();
  void shownHandChanged(intentscope::Hand hand);
  void modelChanged();

 private:
  void adoptAnalysis(const study::Trial* trial, const TrialAnalysis& analysis);
  void requestAnalysis();
  void updateShownHand();
  /// The three feature plots' curves, or only those of the shown hand (TPA, GS).
  void refreshFeatureCurves(bool handPlotsOnly);
  void refreshLikelihoods();

  QString m_directory;
  std::shared_ptr<const study::Study> m_study;
  const study::Trial* m_trial = nullptr;
  AnalysisState m_state = AnalysisState::kNone;
  TrialAnalysis m_analysis;
  QString m_analysisError;
  HandSelection m_handSelection = HandSelection::kActing;
  Hand m_shownHand = Hand::kRight;
  std::shared_ptr<const intent::IntentionModel> m_model;
  QString m_modelSource;
  QString m_modelStatus;
  PlaybackClock* m_clock;
  SegmentModel* m_segments;
  FeatureCurvesModel* m_featureCurves;
  LikelihoodModel* m_likelihoods;
  TrialAnalysisCache* m_cache;
  LabelDocument* m_labelDocument;
};

}  // namespace intentscope::widgets
