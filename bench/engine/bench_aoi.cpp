// Per-frame AOI rendering for the paper's scene (SPEC §4): the online cost
// paid at 120 Hz by the streaming predictor. Target (issue 4): median ≤ 50 µs
// per frame, single-threaded, default options.
//
// BM_AoiRenderFrame: a seated participant's eye, gaze around every AOI with
// 3 cm of seeded jitter (the scene's initial poses), so the mix of edges,
// occlusions and empty space is that of a real trial; Arg = quadrature_steps
// (12 is the default). BM_AoiRenderRecordedFrame: every 5th frame of one
// participant of the simulated demo study, poses of that frame applied
// (moving grippers, held cylinders interpenetrating their gripper); Arg 0 =
// bounding boxes (the default), 1 = exact shapes.

#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "engine/gaze/aoi_renderer.h"
#include "engine/gaze/trial_poses.h"
#include "engine/scene/scene_json.h"
#include "engine/sim/simulate.h"

namespace {

using intentscope::gaze::AoiOptions;
using intentscope::gaze::AoiRenderer;

intentscope::scene::Scene DemoScene() {
  return intentscope::scene::LoadScene(std::filesystem::path(INTENTSCOPE_SOURCE_DIR) /
                                       "resources/scenes/pick-place-12.json");
}

void BM_AoiRenderFrame(benchmark::State& state) {
  const auto scene = DemoScene();
  AoiOptions options;
  options.quadrature_steps = static_cast<int>(state.range(0));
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
}
BENCHMARK(BM_AoiRenderFrame)
    ->Arg(6)
    ->Arg(12)  // the default
    ->Arg(24)
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

void BM_AoiRenderRecordedFrame(benchmark::State& state) {
  using namespace intentscope;
  static const study::Study study = [] {
    sim::SimulationOptions options;
    options.scene = DemoScene();
    options.participants = 1;
    options.threads = 1;
    return sim::SimulateStudy(options);
  }();
  struct Frame {
    const study::Trial* trial;
    std::size_t index;
  };
  std::vector<Frame> frames;
  for (const auto& block : study.participants.front().blocks) {
    for (const study::Trial& t : block.trials) {
      for (std::size_t f = 0; f < t.FrameCount(); f += 5) {
        if (t.gaze[f].valid) frames.push_back({&t, f});
      }
    }
  }
  AoiOptions options;
  if (state.range(0) == 1) options.shapes = gaze::AoiShapes::kExact;
  AoiRenderer renderer(study.scene, options);
  gaze::TrialPoses poses(study.scene);
  const study::Trial* bound = nullptr;
  std::size_t i = 0;
  for (auto _ : state) {
    const Frame& f = frames[i];
    if (f.trial != bound) {
      poses.Bind(*f.trial, &renderer);
      bound = f.trial;
    }
    poses.Apply(f.index, &renderer);
    const study::GazeSample& g = f.trial->gaze[f.index];
    const auto frame = renderer.Render(g.origin, g.direction);
    benchmark::DoNotOptimize(frame.probability.data());
    i = (i + 1) % frames.size();
  }
}
BENCHMARK(BM_AoiRenderRecordedFrame)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace
