#pragma once

// The simulated VR study (SPEC §3): the built-in demo data. Generates raw
// signals only — gaze rays with validity, head pose, both hands' pose,
// trigger and validity, and the pose of every pickable object — at the frame
// rate, for participants × 4 block types × trials (each pick target × each
// place target, order shuffled per block). Features and labels are computed
// from these by the same code that processes real recordings
// (study::DefaultLabels derives the pick/place segments from the trigger).
//
// The behaviour model and every parameter with its source are in
// docs/SIMULATION.md; in short: cue off at t = 0, saccade latency ~200 ms,
// search fixations (a wrong cylinder, obstacle checks of the target's
// neighbours), gaze on the pick target ~0.5 s before the trigger press,
// main-sequence saccades, 150–400 ms fixations with drift, tracker offset and
// noise, blinks; minimum-jerk reaches through via points that stay generic
// until late and clear the neighbours, grasp from above behind the front row,
// lift / transport / lower with release on contact, monitoring of the held
// object, hand-over at a meeting point near the midline; the other hand rests.
//
// Frames (SPEC §1): metres, seconds, world x right, y away, z up, table top
// z = 0; trial time t = 0 at cue off, frame i at t = i / frame_rate.
//
// Determinism: every trial draws from its own generator seeded by
// (seed, participant, block, trial) and participants from (seed, participant),
// so the study is the same for any thread count and a participant's data do
// not depend on how many participants are simulated.

#include <cstdint>
#include <filesystem>

#include "engine/scene/scene.h"
#include "engine/study/study.h"

namespace intentscope::sim {

/// Seed used when none is given (and by the demo study).
inline constexpr std::uint64_t kDefaultSeed = 20230523;

struct SimulationOptions {
  /// The scene to act in; see LoadDefaultScene(). Needs at least one
  /// pickable and one placeable, pickables upright.
  scene::Scene scene;
  int participants = 10;  ///< >= 1
  /// Trials per block; 0 = every (pickable, placeable) pair once (36 in the
  /// paper's scene). Otherwise the pairs are cycled in a shuffled order.
  int trials_per_block = 0;
  std::uint64_t seed = kDefaultSeed;
  unsigned threads = 0;       ///< ParallelFor workers over trials; 0 = all cores
  double frame_rate = 120.0;  ///< Hz, in [30, 1000]
};

/// Generates the study. Trial ids are "P03-handover_rl-07" (participant,
/// block type, 0-based index in the block); blocks come in the order right,
/// left, handover R→L, handover L→R.
///
/// Throws intentscope::InputError (file "<options>") for participants < 1,
/// trials_per_block < 0, or a frame rate outside [30, 1000] Hz, and (file
/// "<scene>") for a scene the simulator cannot act in (see AnalyzeScene).
study::Study SimulateStudy(const SimulationOptions& options);

/// The paper's scene file, resources/scenes/pick-place-12.json, looked up in
/// order: $INTENTSCOPE_RESOURCE_DIR/scenes, the installed data directory
/// (<prefix>/share/intentscope/scenes), the source tree this was built from.
/// Throws intentscope::InputError if none exists.
std::filesystem::path DefaultScenePath();

/// Loads a scene file (scene::LoadScene; throws InputError on bad files).
scene::Scene LoadDefaultScene(const std::filesystem::path& path = DefaultScenePath());

}  // namespace intentscope::sim
