#pragma once

// The outline of a convex object seen from the eye, on the gaze's gnomonic
// tangent plane (docs/AOI.md "Integration").
//
// Seen from a point, a convex polyhedron covers exactly the convex hull of
// its vertices' projections (straight 3D edges stay straight in the gnomonic
// plane), so a box's outline is a convex polygon of 4 or 6 of its corners.
// Vertices are given in the tangent frame (u, v, g) relative to the eye;
// the part of the object closer than kNearPlane along g (behind the eye, or
// within a micrometre of it) is clipped off first, which leaves everything
// that can be seen within the cap. Each edge keeps its line as the normal of
// the plane through the eye and the edge's two 3D ends, w·(x, y, 1) = 0 —
// exact even when an end projects far away.
//
// Capacity is fixed at construction; Build does not allocate.

#include <cstddef>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "engine/gaze/convex_shape.h"

namespace intentscope::gaze {

class Outline {
 public:
  static constexpr double kNearPlane = 1e-6;  ///< m along the gaze

  Outline() = default;
  /// Room for the outline of a polyhedron with `max_vertices` vertices and
  /// `max_edges` edges (clipping adds at most one point per edge).
  Outline(std::size_t max_vertices, std::size_t max_edges);

  /// The outline of the convex polyhedron with vertices `vertices` (tangent
  /// frame, eye at the origin, m) and edges `edges` (index pairs). Empty when
  /// nothing lies in front of the near plane or the outline has no area.
  void Build(std::span<const Eigen::Vector3d> vertices, std::span<const std::pair<int, int>> edges);

  /// Build's outline of `shape` (vertices as for Build) from its silhouette
  /// seen from `eye` (the eye in the shape's frame): the edges between a
  /// face the eye sees and one it does not, chained into the loop — no sort,
  /// and only the silhouette's corners projected. The same polygon, from the
  /// same corners in the same order; falls back to Build when part of the
  /// shape is behind the near plane or the silhouette does not close (the
  /// eye in the plane of a face).
  void BuildFromSilhouette(std::span<const Eigen::Vector3d> vertices, const ConvexShape& shape,
                           const Eigen::Vector3d& eye);
  bool empty() const { return size_ < 3; }
  std::size_t size() const { return size_; }
  /// Vertex i (counter-clockwise); edge i runs from vertex i to vertex i + 1.
  const Eigen::Vector2d& vertex(std::size_t i) const { return point_[i]; }
  const Eigen::Vector3d& edge_line(std::size_t i) const { return line_[i]; }
  double min_y() const { return min_y_; }
  double max_y() const { return max_y_; }
  double min_x() const { return min_x_; }
  double max_x() const { return max_x_; }

  /// Where the horizontal line at height y enters and leaves the outline:
  /// (x_left, x_right, left edge, right edge), or nothing when it misses.
  struct Span {
    double x0, x1;
    int edge0, edge1;
  };
  std::optional<Span> SpanAt(double y) const;

 private:
  void Finish(std::size_t corners);

  std::vector<Eigen::Vector2d> candidates_;  ///< projected points before the hull
  std::vector<Eigen::Vector3d> candidates_3d_;
  std::vector<int> order_;
  std::vector<int> hull_;
  std::vector<int> next_;    ///< silhouette: the corner after each vertex, −1 if none
  std::vector<char> front_;  ///< silhouette: whether the eye sees each face
  std::vector<Eigen::Vector2d> point_;
  std::vector<Eigen::Vector3d> line_;
  std::size_t size_ = 0;
  std::size_t bottom_ = 0, top_ = 0;  ///< corners with the least and greatest y
  double min_y_ = 0.0, max_y_ = 0.0, min_x_ = 0.0, max_x_ = 0.0;
};

/// x where the line w·(x, y, 1) = 0 crosses height y (w.x() ≠ 0).
inline double LineX(const Eigen::Vector3d& w, double y) { return -(w.y() * y + w.z()) / w.x(); }

}  // namespace intentscope::gaze
