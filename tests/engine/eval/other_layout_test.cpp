// Nothing in the engine assumes the paper's 6 + 6 objects (SPEC §1): a scene
// with 4 cylinders and 3 coasters goes through every stage — simulation,
// saving and loading, features, training, window scoring — and the
// candidates, columns and trial counts follow the scene.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/eval/dataset.h"
#include "engine/eval/segment_training.h"
#include "engine/intent/candidates.h"
#include "engine/intent/window_classifier.h"
#include "engine/scene/scene_json.h"
#include "engine/sim/simulate.h"
#include "engine/study/labels.h"
#include "engine/study/study_io.h"
#include "tests/support/shared_data.h"

namespace intentscope::eval {
namespace {

namespace fs = std::filesystem;

scene::Scene FourAndThree() {
  std::ifstream in(intentscope::testing::ResourceDir() / "scenes" / "pick-place-12.json");
  nlohmann::json j = nlohmann::json::parse(in);
  const std::set<std::string> dropped = {"a4", "a5", "b2", "b4", "b5"};
  nlohmann::json kept = nlohmann::json::array();
  for (const auto& o : j["objects"]) {
    if (!dropped.count(o["id"].get<std::string>())) kept.push_back(o);
  }
  j["objects"] = kept;
  return scene::SceneFromJson(j, "four-and-three.json");
}

TEST(OtherLayoutTest, FourCylindersAndThreeCoastersGoThroughEveryStage) {
  sim::SimulationOptions options;
  options.scene = FourAndThree();
  ASSERT_EQ(options.scene.pickables().size(), 4u);
  ASSERT_EQ(options.scene.placeables().size(), 3u);
  options.participants = 3;
  options.seed = 5;
  const study::Study simulated = sim::SimulateStudy(options);
  ASSERT_EQ(simulated.TrialCount(), 3u * 4u * 12u);  // each pick × place target once per block

  const fs::path dir = fs::temp_directory_path() / ("intentscope-other-layout-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  study::SaveStudy(simulated, study::DefaultLabels(simulated), dir);
  const study::LoadedStudy loaded = study::LoadStudy(dir);
  fs::remove_all(dir);
  ASSERT_EQ(loaded.study.TrialCount(), simulated.TrialCount());

  auto data = BuildEvaluationData(loaded.study, loaded.labels);
  ASSERT_TRUE(data);
  // time, gs, and an AOI and a TPA column per pickable, placeable and gripper.
  EXPECT_EQ(data->columns.size(), 2u + 2u * (4u + 3u + 2u));
  const intent::IntentionModel model = TrainOnSegments(
      *data, {}, [](const EvaluationData& d, const SegmentFrames& s) { return ParticipantOf(d, s) != "P03"; });
  EXPECT_EQ(model.provenance.participants, (std::vector<std::string>{"P01", "P02"}));

  const intent::CandidateLayout layout =
      intent::CandidateLayout::Create(loaded.study.scene, Hand::kRight, data->columns, true);
  ASSERT_EQ(layout.candidates().size(), 4u + 3u + 1u);  // + the other hand as a place target
  const intent::WindowClassifier classifier(model, layout, loaded.study.frame_rate);
  int predicted = 0, correct = 0;
  for (const SegmentFrames& s : data->segments) {
    if (ParticipantOf(*data, s) != "P03" || s.segment->hand != Hand::kRight) continue;
    const Eigen::MatrixXd& features = data->trials[static_cast<std::size_t>(s.trial)].features[Index(Hand::kRight)];
    const Eigen::MatrixXd scores = classifier.ScoreAll(features);
    ASSERT_EQ(scores.cols(), 8);
    const int c = intent::Predict(scores.row(s.end - 1).transpose(), classifier.threshold());
    if (c == intent::kNoCandidate) continue;
    ++predicted;
    correct += layout.candidates()[static_cast<std::size_t>(c)].id == s.segment->target;
  }
  // At the end of a segment the target is all but certain (docs/INTENT.md).
  std::cout << "[ LAYOUT   ] P03 right-hand segments predicted at their last frame: " << predicted << ", correct "
            << correct << "\n";
  EXPECT_GT(predicted, 20);
  EXPECT_GT(correct, predicted * 3 / 4) << correct << " of " << predicted;
}

}  // namespace
}  // namespace intentscope::eval
