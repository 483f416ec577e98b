#pragma once

#include <atomic>
#include <memory>
#include <utility>

#include <QList>
#include <QMetaObject>
#include <QObject>
#include <QPointer>
#include <QThread>

namespace intentscope::widgets {

/// One job at a time on a worker thread, on behalf of a QObject on the GUI
/// thread (the owner): the study loader, the trial analysis cache, the model
/// trainer and the evaluation runner all work this way.
///
/// start() supersedes the job in flight: its cancel flag is set (engine
/// loops poll it) and whatever it posts afterwards is dropped, so a slow old
/// job can never deliver over a newer one. A job posts progress with post()
/// and its result with deliver(), which also ends isBusy(); both run on the
/// owner's thread, and only while the job is still the current one.
///
/// Declare it as the owner's last member: its destructor cancels the job and
/// waits for every worker, before the owner's other members go, and the
/// owner's QObject base drops whatever was posted meanwhile.
class BackgroundJob {
 public:
  /// What a running job sees of its BackgroundJob; copyable, thread-safe.
  class Context {
   public:
    bool cancelled() const { return m_cancel->load(std::memory_order_relaxed); }
    /// For engine functions that take a cancel flag; valid while the job runs.
    const std::atomic<bool>* cancelFlag() const { return m_cancel.get(); }
    /// Runs `call` on the owner's thread unless this job is cancelled or
    /// superseded by then.
    template <typename F>
    void post(F&& call) const {
      QMetaObject::invokeMethod(
          m_job->m_owner,
          [job = m_job, id = m_id, call = std::forward<F>(call)]() mutable {
            if (job->isCurrent(id)) call();
          },
          Qt::QueuedConnection);
    }
    /// post() for the job's outcome: isBusy() is false when `call` runs.
    template <typename F>
    void deliver(F&& call) const {
      post([job = m_job, call = std::forward<F>(call)]() mutable {
        job->m_busy = false;
        call();
      });
    }

   private:
    friend class BackgroundJob;
    Context(BackgroundJob* job, int id, std::shared_ptr<std::atomic<bool>> cancel)
        : m_job(job), m_id(id), m_cancel(std::move(cancel)) {}
    BackgroundJob* m_job;  ///< only dereferenced on the owner's thread, where it is alive
    int m_id;
    std::shared_ptr<std::atomic<bool>> m_cancel;  ///< the worker's own reference: outlives a cancel
  };

  explicit BackgroundJob(QObject* owner) : m_owner(owner) {}
  ~BackgroundJob();
  BackgroundJob(const BackgroundJob&) = delete;
  BackgroundJob& operator=(const BackgroundJob&) = delete;

  /// Cancels the job in flight and runs `work(const Context&)` on a new
  /// low-priority thread.
  template <typename Work>
  void start(Work work) {
    cancel();
    m_busy = true;
    m_cancel = std::make_shared<std::atomic<bool>>(false);
    const Context context(this, ++m_generation, m_cancel);
    QThread* worker = QThread::create([context, work = std::move(work)]() mutable { work(context); });
    launch(worker);
  }

  /// Sets the running job's cancel flag and drops what it posts from now on.
  /// True if a job was busy (it has delivered nothing, and never will).
  bool cancel();
  /// Started and neither delivered nor cancelled.
  bool isBusy() const { return m_busy; }
  /// Whether a worker thread still runs (a cancelled one ends at its next check).
  bool hasRunningWorker() const;

 private:
  void launch(QThread* worker);
  bool isCurrent(int id) const { return id == m_generation; }

  QObject* m_owner;
  int m_generation = 0;
  bool m_busy = false;
  std::shared_ptr<std::atomic<bool>> m_cancel;
  QList<QPointer<QThread>> m_workers;
};

}  // namespace intentscope::widgets
