#include "engine/gaze/aoi_tracker.h"

#include <cmath>
#include <vector>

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
  AoiTracker tracker(&renderer_, 120.0);
  ASSERT_EQ(tracker.hold_frames(), 18);
  EXPECT_EQ(tracker.Update(Valid())[0], 1.0);
  for (int k = 1; k <= 18; ++k) {
    EXPECT_EQ(tracker.Update(Invalid())[0], 1.0) << k;
    EXPECT_TRUE(tracker.holding());
  }
  EXPECT_EQ(tracker.Update(Invalid())[0], 0.0);
  EXPECT_FALSE(tracker.holding());
  EXPECT_EQ(tracker.Update(Invalid())[0], 0.0);
  EXPECT_EQ(tracker.Update(Valid())[0], 1.0);
}

TEST_F(AoiTrackerTest, HoldCountsFromTheLastValidSampleNotTheFirstInvalidOne) {
  AoiTracker tracker(&renderer_, 120.0, 0.05);  // 6 frames
  tracker.Update(Valid());
  for (int k = 0; k < 4; ++k) tracker.Update(Invalid());
  tracker.Update(Valid());
  for (int k = 0; k < 6; ++k) EXPECT_EQ(tracker.Update(Invalid())[0], 1.0) << k;
  EXPECT_EQ(tracker.Update(Invalid())[0], 0.0);
}

TEST_F(AoiTrackerTest, InvalidGazeBeforeAnyValidSampleIsZeroAndResetForgets) {
  AoiTracker tracker(&renderer_, 120.0);
  EXPECT_EQ(tracker.Update(Invalid())[0], 0.0);
  tracker.Update(Valid());
  tracker.Reset();
  EXPECT_EQ(tracker.Update(Invalid())[0], 0.0);
}

TEST(AoiTrackerHoldFramesTest, TheFramesWithinTheHoldWholeFramesNotLostToRounding) {
  EXPECT_EQ(AoiTracker::HoldFrames(0.15, 120.0), 18);
  EXPECT_EQ(AoiTracker::HoldFrames(0.15, 60.0), 9);
  EXPECT_EQ(AoiTracker::HoldFrames(0.15, 90.0), 13);  // 13.5: the 14th frame is 156 ms away
  EXPECT_EQ(AoiTracker::HoldFrames(0.15, 100.0), 15);
  EXPECT_EQ(AoiTracker::HoldFrames(0.1, 30.0), 3);  // 0.1 × 30 = 3.0000000000000004
  EXPECT_EQ(AoiTracker::HoldFrames(0.7, 10.0), 7);  // 0.7 × 10 = 6.999999999999999
  EXPECT_EQ(AoiTracker::HoldFrames(0.0, 120.0), 0);
  EXPECT_EQ(AoiTracker::HoldFrames(1e300, 120.0), 1'000'000'000);
  EXPECT_THROW(AoiTracker::HoldFrames(0.15, 0.0), InputError);
  EXPECT_THROW(AoiTracker::HoldFrames(0.15, std::nan("")), InputError);
}

// Frame times as the study loader makes them (start + i / rate): with the
// times compared, an invalid frame exactly `hold` after the last valid one
// was held at about half the positions in a trial and 0 at the others, as
// t_j − t_i fell a rounding error either side of `hold`. Counted in frames,
// every such frame is held and the next one is 0.
TEST_F(AoiTrackerTest, AFrameExactlyOnTheHoldIsHeldWhereverItFalls) {
  for (const double rate : {120.0, 60.0, 100.0}) {
    for (const double start : {-1.25, 0.0, 0.37}) {
      const int hold_frames = static_cast<int>(std::lround(0.15 * rate));
      std::vector<double> time;
      for (int i = 0; i < 1000 + hold_frames + 1; ++i) time.push_back(start + static_cast<double>(i) / rate);
      int apart = 0;  // the case: frames a whole hold apart, more than 0.15 s apart in time
      const auto gap = static_cast<std::size_t>(hold_frames);
      for (std::size_t i = 0; i + gap < time.size(); ++i) apart += time[i + gap] - time[i] > 0.15 ? 1 : 0;
      ASSERT_GT(apart, 0);
      AoiTracker tracker(&renderer_, rate, 0.15);
      int held_at_boundary = 0, zero_after = 0;
      const int trials = 1000;
      for (int i = 0; i < trials; ++i) {
        tracker.Reset();
        tracker.Update(Valid());  // frame i
        for (int k = 1; k < hold_frames; ++k) tracker.Update(Invalid());
        held_at_boundary += tracker.Update(Invalid())[0] == 1.0 ? 1 : 0;  // frame i + hold_frames
        zero_after += tracker.Update(Invalid())[0] == 0.0 ? 1 : 0;
      }
      EXPECT_EQ(held_at_boundary, trials) << rate << " Hz, start " << start;
      EXPECT_EQ(zero_after, trials) << rate << " Hz, start " << start;
    }
  }
}

TEST_F(AoiTrackerTest, RejectsNegativeHoldAndABadFrameRate) {
  EXPECT_THROW(AoiTracker(&renderer_, 120.0, -0.1), InputError);
  EXPECT_THROW(AoiTracker(&renderer_, -120.0), InputError);
}

}  // namespace
}  // namespace intentscope::gaze
