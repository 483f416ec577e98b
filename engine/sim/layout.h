#pragma once

// What the simulator needs to know about a scene, derived once from the
// scene data (nothing here assumes 6 + 6 objects): pickables as upright
// cylinders (a box pickable is treated as its circumscribed cylinder), which
// of them are "behind" another (grasped from above, SPEC §3), their
// neighbours (obstacle-glance candidates), the place locations, and each
// hand's rest pose.
//
// Frames and units: SPEC §1 (metres, world z up, table top at z = 0).

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "engine/scene/scene.h"

namespace intentscope::sim {

struct PickableInfo {
  std::size_t scene_index = 0;
  std::string id;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< initial centre, m
  double radius = 0.05;                              ///< m
  double height = 0.2;                               ///< m
  /// True when another pickable stands in front of it (smaller y, footprints
  /// within 2.6 radii sideways and 2.5 radii in depth): the hand cannot come
  /// from the front and grasps from above.
  bool top_grasp = false;
  /// Indices (into SceneLayout::pickables) of pickables whose centres are
  /// within 0.2 m in the table plane, nearest first.
  std::vector<std::size_t> neighbours;
  double Bottom() const { return centre.z() - 0.5 * height; }
  double Top() const { return centre.z() + 0.5 * height; }
};

struct PlaceableInfo {
  std::size_t scene_index = 0;
  std::string id;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< m
  double top_z = 0.0;                                ///< height of the surface a cylinder rests on
};

struct SceneLayout {
  std::vector<PickableInfo> pickables;
  std::vector<PlaceableInfo> placeables;
  /// Rest position of each hand (indexed by Index(Hand)): the scene's hand
  /// objects, or (±0.25, −0.05, 0.15) m when the scene has none.
  std::array<Eigen::Vector3d, 2> hand_rest;
  /// Centroid of the pickables' initial centres (the gaze's start point and
  /// the head's neutral direction are placed relative to it).
  Eigen::Vector3d pickable_centroid = Eigen::Vector3d::Zero();
  double table_top = 0.0;  ///< z of the table surface, m (SPEC §1)
};

/// Derives the layout. Throws intentscope::InputError (source "<scene>") when
/// the scene has no pickable or no placeable object, or a pickable that is
/// not upright (its local z axis more than 1° from world z).
SceneLayout AnalyzeScene(const scene::Scene& scene);

/// Distance along the ray origin + t·direction (direction unit) to its first
/// intersection with a capped cylinder of `radius` and `height` standing
/// upright with its centre at `centre`; nullopt if it misses (or only hits
/// behind the origin).
std::optional<double> RayUprightCylinder(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                         const Eigen::Vector3d& centre, double radius, double height);

/// How much of pickable `target` the other pickables hide from `eye`, by a
/// 61 × 61 ray grid over the target's angular extent (the same ray-cast
/// depth test as an AOI renderer, restricted to cylinders).
struct OcclusionStats {
  double hidden_fraction = 0.0;       ///< hidden / silhouette, by ray count
  Eigen::Vector3d centre_direction;   ///< unit, eye → target centre
  Eigen::Vector3d visible_direction;  ///< unit, mean direction of visible rays
};
OcclusionStats MeasureOcclusion(const SceneLayout& layout, std::size_t target, const Eigen::Vector3d& eye);

}  // namespace intentscope::sim
