#pragma once

// One simulated trial (internal to engine/sim; SimulateStudy is the public
// entry point). The model is described in docs/SIMULATION.md.

#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/sim/layout.h"
#include "engine/sim/participant_model.h"
#include "engine/study/study.h"

namespace intentscope::sim {

/// What is fixed for the whole study.
struct StudyContext {
  const SceneLayout* layout = nullptr;
  double frame_rate = 120.0;  ///< Hz
  /// Median hand-rest → pickable distance (both hands) and pickable →
  /// placeable distance in the table plane, m: durations scale with
  /// (distance / reference)^k so that medians stay at the participant's.
  double pick_reference = 0.3;
  double place_reference = 0.4;
  /// Median meeting point → placeable distance (hand-over blocks), m.
  double handover_reference = 0.4;
};

StudyContext MakeStudyContext(const SceneLayout& layout, double frame_rate);

struct TrialSpec {
  study::BlockType block = study::BlockType::kRight;
  int index = 0;          ///< position in the block
  std::size_t pick = 0;   ///< index into layout.pickables
  std::size_t place = 0;  ///< index into layout.placeables
  std::string cue_color;
  std::uint64_t seed = 0;  ///< the trial's own stream
};

/// Simulates one trial; deterministic in (context, participant, spec).
study::Trial SimulateTrial(const StudyContext& context, const ParticipantModel& participant, const TrialSpec& spec);

}  // namespace intentscope::sim
