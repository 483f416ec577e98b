// The Analysis dock on the demo study (issue 20 targets): switching between
// its tabs and hovering the confusion matrix stay under 16 ms per event, and
// the in-app evaluation (Analysis → Evaluate Study…, EvaluationRunner) is not
// slower than `intentscope-cli evaluate` by more than 10 %.
//
// BM_EvaluateInAppVsCli runs the same evaluation (the engine's defaults, the
// feature cache warm) in the window and with the CLI, in turn. The hover and tab benchmarks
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

/// `intentscope-cli evaluate` on the demo study (SVG figures only, as the
/// in-app run draws no PNG); seconds, or < 0 on failure.
double EvaluateWithCli(QString* error) {
  QTemporaryDir out;
  QElapsedTimer timer;
  timer.start();
  QProcess cli;
  cli.start(QStringLiteral(INTENTSCOPE_CLI),
            {"evaluate", intentscope::bench::DemoStudyDir(), "--out", out.path(), "--no-png"});
  if (!cli.waitForFinished(-1) || cli.exitCode() != 0) {
    *error = QString::fromUtf8(cli.readAllStandardError().left(400));
    return -1;
  }
  return static_cast<double>(timer.nsecsElapsed()) * 1e-9;
}

// The two in turn, so that a change of the machine's load hits both alike;
// the time is the in-app run's, the counters give both and their ratio.
void BM_EvaluateInAppVsCli(benchmark::State& state) {
  auto& window = Window();
  if (!window) return state.SkipWithError("cannot open the demo study");
  std::vector<double> inApp, cli, ratio;
  for (auto _ : state) {
    const double a = EvaluateInApp(*window);
    QString error;
    const double c = EvaluateWithCli(&error);
    if (a < 0 || c < 0) return state.SkipWithError(("the evaluation failed: " + error).toStdString().c_str());
    inApp.push_back(a);
    cli.push_back(c);
    ratio.push_back(a / c);
    state.SetIterationTime(a);
  }
  state.counters["in_app_s"] = Quantile(inApp, 0.5);
  state.counters["cli_s"] = Quantile(cli, 0.5);
  state.counters["in_app_over_cli"] = Quantile(ratio, 0.5);
}
BENCHMARK(BM_EvaluateInAppVsCli)->Unit(benchmark::kSecond)->UseManualTime()->Iterations(2);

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

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("IntentscopeBench");
  QApplication::setApplicationName("intentscope-bench");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  Window().reset();  // before the QApplication goes
  return 0;
}
