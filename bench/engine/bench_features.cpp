// Raw features (GS, AOI, TPA; acting hand) of the whole simulated demo study
// (10 participants × 4 blocks × 36 trials), in parallel over trials on 2
// threads. Target (issue 4): ≤ 30 s on 2 cores. The study is simulated once,
// outside the timed loop; the median is over 3 repetitions of one pass each.

#include <benchmark/benchmark.h>

#include "engine/features/study_features.h"
#include "engine/scene/scene_json.h"
#include "engine/sim/simulate.h"

namespace {

using namespace intentscope;

const study::Study& DemoStudy() {
  static const study::Study study = [] {
    sim::SimulationOptions options;
    options.scene =
        scene::LoadScene(std::filesystem::path(INTENTSCOPE_SOURCE_DIR) / "resources/scenes/pick-place-12.json");
    options.seed = sim::kDefaultSeed;
    options.threads = 2;
    return sim::SimulateStudy(options);
  }();
  return study;
}

void BM_StudyFeatures(benchmark::State& state) {
  const study::Study& study = DemoStudy();
  features::StudyFeaturesOptions options;
  options.threads = static_cast<unsigned>(state.range(0));
  std::size_t frames = 0;
  for (auto _ : state) {
    const auto result = features::ComputeStudyFeatures(study, features::HandChoice::kActing, nullptr, options);
    frames = 0;
    for (const auto& t : result.tables) frames += static_cast<std::size_t>(t.FrameCount());
    benchmark::DoNotOptimize(result.tables.data());
  }
  state.counters["trials"] = static_cast<double>(study.TrialCount());
  state.counters["frames"] = static_cast<double>(frames);
}
BENCHMARK(BM_StudyFeatures)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

}  // namespace
