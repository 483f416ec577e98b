#include "engine/importers/hot3d.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/common/input_error.h"
#include "engine/study/study_io.h"
#include "tests/support/shared_data.h"

namespace intentscope::importers {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

constexpr const char* kSample = "datasets/hot3d_sample/Aria/P0003_c701bd11";

fs::path Recording() { return intentscope::testing::SharedDir() / kSample; }

const ImportedStudy& Imported() {
  static const ImportedStudy imported = ReadHot3d(Recording());
  return imported;
}

const study::Trial& TrialOf(const ImportedStudy& s) { return s.study.participants.at(0).blocks.at(0).trials.at(0); }

const ObjectSummary* FindObject(const ImportSummary& s, const std::string& id) {
  for (const ObjectSummary& o : s.objects)
    if (o.id == id) return &o;
  return nullptr;
}

TEST(Hot3dTest, ExcerptImports) {
  INTENTSCOPE_REQUIRE_SHARED(kSample);
  const ImportedStudy& s = Imported();
  ASSERT_EQ(s.study.TrialCount(), 1u);
  const study::Trial& t = TrialOf(s);
  EXPECT_EQ(t.info.id, "P0003_c701bd11");
  EXPECT_EQ(t.info.participant, "P0003");
  // 1.100111 s of ground truth at 120 Hz.
  EXPECT_EQ(t.FrameCount(), 133u);
  EXPECT_EQ(s.study.frame_rate, 120.0);
  // The clock offset of FORMAT.md §1, derived from all 68 headset poses.
  EXPECT_THAT(s.summary.notes, ::testing::Contains(HasSubstr("clock offset 56833060906627 ns (device − time code), "
                                                             "derived from 68 of 68 headset poses")));
  EXPECT_THAT(s.summary.notes, ::testing::Contains(HasSubstr("MPS personalized eye gaze")));
  // Streams: 11 gaze samples, 68 poses each, nothing dropped.
  for (const StreamSummary& st : s.summary.streams) {
    EXPECT_EQ(st.rows, st.stream == "gaze" ? 11u : 68u) << st.stream;
    EXPECT_EQ(st.used, st.rows) << st.stream;
  }
  for (const study::GazeSample& g : t.gaze) EXPECT_TRUE(g.valid);
  for (Hand h : kBothHands)
    for (std::size_t i = 0; i < t.FrameCount(); ++i) EXPECT_TRUE(t.hand(h, i).valid);
  // The four objects with meshes have their boxes (FORMAT.md §5 extents).
  auto sizes = [&](const std::string& id) {
    const auto i = s.study.scene.IndexOf(id);
    EXPECT_TRUE(i.has_value()) << id;
    if (!i) return Eigen::Vector3d(0, 0, 0);
    Eigen::Vector3d v = s.study.scene.object(*i).shape.size;
    std::sort(v.data(), v.data() + 3);
    return v;
  };
  EXPECT_TRUE(sizes("puzzle_toy").isApprox(Eigen::Vector3d(0.058, 0.058, 0.058), 0.03));
  EXPECT_TRUE(sizes("keyboard").isApprox(Eigen::Vector3d(0.02, 0.13, 0.43), 0.05));
  EXPECT_TRUE(sizes("mouse").isApprox(Eigen::Vector3d(0.04, 0.07, 0.11), 0.08));
  EXPECT_TRUE(sizes("cellphone").isApprox(Eigen::Vector3d(0.01, 0.07, 0.15), 0.08));
  // The world is aligned: z up, the lowest object bottom on z = 0, objects in front (+y).
  for (std::size_t i = 0; i < s.study.scene.size(); ++i) {
    const scene::SceneObject& o = s.study.scene.object(i);
    if (o.kind == scene::ObjectKind::kHand) continue;
    EXPECT_GT(o.pose.position.y(), 0.2) << o.id;
    EXPECT_GT(o.pose.position.z(), -0.01) << o.id;
  }
  EXPECT_GT(t.head[0].position.z(), 0.3);
}

TEST(Hot3dTest, GazeRayWithinTenDegreesOfTheObjectClusterInEveryFrame) {
  INTENTSCOPE_REQUIRE_SHARED(kSample);
  const ImportedStudy& s = Imported();
  const study::Trial& t = TrialOf(s);
  double worst = 0.0;
  for (std::size_t i = 0; i < t.FrameCount(); ++i) {
    const study::GazeSample& g = t.gaze[i];
    double best = 180.0;
    for (std::size_t k = 0; k < s.study.scene.size(); ++k) {
      const scene::SceneObject& o = s.study.scene.object(k);
      if (o.kind == scene::ObjectKind::kHand) continue;
      const Eigen::Vector3d to = (o.pose.position - g.origin).normalized();
      best = std::min(best, std::acos(std::clamp(to.dot(g.direction), -1.0, 1.0)) * 180.0 / std::numbers::pi);
    }
    worst = std::max(worst, best);
  }
  EXPECT_LE(worst, 10.0);
  // The ray points down into the objects, 0.4–0.7 m away.
  EXPECT_LT(t.gaze[0].direction.z(), -0.3);
}

TEST(Hot3dTest, TheCoffeePotIsTheOnlyMovedObjectAndTheLeftHandHoldsIt) {
  INTENTSCOPE_REQUIRE_SHARED(kSample);
  const ImportedStudy& s = Imported();
  const ObjectSummary* pot = FindObject(s.summary, "coffee_pot");
  ASSERT_NE(pot, nullptr);
  EXPECT_GT(pot->moved, 0.005);
  for (const ObjectSummary& o : s.summary.objects) {
    if (o.id == "coffee_pot") continue;
    EXPECT_LT(o.moved, 0.0015) << o.id;
    EXPECT_EQ(o.role, o.id == "mug_white" ? "skipped" : "occluder") << o.id;  // the mug has no mesh either
  }
  // No mesh and no box option: reported, not in the scene.
  EXPECT_EQ(pot->role, "skipped");
  EXPECT_FALSE(s.study.scene.IndexOf("coffee_pot").has_value());
  EXPECT_THAT(pot->note, HasSubstr("no mesh (228358276546933.glb) and no box option"));
  EXPECT_EQ(FindObject(s.summary, "mug_white")->role, "skipped");
  // Derived: the left hand holds the pot throughout; the right hand nothing.
  ASSERT_EQ(s.summary.grasps.size(), 1u);
  EXPECT_EQ(s.summary.grasps[0].hand, Hand::kLeft);
  EXPECT_EQ(s.summary.grasps[0].object, "coffee_pot");
  const study::Trial& t = TrialOf(s);
  for (std::size_t i = 0; i < t.FrameCount(); ++i) {
    EXPECT_TRUE(t.hand(Hand::kLeft, i).trigger) << i;
    EXPECT_FALSE(t.hand(Hand::kRight, i).trigger) << i;
  }
  EXPECT_TRUE(s.summary.labels_derived);
  EXPECT_FALSE(s.summary.place_intentions);
  EXPECT_TRUE(s.labels.empty());  // already held at the start; nothing to label
}

TEST(Hot3dTest, BoxOptionMakesThePotAPickableTargetAndRegionsPlaceables) {
  INTENTSCOPE_REQUIRE_SHARED(kSample);
  Hot3dOptions options;
  options.object_boxes["coffee_pot"] = Eigen::Vector3d(0.15, 0.15, 0.2);
  options.default_object_box = Eigen::Vector3d(0.1, 0.1, 0.12);
  options.place_regions.push_back(
      {"shelf", {Eigen::Vector3d(0.5, 0.5, -0.4), Eigen::Quaterniond::Identity()}, Eigen::Vector3d(0.2, 0.2, 0.05)});
  const ImportedStudy s = ReadHot3d(Recording(), options);
  const auto pot = s.study.scene.IndexOf("coffee_pot");
  ASSERT_TRUE(pot.has_value());
  EXPECT_EQ(s.study.scene.object(*pot).kind, scene::ObjectKind::kPickable);
  EXPECT_EQ(s.study.scene.object(*s.study.scene.IndexOf("mug_white")).kind, scene::ObjectKind::kOccluder);
  EXPECT_EQ(FindObject(s.summary, "mug_white")->box, "option");
  EXPECT_EQ(s.study.scene.object(*s.study.scene.IndexOf("shelf")).kind, scene::ObjectKind::kPlaceable);
  EXPECT_TRUE(s.summary.place_intentions);
  const study::Trial& t = TrialOf(s);
  EXPECT_EQ(t.object_ids, std::vector<std::string>{"coffee_pot"});
  EXPECT_EQ(t.info.pick_target, "coffee_pot");
  EXPECT_EQ(t.info.block, study::BlockType::kLeft);
  ASSERT_EQ(s.summary.grasps.size(), 1u);
  EXPECT_THAT(s.summary.grasps[0].note, HasSubstr("grasp under way at the trial start"));
}

TEST(Hot3dTest, DeviceSubtypeMovesTheGazeOriginByTwoMillimetres) {
  INTENTSCOPE_REQUIRE_SHARED(kSample);
  // In HOT3D's world (the aligned one is placed by the eyes, which move too).
  Hot3dOptions options;
  options.world = WorldFrame::kHot3d;
  const ImportedStudy s = ReadHot3d(Recording(), options);
  options.device = AriaSubtype::kDvtL;
  const ImportedStudy l = ReadHot3d(Recording(), options);
  const double d = (TrialOf(l).gaze[0].origin - TrialOf(s).gaze[0].origin).norm();
  EXPECT_NEAR(d, 0.0024356, 1e-7);
  EXPECT_TRUE(TrialOf(l).gaze[0].direction.isApprox(TrialOf(s).gaze[0].direction, 1e-12));
}

TEST(Hot3dTest, AWrongClockOffsetPutsTheGazeOutsideTheTrajectory) {
  INTENTSCOPE_REQUIRE_SHARED(kSample);
  Hot3dOptions options;
  options.clock_offset_ns = 56'833'060'906'627 - 10'000'000'000;  // 10 s off
  try {
    ReadHot3d(Recording(), options);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.file(), HasSubstr("personalized_eye_gaze.csv"));
    EXPECT_EQ(e.line(), 2u);
    EXPECT_EQ(e.field(), "tracking_timestamp_us");
    EXPECT_THAT(e.what(), HasSubstr("outside the headset trajectory's time range"));
  }
  // The right offset, given, is the derived one.
  options.clock_offset_ns = 56'833'060'906'627;
  EXPECT_TRUE(TrialOf(ReadHot3d(Recording(), options))
                  .gaze[5]
                  .direction.isApprox(TrialOf(Imported()).gaze[5].direction, 1e-15));
}

