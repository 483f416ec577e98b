// Loading the paper's scene: the cost paid once per study open.

#include <benchmark/benchmark.h>

#include "engine/scene/scene_json.h"

namespace {

void BM_LoadScene(benchmark::State& state) {
  const auto path = std::filesystem::path(INTENTSCOPE_SOURCE_DIR) / "resources/scenes/pick-place-12.json";
  for (auto _ : state) {
    auto scene = intentscope::scene::LoadScene(path);
    benchmark::DoNotOptimize(scene);
  }
}
BENCHMARK(BM_LoadScene)->Unit(benchmark::kMicrosecond);

}  // namespace
