// The streaming predictor allocates nothing per frame (issue 7): the
// executable's operator new counts (tests/support/allocation_counter.h), and
// the count must not move while a frame is pushed. Its own executable, so
// that no other test shares the replaced allocation functions.

#include <gtest/gtest.h>

#include "engine/eval/dataset.h"
#include "engine/eval/segment_training.h"
#include "engine/intent/streaming_predictor.h"
#include "engine/sim/simulate.h"
#include "engine/study/labels.h"
#include "tests/support/allocation_counter.h"
#include "tests/support/shared_data.h"

namespace intentscope::intent {
namespace {

TEST(StreamingAllocationTest, PushingAFrameAllocatesNothing) {
  sim::SimulationOptions options;
  options.scene = sim::LoadDefaultScene(intentscope::testing::ResourceDir() / "scenes" / "pick-place-12.json");
  options.participants = 1;
  options.trials_per_block = 2;
  options.seed = 5;
  const study::Study study = sim::SimulateStudy(options);
  const auto data = eval::BuildEvaluationData(study, study::DefaultLabels(study));
  TrainingOptions training;
  training.fit.n_iter = 3;
  const IntentionModel model = eval::TrainOnSegments(*data, training);
  ASSERT_EQ(model.scoring, Scoring::kLikelihoodRatio);
  StreamingPredictor predictor(model, study.scene, study.frame_rate);
  const study::Trial& trial = study.participants[0].blocks[2].trials[0];  // a hand-over: both hands busy
  ASSERT_GT(trial.FrameCount(), 4u * static_cast<std::size_t>(predictor.window_frames()));
  predictor.Reset(trial.object_ids);
  long pushed = 0, allocations = 0;
  for (std::size_t f = 0; f < trial.FrameCount(); ++f) {
    const features::FrameInput in = features::InputAt(trial, f);
    // The first frames may size what Reset could not know; after that, nothing.
    const bool measured = f >= 2;
    const long before = intentscope::testing::AllocationCount();
    predictor.Push(in);
    if (measured) allocations += intentscope::testing::AllocationCount() - before;
    pushed += measured;
  }
  EXPECT_GT(pushed, 3 * predictor.window_frames()) << "several block ends must be crossed";
  EXPECT_EQ(allocations, 0) << "allocations while pushing " << pushed << " frames";
}

}  // namespace
}  // namespace intentscope::intent