// A recording whose object pose file lacks a column says which file, which
// column, and that HOT3D's format asks for it (there is no mapping here).
TEST(Hot3dTest, AMissingColumnNamesTheFileTheColumnAndTheFormat) {
  INTENTSCOPE_REQUIRE_SHARED(kSample);
  const fs::path copy = fs::temp_directory_path() / ("intentscope-hot3d-column-" + std::to_string(::getpid()));
  fs::remove_all(copy);
  fs::copy(Recording(), copy, fs::copy_options::recursive);
  const fs::path poses = copy / "dynamic_objects.csv";
  std::string text;
  {
    std::ifstream in(poses, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::size_t at = text.find("q_wo_w");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 6, "qw");
  std::ofstream(poses, std::ios::binary) << text;
  Hot3dOptions options;
  options.object_library = Recording().parent_path().parent_path() / "object_library";
  try {
    ReadHot3d(copy, options);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), poses.string());
    EXPECT_EQ(e.line(), 1u);
    EXPECT_EQ(e.field(), "q_wo_w");
    EXPECT_THAT(e.what(), HasSubstr("missing column 'q_wo_w' (the HOT3D pose file format names it"));
    EXPECT_THAT(e.what(), ::testing::Not(HasSubstr("mapping")));
  }
  fs::remove_all(copy);
}

