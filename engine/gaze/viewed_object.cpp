#include "engine/gaze/viewed_object.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace intentscope::gaze {

namespace {

// Overlaps shallower than this count as touching (objects resting on the
// table, boxes side by side).
constexpr double kTouching = 1e-9;  // m

}  // namespace

// Separating-axis test (Gottschalk et al. 1996) on the 15 candidate axes; the
// rows of `basis` are the object's axes in the tangent frame.
bool BoundingBoxesOverlap(const ViewedObject& a, const ViewedObject& b) {
  const Eigen::Matrix3d r = a.basis * b.basis.transpose();  // r(i, j) = a_i · b_j
  const Eigen::Matrix3d abs_r = r.cwiseAbs().array() + 1e-12;
  const Eigen::Vector3d t = a.basis * (b.centre - a.centre);
  const Eigen::Vector3d& ha = a.box_half_extents;
  const Eigen::Vector3d& hb = b.box_half_extents;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(t[i]) >= ha[i] + abs_r.row(i).dot(hb) - kTouching) return false;
  }
  for (int j = 0; j < 3; ++j) {
    if (std::abs(r.col(j).dot(t)) >= abs_r.col(j).dot(ha) + hb[j] - kTouching) return false;
  }
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      // Axis a_i × b_j, of length sin∠(a_i, b_j): projections scale with it,
      // and for parallel edges it is no axis at all.
      const double gap = std::abs(t[i2] * r(i1, j) - t[i1] * r(i2, j));
      const double extent =
          ha[i1] * abs_r(i2, j) + ha[i2] * abs_r(i1, j) + hb[j1] * abs_r(i, j2) + hb[j2] * abs_r(i, j1);
      const double length = std::sqrt(std::max(0.0, 1.0 - r(i, j) * r(i, j)));
      if (gap >= extent - kTouching * length) return false;
    }
  }
  return true;
}

namespace {

// A capsule around an object (tangent frame): a prism's axis and corner
// radius; a box's longest axis and the radius of the other two.
struct Capsule {
  Eigen::Vector3d centre, half_axis;
  double radius;
};

Capsule BoundingCapsule(const ViewedObject& v) {
  const Eigen::Vector3d& h = v.box_half_extents;
  if (v.shape->prism_sides() > 0) {
    return {v.centre, h.z() * v.basis.row(2).transpose(), v.shape->prism_corner_radius()};
  }
  int axis = 0;
  h.maxCoeff(&axis);
  // The rows of `basis` are the object's axes in the tangent frame.
  return {v.centre, h[axis] * v.basis.row(axis).transpose(), std::sqrt(h.squaredNorm() - h[axis] * h[axis])};
}

// Distance between the segments c1 ± u1 and c2 ± u2 (Ericson, Real-Time
// Collision Detection, 5.1.9, on the parameters s, t ∈ [−1, 1]).
double SegmentDistance(const Capsule& p, const Capsule& q) {
  const Eigen::Vector3d r = p.centre - q.centre;
  const double a = p.half_axis.squaredNorm(), e = q.half_axis.squaredNorm();
  const double b = p.half_axis.dot(q.half_axis), c = p.half_axis.dot(r), f = q.half_axis.dot(r);
  const double denom = a * e - b * b;
  double s = denom > 1e-12 * a * e ? std::clamp((b * f - c * e) / denom, -1.0, 1.0) : 0.0;
  double t = (b * s + f) / e;
  if (t < -1.0 || t > 1.0) {
    t = std::clamp(t, -1.0, 1.0);
    s = std::clamp((b * t - c) / a, -1.0, 1.0);
  }
  return (r + s * p.half_axis - t * q.half_axis).norm();
}

}  // namespace

// Objects whose bounding boxes overlap often do not touch at all (a lifted
// cylinder's box dips into its neighbour's): when their bounding capsules
// are apart by more than the clipping's rounding could ever bridge, no face
// of the one keeps a piece inside the other, and there is no crease.
void AppendCreases(const ViewedObject& a, const ViewedObject& b, std::vector<Crease>* creases, CreaseScratch* scratch) {
  const Capsule ca = BoundingCapsule(a), cb = BoundingCapsule(b);
  if (SegmentDistance(ca, cb) > ca.radius + cb.radius + 1e-6) return;
  const ViewedObject& clipped = a.shape->face_count() <= b.shape->face_count() ? a : b;
  const ViewedObject& clipper = &clipped == &a ? b : a;
  const ConvexShape& shape = *clipped.shape;
  const ConvexShape& other = *clipper.shape;
  std::vector<Eigen::Vector3d>& points = scratch->points;
  std::vector<int>& marks = scratch->marks;
  // The clipper's faces in the tangent frame: N·x ≤ C as (N, C).
  std::vector<Eigen::Vector4d>& planes = scratch->planes;
  planes.resize(other.face_count());
  for (std::size_t g = 0; g < other.face_count(); ++g) {
    planes[g] << clipper.basis.transpose() * other.normal(g), other.offset(g) - other.normal(g).dot(clipper.origin);
  }
  // Polygon in the first half of the scratch, clipping output in the second.
  const std::size_t room = shape.max_face_size() + other.face_count();
  points.resize(2 * room);
  marks.resize(2 * room);
  for (std::size_t f = 0; f < shape.face_count(); ++f) {
    std::size_t n = 0;
    for (int v : shape.face(f)) {
      points[n] = clipped.basis.transpose() * (shape.vertices()[static_cast<std::size_t>(v)] - clipped.origin);
      marks[n++] = -1;
    }
    std::size_t in = 0, out = room;
    for (std::size_t g = 0; g < other.face_count() && n >= 3; ++g) {
      const Eigen::Vector3d normal = planes[g].head<3>();
      const double offset = planes[g].w();
      bool cut = false;
      for (std::size_t i = 0; i < n && !cut; ++i) cut = normal.dot(points[in + i]) > offset;
      if (!cut) continue;  // the polygon lies inside this face's half-space
      std::size_t m = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d& p = points[in + i];
        const Eigen::Vector3d& q = points[in + (i + 1 == n ? 0 : i + 1)];
        const double sp = normal.dot(p) - offset, sq = normal.dot(q) - offset;
        const int mark = marks[in + i];
        if (sp <= 0.0) {
          points[out + m] = p;
          marks[out + m++] = mark;
          if (sq > 0.0) {
            points[out + m] = p + sp / (sp - sq) * (q - p);
            marks[out + m++] = static_cast<int>(g);
          }
        } else if (sq <= 0.0) {
          points[out + m] = p + sp / (sp - sq) * (q - p);
          marks[out + m++] = mark;
        }
      }
      n = m;
      std::swap(in, out);
    }
    for (std::size_t i = 0; i < n && n >= 3; ++i) {
      if (marks[in + i] < 0) continue;
      Eigen::Vector3d p = points[in + i], q = points[in + (i + 1 == n ? 0 : i + 1)];
      // Keep the part in front of the eye.
      const double z = Outline::kNearPlane;
      if (p.z() < z && q.z() < z) continue;
      if (p.z() < z) p += (z - p.z()) / (q.z() - p.z()) * (q - p);
      if (q.z() < z) q += (z - q.z()) / (p.z() - q.z()) * (p - q);
      const Eigen::Vector3d line = p.cross(q);
      if (line.isZero()) continue;
      creases->push_back({p.head<2>() / p.z(), q.head<2>() / q.z(), line});
    }
  }
}

}  // namespace intentscope::gaze
