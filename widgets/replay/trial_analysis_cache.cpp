#include "widgets/replay/trial_analysis_cache.h"

#include "widgets/replay/trial_features.h"
#include "widgets/replay/trial_scores.h"

namespace intentscope::widgets {

TrialAnalysisCache::TrialAnalysisCache(QObject* parent) : QObject(parent) {}

TrialAnalysisCache::~TrialAnalysisCache() = default;

void TrialAnalysisCache::setStudy(std::shared_ptr<const study::Study> study) {
  m_job.cancel();
  m_entries.clear();
  m_study = std::move(study);
}

void TrialAnalysisCache::setModel(std::shared_ptr<const intent::IntentionModel> model) { m_model = std::move(model); }

std::optional<TrialAnalysis> TrialAnalysisCache::request(const study::Trial* trial) {
  if (!m_study || trial == nullptr) return std::nullopt;
  // The AOI geometry the model was trained on (boxes without a model).
  const gaze::AoiShapes shapes = m_model ? m_model->aoi_shapes : gaze::AoiShapes::kBoundingBoxes;
  std::shared_ptr<const TrialFeatures> features;
  for (auto it = m_entries.begin(); it != m_entries.end(); ++it) {
    if (it->trial != trial) continue;
    if (it->analysis.features->aoiShapes() != shapes) break;  // computed for another model's AOIs
    if (!m_model || it->scoredWith == m_model) {
      m_entries.splice(m_entries.begin(), m_entries, it);
      TrialAnalysis analysis = m_entries.front().analysis;
      if (!m_model) analysis = {analysis.features, nullptr, {}};  // scores of a model no longer chosen
      return analysis;
    }
    features = it->analysis.features;  // only the scores are out of date
    break;
  }

  m_job.start([this, trial, features, shapes, study = m_study, model = m_model](const BackgroundJob::Context& job) {
    std::optional<TrialAnalysis> result;
    QString error;
    try {
      TrialAnalysis analysis;
      analysis.features = features;
      if (!analysis.features) {
        if (std::optional<TrialFeatures> computed =
                TrialFeatures::compute(study->scene, study->frame_rate, *trial, job.cancelFlag(), shapes))
          analysis.features = std::make_shared<const TrialFeatures>(std::move(*computed));
      }
      if (analysis.features && model) {
        try {
          analysis.scores = std::make_shared<const TrialScores>(
              TrialScores::compute(*model, study->scene, study->frame_rate, *analysis.features));
        } catch (const std::exception& e) {
          analysis.scoreError = tr("The intention model cannot score this trial: %1").arg(QString::fromUtf8(e.what()));
        }
      }
      if (analysis.features && !job.cancelled()) result = std::move(analysis);
    } catch (const std::exception& e) {
      error =
          tr("Features of %1 unavailable: %2").arg(QString::fromStdString(trial->info.id), QString::fromUtf8(e.what()));
    }
    job.deliver([this, trial, result, model, error] { finish(trial, result, model, error); });
  });
  return std::nullopt;
}

std::shared_ptr<const TrialFeatures> TrialAnalysisCache::cachedFeatures(const study::Trial* trial) const {
  for (const Entry& e : m_entries)
    if (e.trial == trial) return e.analysis.features;
  return nullptr;
}

void TrialAnalysisCache::finish(const study::Trial* trial, std::optional<TrialAnalysis> analysis,
                                std::shared_ptr<const intent::IntentionModel> model, const QString& error) {
  if (analysis) {
    remember({trial, *analysis, std::move(model)});
    emit ready(trial, *analysis);
  } else if (!error.isEmpty()) {
    emit failed(trial, error);
  }
}

void TrialAnalysisCache::remember(Entry entry) {
  m_entries.remove_if([&](const Entry& e) { return e.trial == entry.trial; });
  m_entries.push_front(std::move(entry));
  while (m_entries.size() > kCapacity) m_entries.pop_back();
}

}  // namespace intentscope::widgets
