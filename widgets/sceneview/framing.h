#pragma once

// What the 3D view keeps in view, and where the participant's-eye view looks
// (docs/GUI.md "3D view", Camera). Plain functions of the study's data; no GL.

#include <cstddef>
#include <vector>

#include <QMatrix4x4>
#include <QVector3D>

#include "engine/study/study.h"

namespace intentscope::widgets {

/// world_from_object as a matrix.
QMatrix4x4 toMatrix(const scene::Pose& pose);

/// world_from_object of scene object `index` at `frame` of `trial`: a
/// gripper's tracked pose, a recorded object's pose, else its scene pose
/// (also when `trial` is null or empty). `tracked`, if given, is set to false
/// for a gripper whose tracking is invalid in that frame, else true.
/// Precondition: `index` < scene.size(), `frame` < trial->FrameCount().
QMatrix4x4 objectPoseAt(const scene::Scene& scene, const study::Trial* trial, std::size_t frame, std::size_t index,
                        bool* tracked = nullptr);

/// Which objects a set of framing points covers.
enum class FramingSet {
  kAll,           ///< table (every occluder), cylinders, coasters and both grippers
  kTableObjects,  ///< cylinders and coasters only
};

/// World points (m) that must be in view to show `set`: the eight corners
/// of every such object's bounding box (Shape::size, in its pose) at every
/// 10th frame of `trial` and its last (the scene poses without a trial;
/// a gripper only where it is tracked), plus, for cylinders and coasters, a
/// point 6 cm above the top centre, where its label and the AOI label go.
/// Movable objects and grippers are covered along the whole trial, so a
/// framing holds through the replay.
std::vector<QVector3D> framingPoints(const scene::Scene& scene, const study::Trial* trial, FramingSet set);

/// The participant's-eye camera at one frame, world frame (m, unit vectors).
struct EyePose {
  QVector3D eye;
  QVector3D forward;
  QVector3D up;
  QMatrix4x4 view() const;
};

/// How far the eyes look down in the head during `trial`, degrees (negative
/// = down): the elevation, in the head frame of docs/GUI.md (+y forward, +z
/// up), of the mean of the valid gaze directions mapped into it (head⁻¹ ·
/// direction). The head turns only part of each gaze shift
/// (docs/SIMULATION.md: 15–35 %; Freedman 2008), so its +y points over the
/// table while the eyes look down at it. Without any valid sample: the
/// elevation of the centre of the cylinders' and coasters' scene poses seen
/// from the first head pose (0 if there are none).
/// Precondition: trial.head.size() == trial.FrameCount() > 0.
float eyeElevationInHead(const scene::Scene& scene, const study::Trial& trial);

/// The view at `frame`: from the gaze origin (the head position when the
/// sample is invalid) along head · Rx(elevation) · (0, 1, 0), up head ·
/// Rx(elevation) · (0, 0, 1). The head pose moves, turns and rolls the view;
/// the eyes' mean elevation tilts it down where they look. Their mean
/// left/right offset is left out: it is that of the trial's targets, and the
/// head already turns part of the way towards each.
EyePose eyePoseAt(const study::Trial& trial, std::size_t frame, float elevationDegrees);

/// The smallest vertical field of view (degrees, clamped to [minDegrees,
/// maxDegrees]) of a perspective view with `aspect` (width / height) in
/// which every one of `points` that lies at least 5 cm in front of the
/// camera falls within `fill` (0 < fill ≤ 1) of the half-extents of the
/// viewport, for every camera of `views` (view matrices, camera_from_world;
/// the camera looks along its −z). minDegrees without points.
float fittingVerticalFov(const std::vector<QVector3D>& points, const std::vector<QMatrix4x4>& views, float aspect,
                         float fill, float minDegrees, float maxDegrees);

}  // namespace intentscope::widgets
