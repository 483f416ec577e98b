// The worker-thread job of the study loader, the analysis cache, the model
// trainer and the evaluation runner (widgets/common/background_job.h).

#include "widgets/common/background_job.h"

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>
#include <vector>

#include <QCoreApplication>
#include <QObject>
#include <QPointer>
#include <QTest>
#include <gtest/gtest.h>

namespace intentscope::widgets {
namespace {

class Owner : public QObject {
 public:
  std::vector<int> delivered;
  int progress = 0;
  BackgroundJob job{this};  // last, as the job asks
};

bool WaitUntil(const std::atomic<bool>& flag) {
  return QTest::qWaitFor([&] { return flag.load(); }, 10000);
}

TEST(BackgroundJobTest, ASupersededJobIsCancelledAndItsResultDropped) {
  Owner owner;
  std::atomic<bool> release{false}, firstSawCancel{false}, firstDone{false}, secondDone{false};
  owner.job.start([&](const BackgroundJob::Context& job) {
    while (!release.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    firstSawCancel = job.cancelled();
    job.deliver([&] { owner.delivered.push_back(1); });
    firstDone = true;
  });
  owner.job.start([&](const BackgroundJob::Context& job) {
    job.deliver([&] { owner.delivered.push_back(2); });
    secondDone = true;
  });
  release = true;
  ASSERT_TRUE(WaitUntil(firstDone));
  ASSERT_TRUE(WaitUntil(secondDone));
  EXPECT_TRUE(QTest::qWaitFor([&] { return !owner.job.isBusy(); }, 10000));
  QTest::qWait(20);  // the first job's delivery, had it not been dropped
  EXPECT_TRUE(firstSawCancel);
  EXPECT_EQ(owner.delivered, std::vector<int>{2});
}

TEST(BackgroundJobTest, ProgressKeepsItBusyTheDeliveryEndsItACancelDropsBoth) {
  Owner owner;
  std::atomic<bool> posted{false}, release{false}, done{false};
  owner.job.start([&](const BackgroundJob::Context& job) {
    job.post([&] { ++owner.progress; });
    posted = true;
    while (!release.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    job.deliver([&] { owner.delivered.push_back(owner.job.isBusy() ? -1 : 1); });
    done = true;
  });
  ASSERT_TRUE(WaitUntil(posted));
  EXPECT_TRUE(QTest::qWaitFor([&] { return owner.progress == 1; }, 10000));
  EXPECT_TRUE(owner.job.isBusy());
  release = true;
  EXPECT_TRUE(QTest::qWaitFor([&] { return !owner.delivered.empty(); }, 10000));
  EXPECT_EQ(owner.delivered, std::vector<int>{1});  // not busy when the delivery ran
  EXPECT_FALSE(owner.job.cancel()) << "nothing was running";

  std::atomic<bool> go{false}, cancelledDone{false};
  owner.job.start([&](const BackgroundJob::Context& job) {
    while (!go.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    job.post([&] { ++owner.progress; });
    job.deliver([&] { owner.delivered.push_back(3); });
    cancelledDone = true;
  });
  EXPECT_TRUE(owner.job.cancel());
  EXPECT_FALSE(owner.job.isBusy());
  go = true;
  ASSERT_TRUE(WaitUntil(cancelledDone));
  QTest::qWait(20);
  EXPECT_EQ(owner.progress, 1);
  EXPECT_EQ(owner.delivered, std::vector<int>{1});
  EXPECT_TRUE(QTest::qWaitFor([&] { return !owner.job.hasRunningWorker(); }, 10000));
}

// The owner may go while its worker runs (closing the window mid-load): the
// job stops it, waits for it and frees the thread even if no event loop runs
// again to process its deleteLater.
TEST(BackgroundJobTest, DestroyingTheOwnerWaitsForTheWorkerAndFreesItsThread) {
  auto owner = std::make_unique<Owner>();
  std::atomic<QThread*> thread{nullptr};
  std::atomic<bool> finished{false};
  owner->job.start([&](const BackgroundJob::Context& job) {
    thread = QThread::currentThread();
    while (!job.cancelled()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    job.deliver([&] { owner->delivered.push_back(1); });
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    finished = true;
  });
  ASSERT_TRUE(QTest::qWaitFor([&] { return thread.load() != nullptr; }, 10000));
  const QPointer<QThread> worker(thread.load());
  owner.reset();  // no event processing from here on
  EXPECT_TRUE(finished) << "the destructor returned before the worker ended";
  EXPECT_TRUE(worker.isNull()) << "the finished worker's QThread was left for a deleteLater that may never run";
}

}  // namespace
}  // namespace intentscope::widgets
