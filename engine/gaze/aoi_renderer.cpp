#include "engine/gaze/aoi_renderer.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <string>

#include "engine/common/input_error.h"

namespace intentscope::gaze {

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();
// Direction components smaller than this are replaced by it in the slab test,
// so that 1/d stays finite and (h − o)/d never becomes 0·∞ = NaN.
constexpr float kTinyComponent = 1e-20f;
// Mixed cells with more than one straight boundary are subdivided this often.
constexpr int kMaxSubdivision = 3;

inline float Guard(float d) { return std::copysign(std::max(std::abs(d), kTinyComponent), d); }

// Entry distance t > 0 of the ray o + t d into the local box [−h, h]³ (slab
// test), or +∞ when it misses or starts inside.
inline float BoxEntry(float ox, float oy, float oz, float dx, float dy, float dz, float hx,
                      float hy, float hz) {
  const float ix = 1.0f / Guard(dx), iy = 1.0f / Guard(dy), iz = 1.0f / Guard(dz);
  const float tx1 = (-hx - ox) * ix, tx2 = (hx - ox) * ix;
  const float ty1 = (-hy - oy) * iy, ty2 = (hy - oy) * iy;
  const float tz1 = (-hz - oz) * iz, tz2 = (hz - oz) * iz;
  const float near = std::max(std::max(std::min(tx1, tx2), std::min(ty1, ty2)), std::min(tz1, tz2));
  const float far = std::min(std::min(std::max(tx1, tx2), std::max(ty1, ty2)), std::max(tz1, tz2));
  const bool hit = (near <= far) & (near > 0.0f);  // no short-circuit: keeps the loop vectorizable
  return hit ? near : kInfinity;
}

// Entry distance into the local cylinder x² + y² ≤ r², |z| ≤ h: the z slab
// intersected with the interval inside the infinite cylinder, where
// |o + t d|² = r² in x, y reads a t² + 2 b t + c = 0 (c = ox² + oy² − r²).
inline float CylinderEntry(float ox, float oy, float oz, float c, float dx, float dy, float dz,
                           float hz) {
  const float iz = 1.0f / Guard(dz);
  const float tz1 = (-hz - oz) * iz, tz2 = (hz - oz) * iz;
  const float a = std::max(dx * dx + dy * dy, 1e-30f);
  const float b = ox * dx + oy * dy;
  const float disc = b * b - a * c;
  const float root = std::sqrt(std::max(disc, 0.0f));
  const float t1 = (-b - root) / a, t2 = (-b + root) / a;
  const float near = std::max(std::min(tz1, tz2), t1);
  const float far = std::min(std::max(tz1, tz2), t2);
  const bool hit = (disc >= 0.0f) & (near <= far) & (near > 0.0f);
  return hit ? near : kInfinity;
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

}  // namespace

// Within one cell only density ratios matter; the planar Gaussian in the
// tangent plane matches p(θ) J to 1e-3 relative within 3σ = 3° and costs one exp.
double AoiRenderer::RelativeDensity(const Eigen::Vector2d& p) const {
  return std::exp(-p.squaredNorm() * inv_two_sigma2_);
}

AoiRenderer::AoiRenderer(const scene::Scene& scene, AoiOptions options)
    : options_(options), pattern_(options.sigma, options.grid_cells) {
  if (options.refinement_steps < 0 || options.refinement_steps > 20) {
    throw InputError("<aoi options>", 0, 0, "refinement_steps",
                     "expected 0 to 20 bisection steps, got " +
                         std::to_string(options.refinement_steps));
  }
  inv_two_sigma2_ = 1.0 / (2.0 * options.sigma * options.sigma);
  const std::size_t n = scene.size();
  objects_.resize(n);
  initial_poses_.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const scene::SceneObject& o = scene.object(j);
    Object& obj = objects_[j];
    obj.half_extents = o.shape.HalfExtents().cast<float>();
    obj.bounding_radius = o.shape.HalfExtents().norm();
    obj.exact_cylinder =
        options_.shapes == AoiShapes::kExact && o.shape.type == scene::ShapeType::kCylinder;
    obj.radius = static_cast<float>(o.shape.radius());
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
  depth_.resize(pattern_.size());
  owner_.resize(pattern_.size());
  candidates_.reserve(n);
  object_mass_.resize(n);
  crossing_.resize(static_cast<std::size_t>(2 * pattern_.cells() * (pattern_.cells() + 1)));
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

AoiFrame AoiRenderer::Render(const Eigen::Vector3d& eye, const Eigen::Vector3d& gaze) {
  const double length = gaze.norm();
  if (!eye.allFinite()) {
    throw InputError("<gaze>", 0, 0, "origin", "expected a finite eye position");
  }
  if (!gaze.allFinite() || !(length > 1e-12)) {
    throw InputError("<gaze>", 0, 0, "direction", "expected a finite, non-zero gaze direction");
  }
  const Eigen::Vector3d g = gaze / length;
  const Eigen::Matrix3d frame = TangentFrame(g);
  std::fill(depth_.begin(), depth_.end(), kInfinity);
  std::fill(owner_.begin(), owner_.end(), -1);
  const double reach = pattern_.theta().back();  // the grid's outermost ray

  // Candidates: objects whose bounding sphere meets the 3σ cone.
  candidates_.clear();
  for (std::size_t j = 0; j < objects_.size(); ++j) {
    const Object& obj = objects_[j];
    const Eigen::Vector3d to_centre = obj.position - eye;
    const double distance = to_centre.norm();
    if (distance > obj.bounding_radius) {
      // Rays that can touch the bounding sphere lie within β of its centre's
      // direction, i.e. at angles [α − β, α + β] from the gaze.
      const double alpha = std::atan2(g.cross(to_centre).norm(), g.dot(to_centre));
      const double beta = std::asin(obj.bounding_radius / distance);
      if (alpha - beta > reach) continue;
    }
    Candidate c;
    c.object = static_cast<std::int32_t>(j);
    // The projection of the box lies in the rectangle of its 8 corners'
    // projections (when all are in front of the eye); else use the whole grid.
    const double big = 2.0 * pattern_.half_width();
    c.x0 = c.y0 = big;
    c.x1 = c.y1 = -big;
    bool in_front = true;
    for (int k = 0; k < 8 && in_front; ++k) {
      const Eigen::Vector3d local((k & 1 ? 1.0 : -1.0) * obj.half_extents.x(),
                                  (k & 2 ? 1.0 : -1.0) * obj.half_extents.y(),
                                  (k & 4 ? 1.0 : -1.0) * obj.half_extents.z());
      const Eigen::Vector3d q =
          frame.transpose() * (to_centre + obj.world_from_object_rotation * local);
      if (q.z() <= 1e-9) {
        in_front = false;
        break;
      }
      c.x0 = std::min(c.x0, q.x() / q.z());
      c.x1 = std::max(c.x1, q.x() / q.z());
      c.y0 = std::min(c.y0, q.y() / q.z());
      c.y1 = std::max(c.y1, q.y() / q.z());
    }
    if (!in_front) {
      c.x0 = c.y0 = -big;
      c.x1 = c.y1 = big;
    }
    constexpr double kMargin = 1e-6;
    c.x0 -= kMargin;
    c.y0 -= kMargin;
    c.x1 += kMargin;
    c.y1 += kMargin;
    const double lo = -pattern_.half_width();
    const double h = pattern_.cell_size();
    const int cells = pattern_.cells();
    c.c0 = std::max(0, static_cast<int>(std::ceil((c.x0 - lo) / h)));
    c.c1 = std::min(cells, static_cast<int>(std::floor((std::min(c.x1, big) - lo) / h)));
    c.r0 = std::max(0, static_cast<int>(std::ceil((c.y0 - lo) / h)));
    c.r1 = std::min(cells, static_cast<int>(std::floor((std::min(c.y1, big) - lo) / h)));
    if (c.x1 < lo || c.y1 < lo || c.x0 > -lo || c.y0 > -lo) continue;
    const Eigen::Matrix3d rt = obj.world_from_object_rotation.transpose();
    c.origin = (rt * (eye - obj.position)).cast<float>();
    c.basis = (rt * frame).cast<float>();
    candidates_.push_back(c);
  }
  const std::size_t stride = static_cast<std::size_t>(pattern_.cells() + 1);
  for (const Candidate& c : candidates_) {
    if (c.c0 > c.c1) continue;
    for (int r = c.r0; r <= c.r1; ++r) {
      const std::size_t row = static_cast<std::size_t>(r) * stride;
      Cast(c, row + static_cast<std::size_t>(c.c0), row + static_cast<std::size_t>(c.c1) + 1);
    }
  }

  std::fill(object_mass_.begin(), object_mass_.end(), 0.0);
  std::fill(crossing_.begin(), crossing_.end(), -1.0f);
  miss_ = 0.0;
  const int cells = pattern_.cells();
  for (int r = 0; r < cells; ++r) {
    for (int c = 0; c < cells; ++c) {
      const double mass = pattern_.CellMass(r, c);
      if (mass == 0.0) continue;
      // Corners counter-clockwise from (r, c).
      const std::int32_t owner[4] = {owner_[pattern_.Slot(r, c)], owner_[pattern_.Slot(r, c + 1)],
                                     owner_[pattern_.Slot(r + 1, c + 1)],
                                     owner_[pattern_.Slot(r + 1, c)]};
      if (owner[0] == owner[1] && owner[1] == owner[2] && owner[2] == owner[3]) {
        AddMass(owner[0], mass);
      } else {
        SplitCell(r, c, owner, mass);
      }
    }
  }
  const double miss = miss_;

  double total = 0.0;
  double occluded = 0.0;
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
  return AoiFrame{probability_, mass_, occluded, miss};
}

void AoiRenderer::Cast(const Candidate& candidate, std::size_t first, std::size_t last) {
  const Object& object = objects_[static_cast<std::size_t>(candidate.object)];
  const float* __restrict px = pattern_.x().data();
  const float* __restrict py = pattern_.y().data();
  const float* __restrict pz = pattern_.z().data();
  float* __restrict depth = depth_.data();
  std::int32_t* __restrict owner = owner_.data();
  const std::int32_t id = candidate.object;
  const float ox = candidate.origin.x(), oy = candidate.origin.y(), oz = candidate.origin.z();
  const float hx = object.half_extents.x(), hy = object.half_extents.y(),
              hz = object.half_extents.z();
  const Eigen::Matrix3f& b = candidate.basis;
  const float b00 = b(0, 0), b01 = b(0, 1), b02 = b(0, 2);
  const float b10 = b(1, 0), b11 = b(1, 1), b12 = b(1, 2);
  const float b20 = b(2, 0), b21 = b(2, 1), b22 = b(2, 2);
  if (object.exact_cylinder) {
    const float c = ox * ox + oy * oy - object.radius * object.radius;
    for (std::size_t i = first; i < last; ++i) {
      const float t = CylinderEntry(ox, oy, oz, c, b00 * px[i] + b01 * py[i] + b02 * pz[i],
                                    b10 * px[i] + b11 * py[i] + b12 * pz[i],
                                    b20 * px[i] + b21 * py[i] + b22 * pz[i], hz);
      const bool hit = t < depth[i];
      owner[i] = hit ? id : owner[i];
      depth[i] = std::min(t, depth[i]);
    }
  } else {
    for (std::size_t i = first; i < last; ++i) {
      const float t = BoxEntry(ox, oy, oz, b00 * px[i] + b01 * py[i] + b02 * pz[i],
                               b10 * px[i] + b11 * py[i] + b12 * pz[i],
                               b20 * px[i] + b21 * py[i] + b22 * pz[i], hx, hy, hz);
      const bool hit = t < depth[i];
      owner[i] = hit ? id : owner[i];
      depth[i] = std::min(t, depth[i]);
    }
  }
}

void AoiRenderer::AddMass(std::int32_t owner, double mass) {
  if (owner < 0) {
    miss_ += mass;
  } else {
    object_mass_[static_cast<std::size_t>(owner)] += mass;
  }
}

std::int32_t AoiRenderer::CastOne(const Eigen::Vector2d& p) const {
  const Eigen::Vector3f dir = Eigen::Vector3d(p.x(), p.y(), 1.0).normalized().cast<float>();
  float best = kInfinity;
  std::int32_t owner = -1;
  for (const Candidate& c : candidates_) {
    if (p.x() < c.x0 || p.x() > c.x1 || p.y() < c.y0 || p.y() > c.y1) continue;
    const Object& object = objects_[static_cast<std::size_t>(c.object)];
    const Eigen::Vector3f d = c.basis * dir;
    const float t =
        object.exact_cylinder
            ? CylinderEntry(c.origin.x(), c.origin.y(), c.origin.z(),
                            c.origin.x() * c.origin.x() + c.origin.y() * c.origin.y() -
                                object.radius * object.radius,
                            d.x(), d.y(), d.z(), object.half_extents.z())
            : BoxEntry(c.origin.x(), c.origin.y(), c.origin.z(), d.x(), d.y(), d.z(),
                       object.half_extents.x(), object.half_extents.y(), object.half_extents.z());
    if (t < best) {
      best = t;
      owner = c.object;
    }
  }
  return owner;
}

double AoiRenderer::Crossing(int r0, int c0, int r1, int c1) {
  const int cells = pattern_.cells();
  // Horizontal edges first ((G+1) rows × G), then vertical ones (G rows × (G+1)).
  const std::size_t edge = r1 == r0 ? static_cast<std::size_t>(r0 * cells + c0)
                                    : static_cast<std::size_t>((cells + 1) * cells +
                                                               r0 * (cells + 1) + c0);
  if (crossing_[edge] >= 0.0f) return crossing_[edge];
  const double t = Bisect(pattern_.Corner(r0, c0), pattern_.Corner(r1, c1),
                         owner_[pattern_.Slot(r0, c0)]);
  crossing_[edge] = static_cast<float>(t);
  return t;
}

double AoiRenderer::Bisect(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1,
                          std::int32_t base_owner) const {
  double low = 0.0, high = 1.0;
  for (int step = 0; step < options_.refinement_steps; ++step) {
    const double mid = 0.5 * (low + high);
    if (CastOne(p0 + mid * (p1 - p0)) == base_owner) {
      low = mid;
    } else {
      high = mid;
    }
  }
  return 0.5 * (low + high);
}

// Marching squares on one grid cell with corners P0 = (r, c), P1 = (r, c+1),
// P2 = (r+1, c+1), P3 = (r+1, c), counter-clockwise.
void AoiRenderer::SplitCell(int row, int col, const std::int32_t (&owner)[4], double mass) {
  const int rr[4] = {row, row, row + 1, row + 1};
  const int cc[4] = {col, col + 1, col + 1, col};
  Eigen::Vector2d corner[4];
  for (int k = 0; k < 4; ++k) corner[k] = pattern_.Corner(rr[k], cc[k]);
  SplitQuad(corner, owner, mass, 0, row, col);
}

// The boundary point on side k (corner k → k+1) of a quad. On grid cells
// (row ≥ 0) crossings are shared with the neighbour cell and cached.
Eigen::Vector2d AoiRenderer::SideCrossing(const Eigen::Vector2d (&corner)[4],
                                          const std::int32_t (&owner)[4], int k, int row,
                                          int col) {
  const int k1 = (k + 1) % 4;
  if (row < 0) return corner[k] + Bisect(corner[k], corner[k1], owner[k]) * (corner[k1] - corner[k]);
  const int rr[4] = {row, row, row + 1, row + 1};
  const int cc[4] = {col, col + 1, col + 1, col};
  const int from = k < 2 ? k : k1;  // grid edges run right or up
  const int to = k < 2 ? k1 : k;
  const double t = Crossing(rr[from], cc[from], rr[to], cc[to]);
  return corner[from] + t * (corner[to] - corner[from]);
}

void AoiRenderer::SplitQuad(const Eigen::Vector2d (&corner)[4], const std::int32_t (&owner)[4],
                            double mass, int depth, int row, int col) {
  if (owner[0] == owner[1] && owner[1] == owner[2] && owner[2] == owner[3]) {
    AddMass(owner[0], mass);
    return;
  }
  int changes = 0;
  for (int k = 0; k < 4; ++k) changes += owner[k] != owner[(k + 1) % 4];
  const std::int32_t a = owner[0];
  std::int32_t b = a;
  bool two_owners = true;
  for (int k = 1; k < 4; ++k) {
    if (owner[k] == a) continue;
    if (b == a) b = owner[k];
    two_owners = two_owners && owner[k] == b;
  }
  if (!two_owners || changes != 2) {
    if (depth >= kMaxSubdivision) {
      for (int k = 0; k < 4; ++k) AddMass(owner[k], 0.25 * mass);
      return;
    }
    // Subdivide into 2 × 2 with five more rays; sub-cell masses ∝ area × density.
    const Eigen::Vector2d mid[4] = {0.5 * (corner[0] + corner[1]), 0.5 * (corner[1] + corner[2]),
                                    0.5 * (corner[2] + corner[3]), 0.5 * (corner[3] + corner[0])};
    const Eigen::Vector2d centre = 0.25 * (corner[0] + corner[1] + corner[2] + corner[3]);
    std::int32_t mid_owner[4];
    for (int k = 0; k < 4; ++k) mid_owner[k] = CastOne(mid[k]);
    const std::int32_t centre_owner = CastOne(centre);
    Eigen::Vector2d sub[4][4];
    std::int32_t sub_owner[4][4];
    double weight[4];
    double total = 0.0;
    for (int k = 0; k < 4; ++k) {
      // Sub-cell k holds corner k, counter-clockwise.
      const int prev = (k + 3) % 4;
      const Eigen::Vector2d pts[4] = {corner[k], mid[k], centre, mid[prev]};
      const std::int32_t own[4] = {owner[k], mid_owner[k], centre_owner, mid_owner[prev]};
      for (int q = 0; q < 4; ++q) {
        sub[k][(q + k) % 4] = pts[q];
        sub_owner[k][(q + k) % 4] = own[q];
      }
      const Eigen::Vector2d c = 0.5 * (corner[k] + centre);
      weight[k] = RelativeDensity(c);
      total += weight[k];
    }
    for (int k = 0; k < 4; ++k) {
      const double sub_mass = total > 0.0 ? mass * weight[k] / total : 0.25 * mass;
      SplitQuad(sub[k], sub_owner[k], sub_mass, depth + 1, -1, -1);
    }
    return;
  }
  // Two owners, each on a contiguous run of corners: one straight boundary.
  // Area × density at the centroid of the part owned by `who` (≤ 6 vertices).
  auto part_weight = [&](std::int32_t who, double* area_out) {
    Eigen::Vector2d poly[8];
    int n = 0;
    for (int k = 0; k < 4; ++k) {
      if (owner[k] == who) poly[n++] = corner[k];
      if (owner[k] != owner[(k + 1) % 4]) poly[n++] = SideCrossing(corner, owner, k, row, col);
    }
    double area2 = 0.0;
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d& p = poly[i];
      const Eigen::Vector2d& q = poly[(i + 1) % n];
      const double cross = p.x() * q.y() - q.x() * p.y();
      area2 += cross;
      centroid += cross * (p + q);
    }
    const double area = std::abs(0.5 * area2);
    *area_out = area;
    if (area <= 0.0) return 0.0;
    centroid /= 3.0 * area2;
    return area * RelativeDensity(centroid);
  };
  double area_a = 0.0, area_b = 0.0;
  const double wa = part_weight(a, &area_a);
  const double wb = part_weight(b, &area_b);
  double fraction = 0.5;
  if (wa + wb > 0.0) {
    fraction = wa / (wa + wb);
  } else if (area_a + area_b > 0.0) {
    fraction = area_a / (area_a + area_b);
  }
  AddMass(a, fraction * mass);
  AddMass(b, (1.0 - fraction) * mass);
}

}  // namespace intentscope::gaze
