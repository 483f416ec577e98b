#pragma once

// Grasps and pick/place segments derived from object and wrist motion, for
// recordings without a grasp trigger or labels (HOT3D; issue 21,
// docs/IMPORT.md "Derived grasps"). On the trial's frame timeline:
//
//  speed(o, i)  = |c_o(i+k) − c_o(i−k)| / (t(i+k) − t(i−k)), k = round(speed_window · rate / 2),
//                 clamped to the trial (c_o: the object's centre);
//  motion       = a run of frames with speed > moving_speed; runs closer than
//                 rest_duration are one motion; motions shorter than
//                 min_motion_duration are dropped (tracking noise);
//  near(h, o, i)= hand h valid and its wrist within grasp_distance of the
//                 object (of its box, 0 inside, when it has one; else of its
//                 centre);
//  grasp        = per motion, the hand near the object in the most of its
//                 frames holds it from the first such frame (grasp start)
//                 to the motion's last frame (release); a motion with no hand
//                 near is no grasp (reported);
//  hand leaves  = the first frame after the release where the wrist is
//                 invalid or farther than release_distance (else the trial's end);
//  pick segment = [max(trial start, grasp start − max_pick_duration, the
//                 hand's previous segment end), grasp start], if not empty;
//  place segment= [grasp start, hand leaves], when the object's centre rests
//                 (at the frame after the release) inside a place region.
//
// A hand already holding an object (its grasp overlaps an earlier grasp of
// the same hand) gets no segments for the later one (reported).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "engine/common/hand.h"
#include "engine/scene/scene.h"
#include "engine/study/study.h"

namespace intentscope::importers {

/// Thresholds of the grasp rule (defaults chosen on the HOT3D excerpt: its
/// static objects' speed stays ≤ 2 mm/s, the carried coffee pot's 7–62 mm/s,
/// the holding wrist is 8 cm from the pot's origin and the other ≥ 19 cm away
/// from every object).
struct GraspRule {
  double speed_window = 0.1;         ///< s, centred window of the speed estimate
  double moving_speed = 0.005;       ///< m/s, faster = moving
  double rest_duration = 0.25;       ///< s, a pause at least this long ends a motion
  double min_motion_duration = 0.1;  ///< s, shorter motions are ignored
  double grasp_distance = 0.12;      ///< m, wrist to the object's box (or centre)
  double release_distance = 0.15;    ///< m, the hand has left the object beyond this
  double max_pick_duration = 2.0;    ///< s, the longest pick segment before a grasp
};

/// One object's track on the frame timeline.
struct TrackedObject {
  std::string id;
  std::vector<scene::Pose> poses;               ///< per frame; the pose of the box centre (or the object origin)
  std::optional<Eigen::Vector3d> half_extents;  ///< m, of its box in the pose's frame; nullopt: distances to the centre
  bool labelable = true;                        ///< a pickable scene object (may be a pick target)
};

/// A named place region: an oriented box.
struct PlaceRegion {
  std::string id;
  scene::Pose pose;                                ///< centre and orientation
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< m, full edge lengths
};

struct DerivedGrasp {
  Hand hand = Hand::kLeft;
  std::size_t object = 0;                                    ///< index into the objects given
  std::size_t start = 0;                                     ///< frame: grasp start
  std::size_t release = 0;                                   ///< frame: last moving frame
  std::size_t leaves = 0;                                    ///< frame: the hand has left (or the last frame)
  std::string place_target;                                  ///< region containing the object at rest; "" = none
  std::optional<std::pair<std::size_t, std::size_t>> pick;   ///< frames of the pick segment
  std::optional<std::pair<std::size_t, std::size_t>> place;  ///< frames of the place segment
  std::string note;                                          ///< why a segment is missing
};

struct GraspDerivation {
  std::vector<DerivedGrasp> grasps;       ///< by start frame
  std::array<std::vector<bool>, 2> held;  ///< [Index(hand)][frame]: holding something
  std::vector<double> moved;              ///< per object: m, largest displacement of its centre from frame 0
  std::vector<std::string> notes;         ///< motions without a hand, overlapping grasps
};

/// Derives the grasps of one trial from `trial.time` and `trial.hands`
/// (wrist positions and validity) and the objects' tracks; `regions` are the
/// place regions. Throws std::invalid_argument for a negative or non-finite
/// threshold or tracks of another length than the trial.
GraspDerivation DeriveGrasps(const study::Trial& trial, const std::vector<TrackedObject>& objects,
                             const std::vector<PlaceRegion>& regions, const GraspRule& rule);

/// The rule with its thresholds in one line (for import.json and the summary).
std::string DescribeRule(const GraspRule& rule);

}  // namespace intentscope::importers
