#include "engine/scene/scene.h"

#include <cmath>
#include <set>

#include <fmt/format.h>

#include "engine/common/input_error.h"

namespace intentscope::scene {

Eigen::Isometry3d Pose::ToIsometry() const {
  Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
  iso.linear() = orientation.toRotationMatrix();
  iso.translation() = position;
  return iso;
}

std::string_view ToString(ObjectKind kind) {
  switch (kind) {
    case ObjectKind::kPickable:
      return "pickable";
    case ObjectKind::kPlaceable:
      return "placeable";
    case ObjectKind::kHand:
      return "hand";
    case ObjectKind::kOccluder:
      return "occluder";
  }
  return "occluder";
}

std::optional<ObjectKind> ParseObjectKind(std::string_view text) {
  if (text == "pickable") return ObjectKind::kPickable;
  if (text == "placeable") return ObjectKind::kPlaceable;
  if (text == "hand") return ObjectKind::kHand;
  if (text == "occluder") return ObjectKind::kOccluder;
  return std::nullopt;
}

Shape Shape::Box(const Eigen::Vector3d& size) { return Shape{ShapeType::kBox, size}; }

Shape Shape::Cylinder(double radius, double height) {
  return Shape{ShapeType::kCylinder, Eigen::Vector3d(2 * radius, 2 * radius, height)};
}

Scene Scene::Create(std::string name, std::vector<SceneObject> objects, const std::string& source) {
  std::set<std::string, std::less<>> ids;
  bool hand_seen[2] = {false, false};
  for (std::size_t i = 0; i < objects.size(); ++i) {
    SceneObject& o = objects[i];
    const std::string where = fmt::format("objects[{}]", i);
    auto fail = [&](const std::string& field, const std::string& problem) {
      throw InputError(source, 0, 0, where + field, problem);
    };
    if (o.id.empty()) fail(".id", "object id must not be empty");
    if (!ids.insert(o.id).second) fail(".id", fmt::format("duplicate object id '{}'", Excerpt(o.id)));
    if (!(o.shape.size.array() > 0).all() || !(o.shape.size.array() <= kMaxAbsCoordinate).all())
      fail(".shape",
           fmt::format("object '{}' needs positive sizes of at most {:g} m", Excerpt(o.id), kMaxAbsCoordinate));
    if (o.shape.type == ShapeType::kCylinder && o.shape.size.x() != o.shape.size.y())
      fail(".shape", fmt::format("cylinder '{}' must have equal x and y extents", Excerpt(o.id)));
    if (!(o.pose.position.array().abs() <= kMaxAbsCoordinate).all())
      fail(".position", fmt::format("position must lie within ±{:g} m of the origin", kMaxAbsCoordinate));
    const double norm = o.pose.orientation.norm();
    if (!std::isfinite(norm) || std::abs(norm - 1.0) > 1e-6)
      fail(".orientation", fmt::format("quaternion of '{}' has norm {}, expected 1", Excerpt(o.id), norm));
    o.pose.orientation.normalize();
    if ((o.kind == ObjectKind::kHand) != o.hand.has_value())
      fail(".hand", fmt::format("'{}': a hand object needs \"hand\": \"left\"|\"right\", and only "
                                "hand objects may have one",
                                Excerpt(o.id)));
    if (o.hand) {
      bool& seen = hand_seen[Index(*o.hand)];
      if (seen) fail(".hand", fmt::format("second {} hand object '{}'", ToString(*o.hand), Excerpt(o.id)));
      seen = true;
    }
  }
  Scene scene;
  scene.name_ = std::move(name);
  scene.objects_ = std::move(objects);
  scene.pickables_ = scene.IndicesOf(ObjectKind::kPickable);
  scene.placeables_ = scene.IndicesOf(ObjectKind::kPlaceable);
  return scene;
}

std::optional<std::size_t> Scene::IndexOf(std::string_view id) const {
  for (std::size_t i = 0; i < objects_.size(); ++i)
    if (objects_[i].id == id) return i;
  return std::nullopt;
}

std::vector<std::size_t> Scene::IndicesOf(ObjectKind kind) const {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < objects_.size(); ++i)
    if (objects_[i].kind == kind) out.push_back(i);
  return out;
}

std::optional<std::size_t> Scene::HandIndex(Hand hand) const {
  for (std::size_t i = 0; i < objects_.size(); ++i)
    if (objects_[i].hand == hand) return i;
  return std::nullopt;
}

}  // namespace intentscope::scene
