#include "engine/sim/layout.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "engine/common/input_error.h"

namespace intentscope::sim {

SceneLayout AnalyzeScene(const scene::Scene& scene) {
  SceneLayout layout;
  layout.hand_rest = {Eigen::Vector3d(-0.25, -0.05, 0.15), Eigen::Vector3d(0.25, -0.05, 0.15)};
  for (Hand hand : kBothHands)
    if (auto index = scene.HandIndex(hand)) layout.hand_rest[Index(hand)] = scene.object(*index).pose.position;

  for (std::size_t index : scene.pickables()) {
    const scene::SceneObject& o = scene.object(index);
    const Eigen::Vector3d axis = o.pose.orientation * Eigen::Vector3d::UnitZ();
    if (axis.z() < std::cos(M_PI / 180.0))
      throw InputError("<scene>", 0, 0, fmt::format("objects[{}].orientation", index),
                       fmt::format("the simulator needs upright pickables; '{}' is tilted", o.id));
    PickableInfo p;
    p.scene_index = index;
    p.id = o.id;
    p.centre = o.pose.position;
    p.height = o.shape.size.z();
    p.radius = o.shape.type == scene::ShapeType::kCylinder ? o.shape.radius()
                                                           : 0.5 * std::hypot(o.shape.size.x(), o.shape.size.y());
    layout.pickables.push_back(p);
  }
  for (std::size_t index : scene.placeables()) {
    const scene::SceneObject& o = scene.object(index);
    layout.placeables.push_back({index, o.id, o.pose.position, o.pose.position.z() + 0.5 * o.shape.size.z()});
  }
  if (layout.pickables.empty() || layout.placeables.empty())
    throw InputError("<scene>", 0, 0, "objects", "the simulator needs at least one pickable and one placeable object");

  auto& ps = layout.pickables;
  for (const PickableInfo& p : ps) layout.pickable_centroid += p.centre;
  layout.pickable_centroid /= static_cast<double>(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i) {
    std::vector<std::pair<double, std::size_t>> near;
    for (std::size_t j = 0; j < ps.size(); ++j) {
      if (j == i) continue;
      const Eigen::Vector2d d = (ps[j].centre - ps[i].centre).head<2>();
      const double reach = ps[i].radius + ps[j].radius;
      if (d.y() < 0 && -d.y() < 1.25 * reach && std::abs(d.x()) < 1.3 * reach) ps[i].top_grasp = true;
      if (d.norm() < 0.2) near.emplace_back(d.norm(), j);
    }
    std::sort(near.begin(), near.end());
    for (const auto& [dist, j] : near) ps[i].neighbours.push_back(j);
  }
  return layout;
}

std::optional<double> RayUprightCylinder(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                         const Eigen::Vector3d& centre, double radius, double height) {
  const Eigen::Vector3d o = origin - centre;
  const double half = 0.5 * height;
  double best = std::numeric_limits<double>::infinity();
  // Side: |(o + t d)_xy|² = r².
  const double a = direction.head<2>().squaredNorm();
  if (a > 1e-14) {
    const double b = o.head<2>().dot(direction.head<2>());
    const double c = o.head<2>().squaredNorm() - radius * radius;
    const double disc = b * b - a * c;
    if (disc >= 0) {
      const double sq = std::sqrt(disc);
      for (double t : {(-b - sq) / a, (-b + sq) / a}) {
        if (t > 1e-9 && std::abs(o.z() + t * direction.z()) <= half) {
          best = std::min(best, t);
          break;
        }
      }
    }
  }
  // Caps.
  if (std::abs(direction.z()) > 1e-14) {
    for (double z : {half, -half}) {
      const double t = (z - o.z()) / direction.z();
      if (t > 1e-9 && (o.head<2>() + t * direction.head<2>()).squaredNorm() <= radius * radius)
        best = std::min(best, t);
    }
  }
  if (!std::isfinite(best)) return std::nullopt;
  return best;
}

OcclusionStats MeasureOcclusion(const SceneLayout& layout, std::size_t target, const Eigen::Vector3d& eye) {
  const PickableInfo& p = layout.pickables[target];
  OcclusionStats stats;
  const Eigen::Vector3d to_centre = p.centre - eye;
  stats.centre_direction = to_centre.normalized();
  stats.visible_direction = stats.centre_direction;
  const Eigen::Vector3d u = stats.centre_direction.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d v = u.cross(stats.centre_direction);
  const double bound = std::hypot(p.radius, 0.5 * p.height) / to_centre.norm() * 1.05;
  constexpr int kGrid = 61;
  int hits = 0, hidden = 0;
  Eigen::Vector3d visible_sum = Eigen::Vector3d::Zero();
  for (int i = 0; i < kGrid; ++i) {
    for (int j = 0; j < kGrid; ++j) {
      const double a = bound * (2.0 * (i + 0.5) / kGrid - 1.0);
      const double b = bound * (2.0 * (j + 0.5) / kGrid - 1.0);
      const Eigen::Vector3d d = (stats.centre_direction + a * u + b * v).normalized();
      const auto t = RayUprightCylinder(eye, d, p.centre, p.radius, p.height);
      if (!t) continue;
      ++hits;
      bool blocked = false;
      for (std::size_t k = 0; k < layout.pickables.size() && !blocked; ++k) {
        if (k == target) continue;
        const PickableInfo& q = layout.pickables[k];
        const auto s = RayUprightCylinder(eye, d, q.centre, q.radius, q.height);
        blocked = s && *s < *t;
      }
      if (blocked) {
        ++hidden;
      } else {
        visible_sum += d;
      }
    }
  }
  if (hits > 0) stats.hidden_fraction = static_cast<double>(hidden) / hits;
  if (visible_sum.squaredNorm() > 0) stats.visible_direction = visible_sum.normalized();
  return stats;
}

}  // namespace intentscope::sim
