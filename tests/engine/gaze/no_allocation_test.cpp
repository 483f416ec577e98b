// CONVENTIONS "no allocation per frame in the online path": counts global
// allocations while rendering recorded frames (held cylinders interpenetrating
// their gripper included), with the test binary's counting operator new
// (tests/support/allocation_counter.h).

#include <gtest/gtest.h>

#include "engine/gaze/aoi_renderer.h"
#include "engine/gaze/aoi_tracker.h"
#include "engine/gaze/trial_poses.h"
#include "engine/scene/scene_json.h"
#include "engine/sim/simulate.h"
#include "tests/support/allocation_counter.h"
#include "tests/support/shared_data.h"

namespace intentscope::gaze {
namespace {

using intentscope::testing::AllocationCount;

TEST(AoiNoAllocationTest, RenderingRecordedFramesAllocatesNothing) {
  sim::SimulationOptions options;
  options.scene = scene::LoadScene(intentscope::testing::ResourceDir() / "scenes" / "pick-place-12.json");
  options.participants = 1;
  options.trials_per_block = 3;
  options.threads = 1;
  const study::Study study = sim::SimulateStudy(options);
  for (AoiShapes shapes : {AoiShapes::kBoundingBoxes, AoiShapes::kExact}) {
    AoiOptions aoi;
    aoi.shapes = shapes;
    const long at_start = AllocationCount();
    AoiRenderer renderer(study.scene, aoi);
    AoiTracker tracker(&renderer, study.frame_rate);
    ASSERT_GT(AllocationCount() - at_start, 0);  // the counter sees the library's allocations
    TrialPoses poses(study.scene);
    long during = 0;
    std::size_t frames = 0;
    for (const auto& block : study.participants.at(0).blocks) {
      for (const study::Trial& trial : block.trials) {
        poses.Bind(trial, &renderer);  // allocates: once per trial
        tracker.Reset();
        const long before = AllocationCount();
        for (std::size_t f = 0; f < trial.FrameCount(); f += 3) {
          poses.Apply(f, &renderer);
          tracker.Update(trial.gaze[f]);
          ++frames;
        }
        during += AllocationCount() - before;
      }
    }
    EXPECT_GT(frames, 1000u);
    EXPECT_EQ(during, 0) << (shapes == AoiShapes::kExact ? "exact shapes" : "bounding boxes");
  }
}

}  // namespace
}  // namespace intentscope::gaze
