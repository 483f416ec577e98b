#pragma once

// The scene: the static description of a manipulation set-up (objects, their
// kinds, shapes and initial poses). A scene is data loaded from JSON
// (docs/FORMAT.md, "Scene"); nothing in the engine assumes a particular layout
// or object count.
//
// Frames and units (SPEC §1): SI units; world x to the participant's right,
// y away from the participant, z up; origin at the centre of the table's near
// edge, table top at z = 0.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "engine/common/hand.h"

namespace intentscope::scene {

/// The plausible range of a coordinate (m): scene positions and sizes, and
/// every recorded position of a study, lie within ±1 km of the origin (a
/// table-top task tracked in a room). Checked on load (docs/FORMAT.md,
/// "Limits"), so that no absurd value reaches the geometry.
inline constexpr double kMaxAbsCoordinate = 1000.0;

/// A rigid pose: world_from_object. `position` is the object's geometric
/// centre in metres (for a cylinder standing on the table, half its height
/// above the top); `orientation` rotates object-local axes into the world.
struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();

  Eigen::Isometry3d ToIsometry() const;
};

enum class ObjectKind {
  kPickable,   ///< can be grasped and moved (the cylinders a_i)
  kPlaceable,  ///< a place location (the coasters b_k)
  kHand,       ///< a gripper driven by a tracked hand
  kOccluder,   ///< blocks gaze but is never an AOI or a target (the table)
};

std::string_view ToString(ObjectKind kind);
std::optional<ObjectKind> ParseObjectKind(std::string_view text);

enum class ShapeType {
  kBox,       ///< an axis-aligned box in object-local coordinates
  kCylinder,  ///< axis along local z, centred at the origin (a disc is a flat cylinder)
};

/// An object's geometry in its local frame, centred at the local origin.
struct Shape {
  ShapeType type = ShapeType::kBox;
  /// Box: full edge lengths along local x, y, z.
  /// Cylinder: (2·radius, 2·radius, height) — i.e. its bounding box.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();

  double radius() const { return 0.5 * size.x(); }
  double height() const { return size.z(); }
  /// Half edge lengths of the local bounding box (what AOIs use by default).
  Eigen::Vector3d HalfExtents() const { return 0.5 * size; }

  static Shape Box(const Eigen::Vector3d& size);
  static Shape Cylinder(double radius, double height);
};

struct SceneObject {
  std::string id;  ///< unique, e.g. "a3", "b0", "hand_right", "table"
  ObjectKind kind = ObjectKind::kOccluder;
  Shape shape;
  Pose pose;                 ///< initial pose
  std::string color;         ///< "#rrggbb" for display; empty means the viewer's default
  std::optional<Hand> hand;  ///< set exactly for kind == kHand
};

/// An immutable, validated set of objects. Construct with `Scene::Create`
/// (or the JSON loader in scene_json.h), which checks the invariants.
class Scene {
 public:
  Scene() = default;

  /// Validates: ids unique and non-empty; sizes positive; unit-norm
  /// orientations (renormalized within 1e-6, rejected beyond); at most one
  /// hand object per side, and `hand` set iff kind is kHand.
  /// Throws intentscope::InputError naming `source` and the offending object.
  static Scene Create(std::string name, std::vector<SceneObject> objects, const std::string& source = "<scene>");

  const std::string& name() const { return name_; }
  const std::vector<SceneObject>& objects() const { return objects_; }
  const SceneObject& object(std::size_t index) const { return objects_.at(index); }
  std::size_t size() const { return objects_.size(); }

  std::optional<std::size_t> IndexOf(std::string_view id) const;
  /// Indices of all objects of `kind`, in file order.
  std::vector<std::size_t> IndicesOf(ObjectKind kind) const;
  const std::vector<std::size_t>& pickables() const { return pickables_; }
  const std::vector<std::size_t>& placeables() const { return placeables_; }
  /// Index of the gripper object for `hand`, if the scene has one.
  std::optional<std::size_t> HandIndex(Hand hand) const;

 private:
  std::string name_;
  std::vector<SceneObject> objects_;
  std::vector<std::size_t> pickables_;
  std::vector<std::size_t> placeables_;
};

}  // namespace intentscope::scene
