#include "engine/importers/grasp_derivation.h"

#include <gtest/gtest.h>

namespace intentscope::importers {
namespace {

// A 4 s trial at 100 Hz: the right wrist reaches the object (at x = 0.3) by
// t = 1 s, carries it 0.3 m along y from 1.0 to 2.0 s, lets go, and leaves
// upwards from 2.3 s. The left hand rests far away.
struct Scenario {
  study::Trial trial;
  TrackedObject object;

  Scenario() {
    const int n = 401;
    object.id = "cup";
    object.half_extents = Eigen::Vector3d(0.03, 0.03, 0.05);
    for (int i = 0; i < n; ++i) {
      const double t = i / 100.0;
      trial.time.push_back(t);
      const double carried = std::clamp(t - 1.0, 0.0, 1.0) * 0.3;
      const Eigen::Vector3d cup(0.3, 0.4 + carried, 0.05);
      object.poses.push_back({cup, Eigen::Quaterniond::Identity()});
      Eigen::Vector3d wrist;
      if (t < 1.0)
        wrist = Eigen::Vector3d(0.3 * t, 0.1 + 0.3 * t, 0.15);  // the reach
      else if (t < 2.3)
        wrist = cup + Eigen::Vector3d(0, -0.06, 0.05);
      else
        wrist = cup + Eigen::Vector3d(0, -0.06, 0.05 + (t - 2.3) * 0.5);
      trial.hands[Index(Hand::kRight)].push_back({{wrist, Eigen::Quaterniond::Identity()}, false, true});
      trial.hands[Index(Hand::kLeft)].push_back(
          {{Eigen::Vector3d(-0.5, 0, 0.1), Eigen::Quaterniond::Identity()}, false, true});
    }
  }
};

TEST(GraspDerivationTest, PickUntilTheGraspPlaceUntilTheHandLeaves) {
  Scenario s;
  const PlaceRegion tray{
      "tray", {Eigen::Vector3d(0.3, 0.7, 0.0), Eigen::Quaterniond::Identity()}, Eigen::Vector3d(0.2, 0.2, 0.2)};
  const GraspDerivation d = DeriveGrasps(s.trial, {s.object}, {tray}, GraspRule{});
  ASSERT_EQ(d.grasps.size(), 1u);
  const DerivedGrasp& g = d.grasps[0];
  EXPECT_EQ(g.hand, Hand::kRight);
  EXPECT_EQ(g.place_target, "tray");
  // Moving from 1.0 to 2.0 s, seen through the ±0.05 s speed window.
  EXPECT_NEAR(s.trial.time[g.start], 0.96, 1e-9);
  EXPECT_NEAR(s.trial.time[g.release], 2.04, 1e-9);
  // The wrist rests 0.03 m from the cup's box; rising at 0.5 m/s from 2.3 s
  // it is beyond 0.15 m when 0.5 (t − 2.3) > √(0.15² − 0.03²) = 0.147, t > 2.594.
  EXPECT_NEAR(s.trial.time[g.leaves], 2.60, 1e-9);
  ASSERT_TRUE(g.pick && g.place);
  EXPECT_EQ(g.pick->first, 0u);
  EXPECT_EQ(g.pick->second, g.start);
  EXPECT_EQ(g.place->first, g.start);
  EXPECT_EQ(g.place->second, g.leaves);
  for (std::size_t i = 0; i < s.trial.FrameCount(); ++i) {
    EXPECT_EQ(d.held[Index(Hand::kRight)][i], i >= g.start && i <= g.release) << i;
    EXPECT_FALSE(d.held[Index(Hand::kLeft)][i]);
  }
  EXPECT_NEAR(d.moved[0], 0.3, 1e-12);
}

TEST(GraspDerivationTest, NoRegionNoPlaceAndPickCappedAtMaxDuration) {
  Scenario s;
  GraspRule rule;
  rule.max_pick_duration = 0.5;
  const GraspDerivation d = DeriveGrasps(s.trial, {s.object}, {}, rule);
  ASSERT_EQ(d.grasps.size(), 1u);
  const DerivedGrasp& g = d.grasps[0];
  ASSERT_TRUE(g.pick.has_value());
  EXPECT_NEAR(s.trial.time[g.pick->second] - s.trial.time[g.pick->first], 0.5, 0.011);
  EXPECT_FALSE(g.place.has_value());
  EXPECT_EQ(g.note, "no place regions: no place segment");
}

TEST(GraspDerivationTest, MotionWithoutAHandNearIsNoGrasp) {
  Scenario s;
  for (auto& h : s.trial.hands[Index(Hand::kRight)]) h.pose.position = Eigen::Vector3d(0.5, -0.3, 0.1);
  const GraspDerivation d = DeriveGrasps(s.trial, {s.object}, {}, GraspRule{});
  EXPECT_TRUE(d.grasps.empty());
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_NE(d.notes[0].find("cup moved from"), std::string::npos);
  EXPECT_NE(d.notes[0].find("no wrist within 0.12 m"), std::string::npos);
}

TEST(GraspDerivationTest, NoiseBelowTheSpeedThresholdIsRest) {
  Scenario s;
  // ±0.2 mm jitter on a static object: at the clamped ends of the trial the
  // speed window sees 0.008 m/s for a few frames, shorter than a motion.
  for (std::size_t i = 0; i < s.object.poses.size(); ++i)
    s.object.poses[i].position = Eigen::Vector3d(0.3, 0.4 + (i % 2 ? 0.0002 : -0.0002), 0.05);
  const GraspDerivation d = DeriveGrasps(s.trial, {s.object}, {}, GraspRule{});
  EXPECT_TRUE(d.grasps.empty());
  EXPECT_TRUE(d.notes.empty());
}

TEST(GraspDerivationTest, BadThresholdsAreRefused) {
  Scenario s;
  GraspRule rule;
  rule.grasp_distance = -1;
  EXPECT_THROW(DeriveGrasps(s.trial, {s.object}, {}, rule), std::invalid_argument);
}

}  // namespace
}  // namespace intentscope::importers
