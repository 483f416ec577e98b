// Seeking (target, issue 8: ≤ 50 ms to any frame), on the demo study's first
// trial with its features (and the cached demo model's scores) shown.
//
// BM_SeekAndShow: from a seek request until the window has shown the new
// frame the way the GUI does it — the views schedule their updates, the 3D
// view's frame reaches the screen (its frameSwapped), glFinish.
// BM_SeekRepaintingEverything: the same with a synchronous repaint of every
// widget (the whole window, not only what changed) — the upper bound.
// BM_SwitchTrial: selecting another trial until its features are shown
// (not cached: 20 different trials).

#include <random>

#include <QOpenGLContext>
#include <QOpenGLFunctions>

#include "bench/widgets/bench_support.h"
#include "engine/study/study.h"

namespace {

using intentscope::bench::OpenDemoWindow;
using intentscope::bench::Quantile;

void Finish(intentscope::widgets::MainWindow& window) {
  window.sceneView()->makeCurrent();
  QOpenGLContext::currentContext()->functions()->glFinish();
  window.sceneView()->doneCurrent();
}

void Report(benchmark::State& state, const std::vector<double>& millis) {
  state.counters["median_ms"] = Quantile(millis, 0.5);
  state.counters["p95_ms"] = Quantile(millis, 0.95);
  state.counters["max_ms"] = Quantile(millis, 1.0);
}

// Seeks to random frames until the 3D view has swapped; with
// `repaint_everything` every widget is also repainted synchronously (the GL
// window paints on its own).
void RunSeeks(benchmark::State& state, bool repaint_everything) {
  auto window = OpenDemoWindow();
  if (!window) {
    state.SkipWithError("cannot open the demo study");
    return;
  }
  const intentscope::study::Trial* trial = window->session()->trial();
  std::mt19937_64 random(20231214);
  std::uniform_int_distribution<std::size_t> frame(0, trial->FrameCount() - 1);
  bool swapped = false;
  QObject::connect(window->sceneView(), &intentscope::widgets::SceneView::frameSwapped, [&] { swapped = true; });
  std::vector<double> millis;
  for (auto _ : state) {
    QElapsedTimer timer;
    timer.start();
    swapped = false;
    window->seek(trial->time[frame(random)]);
    if (repaint_everything) window->repaint();
    while (!swapped && timer.elapsed() < 2000) QApplication::processEvents(QEventLoop::AllEvents, 1);
    Finish(*window);
    millis.push_back(static_cast<double>(timer.nsecsElapsed()) * 1e-6);
    state.SetIterationTime(millis.back() * 1e-3);
    intentscope::bench::ProcessEventsFor(5);  // no leftover work in the next timing
  }
  Report(state, millis);
}

void BM_SeekAndShow(benchmark::State& state) { RunSeeks(state, false); }
BENCHMARK(BM_SeekAndShow)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(60);

void BM_SeekRepaintingEverything(benchmark::State& state) { RunSeeks(state, true); }
BENCHMARK(BM_SeekRepaintingEverything)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(60);

void BM_SwitchTrial(benchmark::State& state) {
  auto window = OpenDemoWindow();
  if (!window) {
    state.SkipWithError("cannot open the demo study");
    return;
  }
  const auto& blocks = window->session()->study()->participants.front().blocks;
  std::size_t i = 1;
  std::vector<double> millis;
  for (auto _ : state) {
    const auto& block = blocks[i % blocks.size()];
    QElapsedTimer timer;
    timer.start();
    window->selectTrial(QString::fromStdString(block.trials[(i / blocks.size()) % block.trials.size()].info.id));
    intentscope::bench::WaitForAnalysis(*window);
    window->repaint();
    Finish(*window);
    millis.push_back(static_cast<double>(timer.nsecsElapsed()) * 1e-6);
    state.SetIterationTime(millis.back() * 1e-3);
    ++i;
  }
  Report(state, millis);
}
BENCHMARK(BM_SwitchTrial)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(20);

}  // namespace

int main(int argc, char** argv) { return intentscope::bench::RunBenchmarks(argc, argv); }
