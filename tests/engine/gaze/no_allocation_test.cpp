// CONVENTIONS "no allocation per frame in the online path": counts global
// allocations while rendering recorded frames (held cylinders interpenetrating
// their gripper included). Replacing operator new is global to this test
// binary; it only counts.

#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "engine/gaze/aoi_renderer.h"
#include "engine/gaze/aoi_tracker.h"
#include "engine/gaze/trial_poses.h"
#include "engine/scene/scene_json.h"
#include "engine/sim/simulate.h"
#include "tests/support/shared_data.h"

namespace {
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  ++allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace intentscope::gaze {
namespace {

TEST(AoiNoAllocationTest, RenderingRecordedFramesAllocatesNothing) {
  sim::SimulationOptions options;
  options.scene =
      scene::LoadScene(intentscope::testing::ResourceDir() / "scenes" / "pick-place-12.json");
  options.participants = 1;
  options.trials_per_block = 3;
  options.threads = 1;
  const study::Study study = sim::SimulateStudy(options);
  for (AoiShapes shapes : {AoiShapes::kBoundingBoxes, AoiShapes::kExact}) {
    AoiOptions aoi;
    aoi.shapes = shapes;
    const long at_start = allocations;
    AoiRenderer renderer(study.scene, aoi);
    AoiTracker tracker(&renderer);
    ASSERT_GT(allocations - at_start, 0);  // the counter sees the library's allocations
    TrialPoses poses(study.scene);
    long during = 0;
    std::size_t frames = 0;
    for (const auto& block : study.participants.at(0).blocks) {
      for (const study::Trial& trial : block.trials) {
        poses.Bind(trial, &renderer);  // allocates: once per trial
        tracker.Reset();
        const long before = allocations;
        for (std::size_t f = 0; f < trial.FrameCount(); f += 3) {
          poses.Apply(f, &renderer);
          tracker.Update(trial.time[f], trial.gaze[f]);
          ++frames;
        }
        during += allocations - before;
      }
    }
    EXPECT_GT(frames, 1000u);
    EXPECT_EQ(during, 0) << (shapes == AoiShapes::kExact ? "exact shapes" : "bounding boxes");
  }
}

}  // namespace
}  // namespace intentscope::gaze
