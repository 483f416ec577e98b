#pragma once

// The study data model (SPEC §2): participants → blocks → trials → frames.
// Recordings are immutable once loaded; labels (labels.h) live apart from
// them and never rewrite them.
//
// Streams are stored column-wise per trial (one std::vector per stream, all of
// FrameCount() length, aligned on the trial's frame timeline), which is how
// they are written to disk and how the feature extractors walk them.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "engine/common/hand.h"
#include "engine/scene/scene.h"

namespace intentscope::study {

using scene::Pose;

/// The four block types of the study (SPEC §3).
enum class BlockType {
  kRight,                ///< pick and place with the right hand
  kLeft,                 ///< pick and place with the left hand
  kHandoverRightToLeft,  ///< right picks, hands over, left places
  kHandoverLeftToRight,  ///< left picks, hands over, right places
};

std::string_view ToString(BlockType type);  ///< "right", "left", "handover_rl", "handover_lr"
std::optional<BlockType> ParseBlockType(std::string_view text);
/// The hand that picks / places in a block of this type.
Hand PickingHand(BlockType type);
Hand PlacingHand(BlockType type);

/// One gaze sample in world coordinates. When `valid` is false (blink,
/// tracker loss) origin and direction carry no information.
struct GazeSample {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();      ///< cyclopean eye, m
  Eigen::Vector3d direction = Eigen::Vector3d::UnitY();  ///< unit vector
  bool valid = false;
};

/// One tracked hand (controller) sample; the gripper follows this pose.
struct HandSample {
  Pose pose;             ///< world_from_gripper
  bool trigger = false;  ///< grasp button pressed
  bool valid = false;    ///< tracking valid
};

/// Per-trial metadata (SPEC §2).
struct TrialInfo {
  std::string id;           ///< unique in the study, e.g. "P03-handover_rl-17"
  std::string participant;  ///< participant id
  BlockType block = BlockType::kRight;
  int index = 0;             ///< 0-based position in its block
  std::string pick_target;   ///< scene object id (pickable); "" = none (an imported recording)
  std::string place_target;  ///< scene object id (placeable); "" = none (e.g. a scene without placeables)
  std::string cue_color;     ///< the colour word shown before the trial
};

/// One trial's recording on its frame timeline (120 Hz in the demo study).
/// Invariants (checked by the loader): every stream has FrameCount()
/// entries; `time` is strictly increasing and finite; t = 0 is cue off.
struct Trial {
  TrialInfo info;
  std::vector<double> time;  ///< s
  std::vector<GazeSample> gaze;
  std::vector<Pose> head;
  std::array<std::vector<HandSample>, 2> hands;  ///< indexed by Index(Hand)
  /// Scene ids of the movable objects whose poses are recorded, in column order.
  std::vector<std::string> object_ids;
  /// Frame-major: object_poses[frame * object_ids.size() + k].
  std::vector<Pose> object_poses;

  std::size_t FrameCount() const { return time.size(); }
  const HandSample& hand(Hand h, std::size_t frame) const { return hands[Index(h)][frame]; }
  const Pose& ObjectPose(std::size_t frame, std::size_t k) const { return object_poses[frame * object_ids.size() + k]; }
  /// Column of a movable object in object_ids, if it is recorded.
  std::optional<std::size_t> ObjectColumn(std::string_view id) const;
};

struct Block {
  BlockType type = BlockType::kRight;
  std::vector<Trial> trials;
};

struct Participant {
  std::string id;
  std::vector<Block> blocks;
};

/// A whole study: the scene it was recorded in and every participant's trials.
struct Study {
  std::string name;
  scene::Scene scene;
  double frame_rate = 120.0;  ///< Hz of the aligned frame timeline
  std::vector<Participant> participants;

  std::size_t TrialCount() const;
  /// Finds a trial by id (linear in the number of trials).
  const Trial* FindTrial(std::string_view id) const;
};

}  // namespace intentscope::study
