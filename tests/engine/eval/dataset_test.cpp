#include "engine/eval/dataset.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "engine/scene/scene_json.h"
#include "engine/sim/simulate.h"
#include "engine/study/labels.h"
#include "tests/support/shared_data.h"

namespace intentscope::eval {
namespace {

study::Study SmallStudy() {
  sim::SimulationOptions options;
  options.scene = scene::LoadScene(intentscope::testing::ResourceDir() / "scenes" / "pick-place-12.json");
  options.participants = 1;
  options.trials_per_block = 1;
  options.seed = 11;
  options.threads = 1;
  return sim::SimulateStudy(options);
}

TEST(EvaluationDataTest, LabeledHandsAreTheTablesOfBothHandsAndTheIdleHandIsLeftOut) {
  const study::Study study = SmallStudy();
  study::Labels labels = study::DefaultLabels(study);
  // One right-hand trial loses its labels: neither hand is needed there.
  const std::string& unlabeled = study.participants[0].blocks[0].trials[0].info.id;
  ASSERT_EQ(study.participants[0].blocks[0].trials[0].info.block, study::BlockType::kRight);
  std::erase_if(labels, [&](const study::Segment& s) { return s.trial == unlabeled; });

  const auto both = BuildEvaluationData(study, labels, {}, {}, nullptr, FeatureHands::kBoth);
  const auto labeled = BuildEvaluationData(study, labels, {}, {}, nullptr, FeatureHands::kLabeled);
  ASSERT_TRUE(both && labeled);
  ASSERT_EQ(both->trials.size(), labeled->trials.size());
  ASSERT_EQ(both->segments.size(), labeled->segments.size());
  int idle = 0;
  for (std::size_t i = 0; i < both->trials.size(); ++i) {
    const study::Trial& trial = *both->trials[i].trial;
    const bool handover = study::PickingHand(trial.info.block) != study::PlacingHand(trial.info.block);
    for (Hand h : kBothHands) {
      const bool has_segment = std::any_of(labels.begin(), labels.end(), [&](const study::Segment& s) {
        return s.trial == trial.info.id && s.hand == h;
      });
      ASSERT_TRUE(both->trials[i].HasFeatures(h));
      if (handover || has_segment) {
        EXPECT_TRUE(labeled->trials[i].features[Index(h)] == both->trials[i].features[Index(h)])
            << trial.info.id << " " << ToString(h);
      } else {
        EXPECT_FALSE(labeled->trials[i].HasFeatures(h)) << trial.info.id << " " << ToString(h);
        EXPECT_EQ(labeled->trials[i].features[Index(h)].cols(), both->trials[i].features[Index(h)].cols());
        ++idle;
      }
    }
  }
  EXPECT_EQ(idle, 2 + 1);  // the unlabeled trial's two hands, the left-hand trial's right hand
}

}  // namespace
}  // namespace intentscope::eval
