// Retraining after a relabel (issue 20 target: ≤ 3 s on the demo study, 2
// cores). Relabeling changes no feature, so the features come from the
// feature cache (engine/features/feature_cache.h):
//   BM_RetrainInMemory — the tables already in memory (the desktop tool's
//     second training of a study): evaluation data from them + the fits;
//   BM_RetrainCacheHit — the tables read from the cache file (the CLI's
//     `train` after a relabel), then the same;
//   BM_RetrainCacheMiss — no cache file: every trial's features computed
//     (both hands) and written, then the fits (what the first training costs);
//   BM_FeatureCacheKey — fingerprinting the study (part of every hit).
// Each iteration moves one label boundary by a frame first, as a relabel does.
// The demo study (sim::EnsureDemoStudy) is loaded once, not timed.

#include <filesystem>

#include <benchmark/benchmark.h>

#include "engine/eval/dataset.h"
#include "engine/eval/segment_training.h"
#include "engine/features/feature_cache.h"
#include "engine/sim/demo_study.h"
#include "engine/study/study_io.h"

namespace {

using namespace intentscope;
namespace fs = std::filesystem;

const study::LoadedStudy& Demo() {
  static const study::LoadedStudy loaded = study::LoadStudy(sim::EnsureDemoStudy());
  return loaded;
}

fs::path CacheDir() { return fs::temp_directory_path() / "intentscope-bench-feature-cache"; }

/// The demo labels with segment `k`'s end moved one frame earlier.
study::Labels Relabeled(int k) {
  study::Labels labels = Demo().labels;
  study::Segment& s = labels[static_cast<std::size_t>(k) % labels.size()];
  s.end -= 1.0 / Demo().study.frame_rate;
  return labels;
}

void Train(const features::StudyFeatureTables& tables, int k) {
  const eval::EvaluationData data =
      eval::EvaluationDataFromTables(Demo().study, Relabeled(k), tables, gaze::AoiShapes::kBoundingBoxes);
  benchmark::DoNotOptimize(eval::TrainOnSegments(data, intent::TrainingOptions{}));
}

void BM_RetrainInMemory(benchmark::State& state) {
  const auto tables = features::LoadOrComputeStudyFeatures(Demo().study, {}, CacheDir());
  int k = 0;
  for (auto _ : state) Train(*tables, ++k);
}
BENCHMARK(BM_RetrainInMemory)->Unit(benchmark::kSecond)->Iterations(3);

void BM_RetrainCacheHit(benchmark::State& state) {
  (void)features::LoadOrComputeStudyFeatures(Demo().study, {}, CacheDir());  // make sure the file is there
  int k = 0;
  for (auto _ : state) {
    features::CacheOutcome outcome{};
    const auto tables = features::LoadOrComputeStudyFeatures(Demo().study, {}, CacheDir(), {}, nullptr, &outcome);
    if (outcome != features::CacheOutcome::kHit) state.SkipWithError("the cache did not hit");
    Train(*tables, ++k);
  }
}
BENCHMARK(BM_RetrainCacheHit)->Unit(benchmark::kSecond)->Iterations(3);

void BM_RetrainCacheMiss(benchmark::State& state) {
  const fs::path fresh = fs::temp_directory_path() / "intentscope-bench-feature-cache-miss";
  int k = 0;
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(fresh);
    state.ResumeTiming();
    const auto tables = features::LoadOrComputeStudyFeatures(Demo().study, {}, fresh);
    Train(*tables, ++k);
  }
  fs::remove_all(fresh);
}
BENCHMARK(BM_RetrainCacheMiss)->Unit(benchmark::kSecond)->Iterations(1);

void BM_FeatureCacheKey(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(features::FeatureCacheKey(Demo().study, {}));
}
BENCHMARK(BM_FeatureCacheKey)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace
