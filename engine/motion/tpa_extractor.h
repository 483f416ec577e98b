#pragma once

// Target Path Analysis (SPEC §5; paper §III-C): per frame, how likely each
// target is the goal of one hand's current motion.
//
// Targets, in scene order: every pickable, every placeable, and the other
// hand's gripper (kinds kPickable, kPlaceable, and the kHand object of the
// other side, as they appear in the scene file; the acting hand's own gripper
// and occluders are never targets). `target_ids()` lists them.
//
// Per frame, with the constant-velocity Kalman filter's p, v, P (kalman
// filter header) and for each target o and approach point a ∈ AP(o):
//   AP: top  — top of o's (oriented) bounding box, approached along −z;
//       side — o's centre, along the hand's horizontal velocity (skipped
//              when the horizontal speed is below `still_speed`);
//       line — o's centre, along the straight line from the hand.
//   spline: Hobby segment (tension `tension`) from p with tangent v̂ (or
//       towards a when |v| < still_speed) to a with a's direction, sampled
//       at n = 8 points of equal arc length (j = 1..8, the 8th is a).
//   horizon: T = clamp(length / max(|v|, horizon_min_speed), horizon_min,
//       horizon_max); the hand at τ_j = j·T/8 is N(p + τ_j v, Σ_pp(τ_j)).
//   spline point j: N(s_j, σ_j² I), σ_j = σ_hand + (σ_target − σ_hand)·j/8.
//   z_{o,a} = Σ_j w_j · D_B(hand_j, spline_j), w_j = 2 − cos θ_j, θ_j between
//       the hand's predicted direction (v̂, or the start tangent when still)
//       and the spline tangent at j.
//   z_o = min over a;  in a place phase (the hand holds object h):
//       z_h = held_object_margin · max_{o≠h} z_o.
//   TPA(o) = softmax(−z̃ / temperature), z̃_o = z_o / max_k z_k.
// Before the first valid hand sample of a trial, and after more than
// `max_coast` s without one, every TPA is 0 (no prediction). All values are
// finite. Parameters and defaults: docs/FEATURES.md, "TPA".
//
// Online use: Update() does not allocate (storage is sized at construction).

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/common/hand.h"
#include "engine/motion/constant_velocity_kalman.h"
#include "engine/motion/hobby_spline.h"
#include "engine/scene/scene.h"

namespace intentscope::motion {

inline constexpr int kTpaPoints = 8;  ///< n of SPEC §5
enum class ApproachKind { kTop = 0, kSide = 1, kLine = 2 };
inline constexpr int kApproachKinds = 3;

struct TpaParams {
  KalmanNoise kalman;
  double temperature = 0.05;         ///< softmax temperature over z̃
  double tension = 1.0;              ///< Hobby tension of every spline
  double still_speed = 0.05;         ///< m/s; below it the hand counts as still
  double horizon_min_speed = 0.10;   ///< m/s; speed floor of T = length / speed
  double horizon_min = 0.10;         ///< s
  double horizon_max = 1.50;         ///< s
  double sigma_target = 0.01;        ///< m, spline point std at the approach point (j = 8)
  double sigma_hand = 0.05;          ///< m, spline point std extrapolated to the hand (j = 0)
  double held_object_margin = 1.01;  ///< z_held = margin · max other z (place phase)
  double max_coast = 0.25;           ///< s of hand-tracking loss bridged by prediction
};

/// One frame of input for one hand.
struct TpaFrame {
  double time = 0.0;                                        ///< s, strictly increasing within a trial
  Eigen::Vector3d hand_position = Eigen::Vector3d::Zero();  ///< m, world
  bool hand_valid = false;
  /// Poses of the movable objects this frame, in the column order passed to
  /// Reset (a study::Trial's object_ids); targets not among them keep their
  /// scene pose. May be empty.
  std::span<const scene::Pose> object_poses;
  Eigen::Vector3d other_hand_position = Eigen::Vector3d::Zero();  ///< m, world
  bool other_hand_valid = false;                                  ///< if false, the last valid position is kept
  std::optional<std::size_t> held_object;                         ///< scene index of the object in this hand
};

/// The best approach of one target in the last frame (for drawing).
struct TpaTargetPath {
  bool valid = false;
  ApproachKind approach = ApproachKind::kLine;
  double horizon = 0.0;                                      ///< T, s
  CubicBezier3d segment;                                     ///< the Hobby spline, m
  std::array<Eigen::Vector3d, kTpaPoints> spline;            ///< sample points j = 1..8
  std::array<Eigen::Vector3d, kTpaPoints> tangent;           ///< unit spline tangents there
  std::array<Eigen::Vector3d, kTpaPoints> hand;              ///< predicted hand at τ_j
  Eigen::Vector3d hand_direction = Eigen::Vector3d::Zero();  ///< v̂ (or the start tangent)
};

class TpaExtractor {
 public:
  /// Throws intentscope::InputError when a parameter is out of range (field
  /// named) or the scene has no target.
  TpaExtractor(const scene::Scene& scene, Hand hand, const TpaParams& params = {});

