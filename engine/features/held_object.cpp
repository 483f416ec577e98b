#include "engine/features/held_object.h"

namespace intentscope::features {

std::vector<std::array<int, 2>> HeldObjects(const study::Trial& trial) {
  std::vector<std::array<int, 2>> held(trial.FrameCount(), {-1, -1});
  const int objects = static_cast<int>(trial.object_ids.size());
  for (Hand hand : kBothHands) {
    GraspTracker tracker;
    for (std::size_t t = 0; t < trial.FrameCount(); ++t) {
      const study::HandSample& h = trial.hand(hand, t);
      held[t][Index(hand)] = tracker.Update(h.trigger, h.pose.position, objects, [&](int k) -> const Eigen::Vector3d& {
        return trial.ObjectPose(t, static_cast<std::size_t>(k)).position;
      });
    }
  }
  return held;
}

}  // namespace intentscope::features