TEST(Hot3dTest, UnknownObjectInTheOptionsIsAnError) {
  INTENTSCOPE_REQUIRE_SHARED(kSample);
  Hot3dOptions options;
  options.object_boxes["teapot"] = Eigen::Vector3d(0.1, 0.1, 0.1);
  try {
    ReadHot3d(Recording(), options);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "object_boxes");
    EXPECT_THAT(e.what(), HasSubstr("no object 'teapot' in the recording (its objects: mug_white, keyboard"));
  }
}

TEST(Hot3dTest, WrittenStudyLoadsWithItsImportRecord) {
  INTENTSCOPE_REQUIRE_SHARED(kSample);
  const fs::path out = fs::temp_directory_path() / fmt::format("intentscope-hot3d-{}", ::getpid());
  fs::remove_all(out);
  std::size_t calls = 0;
  const ImportSummary summary =
      ImportHot3d(Recording(), out, {}, {}, [&](std::size_t, std::size_t, std::string_view) { ++calls; });
  EXPECT_GT(calls, 8u);
  const study::LoadedStudy loaded = study::LoadStudy(out);
  EXPECT_EQ(loaded.study.TrialCount(), 1u);
  EXPECT_TRUE(loaded.labels.empty());
  EXPECT_TRUE(loaded.study.scene.placeables().empty());
  const auto record = ReadImportRecord(out);
  ASSERT_TRUE(record.has_value());
  EXPECT_EQ(record->format, "hot3d");
  EXPECT_TRUE(record->labels_derived);
  EXPECT_FALSE(record->place_intentions);
  EXPECT_THAT(record->labels_rule, HasSubstr("wrist within 0.12 m"));
  EXPECT_EQ(record->labels_sha256.size(), 64u);
  // The summary is kept for the front ends that show it later (the study dock).
  EXPECT_EQ(record->summary, SummaryLines(summary));
  EXPECT_THAT(record->summary, ::testing::Contains(HasSubstr("no mesh (223371871635142.glb) and no box option")));
  EXPECT_TRUE(fs::exists(out / "labels" / "derived.csv"));
  // Cancelled: nothing.
  std::atomic<bool> cancel{false};
  const fs::path other = out.string() + "-cancelled";
  const ImportSummary c = ImportHot3d(
      Recording(), other, {}, {}, [&](std::size_t done, std::size_t, std::string_view) { cancel = done >= 3; },
      &cancel);
  EXPECT_TRUE(c.cancelled);
  EXPECT_FALSE(fs::exists(other));
  fs::remove_all(out);
}

}  // namespace
}  // namespace intentscope::importers
