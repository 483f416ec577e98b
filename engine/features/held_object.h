#pragma once

// Which object each hand holds, frame by frame, from a recording: when a
// hand's trigger goes down, it holds the nearest movable object whose centre
// lies within kGraspRadius of the gripper; it keeps holding it until the
// trigger goes up. (The recording has no explicit grasp attachment; this is
// what the VR set-up did: a press grasps what is in the gripper.)

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/study/study.h"

namespace intentscope::features {

inline constexpr double kGraspRadius = 0.15;  ///< m, gripper position to object centre at a press

/// held[frame][Index(hand)]: column in trial.object_ids, or −1 when empty-handed.
std::vector<std::array<int, 2>> HeldObjects(const study::Trial& trial);

/// Online form of HeldObjects for one hand: feed frames in order.
class GraspTracker {
 public:
  void Reset() {
    held_ = -1;
    pressed_ = false;
  }
  /// Returns the column of the held object (or −1) after this frame.
  /// `object_positions(k)` gives the current position of movable object k.
  template <typename PositionOf>
  int Update(bool trigger, const Eigen::Vector3d& hand_position, int object_count, PositionOf&& object_positions) {
    if (trigger && !pressed_) {
      double best = kGraspRadius;
      held_ = -1;
      for (int k = 0; k < object_count; ++k) {
        const double d = (object_positions(k) - hand_position).norm();
        if (d < best) {
          best = d;
          held_ = k;
        }
      }
    } else if (!trigger) {
      held_ = -1;
    }
    pressed_ = trigger;
    return held_;
  }

 private:
  int held_ = -1;
  bool pressed_ = false;
};

}  // namespace intentscope::features
