#pragma once

// Shared set-up of the widget benchmarks: a QApplication on the real (Xvfb)
// display, the demo study (generated on first use, not timed) and a shown
// main window with it open. Run under xvfb-run (see `make bench`).

#include <algorithm>
#include <cstdio>
#include <memory>
#include <vector>

#include <QApplication>
#include <QElapsedTimer>
#include <QStandardPaths>
#include <QWindow>
#include <benchmark/benchmark.h>

#include "engine/sim/demo_study.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/replay/replay_session.h"
#include "widgets/sceneview/scene_view.h"

namespace intentscope::bench {

inline QString DemoStudyDir() {
  static const QString dir = QString::fromStdString(sim::EnsureDemoStudy().string());
  return dir;
}

/// Processes events for `ms` milliseconds (QTest is not linked here).
inline void ProcessEventsFor(int ms) {
  QElapsedTimer timer;
  timer.start();
  while (timer.elapsed() < ms) QApplication::processEvents(QEventLoop::AllEvents, 5);
}

/// Shows `window` and waits (at most 5 s) until it is exposed.
inline void ShowAndWait(QWidget& window) {
  window.show();
  QElapsedTimer timer;
  timer.start();
  while (timer.elapsed() < 5000 && (window.windowHandle() == nullptr || !window.windowHandle()->isExposed()))
    QApplication::processEvents(QEventLoop::AllEvents, 5);
  ProcessEventsFor(50);
}

/// Processes events until the current trial's features (and scores) are
/// shown, at most `ms`; false on time-out.
inline bool WaitForAnalysis(const widgets::MainWindow& window, int ms = 30000) {
  QElapsedTimer timer;
  timer.start();
  while (window.session()->isAnalysisPending()) {
    if (timer.elapsed() > ms) return false;
    QApplication::processEvents(QEventLoop::AllEvents, 5);
  }
  return true;
}

/// Options of every benchmark window: no settings touched, no dialogs, and
/// no background training — the demo model is the one `intentscope` caches
/// (run it once on the demo study to train it, docs/PERFORMANCE.md).
inline widgets::MainWindow::Options BenchOptions() {
  widgets::MainWindow::Options options;
  options.restoreSession = false;
  options.errorDialogs = false;
  options.trainDemoModel = false;
  options.modelDirectory = QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation) +
                           QStringLiteral("/Intentscope/intentscope/models");
  return options;
}

/// A shown 1600×1000 window with the demo study open on its first trial,
/// features computed; the 3D view on the GL surface `host`.
inline std::unique_ptr<widgets::MainWindow> OpenDemoWindow(widgets::GlHost host = widgets::GlHost::kAuto) {
  widgets::MainWindow::Options options = BenchOptions();
  options.sceneHost = host;
  auto window = std::make_unique<widgets::MainWindow>(options);
  window->resize(1600, 1000);
  ShowAndWait(*window);
  if (!window->openStudyNow(DemoStudyDir()) || !WaitForAnalysis(*window)) return nullptr;
  if (window->session()->model() == nullptr)
    std::fprintf(stderr, "note: no cached demo model; the log-likelihood plot is empty\n");
  ProcessEventsFor(100);
  return window;
}

/// The q-quantile (0..1) of `values` (nearest rank).
inline double Quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1) + 0.5);
  return values[std::min(rank, values.size() - 1)];
}

/// main() for a widget benchmark: QApplication first, then Google Benchmark.
inline int RunBenchmarks(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("IntentscopeBench");
  QApplication::setApplicationName("intentscope-bench");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace intentscope::bench
