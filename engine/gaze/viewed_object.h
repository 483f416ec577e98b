#pragma once

// One scene object as the AOI renderer sees it in one frame: its outline on
// the gaze's tangent plane and what a ray through a tangent-plane point hits
// (docs/AOI.md "Integration").
//
// A ray through tangent-plane point (x, y) has direction D = (x, y, 1) in the
// tangent frame (u, v, g); in the object's frame it starts at `origin` with
// direction basis · D. Distances t are in units of ‖D‖ (equal along one ray,
// which is all the depth comparison needs).

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "engine/gaze/convex_shape.h"
#include "engine/gaze/outline.h"

namespace intentscope::gaze {

struct ViewedObject {
  std::int32_t object = 0;  ///< scene index
  const ConvexShape* shape = nullptr;
  Eigen::Vector3d box_half_extents;  ///< local bounding box of `shape`
  Eigen::Vector3d origin;            ///< eye, object-local
  Eigen::Matrix3d basis;             ///< object_from_tangent rotation
  Eigen::Vector3d centre;            ///< object origin, tangent frame relative to the eye
  Outline outline;

  /// Entry distance of the ray through (x, y), +∞ when it misses.
  double Entry(double x, double y) const { return shape->Entry(origin, basis * Eigen::Vector3d(x, y, 1.0)); }
};

/// Whether two objects' bounding boxes intersect (more than touching): then
/// which of them is in front may change from ray to ray.
bool BoundingBoxesOverlap(const ViewedObject& a, const ViewedObject& b);

/// A straight piece of the visible map that is no outline edge: where the
/// surfaces of two interpenetrating objects meet. `a`, `b` are its ends on
/// the tangent plane, `line` its line w·(x, y, 1) = 0.
struct Crease {
  Eigen::Vector2d a, b;
  Eigen::Vector3d line;
};

/// Working storage of AppendCreases (any content; no allocation once it
/// has held a pair of the largest shapes).
struct CreaseScratch {
  std::vector<Eigen::Vector4d> planes;
  std::vector<Eigen::Vector3d> points;
  std::vector<int> marks;
};

/// Where the surfaces of two convex objects meet: every face of the one with
/// fewer faces clipped to the other, keeping the edges the clipping made.
/// Appends to `creases`.
void AppendCreases(const ViewedObject& a, const ViewedObject& b, std::vector<Crease>* creases, CreaseScratch* scratch);

}  // namespace intentscope::gaze
