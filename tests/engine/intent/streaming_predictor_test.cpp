#include "engine/intent/streaming_predictor.h"

#include <gtest/gtest.h>

#include "engine/eval/dataset.h"
#include "engine/eval/segment_training.h"
#include "engine/intent/training.h"
#include "engine/intent/window_classifier.h"
#include "engine/sim/simulate.h"
#include "engine/study/labels.h"
#include "tests/support/shared_data.h"

namespace intentscope::intent {
namespace {

// A small simulated study (one participant, 3 trials per block) with a model
// trained on it: enough to compare the online and the batch path.
class StreamingPredictorTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    sim::SimulationOptions options;
    options.scene = sim::LoadDefaultScene(intentscope::testing::ResourceDir() / "scenes" / "pick-place-12.json");
    options.participants = 1;
    options.trials_per_block = 3;
    options.seed = 17;
    study_ = new study::Study(sim::SimulateStudy(options));
    data_ = new eval::EvaluationData(std::move(*eval::BuildEvaluationData(*study_, study::DefaultLabels(*study_))));
    TrainingOptions training;
    training.fit.n_iter = 5;
    model_ = new IntentionModel(eval::TrainOnSegments(*data_, training));
  }
  static void TearDownTestSuite() {
    delete model_;
    delete data_;
    delete study_;
  }
  static study::Study* study_;
  static eval::EvaluationData* data_;
  static IntentionModel* model_;
};

study::Study* StreamingPredictorTest::study_ = nullptr;
eval::EvaluationData* StreamingPredictorTest::data_ = nullptr;
IntentionModel* StreamingPredictorTest::model_ = nullptr;

TEST_F(StreamingPredictorTest, EqualsTheBatchClassifierFrameByFrame) {
  StreamingPredictor online(*model_, study_->scene, study_->frame_rate);
  for (std::size_t i : {std::size_t{0}, std::size_t{4}, std::size_t{8}}) {  // right, left and a hand-over block
    const eval::TrialFeatures& tf = data_->trials[i];
    const study::Trial& trial = *tf.trial;
    std::array<Eigen::MatrixXd, 2> batch;
    for (Hand h : kBothHands)
      batch[Index(h)] = WindowClassifier(*model_, online.layout(h), study_->frame_rate).ScoreAll(tf.features[Index(h)]);
    online.Reset(trial.object_ids);
    int predicted_frames = 0;
    for (std::size_t f = 0; f < trial.FrameCount(); ++f) {
      const StreamingOutput& out = online.Push(features::InputAt(trial, f));
      for (Hand h : kBothHands) {
        const auto& scores = out.hands[Index(h)].scores;
        ASSERT_EQ(scores.size(), static_cast<std::size_t>(batch[Index(h)].cols()));
        for (std::size_t c = 0; c < scores.size(); ++c)
          ASSERT_EQ(scores[c], batch[Index(h)](static_cast<Eigen::Index>(f), static_cast<Eigen::Index>(c)))
              << trial.info.id << " frame " << f << " hand " << ToString(h) << " candidate " << c;
        const int expected =
            Predict(batch[Index(h)].row(static_cast<Eigen::Index>(f)).transpose(), DecisionThreshold(*model_));
        ASSERT_EQ(out.hands[Index(h)].candidate, expected);
        predicted_frames += expected != kNoCandidate;
      }
    }
    EXPECT_GT(predicted_frames, 0) << "the model never predicts anything on " << trial.info.id;
  }
}

}  // namespace
}  // namespace intentscope::intent
