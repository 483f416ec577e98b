#pragma once

// A tiny simulated study with a trained intention model, for the widget tests
// that need real scores: sim::SimulateStudy with one participant and 3 trials
// per block (12 trials, the four block types), saved into a temporary
// directory, and a model trained on it the way `intentscope-cli train` does
// (eval::BuildEvaluationData + eval::TrainOnSegments, 5 EM iterations to keep
// the suite fast), saved as JSON. Built once per test binary on first use and
// removed at exit.

#include <filesystem>

#include "engine/intent/intention_model.h"
#include "engine/study/study_io.h"

namespace intentscope::testing {

struct SimulatedStudy {
  std::filesystem::path directory;  ///< the saved study
  std::filesystem::path modelFile;  ///< the trained model (JSON)
  study::LoadedStudy loaded;        ///< the study as loaded back from `directory`
  intent::IntentionModel model;
};

/// The study and model above (simulated, saved, trained on first call).
const SimulatedStudy& TinySimulatedStudy();

}  // namespace intentscope::testing
