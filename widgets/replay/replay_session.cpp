#include "widgets/replay/replay_session.h"

#include "widgets/playback/playback_clock.h"
#include "widgets/timeline/likelihood_model.h"
#include "widgets/timeline/segment_model.h"

namespace intentscope::widgets {

ReplaySession::ReplaySession(QObject* parent)
    : QObject(parent),
      m_clock(new PlaybackClock(this)),
      m_segments(new SegmentModel(this)),
      m_likelihoods(new LikelihoodModel(this)) {}

ReplaySession::~ReplaySession() = default;

void ReplaySession::setStudy(const QString& dir, std::shared_ptr<study::LoadedStudy> loaded) {
  m_trial = nullptr;
  m_motion = {};
  m_motionError.clear();
  m_clock->setTrial(nullptr);
  m_segments->clear();
  m_likelihoods->clear();
  m_directory = dir;
  m_labels = std::move(loaded->labels);
  // The study is shared with the views (which keep it alive); it stays immutable.
  m_study = std::shared_ptr<const study::Study>(loaded, &loaded->study);
  emit studyChanged();
  emit trialChanged(nullptr);
}

bool ReplaySession::selectTrial(const QString& id) {
  if (!m_study) return false;
  const study::Trial* trial = m_study->FindTrial(id.toStdString());
  if (trial == nullptr) return false;
  if (trial == m_trial) return true;
  m_trial = trial;
  m_motionError.clear();
  try {
    m_motion = TrialMotion::compute(m_study->scene, *trial, actingHand());
  } catch (const std::exception& e) {
    m_motion = {};
    m_motionError = tr("TPA features unavailable for %1: %2").arg(id, QString::fromUtf8(e.what()));
  }
  m_aoiError.clear();
  try {
    m_aoi = TrialAoi::compute(m_study->scene, *trial);
  } catch (const std::exception& e) {
    m_aoi = {};
    m_aoiError = tr("AOI features unavailable for %1: %2").arg(id, QString::fromUtf8(e.what()));
  }
  m_segments->setTrial(m_labels, id);
  m_likelihoods->clear();  // scores come with a trained model (engine/intent)
  m_clock->setTrial(trial);
  emit trialChanged(trial);
  return true;
}

Hand ReplaySession::actingHand() const {
  return m_trial != nullptr ? study::PickingHand(m_trial->info.block) : Hand::kRight;
}

}  // namespace intentscope::widgets
