#include "engine/gaze/convex_shape.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace intentscope::gaze {

ConvexShape ConvexShape::Box(const Eigen::Vector3d& h) {
  ConvexShape s;
  for (int k = 0; k < 8; ++k) {
    s.vertices_.emplace_back((k & 1 ? 1.0 : -1.0) * h.x(), (k & 2 ? 1.0 : -1.0) * h.y(), (k & 4 ? 1.0 : -1.0) * h.z());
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
  s.FindEdgeFaces();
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
  s.sides_ = sides;
  s.corner_radius_ = corner_radius;
  s.apothem_ = corner_radius * std::cos(std::numbers::pi / sides);
  s.FindEdgeFaces();
  return s;
}

void ConvexShape::FindEdgeFaces() {
  std::vector<std::vector<std::size_t>> at_vertex(vertices_.size());
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    at_vertex[static_cast<std::size_t>(edges_[e].first)].push_back(e);
    at_vertex[static_cast<std::size_t>(edges_[e].second)].push_back(e);
  }
  edge_faces_.assign(edges_.size(), {-1, -1});
  for (std::size_t f = 0; f < face_count(); ++f) {
    const std::span<const int> corners = face(f);
    for (std::size_t i = 0; i < corners.size(); ++i) {
      const int a = corners[i], b = corners[(i + 1) % corners.size()];
      for (std::size_t e : at_vertex[static_cast<std::size_t>(a)]) {
        if (edges_[e] == std::pair(a, b)) edge_faces_[e].first = static_cast<int>(f);
        if (edges_[e] == std::pair(b, a)) edge_faces_[e].second = static_cast<int>(f);
      }
    }
  }
}

void ConvexShape::AddFace(std::initializer_list<int> corners) { AddFace(std::vector<int>(corners)); }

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

namespace {

// One face's bound on the ray o + t d: inside the half-space n·x ≤ c for t
// beyond `near` (a face the ray moves towards) or before `far`; false when
// the ray runs parallel to the face outside it.
inline bool Bound(const Eigen::Vector3d& n, double c, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double& near,
                  double& far) {
  const double nd = n.dot(d);
  const double room = c - n.dot(o);
  if (nd > 0.0) {
    far = std::min(far, room / nd);
  } else if (nd < 0.0) {
    near = std::max(near, room / nd);
  } else if (room < 0.0) {
    return false;
  }
  return true;
}

constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace

double ConvexShape::Entry(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
  double entry;
  if (sides_ > 0 && PrismEntry(o, d, &entry)) return entry;
  return EveryFaceEntry(o, d);
}

// Inside every half-space n·(o + t d) ≤ c: faces the ray moves towards bound
// t from above, faces it moves away from bound it from below.
double ConvexShape::EveryFaceEntry(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
  double near = -kInfinity, far = kInfinity;
  for (std::size_t f = 0; f < normal_.size(); ++f) {
    if (!Bound(normal_[f], offset_[f], o, d, near, far)) return kInfinity;
  }
  return near <= far && near > 0.0 ? near : kInfinity;
}

// EveryFaceEntry's result from the few faces that decide it. The bound over
// all faces is attained by the side face the ray's line crosses into the
// polygon and the one it leaves by (and the caps); every other face's bound
// is weaker, so the maximum and minimum over any set that contains those
// faces are the same numbers. When the line passes through the polygon's
// inscribed circle, it enters the circumscribed circle through the arc of
// the side it then crosses (the region between the circle and that side is
// all it passes on the way), so that side is the sector of the circle entry
// point, give or take one for rounding; likewise on the way out. A line
// between the two circles may graze a corner: false, every face decides.
bool ConvexShape::PrismEntry(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double* entry) const {
  const double dx = d.x(), dy = d.y();
  const double qa = dx * dx + dy * dy;
  if (!(qa > 1e-12 * d.squaredNorm())) return false;  // (nearly) along the axis
  const double cross = o.x() * dy - o.y() * dx;       // |cross| / √qa: the line's distance from the axis
  const double cross2 = cross * cross;
  const double outer = corner_radius_ * (1.0 + 1e-9), inner = apothem_ * (1.0 - 1e-9);
  if (cross2 > outer * outer * qa) {
    *entry = kInfinity;  // the line misses the circumscribed circle
    return true;
  }
  if (cross2 >= inner * inner * qa) return false;
  const double qb = o.x() * dx + o.y() * dy;
  const double root = std::sqrt(corner_radius_ * corner_radius_ * qa - cross2);
  const double scale = sides_ / (2.0 * std::numbers::pi);
  auto sector = [&](double t) {
    double a = std::atan2(o.y() + t * dy, o.x() + t * dx);
    if (a < 0.0) a += 2.0 * std::numbers::pi;
    return static_cast<int>(a * scale);
  };
  const int in = sector((-qb - root) / qa), out = sector((-qb + root) / qa);
  double near = -kInfinity, far = kInfinity;
  for (int k : {in - 1, in, in + 1, out - 1, out, out + 1}) {
    const auto f = static_cast<std::size_t>((k % sides_ + sides_) % sides_);
    if (!Bound(normal_[f], offset_[f], o, d, near, far)) return false;  // not for a line through the polygon
  }
  for (std::size_t f = static_cast<std::size_t>(sides_); f < normal_.size(); ++f) {
    if (!Bound(normal_[f], offset_[f], o, d, near, far)) {
      *entry = kInfinity;
      return true;
    }
  }
  *entry = near <= far && near > 0.0 ? near : kInfinity;
  return true;
}

bool ConvexShape::Contains(const Eigen::Vector3d& p) const {
  for (std::size_t f = 0; f < normal_.size(); ++f) {
    if (normal_[f].dot(p) > offset_[f]) return false;
  }
  return true;
}

}  // namespace intentscope::gaze
