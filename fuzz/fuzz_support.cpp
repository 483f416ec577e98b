#include "fuzz/fuzz_support.h"

#include <algorithm>

#include "engine/sim/simulate.h"

namespace intentscope::fuzz {

const scene::Scene& DemoScene() {
  static const scene::Scene scene = sim::LoadDefaultScene();
  return scene;
}

const study::Study& SmallDemoStudy() {
  static const study::Study study = [] {
    sim::SimulationOptions options;
    options.scene = DemoScene();
    options.participants = 1;
    options.trials_per_block = 1;
    options.threads = 1;
    return sim::SimulateStudy(options);
  }();
  return study;
}

study::Study TinyDemoStudy() {
  study::Study study = SmallDemoStudy();
  for (study::Participant& p : study.participants)
    for (study::Block& b : p.blocks)
      for (study::Trial& t : b.trials) {
        const std::size_t n = std::min(kTinyTrialFrames, t.FrameCount());
        t.time.resize(n);
        t.gaze.resize(n);
        t.head.resize(n);
        for (auto& hand : t.hands) hand.resize(n);
        t.object_poses.resize(n * t.object_ids.size());
      }
  return study;
}

}  // namespace intentscope::fuzz
