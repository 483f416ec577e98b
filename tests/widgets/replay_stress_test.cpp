// The replay under a researcher who never waits (issue 22): 1,000 random
// seeks, trial switches, hand switches, model loads (good, broken, none) and
// play/pause toggles on the tiny simulated study, most of them while a
// trial's features are still being computed. The window must not crash
// (under ASan/UBSan: no report either), and must still answer at the end.
// Every run prints its seed; INTENTSCOPE_STRESS_SEED=<n> replays its actions
// (not their timing against the workers).

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <QLabel>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <gtest/gtest.h>

#include "tests/widgets/gui_test_support.h"
#include "tests/widgets/simulated_study.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/mainwindow/model_controller.h"
#include "widgets/playback/playback_bar.h"
#include "widgets/playback/playback_clock.h"
#include "widgets/playback/trial_time.h"
#include "widgets/replay/replay_session.h"
#include "widgets/sceneview/scene_view.h"
#include "widgets/timeline/timeline_panel.h"

namespace intentscope::widgets {
namespace {

const auto* const kSettingsEnvironment = ::testing::AddGlobalTestEnvironment(new testing::IsolatedSettings);

std::uint64_t StressSeed() {
  if (const char* env = std::getenv("INTENTSCOPE_STRESS_SEED")) return std::strtoull(env, nullptr, 10);
  return static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
}

TEST(ReplayStressTest, AThousandRandomActionsLeaveAResponsiveWindow) {
  const std::uint64_t seed = StressSeed();
  std::printf("replay stress seed %llu (INTENTSCOPE_STRESS_SEED=%llu reruns it)\n",
              static_cast<unsigned long long>(seed), static_cast<unsigned long long>(seed));
  RecordProperty("seed", std::to_string(seed));
  std::mt19937_64 rng(seed);

  const testing::SimulatedStudy& tiny = testing::TinySimulatedStudy();
  QTemporaryDir models;
  ASSERT_TRUE(models.isValid());
  const QString goodModel = QString::fromStdString(tiny.modelFile.string());
  const QString brokenModel = models.filePath("broken.json");
  std::ofstream(brokenModel.toStdString()) << R"({"schema_version": 4, "feature_set": "all", "window_s": )";

  MainWindow::Options options;
  options.restoreSession = false;
  options.errorDialogs = false;  // 1,000 actions would stack up dialogs; errors still reach errorReported
  options.modelDirectory = models.path();
  options.trainDemoModel = false;
  MainWindow window(options);
  window.resize(1000, 700);  // a smaller 3D view to redraw: the actions, not llvmpipe, are under test
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ASSERT_TRUE(window.openStudyNow(QString::fromStdString(tiny.directory.string())));

  std::vector<QString> trials;
  for (const auto& p : tiny.loaded.study.participants)
    for (const auto& b : p.blocks)
      for (const auto& t : b.trials) trials.push_back(QString::fromStdString(t.info.id));
  ASSERT_GE(trials.size(), 4u);
  const auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  const auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };

  int counts[5] = {};
  PlaybackClock* clock = window.session()->clock();
  const auto started = std::chrono::steady_clock::now();
  for (int i = 0; i < 1000; ++i) {
    // Weights: seeks 9, trials 4, hands 3, models 1 (each a file read and a rescoring), play/pause 3.
    const std::size_t action = pick(20);
    if (action < 9) {
      const study::Trial* trial = window.session()->trial();
      const double t0 = trial ? trialStart(*trial) : 0.0, t1 = trial ? trialEnd(*trial) : 1.0;
      window.seek(uniform(t0 - 0.5, t1 + 0.5));  // also before the start and past the end
      ++counts[0];
    } else if (action < 13) {
      EXPECT_TRUE(window.selectTrial(trials[pick(trials.size())]));
      ++counts[1];
    } else if (action < 16) {
      window.setHandSelection(static_cast<HandSelection>(pick(3)));
      ++counts[2];
    } else if (action < 17) {
      switch (pick(3)) {
        case 0:
          EXPECT_TRUE(window.loadModel(goodModel));
          break;
        case 1:
          EXPECT_FALSE(window.loadModel(brokenModel)) << "a truncated model file was accepted";
          break;
        default:
          window.models()->unloadModel();
          break;
      }
      ++counts[3];
    } else {
      clock->togglePlay();
      ++counts[4];
    }
    // Often the next action before any event is processed (a burst of keys),
    // sometimes one pass of the event loop, now and then long enough for a
    // job to finish. Each pass also redraws the 3D view, the test's main cost.
    const std::size_t pause = pick(10);
    if (pause == 0)
      QTest::qWait(static_cast<int>(pick(20)));
    else if (pause < 5)
      QCoreApplication::processEvents();
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::printf("%d seeks, %d trial switches, %d hand switches, %d model loads, %d play/pause in %.1f s\n", counts[0],
              counts[1], counts[2], counts[3], counts[4], seconds);

  // Still answering: the last request completes, and a seek reaches every view.
  clock->pause();
  ASSERT_TRUE(window.loadModel(goodModel));
  ASSERT_TRUE(window.selectTrial(trials.front()));
  ASSERT_TRUE(testing::WaitForAnalysis(*window.session(), 60000)) << "the analysis never arrived";
  EXPECT_NE(window.session()->features(), nullptr);
  EXPECT_NE(window.session()->scores(), nullptr) << window.session()->analysisError().toStdString();
  const study::Trial& trial = *window.session()->trial();
  const double t = 0.5 * (trialStart(trial) + trialEnd(trial));
  window.seek(t);
  bool timerFired = false;
  QTimer::singleShot(0, &window, [&] { timerFired = true; });
  EXPECT_TRUE(QTest::qWaitFor([&] { return timerFired; }, 2000)) << "the event loop does not answer";
  EXPECT_NEAR(window.sceneView()->time(), t, 1e-9);
  for (TimelinePlot* plot : window.timelines()->plots()) EXPECT_NEAR(plot->cursorTime(), t, 1e-9);
  const auto* readout = window.playbackBar()->findChild<QLabel*>("timeReadout");
  ASSERT_NE(readout, nullptr);
  EXPECT_EQ(readout->text(), PlaybackBar::formatReadout(t, trialEnd(trial)));
}

}  // namespace
}  // namespace intentscope::widgets
