#include "widgets/common/background_job.h"

namespace intentscope::widgets {

BackgroundJob::~BackgroundJob() {
  cancel();
  // A finished worker's deleteLater may never be processed (the event loop
  // can be gone by now): delete the thread objects here, after their run.
  for (const QPointer<QThread>& worker : m_workers) {
    if (!worker) continue;
    worker->wait();
    delete worker.data();
  }
}

bool BackgroundJob::cancel() {
  if (m_cancel) m_cancel->store(true);
  ++m_generation;
  const bool wasBusy = m_busy;
  m_busy = false;
  return wasBusy;
}

bool BackgroundJob::hasRunningWorker() const {
  for (const QPointer<QThread>& worker : m_workers)
    if (worker && worker->isRunning()) return true;
  return false;
}

void BackgroundJob::launch(QThread* worker) {
  QObject::connect(worker, &QThread::finished, worker, &QObject::deleteLater);
  m_workers.removeAll(nullptr);
  m_workers.append(worker);
  worker->start(QThread::LowPriority);
}

}  // namespace intentscope::widgets
