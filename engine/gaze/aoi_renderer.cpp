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

inline float Guard(float d) { return std::abs(d) < kTinyComponent ? kTinyComponent : d; }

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
  return near <= far && near > 0.0f ? near : kInfinity;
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
  return disc >= 0.0f && near <= far && near > 0.0f ? near : kInfinity;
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

AoiRenderer::AoiRenderer(const scene::Scene& scene, AoiOptions options)
    : options_(options), pattern_(options.sigma, options.spokes, options.rings) {
  if (options.refinement_steps < 0 || options.refinement_steps > 20) {
    throw InputError("<aoi options>", 0, 0, "refinement_steps",
                     "expected 0 to 20 bisection steps, got " +
                         std::to_string(options.refinement_steps));
  }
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
  const std::size_t n = pattern_.size();
  std::fill(depth_.begin(), depth_.end(), kInfinity);
  std::fill(owner_.begin(), owner_.end(), -1);
  const double cap = pattern_.cap_angle();

  // Candidates: objects whose bounding sphere meets the 3σ cone.
  candidates_.clear();
  for (std::size_t j = 0; j < objects_.size(); ++j) {
    const Object& obj = objects_[j];
    const Eigen::Vector3d to_centre = obj.position - eye;
    const double distance = to_centre.norm();
    Candidate c;
    c.object = static_cast<std::int32_t>(j);
    c.theta_low = 0.0;
    c.theta_high = std::numeric_limits<double>::infinity();
    if (distance > obj.bounding_radius) {
      // Rays that can touch the bounding sphere lie within β of its centre's
      // direction, i.e. at angles [α − β, α + β] from the gaze.
      const double alpha = std::atan2(g.cross(to_centre).norm(), g.dot(to_centre));
      const double beta = std::asin(obj.bounding_radius / distance);
      if (alpha - beta > cap) continue;
      c.theta_low = alpha - beta - 1e-9;
      c.theta_high = alpha + beta + 1e-9;
    }
    const Eigen::Matrix3d rt = obj.world_from_object_rotation.transpose();
    c.origin = (rt * (eye - obj.position)).cast<float>();
    c.basis = (rt * frame).cast<float>();
    candidates_.push_back(c);
  }
  for (const Candidate& c : candidates_) {
    const std::size_t first = pattern_.FirstRayAtOrBeyond(c.theta_low);
    const std::size_t last = std::min(n, pattern_.FirstRayAtOrBeyond(c.theta_high));
    if (first < last) Cast(c, first, last);
  }

  // Integrate along each spoke, splitting cells at located boundaries.
  std::fill(object_mass_.begin(), object_mass_.end(), 0.0);
  double miss = 0.0;
  const std::size_t spokes = pattern_.spokes();
  const std::size_t rings = pattern_.rings();
  const double inv_spokes = 1.0 / static_cast<double>(spokes);
  auto add = [&](std::int32_t owner, double mass) {
    if (owner < 0) {
      miss += mass;
    } else {
      object_mass_[static_cast<std::size_t>(owner)] += mass;
    }
  };
  for (std::size_t j = 0; j < spokes; ++j) {
    double start_mass = 0.0;
    for (std::size_t k = 0; k + 1 < rings; ++k) {
      const std::int32_t inner = owner_[k * spokes + j];
      if (owner_[(k + 1) * spokes + j] == inner) continue;
      const double split = options_.refinement_steps > 0
                               ? SplitPoint(j, k, inner)
                               : static_cast<double>(k + 1) * pattern_.ring_width();
      const double split_mass = pattern_.MassWithin(split);
      add(inner, (split_mass - start_mass) * inv_spokes);
      start_mass = split_mass;
    }
    add(owner_[(rings - 1) * spokes + j], (pattern_.cap_mass() - start_mass) * inv_spokes);
  }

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
      depth[i] = hit ? t : depth[i];
      owner[i] = hit ? id : owner[i];
    }
  } else {
    for (std::size_t i = first; i < last; ++i) {
      const float t = BoxEntry(ox, oy, oz, b00 * px[i] + b01 * py[i] + b02 * pz[i],
                               b10 * px[i] + b11 * py[i] + b12 * pz[i],
                               b20 * px[i] + b21 * py[i] + b22 * pz[i], hx, hy, hz);
      const bool hit = t < depth[i];
      depth[i] = hit ? t : depth[i];
      owner[i] = hit ? id : owner[i];
    }
  }
}

std::int32_t AoiRenderer::CastOne(double theta, std::size_t spoke) const {
  const float px = static_cast<float>(std::sin(theta) * pattern_.cos_phi()[spoke]);
  const float py = static_cast<float>(std::sin(theta) * pattern_.sin_phi()[spoke]);
  const float pz = static_cast<float>(std::cos(theta));
  float best = kInfinity;
  std::int32_t owner = -1;
  for (const Candidate& c : candidates_) {
    if (theta < c.theta_low || theta > c.theta_high) continue;
    const Object& object = objects_[static_cast<std::size_t>(c.object)];
    const Eigen::Vector3f d = c.basis * Eigen::Vector3f(px, py, pz);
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

// The boundary on spoke j between ring k (first hit `inner_owner`) and ring
// k + 1 (another first hit), by bisection on θ.
double AoiRenderer::SplitPoint(std::size_t spoke, std::size_t ring, std::int32_t inner_owner) const {
  double low = pattern_.ring_theta()[ring];
  double high = pattern_.ring_theta()[ring + 1];
  for (int step = 0; step < options_.refinement_steps; ++step) {
    const double mid = 0.5 * (low + high);
    if (CastOne(mid, spoke) == inner_owner) {
      low = mid;
    } else {
      high = mid;
    }
  }
  return 0.5 * (low + high);
}

}  // namespace intentscope::gaze
