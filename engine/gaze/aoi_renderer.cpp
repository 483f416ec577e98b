#include "engine/gaze/aoi_renderer.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

#include "engine/common/input_error.h"

namespace intentscope::gaze {

std::string_view ToString(AoiShapes shapes) { return shapes == AoiShapes::kExact ? "exact" : "boxes"; }

std::optional<AoiShapes> ParseAoiShapes(std::string_view text) {
  if (text == "boxes") return AoiShapes::kBoundingBoxes;
  if (text == "exact") return AoiShapes::kExact;
  return std::nullopt;
}

namespace {

// Exact-shape cylinders are prisms of this many sides, their corners at a
// radius that puts the true rim halfway between corners and edge midpoints.
constexpr int kPrismSides = 128;
// Safety net: a strip whose boundaries cross inside is split at the crossing,
// this often at most.
constexpr int kMaxDepth = 8;
// Scratch is sized for this many interpenetrating pairs (each gripper with
// the object it holds); more cost an allocation, not a wrong answer.
constexpr std::size_t kReservedCreasePairs = 2;

std::size_t MaxFaces(const scene::Scene& scene, AoiShapes shapes) {
  for (const scene::SceneObject& o : scene.objects()) {
    if (shapes == AoiShapes::kExact && o.shape.type == scene::ShapeType::kCylinder) {
      return kPrismSides + 2;
    }
  }
  return 6;
}

// A tangent frame (u, v, g) with u × v = g, continuous in g except near ±z.
Eigen::Matrix3d TangentFrame(const Eigen::Vector3d& g) {
  Eigen::Vector3d u = g.cross(Eigen::Vector3d::UnitZ());
  if (u.norm() < 1e-6) u = g.cross(Eigen::Vector3d::UnitX());
  u.normalize();
  Eigen::Matrix3d frame;
  frame.col(0) = u;
  frame.col(1) = g.cross(u);
  frame.col(2) = g;
  return frame;
}

inline double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

inline bool Overlap(const Outline& p, const Outline& q) {
  return p.max_x() > q.min_x() && q.max_x() > p.min_x() && p.max_y() > q.min_y() && q.max_y() > p.min_y();
}

}  // namespace

AoiRenderer::AoiRenderer(const scene::Scene& scene, AoiOptions options)
    : options_(options),
      cap_(options.sigma, options.quadrature_steps),
      order_(scene.size()),
      scanline_(scene.size(), kReservedCreasePairs * 6 * MaxFaces(scene, options.shapes)) {
  const std::size_t n = scene.size();
  objects_.resize(n);
  initial_poses_.resize(n);
  std::size_t max_vertices = 0, max_edges = 0, max_faces = 0, max_face = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const scene::SceneObject& o = scene.object(j);
    Object& obj = objects_[j];
    const Eigen::Vector3d h = o.shape.HalfExtents();
    if (options_.shapes == AoiShapes::kExact && o.shape.type == scene::ShapeType::kCylinder) {
      const double corner = o.shape.radius() * 2.0 / (1.0 + std::cos(std::numbers::pi / kPrismSides));
      obj.shape = ConvexShape::Prism(corner, h.z(), kPrismSides);
      obj.box_half_extents = Eigen::Vector3d(corner, corner, h.z());
    } else {
      obj.shape = ConvexShape::Box(h);
      obj.box_half_extents = h;
    }
    for (const Eigen::Vector3d& v : obj.shape.vertices()) {
      obj.bounding_radius = std::max(obj.bounding_radius, v.norm());
    }
    max_vertices = std::max(max_vertices, obj.shape.vertices().size());
    max_edges = std::max(max_edges, obj.shape.edges().size());
    max_faces = std::max(max_faces, obj.shape.face_count());
    max_face = std::max(max_face, obj.shape.max_face_size());
    initial_poses_[j] = o.pose;
  }
  auto add_aoi = [&](std::size_t j) {
    objects_[j].aoi = static_cast<int>(aoi_ids_.size());
    aoi_ids_.push_back(scene.object(j).id);
    aoi_scene_index_.push_back(j);
  };
  for (std::size_t j : scene.pickables()) add_aoi(j);
  for (std::size_t j : scene.placeables()) add_aoi(j);
  for (Hand h : kBothHands) {
    if (auto j = scene.HandIndex(h)) add_aoi(*j);
  }
  ResetPoses();
  viewed_.resize(n);
  for (ViewedObject& v : viewed_) v.outline = Outline(max_vertices, max_edges);
  tangent_vertices_.resize(max_vertices);
  // A box clipped by a convex shape gains at most one crease per face of it.
  const std::size_t creases = kReservedCreasePairs * 6 * max_faces;
  creases_.reserve(creases);
  clip_.planes.resize(max_faces);
  clip_.points.resize(2 * (max_face + max_faces));
  clip_.marks.resize(2 * (max_face + max_faces));
  // Events: segment ends and two rim crossings per segment; crossings of
  // two convex outlines, at most two per edge of one; a few per crease.
  const std::size_t outline = max_vertices + max_edges;
  const std::size_t segments = n * outline + creases;
  segments_.reserve(segments);
  events_.reserve(3 * segments + n * n * outline + 8 * creases);
  const std::size_t runs = 2 * n + creases + 1;
  for (std::vector<double>* v : {&x0_, &x1_, &below_.x, &above_.x}) v->reserve(runs);
  below_.owner.reserve(runs);
  above_.owner.reserve(runs);
  mass_by_viewed_.resize(n + 1);
  object_mass_.resize(n);
  mass_.resize(aoi_ids_.size());
  probability_.resize(aoi_ids_.size());
}

