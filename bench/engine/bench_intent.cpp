// Issue 7's speed targets, on the simulated study:
//   BM_StreamingPredictorFrame — median cost per frame of the streaming
//     predictor for both hands, features (AOI + TPA) included (≤ 250 µs);
//   BM_EvaluateDemoStudy — the whole `evaluate` on the demo-size study
//     (10 participants, 1440 trials, the demo's seed), features included,
//     both scoring rules (issue 17: ≤ 60 s on 2 cores).

#include <benchmark/benchmark.h>

#include "engine/eval/dataset.h"
#include "engine/eval/evaluation.h"
#include "engine/eval/segment_training.h"
#include "engine/intent/streaming_predictor.h"
#include "engine/intent/training.h"
#include "engine/sim/simulate.h"
#include "engine/study/labels.h"

namespace {

using namespace intentscope;

study::Study Simulate(int participants, int trials_per_block) {
  sim::SimulationOptions o;
  o.scene =
      sim::LoadDefaultScene(std::filesystem::path(INTENTSCOPE_SOURCE_DIR) / "resources/scenes/pick-place-12.json");
  o.participants = participants;
  o.trials_per_block = trials_per_block;
  return sim::SimulateStudy(o);
}

void BM_StreamingPredictorFrame(benchmark::State& state) {
  const study::Study study = Simulate(2, 6);
  const auto data = eval::BuildEvaluationData(study, study::DefaultLabels(study));
  const intent::IntentionModel model = eval::TrainOnSegments(*data, {});
  intent::StreamingPredictor predictor(model, study.scene, study.frame_rate);
  const study::Trial& trial = study.participants[0].blocks[2].trials[0];  // a hand-over trial
  predictor.Reset(trial.object_ids);
  std::size_t f = 0;
  for (auto _ : state) {
    if (f == trial.FrameCount()) {
      state.PauseTiming();
      predictor.Reset(trial.object_ids);
      f = 0;
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(predictor.Push(features::InputAt(trial, f)));
    ++f;
  }
}
BENCHMARK(BM_StreamingPredictorFrame)->Unit(benchmark::kMicrosecond);

void BM_EvaluateDemoStudy(benchmark::State& state) {
  const study::Study study = Simulate(10, 0);
  for (auto _ : state) {
    const auto data =
        eval::BuildEvaluationData(study, study::DefaultLabels(study), {}, {}, nullptr, eval::FeatureHands::kLabeled);
    const eval::Report report = eval::Evaluate(*data, {});
    benchmark::DoNotOptimize(report.ablation().data());
  }
}
BENCHMARK(BM_EvaluateDemoStudy)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
