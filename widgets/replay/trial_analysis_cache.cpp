#include "widgets/replay/trial_analysis_cache.h"

#include <QMetaObject>

#include "widgets/replay/trial_features.h"
#include "widgets/replay/trial_scores.h"

namespace intentscope::widgets {

TrialAnalysisCache::TrialAnalysisCache(QObject* parent) : QObject(parent) {}

TrialAnalysisCache::~TrialAnalysisCache() {
  // A worker posts its result to this object: stop it and let it finish first.
  cancelRunning();
  for (const QPointer<QThread>& worker : m_workers)
    if (worker) worker->wait();
}

void TrialAnalysisCache::setStudy(std::shared_ptr<const study::Study> study) {
  cancelRunning();
  m_entries.clear();
  m_study = std::move(study);
}

void TrialAnalysisCache::setModel(std::shared_ptr<const intent::IntentionModel> model) {
  m_model = std::move(model);
}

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

  cancelRunning();
  const int id = ++m_generation;
  m_running = id;
  m_cancel = std::make_shared<std::atomic<bool>>(false);
  QThread* worker = QThread::create([this, id, trial, features, shapes, study = m_study, model = m_model,
                                     cancel = m_cancel] {
    std::optional<TrialAnalysis> result;
    QString error;
    try {
      TrialAnalysis analysis;
      analysis.features = features;
      if (!analysis.features) {
        if (std::optional<TrialFeatures> computed = TrialFeatures::compute(study->scene, *trial, cancel.get(), shapes))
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
      if (analysis.features && !cancel->load()) result = std::move(analysis);
    } catch (const std::exception& e) {
      error = tr("Features of %1 unavailable: %2")
                  .arg(QString::fromStdString(trial->info.id), QString::fromUtf8(e.what()));
    }
    QMetaObject::invokeMethod(
        this, [this, id, trial, result, model, error] { finish(id, trial, result, model, error); },
        Qt::QueuedConnection);
  });
  connect(worker, &QThread::finished, worker, &QObject::deleteLater);
  m_workers.removeAll(nullptr);
  m_workers.append(worker);
  worker->start(QThread::LowPriority);
  return std::nullopt;
}

std::shared_ptr<const TrialFeatures> TrialAnalysisCache::cachedFeatures(const study::Trial* trial) const {
  for (const Entry& e : m_entries)
    if (e.trial == trial) return e.analysis.features;
  return nullptr;
}

void TrialAnalysisCache::finish(int id, const study::Trial* trial, std::optional<TrialAnalysis> analysis,
                                std::shared_ptr<const intent::IntentionModel> model, const QString& error) {
  if (m_running != id) return;  // cancelled or superseded
  m_running.reset();
  if (analysis) {
    remember({trial, *analysis, std::move(model)});
    emit ready(trial, *analysis);
  } else if (!error.isEmpty()) {
    emit failed(trial, error);
  }
}

void TrialAnalysisCache::cancelRunning() {
  if (m_cancel) m_cancel->store(true);
  m_running.reset();
}

void TrialAnalysisCache::remember(Entry entry) {
  m_entries.remove_if([&](const Entry& e) { return e.trial == entry.trial; });
  m_entries.push_front(std::move(entry));
  while (m_entries.size() > kCapacity) m_entries.pop_back();
}

}  // namespace intentscope::widgets