std::optional<std::size_t> AoiRenderer::AoiIndexOf(std::string_view id) const {
  for (std::size_t k = 0; k < aoi_ids_.size(); ++k) {
    if (aoi_ids_[k] == id) return k;
  }
  return std::nullopt;
}

void AoiRenderer::SetPose(std::size_t scene_index, const scene::Pose& pose) {
  assert(scene_index < objects_.size());
  Object& obj = objects_[scene_index];
  obj.world_from_object_rotation = pose.orientation.toRotationMatrix();
  obj.position = pose.position;
}

void AoiRenderer::ResetPoses() {
  for (std::size_t j = 0; j < objects_.size(); ++j) SetPose(j, initial_poses_[j]);
}

double AoiRenderer::HalfChord(double y) const {
  const double l = cap_.half_width();
  return std::sqrt(std::max(0.0, l * l - y * y));
}

AoiFrame AoiRenderer::Render(const Eigen::Vector3d& eye, const Eigen::Vector3d& gaze) {
  const double length = gaze.norm();
  if (!eye.allFinite()) {
    throw InputError("<gaze>", 0, 0, "origin", "expected a finite eye position");
  }
  if (!gaze.allFinite() || !(length > 1e-12)) {
    throw InputError("<gaze>", 0, 0, "direction", "expected a finite, non-zero gaze direction");
  }
  const Eigen::Vector3d g = gaze / length;
  View(eye, g, TangentFrame(g));
  FindCreases();
  CollectEvents();
  std::fill(mass_by_viewed_.begin(), mass_by_viewed_.end(), 0.0);
  const double l = cap_.half_width();
  below_.x.clear();
  below_.owner.assign(1, -1);
  double y = -l;
  for (double e : events_) {
    if (e <= y || e >= l) continue;
    Strip(y, e, 0);
    y = e;
  }
  Strip(y, l, 0);

  std::fill(object_mass_.begin(), object_mass_.end(), 0.0);
  for (std::size_t i = 0; i < viewed_count_; ++i) {
    object_mass_[static_cast<std::size_t>(viewed_[i].object)] = std::max(0.0, mass_by_viewed_[i + 1]);
  }
  double total = 0.0, occluded = 0.0;
  for (std::size_t j = 0; j < objects_.size(); ++j) {
    if (objects_[j].aoi >= 0) {
      mass_[static_cast<std::size_t>(objects_[j].aoi)] = object_mass_[j];
      total += object_mass_[j];
    } else {
      occluded += object_mass_[j];
    }
  }
  for (std::size_t k = 0; k < mass_.size(); ++k) {
    probability_[k] = total > 0.0 ? mass_[k] / total : 0.0;
  }
  return AoiFrame{probability_, mass_, occluded, std::max(0.0, mass_by_viewed_[0])};
}

