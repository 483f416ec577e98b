// docs/IMPORT.md's two worked examples are real files (docs/examples/) that
// import as they are, and the page shows their mappings verbatim: an example
// that drifts from the importer, or the page from the example, fails here.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/importers/import_result.h"
#include "engine/importers/mapped_csv.h"
#include "tests/support/shared_data.h"

namespace intentscope::importers {
namespace {

namespace fs = std::filesystem;
using ::testing::Contains;
using ::testing::HasSubstr;
using intentscope::testing::SourceDir;

std::string ReadText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path Example(const std::string& name) { return SourceDir() / "docs" / "examples" / name / "mapping.json"; }

TEST(WorkedExamplesTest, ImportMdShowsEachExamplesMappingVerbatim) {
  const std::string page = ReadText(SourceDir() / "docs" / "IMPORT.md");
  for (const char* name : {"unity-log", "ros-log"}) {
    const std::string mapping = ReadText(Example(name));
    ASSERT_FALSE(mapping.empty()) << name;
    EXPECT_NE(page.find(mapping), std::string::npos)
        << "docs/IMPORT.md does not show docs/examples/" << name << "/mapping.json as it is";
  }
}

TEST(WorkedExamplesTest, TheUnityLogImportsIntoTheStudysFrame) {
  const ImportedStudy imported = ReadMappedCsv(Example("unity-log"));
  ASSERT_EQ(imported.study.TrialCount(), 1u);
  const study::Trial& t = imported.study.participants.at(0).blocks.at(0).trials.at(0);
  ASSERT_EQ(t.FrameCount(), 49u);  // 0.4 s at 120 Hz
  // Unity (x right, y up, z forward), millimetres, the floor 0.75 m below the table top.
  EXPECT_TRUE(t.head[0].position.isApprox(Eigen::Vector3d(-0.02, -0.19, 0.50), 1e-12));
  EXPECT_TRUE(t.hand(Hand::kRight, 0).pose.position.isApprox(Eigen::Vector3d(0.25, -0.05, 0.15), 1e-12));
  EXPECT_TRUE(t.hand(Hand::kLeft, 0).pose.position.isApprox(Eigen::Vector3d(-0.25, -0.05, 0.15), 1e-12));
  // The logged cylinder a4 stands where the scene puts it until it is grasped.
  const auto a4 = t.ObjectColumn("a4");
  ASSERT_TRUE(a4.has_value());
  const auto index = imported.study.scene.IndexOf("a4");
  ASSERT_TRUE(index.has_value());
  const scene::SceneObject* object = &imported.study.scene.object(*index);
  EXPECT_TRUE(t.ObjectPose(0, *a4).position.isApprox(object->pose.position, 1e-12));
  // The blink at 200 ms is an invalid gaze sample; the gaze aims below the horizon.
  EXPECT_FALSE(t.gaze[24].valid);
  EXPECT_LT(t.gaze[0].direction.z(), 0.0);
  // The trigger pressed at 300 ms ends the default pick segment.
  ASSERT_EQ(imported.labels.size(), 1u);
  EXPECT_EQ(imported.labels[0].target, "a4");
  EXPECT_NEAR(imported.labels[0].end, 0.3, 1e-9);
  EXPECT_THAT(SummaryLines(imported.summary),
              Contains(HasSubstr("P01-right-00 gaze: 9 rows, 9 used (1 invalid); nothing dropped")));
}

TEST(WorkedExamplesTest, TheRosLogImportsIntoTheStudysFrame) {
  const ImportedStudy imported = ReadMappedCsv(Example("ros-log"));
  const study::Trial& t = imported.study.participants.at(0).blocks.at(0).trials.at(0);
  // REP 103 (x forward, y left, z up), base_link 0.75 m below the table top.
  EXPECT_TRUE(t.head[0].position.isApprox(Eigen::Vector3d(0, -0.3, 0.45), 1e-12));
  EXPECT_TRUE(t.hand(Hand::kRight, 0).pose.position.isApprox(Eigen::Vector3d(0.2, 0.1, 0.1), 1e-12));
  const auto cup = t.ObjectColumn("cup");
  ASSERT_TRUE(cup.has_value());
  const auto index = imported.study.scene.IndexOf("cup");
  ASSERT_TRUE(index.has_value());
  const scene::SceneObject* object = &imported.study.scene.object(*index);
  EXPECT_TRUE(t.ObjectPose(0, *cup).position.isApprox(object->pose.position, 1e-12));
  // The head-frame gaze of the second sample aims at the cup.
  const Eigen::Vector3d to_cup = (object->pose.position - t.head[12].position).normalized();
  EXPECT_GT(t.gaze[12].direction.dot(to_cup), std::cos(2.0 * M_PI / 180.0));
  // Grip pressed from 0.2 s to 0.3 s: pick the cup, then place it at the tray.
  ASSERT_EQ(imported.labels.size(), 2u);
  EXPECT_EQ(imported.labels[0].target, "cup");
  EXPECT_EQ(imported.labels[1].target, "tray");
}

}  // namespace
}  // namespace intentscope::importers
