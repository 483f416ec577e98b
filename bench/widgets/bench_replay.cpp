// Replay at 1×: frame times of the 3D view (intervals between its frame
// swaps) while the playback clock runs on wall-clock time, the timelines'
// cursors following, on the demo study's first trial with its features (and
// the cached demo model's scores) shown. Target (issue 8): ≥ 30 fps under
// Xvfb with llvmpipe, reported as the median and 95th percentile frame time.
// BM_ReplayAtRealTime uses the surface the app chooses (a native window on
// llvmpipe); BM_ReplayAtRealTimeOnQOpenGLWidget forces the QOpenGLWidget
// the app takes on a GPU, to show what it costs here (docs/GUI.md).

#include "bench/widgets/bench_support.h"
#include "engine/study/study.h"
#include "widgets/playback/playback_clock.h"
#include "widgets/replay/replay_session.h"

namespace {

void Replay(benchmark::State& state, intentscope::widgets::GlHost host) {
  auto window = intentscope::bench::OpenDemoWindow(host);
  if (!window) {
    state.SkipWithError("cannot open the demo study");
    return;
  }
  intentscope::widgets::PlaybackClock* clock = window->session()->clock();
  intentscope::widgets::SceneView* view = window->sceneView();
  std::vector<double> intervals;
  double replayed = 0.0, wall = 0.0;
  for (auto _ : state) {
    QElapsedTimer frameTimer, wallTimer;
    bool first = true;
    auto connection = QObject::connect(view, &intentscope::widgets::SceneView::frameSwapped, [&] {
      if (!first) intervals.push_back(static_cast<double>(frameTimer.nsecsElapsed()) * 1e-6);
      first = false;
      frameTimer.restart();
    });
    clock->setSpeed(1.0);
    clock->toStart();
    wallTimer.start();
    clock->play();
    while (clock->isPlaying()) QApplication::processEvents(QEventLoop::AllEvents, 5);
    wall += static_cast<double>(wallTimer.nsecsElapsed()) * 1e-9;
    replayed += clock->end() - clock->start();
    QObject::disconnect(connection);
  }
  const double median = intentscope::bench::Quantile(intervals, 0.5);
  const double p95 = intentscope::bench::Quantile(intervals, 0.95);
  state.counters["frames"] = static_cast<double>(intervals.size());
  state.counters["median_frame_ms"] = median;
  state.counters["p95_frame_ms"] = p95;
  state.counters["median_fps"] = median > 0 ? 1000.0 / median : 0.0;
  state.counters["p95_fps"] = p95 > 0 ? 1000.0 / p95 : 0.0;
  // 1.0 = the replay kept real time (trial seconds per wall-clock second).
  state.counters["realtime_ratio"] = wall > 0 ? replayed / wall : 0.0;
}

void BM_ReplayAtRealTime(benchmark::State& state) { Replay(state, intentscope::widgets::GlHost::kAuto); }
BENCHMARK(BM_ReplayAtRealTime)->Unit(benchmark::kSecond)->Iterations(2);

void BM_ReplayAtRealTimeOnQOpenGLWidget(benchmark::State& state) {
  Replay(state, intentscope::widgets::GlHost::kWidget);
}
BENCHMARK(BM_ReplayAtRealTimeOnQOpenGLWidget)->Unit(benchmark::kSecond)->Iterations(2);

}  // namespace

int main(int argc, char** argv) { return intentscope::bench::RunBenchmarks(argc, argv); }
