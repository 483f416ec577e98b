#include "engine/scene/scene.h"

#include <unistd.h>

#include <fstream>

#include <gmock/gmock.h>
#include <nlohmann/json.hpp>
#include <gtest/gtest.h>

#include "engine/common/input_error.h"
#include "engine/scene/scene_json.h"
#include "tests/support/shared_data.h"

namespace intentscope::scene {
namespace {

using nlohmann::json;

Scene PaperScene() { return LoadScene(testing::ResourceDir() / "scenes" / "pick-place-12.json"); }

TEST(SceneTest, PaperSceneHasTheLayoutOfSpecSection1) {
  const Scene s = PaperScene();
  ASSERT_EQ(s.pickables().size(), 6u);
  ASSERT_EQ(s.placeables().size(), 6u);
  ASSERT_TRUE(s.HandIndex(Hand::kLeft) && s.HandIndex(Hand::kRight));
  for (std::size_t i : s.pickables()) {
    const SceneObject& a = s.object(i);
    EXPECT_EQ(a.shape.type, ShapeType::kCylinder);
    EXPECT_DOUBLE_EQ(a.shape.radius(), 0.05);
    EXPECT_DOUBLE_EQ(a.shape.height(), 0.20);
    EXPECT_NEAR(a.pose.position.z(), 0.10, 1e-12) << a.id << " must stand on the table";
  }
  // Rows 0.10 m apart; the far row (even ids) is the one further away.
  const auto& a0 = s.object(*s.IndexOf("a0")).pose.position;
  const auto& a1 = s.object(*s.IndexOf("a1")).pose.position;
  EXPECT_NEAR(a0.y() - a1.y(), 0.10, 1e-12);
  // Coasters 0.66 m apart in x, 0.20 m in y.
  const auto& b0 = s.object(*s.IndexOf("b0")).pose.position;
  const auto& b1 = s.object(*s.IndexOf("b1")).pose.position;
  const auto& b3 = s.object(*s.IndexOf("b3")).pose.position;
  EXPECT_NEAR(b3.x() - b0.x(), 0.66, 1e-12);
  EXPECT_NEAR(b0.y() - b1.y(), 0.20, 1e-12);
}

TEST(SceneTest, JsonRoundTrip) {
  const Scene s = PaperScene();
  const Scene back = SceneFromJson(SceneToJson(s), "roundtrip");
  ASSERT_EQ(back.size(), s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_EQ(back.object(i).id, s.object(i).id);
    EXPECT_EQ(back.object(i).kind, s.object(i).kind);
    EXPECT_TRUE(back.object(i).shape.size.isApprox(s.object(i).shape.size));
    EXPECT_TRUE(back.object(i).pose.position.isApprox(s.object(i).pose.position));
  }
}

json Minimal() {
  return json::parse(R"({"schema_version": 1, "objects": [
    {"id": "a0", "kind": "pickable", "shape": {"type": "cylinder", "radius": 0.05, "height": 0.2},
     "position": [0, 0.3, 0.1]}]})");
}

void ExpectRejected(const json& j, const std::string& field, const std::string& words) {
  try {
    SceneFromJson(j, "bad.json");
    FAIL() << "accepted a scene with a bad " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.json");
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(SceneTest, RejectsBadFieldsByName) {
  json j = Minimal();
  j["schema_version"] = 7;
  ExpectRejected(j, "schema_version", "unsupported scene schema version 7");

  j = Minimal();
  j["objects"][0]["kind"] = "furniture";
  ExpectRejected(j, "objects[0].kind", "unknown kind 'furniture'");

  j = Minimal();
  j["objects"][0]["shape"]["radius"] = "wide";
  ExpectRejected(j, "objects[0].shape.radius", "expected a number");

  j = Minimal();
  j["objects"][0]["shape"]["radius"] = -1;
  ExpectRejected(j, "objects[0].shape", "positive");

  j = Minimal();
  j["objects"].push_back(j["objects"][0]);
  ExpectRejected(j, "objects[1].id", "duplicate object id 'a0'");

  j = Minimal();
  j["objects"][0]["orientation"] = {2, 0, 0, 0};
  ExpectRejected(j, "objects[0].orientation", "norm 2");

  j = Minimal();
  j["objects"][0].erase("position");
  ExpectRejected(j, "objects[0].position", "missing field");

  j = Minimal();
  j["objects"][0]["kind"] = "hand";
  ExpectRejected(j, "objects[0].hand", "hand object needs");
}

TEST(SceneTest, RejectsWhatWouldWrapOrIsImplausible) {
  json j = Minimal();
  j["schema_version"] = 4294967297;  // was read as an int: 1
  ExpectRejected(j, "schema_version", "unsupported scene schema version 4294967297");
  j = Minimal();
  j["objects"][0]["position"] = {0, 1e308, 0.1};
  ExpectRejected(j, "objects[0].position", "within ±1000 m");
  j = Minimal();
  j["objects"][0]["shape"]["radius"] = 1e300;
  ExpectRejected(j, "objects[0].shape", "at most 1000 m");
}

TEST(SceneTest, QuotesLargeValuesShortened) {
  json j = Minimal();
  j["objects"][0]["kind"] = std::string(10'000'000, 'k');
  try {
    SceneFromJson(j, "bad.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_LT(std::string(e.what()).size(), 300u);
    EXPECT_THAT(std::string(e.what()), ::testing::HasSubstr("kkk…"));
  }
  j = Minimal();
  json big = json::array();
  for (int i = 0; i < 100'000; ++i) big.push_back({{"k", i}});
  j["objects"][0]["id"] = big;
  ExpectRejected(j, "objects[0].id", "expected a string, got [{\"k\":0},{\"k\":1}");
}

TEST(SceneTest, ADeeplyNestedFileIsRefusedWithoutExhaustingTheStack) {
  const auto path =
      std::filesystem::temp_directory_path() / ("intentscope-deep-scene-" + std::to_string(::getpid()) + ".json");
  std::ofstream(path) << "{\"schema_version\": " << std::string(100'000, '[') << std::string(100'000, ']') << "}";
  try {
    LoadScene(path);  // the message about the schema version used to print the value: a stack overflow
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 1u);
    EXPECT_EQ(e.column(), 19u + 64u);
    EXPECT_THAT(std::string(e.what()), ::testing::HasSubstr("nested deeper than 64 levels"));
  }
  std::filesystem::remove(path);
}

TEST(SceneTest, SyntaxErrorNamesLineAndColumn) {
  const auto path = std::filesystem::temp_directory_path() / "intentscope-bad-scene.json";
  {
    std::ofstream out(path);
    out << "{\n  \"schema_version\": 1,\n  \"objects\": [,]\n}\n";
  }
  try {
    LoadScene(path);
    FAIL() << "accepted invalid JSON";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3u) << e.what();
    EXPECT_GT(e.column(), 0u);
  }
  std::filesystem::remove(path);
}

TEST(SceneTest, WorksForOtherLayouts) {
  json j = Minimal();
  j["objects"].push_back(json::parse(
      R"({"id": "tray", "kind": "placeable", "shape": {"type": "box", "size": [0.3, 0.2, 0.01]},
          "position": [0.2, 0.5, 0.005]})"));
  const Scene s = SceneFromJson(j, "two.json");
  EXPECT_EQ(s.pickables().size(), 1u);
  EXPECT_EQ(s.placeables().size(), 1u);
  EXPECT_FALSE(s.HandIndex(Hand::kLeft).has_value());
}

}  // namespace
}  // namespace intentscope::scene
