#include "widgets/analysis/evaluation_runner.h"

#include "engine/hmm/gaussian_hmm.h"

namespace intentscope::widgets {

EvaluationRunner::EvaluationRunner(QObject* parent) : QObject(parent) {}

EvaluationRunner::~EvaluationRunner() = default;

void EvaluationRunner::run(std::shared_ptr<const study::Study> study, study::Labels labels,
                           EvaluationSettings settings) {
  cancel();
  settings.evaluation.keep_samples = true;
  m_job.start([this, study, labels = std::move(labels), settings](const BackgroundJob::Context& job) mutable {
    settings.evaluation.cancel = job.cancelFlag();
    int lastPermille = -1;
    settings.evaluation.progress = [&](double fraction, const std::string& stage) {
      const int permille = static_cast<int>(fraction * 1000.0);
      if (permille == lastPermille && stage.rfind("features", 0) == 0) return;  // one message per step
      lastPermille = permille;
      job.post([this, permille, text = QString::fromStdString(stage)] { emit progress(permille, text); });
    };
    try {
      auto report = std::make_shared<const eval::Report>(eval::EvaluateStudy(
          *study, std::move(labels), settings.evaluation, settings.features, settings.featureCacheDir));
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
