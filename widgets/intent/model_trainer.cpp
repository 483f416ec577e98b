#include "widgets/intent/model_trainer.h"

#include <filesystem>

#include "engine/eval/dataset.h"
#include "engine/eval/segment_training.h"

namespace intentscope::widgets {

ModelTrainer::ModelTrainer(QObject* parent) : QObject(parent) {}

ModelTrainer::~ModelTrainer() = default;

void ModelTrainer::train(std::shared_ptr<const study::Study> study, study::Labels labels, const QString& file,
                         const QString& what, const study::LabelsProvenance& labelsProvenance) {
  features::StudyFeaturesOptions featureOptions;
  featureOptions.features.with_tpa = intent::UsesTpa(m_options.feature_set);
  std::shared_ptr<const features::StudyFeatureTables> known = m_memory->find(study, featureOptions.features);
  m_job.start([this, study, labels = std::move(labels), file, what, labelsProvenance, options = m_options, known,
               featureOptions, cacheDir = m_cacheDir](const BackgroundJob::Context& job) mutable {
    try {
      const auto onProgress = [&](std::size_t done, std::size_t total) {
        const int d = static_cast<int>(done), t = static_cast<int>(total);
        job.post([this, d, t] { emit progress(d, t + 1, tr("computing features: %1 of %2 trials").arg(d).arg(t)); });
      };
      features::CacheOutcome outcome = features::CacheOutcome::kHit;
      std::shared_ptr<const features::StudyFeatureTables> tables = known;
      if (!tables)
        tables = features::LoadOrComputeStudyFeatures(*study, featureOptions, cacheDir, onProgress, job.cancelFlag(),
                                                      &outcome);
      if (!tables || job.cancelled()) return;
      job.post([this, tables, outcome, study, keptFor = featureOptions.features] {
        m_memory->keep(study, keptFor, tables);
        m_lastOutcome = outcome;
      });
      std::optional<eval::EvaluationData> data =
          eval::EvaluationDataFromTables(*study, std::move(labels), *tables, featureOptions.features.aoi.shapes);
      const int total = static_cast<int>(data->trials.size());
      job.post([this, total] { emit progress(total, total + 1, tr("fitting the pick and place models…")); });
      intent::Provenance provenance;
      provenance.hands = "both";
      provenance.labels = labelsProvenance;
      options.fit.cancel = job.cancelFlag();  // Cancel stops the fit at its next iteration
      const intent::IntentionModel model = eval::TrainOnSegments(*data, options, {}, std::move(provenance));
      if (job.cancelled()) return;
      const std::filesystem::path path = file.toStdString();
      if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
      intent::SaveIntentionModel(model, path);
      auto shared = std::make_shared<const intent::IntentionModel>(model);
      job.deliver([this, file, shared] { emit finished(file, shared); });
    } catch (const hmm::FitCancelled&) {
      return;  // cancel() has already reset the state
    } catch (const std::exception& e) {
      const QString message = tr("Cannot train a model on %1:\n%2").arg(what, QString::fromUtf8(e.what()));
      job.deliver([this, message] { emit failed(message); });
    }
  });
}

}  // namespace intentscope::widgets