  Hand hand() const { return hand_; }
  std::size_t target_count() const { return target_ids_.size(); }
  const std::vector<std::string>& target_ids() const { return target_ids_; }
  const std::vector<std::size_t>& target_scene_indices() const { return target_scene_indices_; }
  /// Target index of a scene object, if it is a target.
  std::optional<std::size_t> TargetOf(std::size_t scene_index) const;
  const TpaParams& params() const { return params_; }

  /// Starts a trial. `object_columns`: ids of the movable objects whose poses
  /// each frame carries (unknown ids are ignored). Does not allocate.
  void Reset(std::span<const std::string> object_columns = {});

  /// Processes one frame; returns TPA(o) for every target (sums to 1, or all
  /// 0 without a prediction), valid until the next call. Throws
  /// intentscope::InputError when time does not increase or a position is
  /// not finite.
  std::span<const double> Update(const TpaFrame& frame);

  std::span<const double> tpa() const { return tpa_; }
  /// z_o of the last frame (after the place-phase rule); 0 without a prediction.
  std::span<const double> distances() const { return z_; }
  bool has_prediction() const { return has_prediction_; }
  const ConstantVelocityKalman& filter() const { return filter_; }
  /// Best approach per target in the last frame (valid only with a prediction),
  /// for the 3D view: the spline to every target (`spline`, `segment`) and the
  /// Kalman-predicted hand path over that target's horizon (`hand`); the
  /// leading target's `hand` is "the" predicted hand path.
  std::span<const TpaTargetPath> paths() const { return paths_; }

 private:
  // One spline of the frame: all are built first, so that their arc-length
  // tables can be computed in one batch (ArcLengthTables).
  struct Approach {
    std::size_t target = 0;
    ApproachKind kind = ApproachKind::kLine;
    Eigen::Vector3d depart = Eigen::Vector3d::Zero();  ///< the spline's start direction
  };
  void ComputeDistances(const TpaFrame& frame);

  Hand hand_;
  TpaParams params_;
  ConstantVelocityKalman filter_;
  std::vector<std::string> target_ids_;
  std::vector<std::size_t> target_scene_indices_;
  std::vector<std::optional<std::size_t>> target_of_scene_;
  std::vector<scene::Pose> scene_poses_;       ///< initial pose per target
  std::vector<Eigen::Vector3d> half_extents_;  ///< local half extents per target
  std::vector<int> column_of_target_;          ///< −1: not in the frame's poses
  std::optional<std::size_t> other_hand_target_;
  Eigen::Vector3d other_hand_position_ = Eigen::Vector3d::Zero();
  std::optional<double> last_time_;
  double last_valid_time_ = 0.0;
  bool has_prediction_ = false;
  std::vector<double> z_;
  std::vector<double> tpa_;
  std::vector<TpaTargetPath> paths_;
  // Per-frame scratch, kApproachKinds per target, sized at construction.
  std::vector<Approach> approaches_;
  std::vector<CubicBezier3d> segments_;
  std::vector<ArcLengthTable> tables_;
};

}  // namespace intentscope::motion
