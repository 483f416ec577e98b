#include "tests/widgets/simulated_study.h"

#include <memory>

#include <unistd.h>

#include <gtest/gtest.h>

#include "engine/eval/dataset.h"
#include "engine/eval/segment_training.h"
#include "engine/sim/simulate.h"
#include "tests/support/shared_data.h"

namespace intentscope::testing {
namespace {

SimulatedStudy* g_study = nullptr;

/// Removes the temporary files when the test binary ends.
class Cleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    if (g_study == nullptr) return;
    std::filesystem::remove_all(g_study->directory);
    std::filesystem::remove(g_study->modelFile);
    delete g_study;
    g_study = nullptr;
  }
};
const auto* const kCleanup = ::testing::AddGlobalTestEnvironment(new Cleanup);

}  // namespace

const SimulatedStudy& TinySimulatedStudy() {
  if (g_study != nullptr) return *g_study;
  sim::SimulationOptions options;
  options.scene = sim::LoadDefaultScene(ResourceDir() / "scenes" / "pick-place-12.json");
  options.participants = 1;
  options.trials_per_block = 3;
  options.seed = 17;
  const study::Study simulated = sim::SimulateStudy(options);
  const std::string tag = std::to_string(::getpid());
  auto result = std::make_unique<SimulatedStudy>();
  result->directory = std::filesystem::temp_directory_path() / ("intentscope-sim-" + tag);
  result->modelFile = std::filesystem::temp_directory_path() / ("intentscope-sim-model-" + tag + ".json");
  std::filesystem::remove_all(result->directory);
  study::SaveStudy(simulated, study::DefaultLabels(simulated), result->directory);
  // Train on the study as the GUI sees it: loaded back from disk.
  result->loaded = study::LoadStudy(result->directory);
  auto data = eval::BuildEvaluationData(result->loaded.study, result->loaded.labels);
  intent::TrainingOptions training;
  training.fit.n_iter = 5;
  result->model = eval::TrainOnSegments(*data, training);
  intent::SaveIntentionModel(result->model, result->modelFile);
  g_study = result.release();
  return *g_study;
}

}  // namespace intentscope::testing