// The objects that can be hit within the cap, with their outlines: those
// whose bounding sphere meets the cap's cone, in scene order (ties go to the
// earlier object).
void AoiRenderer::View(const Eigen::Vector3d& eye, const Eigen::Vector3d& g, const Eigen::Matrix3d& frame) {
  const double reach = cap_.cap_angle() * (1.0 + 1e-9);
  const double cos_reach = std::cos(reach), sin_reach = std::sin(reach);
  const double l = cap_.half_width();
  viewed_count_ = 0;
  for (std::size_t j = 0; j < objects_.size(); ++j) {
    const Object& obj = objects_[j];
    const Eigen::Vector3d to_centre = obj.position - eye;
    const double distance = to_centre.norm();
    if (distance > obj.bounding_radius) {
      // Rays that can touch the bounding sphere lie within β of its centre's
      // direction; skip it when the gaze is more than 3σ + β from that.
      const double sin_beta = obj.bounding_radius / distance;
      const double cos_beta = std::sqrt(1.0 - sin_beta * sin_beta);
      if (g.dot(to_centre) < distance * (cos_reach * cos_beta - sin_reach * sin_beta)) continue;
    }
    const Eigen::Matrix3d& r = obj.world_from_object_rotation;
    ViewedObject& v = viewed_[viewed_count_];
    v.origin = r.transpose() * (eye - obj.position);
    if (obj.shape.Contains(v.origin)) continue;  // an object around the eye is not seen
    v.object = static_cast<std::int32_t>(j);
    v.shape = &obj.shape;
    v.box_half_extents = obj.box_half_extents;
    v.basis = r.transpose() * frame;
    v.centre = frame.transpose() * to_centre;
    const std::span<const Eigen::Vector3d> local = obj.shape.vertices();
    for (std::size_t k = 0; k < local.size(); ++k) {
      tangent_vertices_[k] = v.basis.transpose() * local[k] + v.centre;
    }
    v.outline.BuildFromSilhouette(std::span(tangent_vertices_.data(), local.size()), obj.shape, v.origin);
    const Outline& out = v.outline;
    if (out.empty() || out.min_x() >= l || out.max_x() <= -l || out.min_y() >= l || out.max_y() <= -l) {
      continue;
    }
    ++viewed_count_;
  }
  order_.Reset(std::span<const ViewedObject>(viewed_.data(), viewed_count_));
}

// Interpenetrating pairs (a held object and its gripper): which is in front
// changes along the creases where their surfaces meet.
void AoiRenderer::FindCreases() {
  creases_.clear();
  for (std::size_t i = 0; i < viewed_count_; ++i) {
    for (std::size_t j = i + 1; j < viewed_count_; ++j) {
      if (!Overlap(viewed_[i].outline, viewed_[j].outline)) continue;
      if (!BoundingBoxesOverlap(viewed_[i], viewed_[j])) continue;
      // Surfaces that do not meet (bounding boxes overlap, shapes not; or one
      // inside the other) keep one depth order, like disjoint objects.
      const std::size_t before = creases_.size();
      AppendCreases(viewed_[i], viewed_[j], &creases_, &clip_);
      if (creases_.size() > before) order_.MarkMixed(static_cast<int>(i), static_cast<int>(j));
    }
  }
}

// Heights where the owner pattern along a horizontal line can change inside
// the cap: corners of outlines and creases, their crossings with the cap's
// rim and with each other. Between two such heights every owner's region is
// bounded by straight lines running from the bottom to the top.
void AoiRenderer::CollectEvents() {
  events_.clear();
  segments_.clear();
  const double l = cap_.half_width();
  auto add = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b, int group) {
    const Eigen::Vector2d lo = a.cwiseMin(b), hi = a.cwiseMax(b);
    if (hi.x() <= -l || lo.x() >= l || hi.y() <= -l || lo.y() >= l) return;
    segments_.push_back({a, b, lo, hi, group});
  };
  for (std::size_t k = 0; k < viewed_count_; ++k) {
    const Outline& out = viewed_[k].outline;
    for (std::size_t i = 0; i < out.size(); ++i) {
      add(out.vertex(i), out.vertex(i + 1 == out.size() ? 0 : i + 1), static_cast<int>(k));
    }
  }
  // Creases are tested against everything: those of two pairs may cross.
  for (const Crease& c : creases_) add(c.a, c.b, -1);
  for (const Segment& s : segments_) AddEvents(s.a, s.b);
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const Segment& s = segments_[i];
    for (std::size_t j = i + 1; j < segments_.size(); ++j) {
      const Segment& t = segments_[j];
      // Edges of one convex outline meet only at its corners.
      if ((s.group == t.group && s.group >= 0) || s.hi.x() < t.lo.x() || t.hi.x() < s.lo.x() || s.hi.y() < t.lo.y() ||
          t.hi.y() < s.lo.y()) {
        continue;
      }
      AddCrossing(s.a, s.b, t.a, t.b);
    }
  }
  std::sort(events_.begin(), events_.end());
}

// The segment's ends inside the cap and its crossings with the rim (an
// outline corner comes twice, as the end of two edges; repeats are skipped).
void AoiRenderer::AddEvents(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double l = cap_.half_width(), l2 = l * l;
  if (a.squaredNorm() < l2) events_.push_back(a.y());
  if (b.squaredNorm() < l2) events_.push_back(b.y());
  const Eigen::Vector2d d = b - a;
  const double qa = d.squaredNorm(), qb = a.dot(d), qc = a.squaredNorm() - l2;
  const double disc = qb * qb - qa * qc;
  if (!(disc > 0.0)) return;
  for (double sign : {-1.0, 1.0}) {
    const double t = (-qb + sign * std::sqrt(disc)) / qa;
    if (t > 0.0 && t < 1.0) events_.push_back(a.y() + t * d.y());
  }
}

