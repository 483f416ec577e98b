#include "engine/gaze/trial_poses.h"

#include <gtest/gtest.h>

#include "tests/engine/gaze/gaze_test_scenes.h"

namespace intentscope::gaze {
namespace {

using scene::ObjectKind;
using testing::Box;

TEST(TrialPosesTest, HeldObjectAndGripperFollowTheRecording) {
  auto hand = Box("hand_right", ObjectKind::kHand, {5, 5, 5}, {0.08, 0.08, 0.14});
  hand.hand = Hand::kRight;
  const scene::Scene scene = testing::MakeScene({Box("a", ObjectKind::kPickable, {0, 1, 0}, {0.1, 0.1, 0.1}), hand});
  study::Trial trial;
  trial.time = {0.0, 1.0 / 120, 2.0 / 120};
  trial.gaze.resize(3);
  trial.head.resize(3);
  trial.object_ids = {"a", "not_in_scene"};
  trial.object_poses.resize(6);
  trial.object_poses[2].position = {-1, 1, 0};  // frame 1: "a" moved left
  for (auto& side : trial.hands) side.resize(3);
  for (std::size_t f = 0; f < 3; ++f) {
    trial.object_poses[2 * f].position = f == 1 ? Eigen::Vector3d(-1, 1, 0) : Eigen::Vector3d(0, 1, 0);
    trial.hands[Index(Hand::kRight)][f].pose.position = {1, 1, 0};
    trial.hands[Index(Hand::kRight)][f].valid = f != 2;
  }
  AoiRenderer renderer(scene);
  TrialPoses poses(scene);
  poses.Bind(trial, &renderer);
  const std::size_t a = *renderer.AoiIndexOf("a");
  const std::size_t h = *renderer.AoiIndexOf("hand_right");
  const Eigen::Vector3d eye = Eigen::Vector3d::Zero();

  poses.Apply(0, &renderer);
  EXPECT_EQ(renderer.Render(eye, {0, 1, 0}).probability[a], 1.0);
  EXPECT_EQ(renderer.Render(eye, {1, 1, 0}).probability[h], 1.0);
  poses.Apply(1, &renderer);
  EXPECT_EQ(renderer.Render(eye, {0, 1, 0}).probability[a], 0.0);
  EXPECT_EQ(renderer.Render(eye, {-1, 1, 0}).probability[a], 1.0);
  poses.Apply(2, &renderer);  // hand tracking lost: the gripper stays where it was
  EXPECT_EQ(renderer.Render(eye, {1, 1, 0}).probability[h], 1.0);
  EXPECT_EQ(renderer.Render(eye, {0, 1, 0}).probability[a], 1.0);
}

}  // namespace
}  // namespace intentscope::gaze
