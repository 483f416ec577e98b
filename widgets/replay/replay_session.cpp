#include "widgets/replay/replay_session.h"

#include "widgets/labeling/label_document.h"
#include "widgets/playback/playback_clock.h"
#include "widgets/replay/feature_series.h"
#include "widgets/replay/trial_features.h"
#include "widgets/replay/trial_scores.h"
#include "widgets/timeline/feature_curves_model.h"
#include "widgets/timeline/likelihood_model.h"
#include "widgets/timeline/segment_model.h"

namespace intentscope::widgets {

ReplaySession::ReplaySession(QObject* parent)
    : QObject(parent),
      m_clock(new PlaybackClock(this)),
      m_segments(new SegmentModel(this)),
      m_featureCurves(new FeatureCurvesModel(this)),
      m_likelihoods(new LikelihoodModel(this)),
      m_cache(new TrialAnalysisCache(this)),
      m_labelDocument(new LabelDocument(this)) {
  // An edit, undo or redo of the current trial's labels redraws its segments
  // (and may change the acting hand); features and scores stay.
  connect(m_labelDocument, &LabelDocument::changed, this, [this](const QString& trialId) {
    if (m_trial == nullptr || (!trialId.isEmpty() && trialId.toStdString() != m_trial->info.id)) return;
    m_segments->setTrial(m_labelDocument->labels(), QString::fromStdString(m_trial->info.id));
    updateShownHand();
  });
  connect(m_cache, &TrialAnalysisCache::ready, this, &ReplaySession::adoptAnalysis);
  connect(m_cache, &TrialAnalysisCache::failed, this, [this](const study::Trial* trial, const QString& message) {
    if (trial != m_trial) return;
    m_state = AnalysisState::kFailed;
    m_analysisError = message;
    refreshFeatureCurves(false);
    refreshLikelihoods();
    emit analysisChanged();
  });
  // Connected before any view, so the views see the hand of the new time.
  connect(m_clock, &PlaybackClock::timeChanged, this, &ReplaySession::updateShownHand);
  refreshLikelihoods();
}

ReplaySession::~ReplaySession() = default;

const study::Labels& ReplaySession::labels() const { return m_labelDocument->labels(); }

void ReplaySession::setStudy(const QString& dir, std::shared_ptr<study::LoadedStudy> loaded) {
  m_trial = nullptr;
  m_state = AnalysisState::kNone;
  m_analysis = {};
  m_analysisError.clear();
  m_clock->setTrial(nullptr);
  m_segments->clear();
  m_directory = dir;
  // The study is shared with the views and workers (which keep it alive); it stays immutable.
  m_study = std::shared_ptr<const study::Study>(loaded, &loaded->study);
  m_labelDocument->reset(m_study, std::move(loaded->labels));
  m_cache->setStudy(m_study);
  refreshFeatureCurves(false);
  refreshLikelihoods();
  emit studyChanged();
  emit trialChanged(nullptr);
}

bool ReplaySession::selectTrial(const QString& id) {
  if (!m_study) return false;
  const study::Trial* trial = m_study->FindTrial(id.toStdString());
  if (trial == nullptr) return false;
  if (trial == m_trial) return true;
  m_trial = trial;
  m_segments->setTrial(m_labelDocument->labels(), id);
  m_clock->setTrial(trial);
  m_shownHand = widgets::shownHand(m_handSelection, m_trial, *m_segments, m_clock->time());
  requestAnalysis();
  emit trialChanged(trial);
  return true;
}

void ReplaySession::requestAnalysis() {
  m_analysisError.clear();
  if (std::optional<TrialAnalysis> cached = m_cache->request(m_trial)) {
    adoptAnalysis(m_trial, *cached);
    return;
  }
  // Features cached for another model stay on screen while only the scores are computed.
  m_analysis = {m_cache->cachedFeatures(m_trial), nullptr, {}};
  m_state = m_trial != nullptr ? AnalysisState::kComputing : AnalysisState::kNone;
  refreshFeatureCurves(false);
  refreshLikelihoods();
  emit analysisChanged();
}

void ReplaySession::adoptAnalysis(const study::Trial* trial, const TrialAnalysis& analysis) {
  if (trial != m_trial) return;
  m_analysis = analysis;
  m_state = AnalysisState::kReady;
  m_analysisError = analysis.scoreError;
  refreshFeatureCurves(false);
  refreshLikelihoods();
  emit analysisChanged();
}

void ReplaySession::setHandSelection(HandSelection selection) {
  m_handSelection = selection;
  updateShownHand();
}

void ReplaySession::updateShownHand() {
  const Hand hand = widgets::shownHand(m_handSelection, m_trial, *m_segments, m_clock->time());
  if (hand == m_shownHand) return;
  m_shownHand = hand;
  refreshFeatureCurves(true);
  refreshLikelihoods();
  emit shownHandChanged(hand);
}

void ReplaySession::setModel(std::shared_ptr<const intent::IntentionModel> model, const QString& source) {
  m_model = std::move(model);
  m_modelSource = m_model ? source : QString();
  m_cache->setModel(m_model);
  emit modelChanged();
  if (m_trial != nullptr)
    requestAnalysis();
  else
    refreshLikelihoods();
}

void ReplaySession::setModelStatus(const QString& text) {
  m_modelStatus = text;
  refreshLikelihoods();
}

void ReplaySession::refreshFeatureCurves(bool handPlotsOnly) {
  const TrialFeatures* features = m_analysis.features.get();
  if (m_trial != nullptr && features != nullptr) {
    const scene::Scene& scene = m_study->scene;
    if (!handPlotsOnly) m_featureCurves->setCurves(FeatureCurvesModel::kAoi, aoiSeries(*features, *m_trial, scene));
    m_featureCurves->setCurves(FeatureCurvesModel::kTpa, tpaSeries(*features, m_shownHand, *m_trial, scene));
    m_featureCurves->setCurves(FeatureCurvesModel::kGs, gsSeries(*features, m_shownHand, *m_trial));
    return;
  }
  if (handPlotsOnly) return;  // nothing shown: nothing of the hand's to change
  QString why;
  if (isAnalysisPending())
    why = tr("computing features of %1…").arg(QString::fromStdString(m_trial->info.id));
  else if (m_trial != nullptr)
    why = m_analysisError;
  m_featureCurves->clear(why);
}

void ReplaySession::refreshLikelihoods() {
  if (m_analysis.scores && m_trial != nullptr) {
    const TrialScores::HandScores& hand = m_analysis.scores->hand(m_shownHand);
    std::vector<std::vector<double>> curves(static_cast<std::size_t>(hand.scores.cols()));
    for (Eigen::Index c = 0; c < hand.scores.cols(); ++c)
      curves[static_cast<std::size_t>(c)].assign(hand.scores.col(c).begin(), hand.scores.col(c).end());
    m_likelihoods->setThreshold(m_analysis.scores->threshold());
    m_likelihoods->setScores(hand.candidates, m_trial->time, std::move(curves), hand.predicted);
    return;
  }
  QString why;
  if (m_trial == nullptr)
    why = tr("no trial selected");
  else if (m_state == AnalysisState::kComputing && m_analysis.features)
    why = tr("scoring %1…").arg(QString::fromStdString(m_trial->info.id));
  else if (m_state == AnalysisState::kComputing)
    why = tr("computing features of %1…").arg(QString::fromStdString(m_trial->info.id));
  else if (!m_analysisError.isEmpty())
    why = m_analysisError;
  else if (!m_model)
    why =
        m_modelStatus.isEmpty() ? tr("no intention model: Model → Load Model… or Train on This Study") : m_modelStatus;
  m_likelihoods->setThreshold(m_model ? intent::DecisionThreshold(*m_model) : 0.0);
  m_likelihoods->clear(why);
}

}  // namespace intentscope::widgets
