#include "widgets/intent/model_trainer.h"

#include <filesystem>

#include <QMetaObject>

#include "engine/eval/dataset.h"
#include "engine/eval/segment_training.h"

namespace intentscope::widgets {

ModelTrainer::ModelTrainer(QObject* parent) : QObject(parent) {}

ModelTrainer::~ModelTrainer() {
  // The worker posts to this object: stop what can be stopped, then wait.
  if (m_cancel) m_cancel->store(true);
  for (const QPointer<QThread>& worker : m_workers)
    if (worker) worker->wait();
}

void ModelTrainer::train(std::shared_ptr<const study::Study> study, study::Labels labels, const QString& file,
                         const QString& what, const study::LabelsProvenance& labelsProvenance) {
  cancel();
  const int id = ++m_generation;
  m_running = id;
  m_cancel = std::make_shared<std::atomic<bool>>(false);
  const auto post = [this, id](auto&& call) {
    QMetaObject::invokeMethod(this, [this, id, call = std::move(call)] {
      if (id == m_generation) call();
    }, Qt::QueuedConnection);
  };
  const bool withTpa = intent::UsesTpa(m_options.feature_set);
  std::shared_ptr<const features::StudyFeatureTables> known =
      m_tablesStudy.lock() == study && m_tablesWithTpa == withTpa ? m_tables : nullptr;
  QThread* worker = QThread::create([this, post, study, labels = std::move(labels), file, what, labelsProvenance,
                                     options = m_options, cancel = m_cancel, known, withTpa,
                                     cacheDir = m_cacheDir]() mutable {
    try {
      features::StudyFeaturesOptions featureOptions;
      featureOptions.features.with_tpa = withTpa;
      const auto onProgress = [&](std::size_t done, std::size_t total) {
        const int d = static_cast<int>(done), t = static_cast<int>(total);
        post([this, d, t] { emit progress(d, t + 1, tr("computing features: %1 of %2 trials").arg(d).arg(t)); });
      };
      features::CacheOutcome outcome = features::CacheOutcome::kHit;
      std::shared_ptr<const features::StudyFeatureTables> tables = known;
      if (!tables) tables = features::LoadOrComputeStudyFeatures(*study, featureOptions, cacheDir, onProgress,
                                                                 cancel.get(), &outcome);
      if (!tables || cancel->load()) return;
      post([this, tables, outcome, weak = std::weak_ptr<const study::Study>(study), withTpa] {
        m_tables = tables;
        m_tablesStudy = weak;
        m_tablesWithTpa = withTpa;
        m_lastOutcome = outcome;
      });
      std::optional<eval::EvaluationData> data = eval::EvaluationDataFromTables(
          *study, std::move(labels), *tables, featureOptions.features.aoi.shapes);
      const int total = static_cast<int>(data->trials.size());
      post([this, total] { emit progress(total, total + 1, tr("fitting the pick and place models…")); });
      intent::Provenance provenance;
      provenance.hands = "both";
      provenance.labels = labelsProvenance;
      options.fit.cancel = cancel.get();  // Cancel stops the fit at its next iteration
      const intent::IntentionModel model = eval::TrainOnSegments(*data, options, {}, std::move(provenance));
      if (cancel->load()) return;
      const std::filesystem::path path = file.toStdString();
      if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
      intent::SaveIntentionModel(model, path);
      auto shared = std::make_shared<const intent::IntentionModel>(model);
      post([this, file, shared] {
        m_running = -1;
        emit finished(file, shared);
      });
    } catch (const hmm::FitCancelled&) {
      return;  // cancel() has already reset the state
    } catch (const std::exception& e) {
      const QString message = tr("Cannot train a model on %1:\n%2").arg(what, QString::fromUtf8(e.what()));
      post([this, message] {
        m_running = -1;
        emit failed(message);
      });
    }
  });
  connect(worker, &QThread::finished, worker, &QObject::deleteLater);
  m_workers.removeAll(nullptr);
  m_workers.append(worker);
  worker->start(QThread::LowPriority);
}

void ModelTrainer::cancel() {
  if (m_cancel) m_cancel->store(true);
  ++m_generation;
  m_running = -1;
}

}  // namespace intentscope::widgets