void AoiRenderer::AddCrossing(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                              const Eigen::Vector2d& d) {
  const double l = cap_.half_width();
  const double denom = Cross(b - a, d - c);
  if (denom == 0.0) return;
  const double t = Cross(c - a, d - c) / denom;
  const double u = Cross(c - a, b - a) / denom;
  if (!(t >= 0.0 && t <= 1.0 && u >= 0.0 && u <= 1.0)) return;
  const Eigen::Vector2d x = a + t * (b - a);
  if (x.squaredNorm() < l * l) events_.push_back(x.y());
}

void AoiRenderer::Strip(double y0, double y1, int depth) {
  if (!(y1 - y0 > 1e-13 * cap_.half_width())) return;
  const double ym = 0.5 * (y0 + y1);
  scanline_.Trace(ym, HalfChord(ym), std::span<const ViewedObject>(viewed_.data(), viewed_count_), creases_, &order_);
  const std::size_t m = scanline_.run_count() - 1;
  const double c0 = HalfChord(y0), c1 = HalfChord(y1);
  x0_.resize(m);
  x1_.resize(m);
  for (std::size_t k = 0; k < m; ++k) {
    const Eigen::Vector3d& w = scanline_.boundary(k);
    x0_[k] = std::clamp(LineX(w, y0), -c0, c0);
    x1_[k] = std::clamp(LineX(w, y1), -c1, c1);
  }
  if (depth < kMaxDepth) {
    if (const auto y = Crossing(y0, y1)) {
      Strip(y0, *y, depth + 1);
      Strip(*y, y1, depth + 1);
      return;
    }
  }
  Accumulate(y0, y1);
}

std::optional<double> AoiRenderer::Crossing(double y0, double y1) const {
  const std::size_t m = scanline_.run_count() - 1;
  const double tol = 1e-12 * cap_.half_width();
  for (std::size_t k = 0; k + 1 < m; ++k) {
    if (x0_[k] <= x0_[k + 1] + tol && x1_[k] <= x1_[k + 1] + tol) continue;
    const Eigen::Vector3d p = scanline_.boundary(k).cross(scanline_.boundary(k + 1));
    if (p.z() != 0.0) {
      const double y = p.y() / p.z();
      if (y > y0 + tol && y < y1 - tol) return y;
    }
    return 0.5 * (y0 + y1);
  }
  return std::nullopt;
}

// Green's theorem over the strip: each boundary is the right side of the run
// on its left and the left side of the run on its right; the outermost runs
// own the cap's rim; horizontal pieces cancel between strips except where the
// owners above and below a height differ (Mismatch).
void AoiRenderer::Accumulate(double y0, double y1) {
  const std::size_t m = scanline_.run_count() - 1;
  const double c0 = HalfChord(y0), c1 = HalfChord(y1);
  for (std::size_t k = 0; k < m; ++k) {
    const double mass = cap_.SegmentMass({x0_[k], y0}, {x1_[k], y1});
    AddMass(scanline_.owner(k), mass);
    AddMass(scanline_.owner(k + 1), -mass);
  }
  AddMass(scanline_.owner(0), cap_.ArcMass({-c1, y1}, {-c0, y0}));
  AddMass(scanline_.owner(m), cap_.ArcMass({c0, y0}, {c1, y1}));
  above_.x.assign(x0_.begin(), x0_.end());
  above_.owner.clear();
  for (std::size_t k = 0; k <= m; ++k) above_.owner.push_back(scanline_.owner(k));
  Mismatch(below_, above_, y0);
  below_.x.assign(x1_.begin(), x1_.end());
  below_.owner.assign(above_.owner.begin(), above_.owner.end());
}

void AoiRenderer::Mismatch(const Partition& below, const Partition& above, double y) {
  const double c = HalfChord(y);
  double x = -c;
  std::size_t i = 0, j = 0;
  while (i < below.owner.size() && j < above.owner.size()) {
    const double next_below = i < below.x.size() ? below.x[i] : c;
    const double next_above = j < above.x.size() ? above.x[j] : c;
    const double next = std::min(std::min(next_below, next_above), c);
    if (next > x && below.owner[i] != above.owner[j]) {
      const double mass = cap_.SegmentMass({x, y}, {next, y});
      AddMass(above.owner[j], mass);
      AddMass(below.owner[i], -mass);
    }
    x = std::max(x, next);
    if (next_below <= next) ++i;
    if (next_above <= next) ++j;
    if (next >= c) break;
  }
}

}  // namespace intentscope::gaze
