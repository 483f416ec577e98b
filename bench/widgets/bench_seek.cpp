// Seeking: the time from a seek request to every view showing the new frame
// (3D view rendered and finished on the GPU, all timelines repainted).
// Target (issue 8): ≤ 50 ms to any frame.

#include <random>

#include <QOpenGLContext>
#include <QOpenGLFunctions>

#include "bench/widgets/bench_support.h"
#include "engine/study/study.h"
#include "widgets/replay/replay_session.h"

namespace {

using intentscope::bench::OpenDemoWindow;

void BM_SeekToRandomFrame(benchmark::State& state) {
  auto window = OpenDemoWindow();
  if (!window) {
    state.SkipWithError("cannot open the demo study");
    return;
  }
  const intentscope::study::Trial* trial = window->session()->trial();
  std::mt19937_64 random(20231214);
  std::uniform_int_distribution<std::size_t> frame(0, trial->FrameCount() - 1);
  std::vector<double> millis;
  for (auto _ : state) {
    QElapsedTimer timer;
    timer.start();
    window->seek(trial->time[frame(random)]);
    window->repaint();  // synchronous paint of every widget, the 3D view included
    window->sceneView()->makeCurrent();
    QOpenGLContext::currentContext()->functions()->glFinish();
    window->sceneView()->doneCurrent();
    millis.push_back(static_cast<double>(timer.nsecsElapsed()) * 1e-6);
  }
  state.counters["median_ms"] = intentscope::bench::Quantile(millis, 0.5);
  state.counters["p95_ms"] = intentscope::bench::Quantile(millis, 0.95);
  state.counters["max_ms"] = intentscope::bench::Quantile(millis, 1.0);
}
BENCHMARK(BM_SeekToRandomFrame)->Unit(benchmark::kMillisecond)->Iterations(60);

void BM_SwitchTrial(benchmark::State& state) {
  auto window = OpenDemoWindow();
  if (!window) {
    state.SkipWithError("cannot open the demo study");
    return;
  }
  const auto& blocks = window->session()->study()->participants.front().blocks;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& block = blocks[i % blocks.size()];
    window->selectTrial(QString::fromStdString(block.trials[(i / blocks.size()) % block.trials.size()].info.id));
    window->repaint();
    ++i;
  }
}
BENCHMARK(BM_SwitchTrial)->Unit(benchmark::kMillisecond)->Iterations(20);

}  // namespace

int main(int argc, char** argv) { return intentscope::bench::RunBenchmarks(argc, argv); }
