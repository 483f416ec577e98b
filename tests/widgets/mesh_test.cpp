#include "widgets/sceneview/mesh.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

#include <QImage>
#include <QTest>
#include <gtest/gtest.h>

#include "tests/support/gui_test.h"
#include "tests/support/shared_data.h"
#include "tests/widgets/test_study.h"
#include "widgets/sceneview/scene_view.h"

namespace intentscope::widgets {
namespace {

namespace fs = std::filesystem;

TEST(MeshTest, BuiltInGripperIsAPalmAndTwoFingersInTheGripperBox) {
  const Mesh mesh = builtinGripperMesh();
  EXPECT_EQ(mesh.triangleCount(), 3u * 12u);  // three boxes
  EXPECT_EQ(mesh.positions.size(), mesh.normals.size());
  // Within the 0.08 × 0.08 × 0.14 m gripper box of SPEC §1, centred on it.
  EXPECT_NEAR(mesh.boundsMin().x(), -0.04f, 1e-6f);
  EXPECT_NEAR(mesh.boundsMax().y(), 0.04f, 1e-6f);
  EXPECT_NEAR(mesh.boundsMin().z(), -0.07f, 1e-6f);
  EXPECT_NEAR(mesh.boundsMax().z(), 0.07f, 1e-6f);
}

TEST(MeshTest, FitToBoxCentresAndScalesTheLargestExtent) {
  Mesh box = makeBox({2.0f, 4.0f, 1.0f});
  for (QVector3D& p : box.positions) p += QVector3D(10, 20, 30);
  box.fitToBox(0.14f);
  EXPECT_NEAR(box.boundsMax().y() - box.boundsMin().y(), 0.14f, 1e-6f);
  EXPECT_NEAR(box.boundsMax().x() - box.boundsMin().x(), 0.07f, 1e-6f);
  EXPECT_NEAR(box.boundsMin().z() + box.boundsMax().z(), 0.0f, 1e-6f);
}

TEST(MeshTest, PrimitivesHaveOutwardNormalsAndTheirSize) {
  const Mesh cylinder = makeCylinder(0.05f, 0.2f, 32);
  EXPECT_EQ(cylinder.triangleCount(), 32u * 4u);
  EXPECT_NEAR(cylinder.boundsMax().z(), 0.1f, 1e-6f);
  EXPECT_NEAR(cylinder.boundsMax().x(), 0.05f, 1e-6f);
  for (std::size_t i = 0; i < cylinder.positions.size(); ++i) {
    const QVector3D& p = cylinder.positions[i];
    // Side normals point away from the axis, cap normals away from the middle.
    EXPECT_GE(QVector3D::dotProduct(p, cylinder.normals[i]), 0.0f) << i;
  }
}

TEST(MeshTest, MissingOrBrokenFilesThrowNamingTheFile) {
  try {
    loadMesh("/nonexistent/gripper.stl");
    FAIL() << "no exception";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/gripper.stl"), std::string::npos) << e.what();
  }
  const fs::path junk = fs::temp_directory_path() / "intentscope-junk-mesh.obj";
  {
    std::FILE* f = std::fopen(junk.c_str(), "w");
    std::fputs("this is not a mesh\n", f);
    std::fclose(f);
  }
  EXPECT_THROW(loadMesh(junk), MeshError);
  fs::remove(junk);
}

/// Every mesh file under ../shared/assets (grippers and scene objects): the
/// formats the Load Gripper Mesh dialog offers (OBJ, STL, COLLADA, glTF).
/// Textures, .mtl files and licences beside them are not meshes.
std::vector<fs::path> SharedMeshes() {
  std::vector<fs::path> files;
  const fs::path root = testing::SharedDir() / "assets";
  if (!fs::exists(root)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    std::string ext = entry.path().extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".stl" || ext == ".obj" || ext == ".dae" || ext == ".gltf" || ext == ".glb")
      files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(MeshTest, FindsTheSharedGripperAndSceneMeshes) {
  INTENTSCOPE_REQUIRE_SHARED("assets");
  const std::vector<fs::path> files = SharedMeshes();
  // 20 gripper parts and 3 scene objects when this was written; more may come.
  EXPECT_GE(files.size(), 23u);
  const fs::path root = testing::SharedDir() / "assets";
  // The scene meshes, beside the grippers: the scan must reach them.
  for (const char* scene :
       {"scene/bullet3_table/table.obj", "scene/bullet3_table/table2.obj", "scene/bullet3_toys/cylinder.obj"})
    EXPECT_TRUE(std::find(files.begin(), files.end(), root / scene) != files.end()) << "not found: " << scene;
}

TEST(MeshTest, LoadsEverySharedMesh) {
  INTENTSCOPE_REQUIRE_SHARED("assets");
  const std::vector<fs::path> files = SharedMeshes();
  ASSERT_GE(files.size(), 23u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    Mesh mesh;
    ASSERT_NO_THROW(mesh = loadMesh(file));
    EXPECT_GE(mesh.triangleCount(), 12u);  // the smallest is the table's cube
    EXPECT_EQ(mesh.positions.size(), mesh.normals.size());
    mesh.fitToBox(0.14f);
    const QVector3D extent = mesh.boundsMax() - mesh.boundsMin();
    EXPECT_NEAR(std::max({extent.x(), extent.y(), extent.z()}), 0.14f, 1e-4f);
    // Centred: bullet3_toys/cylinder.obj has its pivot far off its middle.
    const QVector3D centre = 0.5f * (mesh.boundsMin() + mesh.boundsMax());
    EXPECT_NEAR(centre.length(), 0.0f, 1e-5f);
  }
}

// Pixels that differ between two renders of the same view.
int ChangedPixels(const QImage& a, const QImage& b) {
  int changed = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      if (a.pixel(x, y) != b.pixel(x, y)) ++changed;
  return changed;
}

TEST(MeshTest, RendersEverySharedMeshInTheSceneView) {
  INTENTSCOPE_REQUIRE_SHARED("assets");
  INTENTSCOPE_REQUIRE_GL();
  auto loaded = std::make_shared<study::LoadedStudy>(testing::MakeTestStudy());
  auto study = std::shared_ptr<const study::Study>(loaded, &loaded->study);
  SceneView view;
  view.resize(400, 300);
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  view.setStudy(study);
  // The default camera sees both grippers at their rest poses (no trial selected).
  view.setGripperMesh(Mesh{});
  const QImage empty = view.grabFramebuffer();
  ASSERT_TRUE(view.glReady()) << view.glError().toStdString();
  view.setGripperMesh(builtinGripperMesh());
  const QImage builtin = view.grabFramebuffer();
  EXPECT_GT(ChangedPixels(empty, builtin), 100);
  const std::vector<fs::path> files = SharedMeshes();
  ASSERT_GE(files.size(), 23u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    Mesh mesh = loadMesh(file);
    mesh.fitToBox(0.14f);
    view.setGripperMesh(std::move(mesh));
    const QImage image = view.grabFramebuffer();
    EXPECT_GT(ChangedPixels(empty, image), 100) << "the gripper did not show";
  }
}

}  // namespace
}  // namespace intentscope::widgets
