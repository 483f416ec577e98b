#include "engine/scene/scene_json.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "engine/common/input_error.h"
#include "engine/common/json_file.h"

namespace intentscope::scene {
namespace {

using nlohmann::json;

class Reader {
 public:
  explicit Reader(const std::string& source) : source_(source) {}

  [[noreturn]] void Fail(const std::string& path, const std::string& problem) const {
    throw InputError(source_, 0, 0, path, problem);
  }

  const json& Field(const json& obj, const std::string& path, const char* key) const {
    if (!obj.is_object()) Fail(path, "expected an object");
    auto it = obj.find(key);
    if (it == obj.end()) Fail(path + "." + key, "missing field");
    return *it;
  }

  double Number(const json& j, const std::string& path) const {
    if (!j.is_number()) Fail(path, fmt::format("expected a number, got {}", QuoteJson(j)));
    return j.get<double>();
  }

  std::string String(const json& j, const std::string& path) const {
    if (!j.is_string()) Fail(path, fmt::format("expected a string, got {}", QuoteJson(j)));
    return j.get<std::string>();
  }

  template <int N>
  Eigen::Matrix<double, N, 1> Vector(const json& j, const std::string& path) const {
    if (!j.is_array() || j.size() != N) Fail(path, fmt::format("expected an array of {} numbers", N));
    Eigen::Matrix<double, N, 1> v;
    for (int i = 0; i < N; ++i) v[i] = Number(j[i], fmt::format("{}[{}]", path, i));
    return v;
  }

 private:
  const std::string& source_;
};

Shape ParseShape(const Reader& r, const json& j, const std::string& path) {
  const std::string type = r.String(r.Field(j, path, "type"), path + ".type");
  if (type == "box") return Shape::Box(r.Vector<3>(r.Field(j, path, "size"), path + ".size"));
  if (type == "cylinder" || type == "disc") {
    return Shape::Cylinder(r.Number(r.Field(j, path, "radius"), path + ".radius"),
                           r.Number(r.Field(j, path, "height"), path + ".height"));
  }
  r.Fail(path + ".type", fmt::format("unknown shape type '{}' (expected box, cylinder or disc)", Excerpt(type)));
}

}  // namespace

Scene SceneFromJson(const json& j, const std::string& source) {
  Reader r(source);
  const json& schema = r.Field(j, "", "schema_version");
  if (JsonInteger(schema) != kSceneSchemaVersion)
    r.Fail("schema_version", fmt::format("unsupported scene schema version {} (this build reads {})", QuoteJson(schema),
                                         kSceneSchemaVersion));
  std::string name = j.contains("name") ? r.String(j["name"], "name") : std::string();
  const json& objs = r.Field(j, "", "objects");
  if (!objs.is_array()) r.Fail("objects", "expected an array");

  std::vector<SceneObject> objects;
  for (std::size_t i = 0; i < objs.size(); ++i) {
    const json& o = objs[i];
    const std::string path = fmt::format("objects[{}]", i);
    SceneObject obj;
    obj.id = r.String(r.Field(o, path, "id"), path + ".id");
    const std::string kind = r.String(r.Field(o, path, "kind"), path + ".kind");
    auto parsed = ParseObjectKind(kind);
    if (!parsed)
      r.Fail(path + ".kind", fmt::format("unknown kind '{}' (expected pickable, placeable, hand or "
                                         "occluder)",
                                         Excerpt(kind)));
    obj.kind = *parsed;
    obj.shape = ParseShape(r, r.Field(o, path, "shape"), path + ".shape");
    obj.pose.position = r.Vector<3>(r.Field(o, path, "position"), path + ".position");
    if (o.contains("orientation")) {
      const Eigen::Vector4d q = r.Vector<4>(o["orientation"], path + ".orientation");
      obj.pose.orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);  // w, x, y, z
    }
    if (o.contains("color")) obj.color = r.String(o["color"], path + ".color");
    if (o.contains("hand")) {
      const std::string side = r.String(o["hand"], path + ".hand");
      obj.hand = ParseHand(side);
      if (!obj.hand) r.Fail(path + ".hand", fmt::format("expected \"left\" or \"right\", got '{}'", Excerpt(side)));
    }
    objects.push_back(std::move(obj));
  }
  return Scene::Create(std::move(name), std::move(objects), source);
}

Scene LoadScene(const std::filesystem::path& path) { return SceneFromJson(ReadJsonFile(path), path.string()); }

json SceneToJson(const Scene& scene) {
  json objs = json::array();
  for (const SceneObject& o : scene.objects()) {
    json shape;
    if (o.shape.type == ShapeType::kBox) {
      shape = {{"type", "box"}, {"size", {o.shape.size.x(), o.shape.size.y(), o.shape.size.z()}}};
    } else {
      shape = {{"type", "cylinder"}, {"radius", o.shape.radius()}, {"height", o.shape.height()}};
    }
    const auto& p = o.pose.position;
    const auto& q = o.pose.orientation;
    json obj = {{"id", o.id},
                {"kind", std::string(ToString(o.kind))},
                {"shape", shape},
                {"position", {p.x(), p.y(), p.z()}},
                {"orientation", {q.w(), q.x(), q.y(), q.z()}}};
    if (!o.color.empty()) obj["color"] = o.color;
    if (o.hand) obj["hand"] = std::string(ToString(*o.hand));
    objs.push_back(std::move(obj));
  }
  return {{"schema_version", kSceneSchemaVersion}, {"name", scene.name()}, {"objects", objs}};
}

}  // namespace intentscope::scene
