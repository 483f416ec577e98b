#include "engine/gaze/convex_shape.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace intentscope::gaze {

ConvexShape ConvexShape::Box(const Eigen::Vector3d& h) {
  ConvexShape s;
  for (int k = 0; k < 8; ++k) {
    s.vertices_.emplace_back((k & 1 ? 1.0 : -1.0) * h.x(), (k & 2 ? 1.0 : -1.0) * h.y(),
                             (k & 4 ? 1.0 : -1.0) * h.z());
  }
  for (int k = 0; k < 8; ++k) {
    for (int bit : {1, 2, 4}) {
      if (!(k & bit)) s.edges_.emplace_back(k, k | bit);
    }
  }
  // Corner k has bit 0 set for +x, bit 1 for +y, bit 2 for +z.
  s.AddFace({0, 4, 6, 2});  // −x
  s.AddFace({1, 3, 7, 5});  // +x
  s.AddFace({0, 1, 5, 4});  // −y
  s.AddFace({2, 6, 7, 3});  // +y
  s.AddFace({0, 2, 3, 1});  // −z
  s.AddFace({4, 5, 7, 6});  // +z
  return s;
}

ConvexShape ConvexShape::Prism(double corner_radius, double half_height, int sides) {
  ConvexShape s;
  for (int top = 0; top < 2; ++top) {
    for (int k = 0; k < sides; ++k) {
      const double a = 2.0 * std::numbers::pi * k / sides;
      s.vertices_.emplace_back(corner_radius * std::cos(a), corner_radius * std::sin(a),
                               (top ? 1.0 : -1.0) * half_height);
    }
  }
  std::vector<int> bottom, top;
  for (int k = 0; k < sides; ++k) {
    const int next = (k + 1) % sides;
    s.edges_.emplace_back(k, next);
    s.edges_.emplace_back(sides + k, sides + next);
    s.edges_.emplace_back(k, sides + k);
    s.AddFace({k, next, sides + next, sides + k});
    bottom.push_back(sides - 1 - k);
    top.push_back(sides + k);
  }
  s.AddFace(bottom);
  s.AddFace(top);
  return s;
}

void ConvexShape::AddFace(std::initializer_list<int> corners) {
  AddFace(std::vector<int>(corners));
}

void ConvexShape::AddFace(const std::vector<int>& corners) {
  const Eigen::Vector3d& a = vertices_[static_cast<std::size_t>(corners[0])];
  const Eigen::Vector3d& b = vertices_[static_cast<std::size_t>(corners[1])];
  const Eigen::Vector3d& c = vertices_[static_cast<std::size_t>(corners[2])];
  const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
  normal_.push_back(n);
  offset_.push_back(n.dot(a));
  face_vertex_.insert(face_vertex_.end(), corners.begin(), corners.end());
  face_begin_.push_back(face_vertex_.size());
  max_face_size_ = std::max(max_face_size_, corners.size());
}

// Inside every half-space n·(o + t d) ≤ c: faces the ray moves towards bound
// t from above, faces it moves away from bound it from below.
double ConvexShape::Entry(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  double near = -kInfinity, far = kInfinity;
  for (std::size_t f = 0; f < normal_.size(); ++f) {
    const double nd = normal_[f].dot(d);
    const double room = offset_[f] - normal_[f].dot(o);
    if (nd > 0.0) {
      far = std::min(far, room / nd);
    } else if (nd < 0.0) {
      near = std::max(near, room / nd);
    } else if (room < 0.0) {
      return kInfinity;
    }
  }
  return near <= far && near > 0.0 ? near : kInfinity;
}

bool ConvexShape::Contains(const Eigen::Vector3d& p) const {
  for (std::size_t f = 0; f < normal_.size(); ++f) {
    if (normal_[f].dot(p) > offset_[f]) return false;
  }
  return true;
}

}  // namespace intentscope::gaze
