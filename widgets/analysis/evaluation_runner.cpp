#include "widgets/analysis/evaluation_runner.h"

#include <QLocale>

#include "engine/hmm/gaussian_hmm.h"

namespace intentscope::widgets {

EvaluationRunner::EvaluationRunner(QObject* parent) : QObject(parent) {}

EvaluationRunner::~EvaluationRunner() = default;

QString EvaluationRunner::describe(const eval::EvaluationStage& stage) {
  using Kind = eval::EvaluationStage::Kind;
  // The feature sets and validations keep their names (as in the report).
  const QString run = QStringLiteral("%1 / %2").arg(QString::fromUtf8(intent::ToString(stage.features).data()),
                                                    stage.users ? QStringLiteral("users") : QStringLiteral("hands"));
  switch (stage.kind) {
    case Kind::kFeatures:
      return tr("computing features: %1 of %2 trials").arg(stage.done).arg(stage.total);
    case Kind::kTraining:
      return tr("%1: training %n fold(s)", nullptr, static_cast<int>(stage.total)).arg(run);
    case Kind::kTesting:
      return tr("%1: testing").arg(run);
    case Kind::kFold:
      return tr("%1: fold %2 of %3 tested (%4)")
          .arg(run, QString::number(stage.done), QString::number(stage.total), QString::fromStdString(stage.fold));
    case Kind::kWindow:
      return tr("window %1 s tested").arg(QLocale().toString(stage.window_s, 'f', 2));
    case Kind::kBaseline:
      return tr("fixation baseline compared");
    case Kind::kHandover:
      return tr("hand-over detection done");
  }
  return {};
}

void EvaluationRunner::run(std::shared_ptr<const study::Study> study, study::Labels labels,
                           EvaluationSettings settings) {
  cancel();
  settings.evaluation.keep_samples = true;
  // Tables are kept only where the cache would keep them: without a cache
  // folder the run computes the labeled hands alone, as the CLI's does.
  const bool useTables = m_memory != nullptr && !settings.featureCacheDir.empty();
  std::shared_ptr<const features::StudyFeatureTables> known =
      useTables ? m_memory->find(study, settings.features.features) : nullptr;
  m_job.start(
      [this, study, labels = std::move(labels), settings, useTables, known](const BackgroundJob::Context& job) mutable {
        settings.evaluation.cancel = job.cancelFlag();
        int lastPermille = -1;
        settings.evaluation.progress = [&](double fraction, const eval::EvaluationStage& stage) {
          const int permille = static_cast<int>(fraction * 1000.0);
          if (permille == lastPermille && stage.kind == eval::EvaluationStage::Kind::kFeatures) return;  // one per step
          lastPermille = permille;
          job.post([this, permille, text = describe(stage)] { emit progress(permille, text); });
        };
        try {
          std::shared_ptr<const features::StudyFeatureTables> tables = known;
          auto report = std::make_shared<const eval::Report>(
              useTables ? eval::EvaluateStudy(*study, std::move(labels), settings.evaluation, settings.features,
                                              settings.featureCacheDir, tables)
                        : eval::EvaluateStudy(*study, std::move(labels), settings.evaluation, settings.features,
                                              settings.featureCacheDir));
          if (useTables && !known)
            job.post([this, study, keptFor = settings.features.features, tables] {
              m_memory->keep(study, keptFor, tables);
            });
          job.deliver([this, report] { emit finished(report); });
        } catch (const eval::Cancelled&) {
          // cancel() already reported it
        } catch (const hmm::FitCancelled&) {
        } catch (const std::exception& e) {
          job.deliver([this, message = QString::fromUtf8(e.what())] { emit failed(message); });
        }
      });
}

bool EvaluationRunner::hasRunningWorker() const { return m_job.hasRunningWorker(); }

void EvaluationRunner::cancel() {
  if (m_job.cancel()) emit cancelled();
}

}  // namespace intentscope::widgets
