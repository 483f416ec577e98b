// Per-frame AOI rendering for the paper's scene from a seated participant's
// eye (SPEC §4): the online cost paid at 120 Hz by the streaming predictor.
// Target (issue 4): median ≤ 50 µs per frame, single-threaded, default options.
// Gaze directions: around every AOI with 3 cm of seeded jitter, so the mix of
// edges, occlusions and empty cells is that of a real trial.

#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "engine/gaze/aoi_renderer.h"
#include "engine/scene/scene_json.h"

namespace {

using intentscope::gaze::AoiOptions;
using intentscope::gaze::AoiRenderer;

void BM_AoiRenderFrame(benchmark::State& state) {
  const auto scene = intentscope::scene::LoadScene(std::filesystem::path(INTENTSCOPE_SOURCE_DIR) /
                                                   "resources/scenes/pick-place-12.json");
  AoiOptions options;
  options.grid_cells = static_cast<int>(state.range(0));
  AoiRenderer renderer(scene, options);
  const Eigen::Vector3d eye(0.0, -0.25, 0.45);
  std::mt19937_64 rng(4);
  std::normal_distribution<double> jitter(0.0, 0.03);
  std::vector<Eigen::Vector3d> gazes;
  for (int rep = 0; rep < 20; ++rep) {
    for (std::size_t k = 0; k < renderer.aoi_count(); ++k) {
      gazes.push_back(scene.object(renderer.aoi_scene_index(k)).pose.position +
                      Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng)) - eye);
    }
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const auto frame = renderer.Render(eye, gazes[i]);
    benchmark::DoNotOptimize(frame.probability.data());
    i = (i + 1) % gazes.size();
  }
  state.counters["rays"] = static_cast<double>(renderer.pattern().size());
}
BENCHMARK(BM_AoiRenderFrame)
    ->Arg(32)
    ->Arg(45)  // the default
    ->Arg(64)
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace
