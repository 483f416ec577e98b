// Generating the full simulated study (10 participants × 4 blocks × 36
// trials at 120 Hz), ParallelFor over trials on all cores. Target on the
// 2-core development machine: ≤ 10 s per study.

#include <benchmark/benchmark.h>

#include <filesystem>

#include "engine/sim/simulate.h"

namespace {

void BM_SimulateFullStudy(benchmark::State& state) {
  intentscope::sim::SimulationOptions options;
  options.scene = intentscope::sim::LoadDefaultScene(std::filesystem::path(INTENTSCOPE_SOURCE_DIR) /
                                                     "resources/scenes/pick-place-12.json");
  options.threads = static_cast<unsigned>(state.range(0));
  std::size_t frames = 0;
  for (auto _ : state) {
    const intentscope::study::Study study = intentscope::sim::SimulateStudy(options);
    frames = 0;
    for (const auto& p : study.participants)
      for (const auto& b : p.blocks)
        for (const auto& t : b.trials) frames += t.FrameCount();
    benchmark::DoNotOptimize(frames);
  }
  state.counters["trials"] = 1440;
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsIterationInvariantRate);
}
// 0 = all cores (what the CLI and the demo use); 1 = single-threaded cost.
BENCHMARK(BM_SimulateFullStudy)->Arg(0)->Arg(1)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1)->Repetitions(3);

}  // namespace
