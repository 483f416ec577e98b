#include "widgets/replay/trial_features.h"

#include <atomic>

#include <gtest/gtest.h>

#include "engine/common/input_error.h"
#include "engine/features/feature_extractor.h"
#include "tests/widgets/simulated_study.h"
#include "tests/widgets/test_study.h"

namespace intentscope::widgets {
namespace {

// The GUI must show the numbers the CLI writes: `intentscope-cli features`
// computes its tables with features::FeatureExtractor. Equality is exact.
void ExpectSameAsTheEngine(const study::Study& study, const study::Trial& trial) {
  const std::optional<TrialFeatures> gui = TrialFeatures::compute(study.scene, study.frame_rate, trial);
  ASSERT_TRUE(gui.has_value());
  features::FeatureExtractor extractor(study.scene, study.frame_rate);
  const std::array<features::FeatureTable, 2> both = extractor.ComputeBothHands(trial);
  for (Hand h : kBothHands) {
    EXPECT_EQ(gui->columns().names(), both[Index(h)].columns);
    ASSERT_EQ(gui->rows(h).rows(), both[Index(h)].values.rows());
    EXPECT_TRUE(gui->rows(h) == both[Index(h)].values) << trial.info.id << " " << ToString(h);
  }
  // The CLI's default table (--hand acting) is row by row one of the two.
  const features::FeatureTable acting = extractor.Compute(trial, features::HandChoice::kActing);
  for (Eigen::Index f = 0; f < acting.values.rows(); ++f)
    ASSERT_TRUE(acting.values.row(f) == gui->rows(acting.hand[static_cast<std::size_t>(f)]).row(f))
        << trial.info.id << " frame " << f;
}

TEST(TrialFeaturesTest, EqualsTheEnginesFeatureTablesOfBothHands) {
  const study::LoadedStudy closedForm = testing::MakeTestStudy();
  ExpectSameAsTheEngine(closedForm.study, *closedForm.study.FindTrial(testing::kFirstTestTrial));
  const testing::SimulatedStudy& simulated = testing::TinySimulatedStudy();
  for (const char* id : {"P01-right-00", "P01-handover_lr-01"})
    ExpectSameAsTheEngine(simulated.loaded.study, *simulated.loaded.study.FindTrial(id));
}

TEST(TrialFeaturesTest, OverlaysCarryTheTableValues) {
  const testing::SimulatedStudy& simulated = testing::TinySimulatedStudy();
  const study::Study& study = simulated.loaded.study;
  const study::Trial& trial = *study.FindTrial("P01-right-00");
  const TrialFeatures features = *TrialFeatures::compute(study.scene, study.frame_rate, trial);
  const features::FeatureColumns& columns = features.columns();
  int drawn = 0;
  for (std::size_t f = 0; f < features.frameCount(); f += 7) {
    for (Hand h : kBothHands) {
      const MotionOverlay overlay = features.overlayAt(h, f);
      for (const TargetPath& path : overlay.targets) {
        const int column = *columns.Find("tpa_" + path.targetId);
        EXPECT_EQ(path.tpa, features.rows(h)(static_cast<Eigen::Index>(f), column));
        EXPECT_EQ(path.points.size(), 9u);  // the hand + the 8 spline samples of SPEC §5
        ++drawn;
      }
    }
    // The AOI highlight is the largest AOI column of the frame.
    const std::optional<AoiHighlight> winner = features.aoiWinnerAt(f);
    const Eigen::RowVectorXd aoi =
        features.rows(Hand::kRight).row(static_cast<Eigen::Index>(f)).segment(columns.aoi_begin(), columns.aoi_count());
    if (aoi.maxCoeff() <= 0.0) {
      EXPECT_FALSE(winner.has_value());
    } else {
      ASSERT_TRUE(winner.has_value());
      EXPECT_EQ(winner->probability, aoi.maxCoeff());
      Eigen::Index best = 0;
      aoi.maxCoeff(&best);
      EXPECT_EQ(study.scene.object(winner->sceneIndex).id, columns.aoi_ids()[static_cast<std::size_t>(best)]);
    }
  }
  EXPECT_GT(drawn, 0);
}

TEST(TrialFeaturesTest, StopsWhenCancelledAndRejectsInconsistentStreams) {
  const study::LoadedStudy loaded = testing::MakeTestStudy();
  const study::Trial& trial = *loaded.study.FindTrial(testing::kFirstTestTrial);
  const std::atomic<bool> cancelled{true};
  EXPECT_FALSE(TrialFeatures::compute(loaded.study.scene, loaded.study.frame_rate, trial, &cancelled).has_value());

  study::Trial broken = trial;
  broken.gaze.pop_back();
  try {
    (void)TrialFeatures::compute(loaded.study.scene, loaded.study.frame_rate, broken);
    FAIL() << "a gaze stream one sample short was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "gaze");
    EXPECT_NE(std::string(e.what()).find(testing::kFirstTestTrial), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace intentscope::widgets
