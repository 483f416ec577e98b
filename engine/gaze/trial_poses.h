#pragma once

// Poses of the scene's objects at one frame of a recorded trial, pushed into
// an AoiRenderer: grippers (ObjectKind::kHand) take the tracked pose of their
// hand (HandSample::pose is world_from_gripper, the gripper box centred
// there); every other object whose id is a recorded movable-object column of
// the trial (Trial::object_ids) takes that column's pose; all others keep
// their initial scene pose. A frame where a hand's tracking is invalid keeps
// that gripper at its last valid pose in the trial (initially its scene pose).
//
// Bind once per trial (allocates the column map), then Apply per frame (no
// allocation).

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "engine/gaze/aoi_renderer.h"
#include "engine/scene/scene.h"
#include "engine/study/study.h"

namespace intentscope::gaze {

class TrialPoses {
 public:
  explicit TrialPoses(const scene::Scene& scene);

  /// Maps `trial`'s columns to scene objects and resets `renderer` to the
  /// initial poses. `trial` must outlive the Apply calls. Ids in
  /// trial.object_ids that are not in the scene are ignored.
  void Bind(const study::Trial& trial, AoiRenderer* renderer);

  /// Sets every movable object's pose at `frame` (< trial.FrameCount()).
  void Apply(std::size_t frame, AoiRenderer* renderer) const;

  /// The online form: maps movable-object columns `object_ids` (allocates)
  /// and resets `renderer`; then ApplyFrame per frame with that frame's
  /// object poses (in column order) and hand samples (no allocation).
  void BindColumns(std::span<const std::string> object_ids, AoiRenderer* renderer);
  void ApplyFrame(std::span<const scene::Pose> object_poses, const std::array<study::HandSample, 2>& hands,
                  AoiRenderer* renderer) const;

 private:
  const scene::Scene* scene_;
  const study::Trial* trial_ = nullptr;
  std::vector<std::pair<std::size_t, std::size_t>> columns_;  ///< (scene index, trial column)
  std::array<std::optional<std::size_t>, 2> hand_index_;      ///< scene index per hand
};

}  // namespace intentscope::gaze
