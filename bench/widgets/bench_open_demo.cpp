// Opening the demo study (target, issue 8: ≤ 2 s) and where the time goes.
// The study is generated once before timing; the demo model is used if it
// is cached (bench_support.h).
//
// BM_OpenDemoStudy: from the request to a window showing the study (browser
// tree, first trial in the 3D view; counter opened_ms), painted
// (first_paint_ms), and with the trial's features and scores in every plot
// (complete_ms, the benchmark's time). BM_LoadDemoStudy: the engine's
// study::LoadStudy alone, for comparison.

#include "bench/widgets/bench_support.h"
#include "widgets/study/study_loader.h"

namespace {

using intentscope::bench::Quantile;

void BM_OpenDemoStudy(benchmark::State& state) {
  const QString dir = intentscope::bench::DemoStudyDir();
  intentscope::widgets::MainWindow window(intentscope::bench::BenchOptions());
  window.resize(1600, 1000);
  intentscope::bench::ShowAndWait(window);
  std::vector<double> opened, painted, complete;
  for (auto _ : state) {
    QElapsedTimer timer;
    timer.start();
    if (!window.openStudyNow(dir)) {
      state.SkipWithError("cannot open the demo study");
      return;
    }
    opened.push_back(static_cast<double>(timer.nsecsElapsed()) * 1e-6);
    window.repaint();
    painted.push_back(static_cast<double>(timer.nsecsElapsed()) * 1e-6);
    if (!intentscope::bench::WaitForAnalysis(window)) {
      state.SkipWithError("the first trial's features never arrived");
      return;
    }
    window.repaint();
    complete.push_back(static_cast<double>(timer.nsecsElapsed()) * 1e-6);
    state.SetIterationTime(complete.back() * 1e-3);
  }
  state.counters["opened_ms"] = Quantile(opened, 0.5);
  state.counters["first_paint_ms"] = Quantile(painted, 0.5);
  state.counters["complete_ms"] = Quantile(complete, 0.5);
  state.counters["trials"] = static_cast<double>(window.session()->study()->TrialCount());
}
BENCHMARK(BM_OpenDemoStudy)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(5);

void BM_LoadDemoStudy(benchmark::State& state) {
  const QString dir = intentscope::bench::DemoStudyDir();
  for (auto _ : state) benchmark::DoNotOptimize(intentscope::widgets::StudyLoader::loadNow(dir));
}
BENCHMARK(BM_LoadDemoStudy)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace

int main(int argc, char** argv) { return intentscope::bench::RunBenchmarks(argc, argv); }
