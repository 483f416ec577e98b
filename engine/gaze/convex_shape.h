#pragma once

// A convex polyhedron in an object's local frame: the shape the AOI renderer
// gives each object (its bounding box, or a prism for an exact cylinder).
// Faces are half-spaces n·x ≤ c with outward unit normals n; each face keeps
// its corners counter-clockwise seen from outside.

#include <cstddef>
#include <initializer_list>
#include <span>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

namespace intentscope::gaze {

class ConvexShape {
 public:
  /// The box [−h, h] (half extents h > 0).
  static ConvexShape Box(const Eigen::Vector3d& half_extents);
  /// A prism of `sides` sides about the local z axis, |z| ≤ half_height,
  /// corners at `corner_radius`.
  static ConvexShape Prism(double corner_radius, double half_height, int sides);

  std::span<const Eigen::Vector3d> vertices() const { return vertices_; }
  std::span<const std::pair<int, int>> edges() const { return edges_; }
  /// The two faces at edge e: (the face whose counter-clockwise corners run
  /// first → second, the face that runs second → first).
  std::pair<int, int> edge_faces(std::size_t e) const { return edge_faces_[e]; }
  std::size_t face_count() const { return normal_.size(); }
  const Eigen::Vector3d& normal(std::size_t f) const { return normal_[f]; }
  double offset(std::size_t f) const { return offset_[f]; }
  std::span<const int> face(std::size_t f) const {
    return std::span<const int>(face_vertex_).subspan(face_begin_[f], face_begin_[f + 1] - face_begin_[f]);
  }
  std::size_t max_face_size() const { return max_face_size_; }
  /// A prism's side count (its side face k spans the corner angles 2πk/n to
  /// 2π(k + 1)/n about the local z axis; the bottom and top faces follow),
  /// 0 for any other shape; and its corners' distance from the axis.
  int prism_sides() const { return sides_; }
  double prism_corner_radius() const { return corner_radius_; }

  /// Entry distance t > 0 of the ray o + t d, or +∞ when it misses or
  /// starts inside. For a prism, O(1) faces are tested unless the ray's line
  /// passes within a hair of a side corner; the result is the same number.
  double Entry(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const;
  bool Contains(const Eigen::Vector3d& p) const;

 private:
  double EveryFaceEntry(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const;
  bool PrismEntry(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double* entry) const;
  void AddFace(std::initializer_list<int> corners);
  void AddFace(const std::vector<int>& corners);
  void FindEdgeFaces();

  std::vector<Eigen::Vector3d> vertices_;
  std::vector<std::pair<int, int>> edges_;
  std::vector<std::pair<int, int>> edge_faces_;
  std::vector<Eigen::Vector3d> normal_;
  std::vector<double> offset_;
  std::vector<int> face_vertex_;
  std::vector<std::size_t> face_begin_{0};
  std::size_t max_face_size_ = 0;
  int sides_ = 0;                               // prism only
  double corner_radius_ = 0.0, apothem_ = 0.0;  // apothem_: the side faces' distance from the axis
};

}  // namespace intentscope::gaze
