#pragma once

// HOT3D / Project Aria recordings (issue 21; docs/IMPORT.md "HOT3D"; the
// conventions are those of ../shared/datasets/hot3d_sample/FORMAT.md). One
// recording folder (metadata.json, headset_trajectory.csv,
// dynamic_objects.csv, umetrack_hand_pose_trajectory.jsonl, mps/…) becomes a
// study with one participant and one trial:
//
//  - head: the headset pose T_world_device carried to the central pupil frame
//    (CPF), its axes renamed to the study's head axes (x right, y forward, z up);
//  - gaze: MPS eye gaze (personalized when present, else general), the
//    cyclopean ray from the CPF origin (midway between the eyes) towards the
//    vergence point, direction normalize((tan yaw_L + tan yaw_R)/2, tan pitch, 1)
//    in CPF, put in the world through T_device_cpf (CAD values, DVT-S or
//    DVT-L) and the headset pose at the gaze time — the MPS clock converted
//    to HOT3D's by the clock offset (derived from the closed-loop trajectory
//    as FORMAT.md §1 does, or given);
//  - hands: the UmeTrack wrists (T_world_wrist), "0" left, "1" right; a
//    missing hand pose is an invalid sample;
//  - objects: T_world_object carried to the centre of the object's box, the
//    bounds of its GLB mesh (assimp); an object without a mesh gets a box from
//    the options, or is left out of the scene (reported, never guessed);
//  - roles: pickable = in options.pickable, or (when that is empty) moved more
//    than options.moved_distance; the other objects occlude; placeables = the
//    options' place regions (none: no place intentions, the summary says so);
//  - trigger and labels: derived by the grasp rule (grasp_derivation.h), the
//    labels marked as derived (ImportSummary::labels_derived, import.json);
//    the block is "left" or "right" by the hand of the first grasp ("right"
//    without one), the trial's pick and place targets those of its first
//    grasp of a pickable scene object ("" without one).
//
// Streams keep their own rates (gaze 10 Hz, poses 30 Hz) and are aligned onto
// a frame timeline at options.frame_rate from the first frame every ground-
// truth stream covers (trial time 0) to the last.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/importers/grasp_derivation.h"
#include "engine/importers/import_result.h"

namespace intentscope::importers {

/// The Aria hardware subtype, which fixes the CAD CPF → device translation.
enum class AriaSubtype { kDvtS, kDvtL };
enum class GazeModel { kAuto, kPersonalized, kGeneral };  ///< kAuto: personalized when present
enum class WorldFrame {
  kAligned,  ///< z up kept; +y = the wearer's mean forward; origin below the mean eye position at the lowest object
             ///< bottom
  kHot3d,    ///< HOT3D's world as it is
};

struct Hot3dOptions {
  /// Folder of the <object uid>.glb meshes and instance.json; empty: the first
  /// of <recording>/../../object_library and <recording>/../object_library that exists.
  std::filesystem::path object_library;
  AriaSubtype device = AriaSubtype::kDvtS;
  GazeModel gaze = GazeModel::kAuto;
  /// device_time_ns − timecode_ns; nullopt: derived from
  /// mps/slam/closed_loop_trajectory.csv (the median offset of the headset
  /// poses found there, matched by position within clock_match_tolerance).
  std::optional<std::int64_t> clock_offset_ns;
  double clock_match_tolerance = 1e-6;  ///< m
  /// s: a gaze sample more than this outside the headset trajectory's time
  /// range is an error (a wrong clock offset).
  double gaze_time_tolerance = 0.1;
  double frame_rate = 120.0;  ///< Hz of the study's frame timeline
  WorldFrame world = WorldFrame::kAligned;
  /// Boxes (full edge lengths, m, in the object's frame, centred at its
  /// origin) by instance name, for objects without a mesh; then default_object_box.
  std::map<std::string, Eigen::Vector3d> object_boxes;
  std::optional<Eigen::Vector3d> default_object_box;
  std::vector<std::string> pickable;  ///< instance names; empty = every object that moved
  double moved_distance = 0.005;      ///< m: an object whose centre leaves its first position by more moved
  /// Place regions in HOT3D world coordinates (m): id, centre, orientation, size.
  std::vector<PlaceRegion> place_regions;
  Eigen::Vector3d hand_box = Eigen::Vector3d::Constant(0.1);  ///< m: the grippers' AOI box, centred at the wrist
  double quaternion_tolerance = 1e-3;  ///< a pose quaternion whose norm is off 1 by more is an error
  GraspRule grasp;                     ///< thresholds of the derived grasps and segments
};

/// Checks what does not depend on the recording: the frame rate (1–10000
/// Hz), the tolerances, and every box and region size > 0 m (a region with
/// a name and a finite centre). Throws intentscope::InputError (file
/// "<options>", the field, e.g. "object_boxes: box of 'coffee_pot': expected
/// three sizes > 0 m"). ReadHot3d runs it first; a front end runs it to
/// refuse bad input before an import starts. Names the recording must have
/// (object boxes, pickables, region names) are checked by ReadHot3d.
void CheckHot3dOptions(const Hot3dOptions& options);

/// Reads the recording folder `recording` into memory. Throws
/// intentscope::InputError naming file, line, column and field for a missing
/// or malformed file, a non-unit quaternion, a time going backwards, a gaze
/// sample outside the headset trajectory, a clock offset that cannot be
/// derived, a mesh that does not load, an option naming an unknown object.
/// Returns with summary.cancelled when `cancel` turns true.
ImportedStudy ReadHot3d(const std::filesystem::path& recording, const Hot3dOptions& options = {},
                        const ImportProgress& progress = {}, const std::atomic<bool>* cancel = nullptr);

/// ReadHot3d, then WriteImportedStudy(…, out, write).
ImportSummary ImportHot3d(const std::filesystem::path& recording, const std::filesystem::path& out,
                          const Hot3dOptions& options = {}, const WriteOptions& write = {},
                          const ImportProgress& progress = {}, const std::atomic<bool>* cancel = nullptr);

}  // namespace intentscope::importers
