#pragma once

// Small hand-built scenes for the AOI tests, whose answers are known without
// the renderer.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/scene/scene.h"

namespace intentscope::gaze::testing {

inline scene::SceneObject Box(std::string id, scene::ObjectKind kind, const Eigen::Vector3d& centre,
                              const Eigen::Vector3d& size) {
  scene::SceneObject o;
  o.id = std::move(id);
  o.kind = kind;
  o.shape = scene::Shape::Box(size);
  o.pose.position = centre;
  return o;
}

inline scene::SceneObject Cylinder(std::string id, scene::ObjectKind kind, const Eigen::Vector3d& centre, double radius,
                                   double height) {
  scene::SceneObject o;
  o.id = std::move(id);
  o.kind = kind;
  o.shape = scene::Shape::Cylinder(radius, height);
  o.pose.position = centre;
  return o;
}

inline scene::Scene MakeScene(std::vector<scene::SceneObject> objects) {
  return scene::Scene::Create("test", std::move(objects));
}

}  // namespace intentscope::gaze::testing
