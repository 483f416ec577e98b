// The Analysis dock on the demo study (issue 20 targets): switching between
// its tabs and hovering the confusion matrix stay under 16 ms per event, and
// the in-app evaluation (Analysis → Evaluate Study…, EvaluationRunner) is not
// slower than `intentscope-cli evaluate` by more than 10 %.
//
// BM_InAppEvaluate and BM_CliEvaluate run the same evaluation (the engine's
// defaults, the feature cache warm) once each per repetition; compare their
// medians from one run (docs/PERFORMANCE.md). The hover and tab benchmarks
// time the event's handling plus a synchronous repaint of what it changed.

#include <QDockWidget>
#include <QEventLoop>
#include <QMouseEvent>
#include <QProcess>
#include <QTabWidget>
#include <QTemporaryDir>

#include "bench/widgets/bench_support.h"
#include "widgets/analysis/analysis_panel.h"
#include "widgets/analysis/evaluation_runner.h"
#include "widgets/analysis/figure_view.h"
#include "widgets/mainwindow/analysis_controller.h"

namespace {

using intentscope::bench::OpenDemoWindow;
using intentscope::bench::Quantile;
namespace w = intentscope::widgets;

std::unique_ptr<w::MainWindow>& Window() {
  static std::unique_ptr<w::MainWindow> window;
  if (!window) window = OpenDemoWindow();
  return window;
}

/// Runs Analysis → Evaluate Study with the defaults and waits for the results; seconds, or < 0 on failure.
double EvaluateInApp(w::MainWindow& window) {
  w::AnalysisController* analysis = window.analysis();
  QEventLoop loop;
  bool ok = false;
  QObject::connect(analysis->runner(), &w::EvaluationRunner::finished, &loop, [&] {
    ok = true;
    loop.quit();
  });
  QObject::connect(analysis->runner(), &w::EvaluationRunner::failed, &loop, [&] { loop.quit(); });
  QElapsedTimer timer;
  timer.start();
  analysis->evaluate(w::EvaluationSettings{});
  loop.exec();
  return ok ? static_cast<double>(timer.nsecsElapsed()) * 1e-9 : -1;
}

bool EnsureReport(benchmark::State& state) {
  auto& window = Window();
  if (!window) {
    state.SkipWithError("cannot open the demo study");
    return false;
  }
  if (!window->analysis()->panel()->report() && EvaluateInApp(*window) < 0) {
    state.SkipWithError("the evaluation failed");
    return false;
  }
  window->analysis()->dock()->show();
  window->analysis()->dock()->raise();
  intentscope::bench::ProcessEventsFor(100);
  return true;
}

void BM_InAppEvaluate(benchmark::State& state) {
  auto& window = Window();
  if (!window) return state.SkipWithError("cannot open the demo study");
  for (auto _ : state) {
    const double s = EvaluateInApp(*window);
    if (s < 0) return state.SkipWithError("the evaluation failed");
    state.SetIterationTime(s);
  }
}
BENCHMARK(BM_InAppEvaluate)->Unit(benchmark::kSecond)->UseManualTime()->Iterations(1);

void BM_CliEvaluate(benchmark::State& state) {
  QTemporaryDir out;
  for (auto _ : state) {
    QElapsedTimer timer;
    timer.start();
    QProcess cli;
    cli.start(QStringLiteral(INTENTSCOPE_CLI),
              {"evaluate", intentscope::bench::DemoStudyDir(), "--out", out.path(), "--no-png"});
    if (!cli.waitForFinished(-1) || cli.exitCode() != 0)
      return state.SkipWithError(cli.readAllStandardError().left(400).toStdString().c_str());
    state.SetIterationTime(static_cast<double>(timer.nsecsElapsed()) * 1e-9);
  }
}
BENCHMARK(BM_CliEvaluate)->Unit(benchmark::kSecond)->UseManualTime()->Iterations(1);

void BM_AnalysisTabSwitch(benchmark::State& state) {
  if (!EnsureReport(state)) return;
  QTabWidget* tabs = Window()->analysis()->panel()->tabs();
  std::vector<double> millis;
  int tab = 0;
  for (auto _ : state) {
    QElapsedTimer timer;
    timer.start();
    tab = (tab + 1) % tabs->count();
    tabs->setCurrentIndex(tab);
    Window()->analysis()->dock()->repaint();
    millis.push_back(static_cast<double>(timer.nsecsElapsed()) * 1e-6);
    state.SetIterationTime(millis.back() * 1e-3);
  }
  state.counters["median_ms"] = Quantile(millis, 0.5);
  state.counters["p95_ms"] = Quantile(millis, 0.95);
  state.counters["max_ms"] = Quantile(millis, 1.0);
}
BENCHMARK(BM_AnalysisTabSwitch)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(200);

void BM_ConfusionHover(benchmark::State& state) {
  if (!EnsureReport(state)) return;
  w::AnalysisPanel* panel = Window()->analysis()->panel();
  panel->tabs()->setCurrentIndex(0);
  w::FigureView* matrix = panel->figure(QStringLiteral("confusion_matrix"));
  intentscope::bench::ProcessEventsFor(50);
  // The cells' centres, visited in turn: every move enters another cell.
  std::vector<QPoint> cells;
  for (int r = 0; r < 12; ++r)
    for (int c = 0; c < 13; ++c) {
      const QRectF rect = matrix->elementRect(QStringLiteral("cell-%1-%2").arg(r).arg(c));
      if (!rect.isEmpty()) cells.push_back(rect.center().toPoint());
    }
  if (cells.empty()) return state.SkipWithError("no confusion cells");
  std::vector<double> millis;
  std::size_t k = 0;
  for (auto _ : state) {
    const QPoint at = cells[k++ % cells.size()];
    QElapsedTimer timer;
    timer.start();
    QMouseEvent move(QEvent::MouseMove, at, matrix->mapToGlobal(at), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(matrix, &move);
    matrix->repaint();
    millis.push_back(static_cast<double>(timer.nsecsElapsed()) * 1e-6);
    state.SetIterationTime(millis.back() * 1e-3);
  }
  state.counters["median_ms"] = Quantile(millis, 0.5);
  state.counters["p95_ms"] = Quantile(millis, 0.95);
  state.counters["max_ms"] = Quantile(millis, 1.0);
  state.counters["cells"] = static_cast<double>(cells.size());
}
BENCHMARK(BM_ConfusionHover)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(400);

}  // namespace

int main(int argc, char** argv) { return intentscope::bench::RunBenchmarks(argc, argv); }
