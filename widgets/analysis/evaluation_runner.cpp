#include "widgets/analysis/evaluation_runner.h"

#include <QMetaObject>

#include "engine/hmm/gaussian_hmm.h"

namespace intentscope::widgets {

EvaluationRunner::EvaluationRunner(QObject* parent) : QObject(parent) {}

EvaluationRunner::~EvaluationRunner() {
  if (m_cancel) m_cancel->store(true);
  for (const QPointer<QThread>& worker : m_workers)
    if (worker) worker->wait();
}

void EvaluationRunner::run(std::shared_ptr<const study::Study> study, study::Labels labels,
                           EvaluationSettings settings) {
  cancel();
  const int id = ++m_generation;
  m_busy = true;
  m_cancel = std::make_shared<std::atomic<bool>>(false);
  // Results of a superseded or cancelled run are dropped here, on the GUI thread.
  const auto post = [this, id](auto&& call) {
    QMetaObject::invokeMethod(this, [this, id, call = std::move(call)] {
      if (id == m_generation) call();
    }, Qt::QueuedConnection);
  };
  settings.evaluation.keep_samples = true;
  settings.evaluation.cancel = m_cancel.get();
  QThread* worker = QThread::create([this, post, study, labels = std::move(labels), settings,
                                     cancel = m_cancel]() mutable {
    int lastPermille = -1;
    settings.evaluation.progress = [&](double fraction, const std::string& stage) {
      const int permille = static_cast<int>(fraction * 1000.0);
      if (permille == lastPermille && stage.rfind("features", 0) == 0) return;  // one message per step
      lastPermille = permille;
      post([this, permille, text = QString::fromStdString(stage)] { emit progress(permille, text); });
    };
    try {
      auto report = std::make_shared<const eval::Report>(
          eval::EvaluateStudy(*study, std::move(labels), settings.evaluation, settings.features,
                              settings.featureCacheDir));
      post([this, report] {
        m_busy = false;
        emit finished(report);
      });
    } catch (const eval::Cancelled&) {
      // cancel() already reported it
    } catch (const hmm::FitCancelled&) {
    } catch (const std::exception& e) {
      post([this, message = QString::fromUtf8(e.what())] {
        m_busy = false;
        emit failed(message);
      });
    }
  });
  connect(worker, &QThread::finished, worker, &QObject::deleteLater);
  m_workers.removeAll(nullptr);
  m_workers.append(worker);
  worker->start(QThread::LowPriority);
}

bool EvaluationRunner::hasRunningWorker() const {
  for (const QPointer<QThread>& worker : m_workers)
    if (worker && worker->isRunning()) return true;
  return false;
}

void EvaluationRunner::cancel() {
  if (!m_cancel) return;
  m_cancel->store(true);
  ++m_generation;
  if (m_busy) {
    m_busy = false;
    emit cancelled();
  }
}

}  // namespace intentscope::widgets
