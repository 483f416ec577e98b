#include "engine/features/study_features.h"

#include <atomic>

#include <gtest/gtest.h>

#include "engine/scene/scene_json.h"
#include "engine/sim/simulate.h"
#include "tests/support/shared_data.h"

namespace intentscope::features {
namespace {

const study::Study& SmallStudy() {
  static const study::Study study = [] {
    sim::SimulationOptions options;
    options.scene = scene::LoadScene(intentscope::testing::ResourceDir() / "scenes" / "pick-place-12.json");
    options.participants = 1;
    options.trials_per_block = 2;
    options.seed = 7;
    options.threads = 1;
    return sim::SimulateStudy(options);
  }();
  return study;
}

TEST(StudyFeaturesTest, ParallelEqualsSerialAndReportsProgress) {
  const study::Study& study = SmallStudy();
  StudyFeaturesOptions serial;
  serial.threads = 1;
  StudyFeaturesOptions parallel;
  parallel.threads = 2;
  std::size_t calls = 0, last_done = 0;
  const StudyFeatures a = ComputeStudyFeatures(study, HandChoice::kActing, nullptr, serial);
  const StudyFeatures b =
      ComputeStudyFeatures(study, HandChoice::kActing, nullptr, parallel, [&](std::size_t done, std::size_t total) {
        ++calls;
        last_done = std::max(last_done, done);
        EXPECT_EQ(total, study.TrialCount());
      });
  ASSERT_EQ(a.tables.size(), study.TrialCount());
  ASSERT_EQ(b.tables.size(), study.TrialCount());
  EXPECT_FALSE(b.cancelled);
  EXPECT_EQ(calls, study.TrialCount());
  EXPECT_EQ(last_done, study.TrialCount());
  const auto trials = TrialsInOrder(study);
  for (std::size_t i = 0; i < a.tables.size(); ++i) {
    EXPECT_EQ(a.tables[i].trial, trials[i]->info.id);
    EXPECT_EQ(a.tables[i].values.rows(), static_cast<Eigen::Index>(trials[i]->FrameCount()));
    EXPECT_TRUE(a.tables[i].values.allFinite());
    EXPECT_EQ(a.tables[i].values, b.tables[i].values) << i;
  }
}

TEST(StudyFeaturesTest, GazeOnTheTargetBeforeThePress) {
  // The simulated gaze lands on the pick target before the hand gets there:
  // in the last 100 ms before the press its AOI leads on average.
  const study::Study& study = SmallStudy();
  const StudyFeatures f = ComputeStudyFeatures(study, HandChoice::kActing);
  const auto trials = TrialsInOrder(study);
  double target = 0.0, others = 0.0;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const FeatureTable& t = f.tables[i];
    const double press = ActingSwitchTime(*trials[i], nullptr);
    const int target_column = *FeatureColumns(study.scene, true).Find("aoi_" + trials[i]->info.pick_target);
    for (Eigen::Index r = 0; r < t.values.rows(); ++r) {
      const double time = t.values(r, 0);
      if (time < press - 0.1 || time >= press) continue;
      target += t.values(r, target_column);
      others += t.values.row(r).segment(2, 6).sum() - t.values(r, target_column);
    }
  }
  EXPECT_GT(target, others);
}

TEST(StudyFeaturesTest, CancelBeforeStartGivesNoTables) {
  std::atomic<bool> cancel{true};
  const StudyFeatures f = ComputeStudyFeatures(SmallStudy(), HandChoice::kLeft, nullptr, {}, {}, &cancel);
  EXPECT_TRUE(f.cancelled);
  EXPECT_TRUE(f.tables.empty());
}

}  // namespace
}  // namespace intentscope::features
