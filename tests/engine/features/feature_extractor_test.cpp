#include "engine/features/feature_extractor.h"

#include <algorithm>
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/common/input_error.h"
#include "engine/features/feature_csv.h"
#include "engine/scene/scene_json.h"
#include "tests/support/shared_data.h"

namespace intentscope::features {
namespace {

scene::Scene DemoScene() {
  return scene::LoadScene(intentscope::testing::ResourceDir() / "scenes" / "pick-place-12.json");
}

// A short hand-made trial: the eye looks at a3, then blinks for 200 ms, in a
// handover R→L block; the right hand presses at frame 10, the left at 30.
study::Trial MakeTrial(const scene::Scene& scene) {
  study::Trial trial;
  trial.info.id = "T0";
  trial.info.block = study::BlockType::kHandoverRightToLeft;
  trial.info.pick_target = "a3";
  trial.info.place_target = "b0";
  const Eigen::Vector3d eye(0, -0.25, 0.45);
  const Eigen::Vector3d a3 = scene.object(*scene.IndexOf("a3")).pose.position;
  const int frames = 60;
  for (int f = 0; f < frames; ++f) {
    trial.time.push_back(f / 120.0);
    study::GazeSample g;
    g.origin = eye;
    g.direction = (a3 + Eigen::Vector3d(0, 0, 0.05) - eye).normalized();
    g.valid = !(f >= 20 && f < 44);  // 24 frames = 200 ms invalid
    trial.gaze.push_back(g);
    trial.head.push_back(scene::Pose{});
    for (Hand h : kBothHands) {
      study::HandSample s;
      s.pose.position = h == Hand::kRight ? Eigen::Vector3d(0.25 - 0.002 * f, 0.05 + 0.004 * f, 0.2)
                                          : Eigen::Vector3d(-0.25, 0.05, 0.2);
      s.valid = true;
      s.trigger = h == Hand::kRight ? f >= 10 : f >= 30;
      trial.hands[Index(h)].push_back(s);
    }
  }
  trial.object_ids = {"a3"};
  for (int f = 0; f < frames; ++f) trial.object_poses.push_back(scene.object(*scene.IndexOf("a3")).pose);
  return trial;
}

TEST(FeatureColumnsTest, NamesFollowTheAoiOrderThenTpa) {
  const FeatureColumns columns(DemoScene(), true);
  ASSERT_EQ(columns.size(), 2 + 14 + 14);
  EXPECT_EQ(columns.names()[0], "time");
  EXPECT_EQ(columns.names()[1], "gs");
  EXPECT_EQ(columns.names()[2], "aoi_a0");
  EXPECT_EQ(columns.names()[15], "aoi_hand_right");
  EXPECT_EQ(columns.names()[16], "tpa_a0");
  EXPECT_EQ(columns.Find("tpa_hand_left"), 28);
  EXPECT_EQ(FeatureColumns(DemoScene(), false).size(), 16);
}

TEST(FeatureExtractorTest, RowsCarryTriggerAoiAndTpaOfTheRowHand) {
  const scene::Scene scene = DemoScene();
  const study::Trial trial = MakeTrial(scene);
  FeatureExtractor extractor(scene, 120.0);
  const FeatureTable table = extractor.Compute(trial, HandChoice::kRight);
  const FeatureColumns& c = extractor.columns();
  ASSERT_EQ(table.values.rows(), 60);
  ASSERT_EQ(table.values.cols(), c.size());
  EXPECT_TRUE(table.values.allFinite());
  const int a3 = *c.Find("aoi_a3");
  const int own_tpa = *c.Find("tpa_hand_right");
  for (int f = 0; f < 60; ++f) {
    EXPECT_DOUBLE_EQ(table.values(f, 0), f / 120.0);
    EXPECT_EQ(table.values(f, FeatureColumns::kGsColumn), f >= 10 ? 1.0 : 0.0) << f;
    EXPECT_EQ(table.hand[f], Hand::kRight);
    const double aoi_sum = table.values.row(f).segment(c.aoi_begin(), c.aoi_count()).sum();
    const double tpa_sum = table.values.row(f).segment(c.tpa_begin(), c.tpa_count()).sum();
    EXPECT_TRUE(std::abs(tpa_sum - 1.0) < 1e-9 || tpa_sum == 0.0) << f;
    EXPECT_EQ(table.values(f, own_tpa), 0.0);
    // Valid gaze → a3 dominates; a blink is held 150 ms (18 frames) after the
    // last valid frame 19, i.e. through frame 37 (frames 37/38 sit on the
    // boundary up to rounding), then 0 until frame 44.
    if (f <= 36 || f >= 44) {
      EXPECT_GT(table.values(f, a3), 0.9) << f;
      EXPECT_NEAR(aoi_sum, 1.0, 1e-9) << f;
    } else if (f >= 39) {
      EXPECT_EQ(aoi_sum, 0.0) << f;
    }
  }
  // AOI values are the renderer's.
  gaze::AoiRenderer renderer(scene);
  const gaze::AoiFrame frame = renderer.Render(trial.gaze[0].origin, trial.gaze[0].direction);
  for (int k = 0; k < c.aoi_count(); ++k) {
    EXPECT_DOUBLE_EQ(table.values(0, c.aoi_begin() + k), frame.probability[k]);
  }
}

TEST(FeatureExtractorTest, ActingHandSwitchesAtTheEndOfThePick) {
  const scene::Scene scene = DemoScene();
  const study::Trial trial = MakeTrial(scene);
  FeatureExtractor extractor(scene, 120.0);
  // Default labels: the right hand picks until its press at frame 10.
  EXPECT_DOUBLE_EQ(ActingSwitchTime(trial, nullptr), 10 / 120.0);
  const FeatureTable acting = extractor.Compute(trial, HandChoice::kActing);
  const FeatureTable left = extractor.Compute(trial, HandChoice::kLeft);
  const FeatureTable right = extractor.Compute(trial, HandChoice::kRight);
  for (int f = 0; f < 60; ++f) {
    const FeatureTable& expected = f < 10 ? right : left;
    EXPECT_EQ(acting.hand[f], f < 10 ? Hand::kRight : Hand::kLeft) << f;
    EXPECT_TRUE(acting.values.row(f).isApprox(expected.values.row(f), 1e-12)) << f;
  }
  // Edited labels move the switch.
  study::Labels labels = {{"T0", Hand::kRight, study::Phase::kPick, 0.0, 20 / 120.0, "a3"}};
  EXPECT_DOUBLE_EQ(ActingSwitchTime(trial, &labels), 20 / 120.0);
  EXPECT_EQ(extractor.Compute(trial, HandChoice::kActing, &labels).hand[15], Hand::kRight);
}

TEST(FeatureExtractorTest, GazeOnlyTablesHaveNoTpaColumns) {
  const scene::Scene scene = DemoScene();
  FeatureOptions options;
  options.with_tpa = false;
  FeatureExtractor extractor(scene, 120.0, options);
  const FeatureTable table = extractor.Compute(MakeTrial(scene), HandChoice::kLeft);
  EXPECT_EQ(table.values.cols(), 16);
  EXPECT_THAT(table.columns, ::testing::Not(::testing::Contains("tpa_a0")));
}

TEST(FeatureExtractorTest, RejectsStreamsOfTheWrongLength) {
  const scene::Scene scene = DemoScene();
  study::Trial trial = MakeTrial(scene);
  trial.gaze.pop_back();
  FeatureExtractor extractor(scene, 120.0);
  try {
    extractor.Compute(trial, HandChoice::kRight);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "gaze");
    EXPECT_THAT(e.problem(), ::testing::HasSubstr("expected 60"));
  }
}

TEST(FeatureCsvTest, HeaderAndOneRowPerFrame) {
  const scene::Scene scene = DemoScene();
  FeatureExtractor extractor(scene, 120.0);
  const FeatureTable table = extractor.Compute(MakeTrial(scene), HandChoice::kActing);
  const std::string csv = FeatureCsv({table});
  EXPECT_THAT(csv, ::testing::StartsWith("trial,time,hand,gs,aoi_a0,"));
  EXPECT_THAT(csv, ::testing::HasSubstr(",aoi_hand_right,tpa_a0,"));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 61);
  EXPECT_THAT(csv, ::testing::HasSubstr("\nT0,0.000000,right,0,"));
  EXPECT_THAT(csv, ::testing::HasSubstr("\nT0,0.250000,left,1,"));
}

}  // namespace
}  // namespace intentscope::features
