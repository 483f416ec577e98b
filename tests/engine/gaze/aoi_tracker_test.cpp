#include "engine/gaze/aoi_tracker.h"

#include <gtest/gtest.h>

#include "engine/common/input_error.h"
#include "tests/engine/gaze/gaze_test_scenes.h"

namespace intentscope::gaze {
namespace {

using scene::ObjectKind;
using testing::Box;
using testing::MakeScene;

study::GazeSample Valid() {
  study::GazeSample g;
  g.origin = Eigen::Vector3d::Zero();
  g.direction = Eigen::Vector3d::UnitY();
  g.valid = true;
  return g;
}

study::GazeSample Invalid() { return study::GazeSample{}; }

class AoiTrackerTest : public ::testing::Test {
 protected:
  AoiRenderer renderer_{MakeScene({Box("a", ObjectKind::kPickable, {0, 1, 0}, {0.2, 0.2, 0.2})})};
};

TEST_F(AoiTrackerTest, HoldsTheLastValidValuesFor150msThenZero) {
  AoiTracker tracker(&renderer_);
  EXPECT_EQ(tracker.Update(0.0, Valid())[0], 1.0);
  EXPECT_EQ(tracker.Update(0.1, Invalid())[0], 1.0);
  EXPECT_TRUE(tracker.holding());
  EXPECT_EQ(tracker.Update(0.15, Invalid())[0], 1.0);
  EXPECT_EQ(tracker.Update(0.1501, Invalid())[0], 0.0);
  EXPECT_FALSE(tracker.holding());
  EXPECT_EQ(tracker.Update(0.3, Valid())[0], 1.0);
}

TEST_F(AoiTrackerTest, HoldCountsFromTheLastValidSampleNotTheFirstInvalidOne) {
  AoiTracker tracker(&renderer_, 0.05);
  tracker.Update(0.0, Valid());
  EXPECT_EQ(tracker.Update(0.06, Invalid())[0], 0.0);
}

TEST_F(AoiTrackerTest, InvalidGazeBeforeAnyValidSampleIsZeroAndResetForgets) {
  AoiTracker tracker(&renderer_);
  EXPECT_EQ(tracker.Update(0.0, Invalid())[0], 0.0);
  tracker.Update(0.01, Valid());
  tracker.Reset();
  EXPECT_EQ(tracker.Update(0.02, Invalid())[0], 0.0);
}

TEST_F(AoiTrackerTest, RejectsNegativeHold) {
  EXPECT_THROW(AoiTracker(&renderer_, -0.1), InputError);
}

}  // namespace
}  // namespace intentscope::gaze
