// Opening the demo study: load from disk (study::LoadStudy) and show it in
// the window (browser tree, first trial in the 3D view and timelines). The
// study is generated once before timing. Target (issue 8): ≤ 2 s.

#include "bench/widgets/bench_support.h"
#include "widgets/replay/replay_session.h"

namespace {

void BM_OpenDemoStudy(benchmark::State& state) {
  const QString dir = intentscope::bench::DemoStudyDir();
  intentscope::widgets::MainWindow::Options options;
  options.restoreSession = false;
  options.errorDialogs = false;
  intentscope::widgets::MainWindow window(options);
  window.resize(1600, 1000);
  intentscope::bench::ShowAndWait(window);
  for (auto _ : state) {
    if (!window.openStudyNow(dir)) {
      state.SkipWithError("cannot open the demo study");
      return;
    }
    window.repaint();
  }
  state.counters["trials"] = static_cast<double>(window.session()->study()->TrialCount());
}
BENCHMARK(BM_OpenDemoStudy)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

int main(int argc, char** argv) { return intentscope::bench::RunBenchmarks(argc, argv); }
