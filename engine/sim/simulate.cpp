#include "engine/sim/simulate.h"

#include <array>
#include <cstdlib>
#include <vector>

#include <fmt/format.h>

#include "engine/common/input_error.h"
#include "engine/common/parallel_for.h"
#include "engine/scene/scene_json.h"
#include "engine/sim/layout.h"
#include "engine/sim/participant_model.h"
#include "engine/sim/random.h"
#include "engine/sim/trial_simulator.h"

namespace intentscope::sim {
namespace {

constexpr std::array<study::BlockType, 4> kBlockOrder = {study::BlockType::kRight, study::BlockType::kLeft,
                                                         study::BlockType::kHandoverRightToLeft,
                                                         study::BlockType::kHandoverLeftToRight};

// Colour words of the cue; the cued cylinder and coaster wear this colour in
// the trial (the paper randomized colours over positions in every trial).
constexpr std::array<const char*, 6> kCueColors = {"red", "green", "blue", "yellow", "purple", "orange"};

}  // namespace

study::Study SimulateStudy(const SimulationOptions& options) {
  if (options.participants < 1)
    throw InputError("<options>", 0, 0, "participants",
                     fmt::format("need at least 1 participant, got {}", options.participants));
  if (options.trials_per_block < 0)
    throw InputError("<options>", 0, 0, "trials_per_block",
                     fmt::format("must be >= 0 (0 = all pairs), got {}", options.trials_per_block));
  if (!(options.frame_rate >= 30.0 && options.frame_rate <= 1000.0))
    throw InputError("<options>", 0, 0, "frame_rate",
                     fmt::format("must be within [30, 1000] Hz, got {}", options.frame_rate));
  const SceneLayout layout = AnalyzeScene(options.scene);
  const StudyContext context = MakeStudyContext(layout, options.frame_rate);

  const auto participants = static_cast<std::size_t>(options.participants);
  std::vector<ParticipantModel> models(participants);
  ParallelFor(participants, options.threads,
              [&](std::size_t p, unsigned) { models[p] = DrawParticipant(layout, options.seed, static_cast<int>(p)); });

  // Trial specs: per block, the (pick, place) pairs in a shuffled order.
  const std::size_t pairs = layout.pickables.size() * layout.placeables.size();
  const std::size_t per_block =
      options.trials_per_block == 0 ? pairs : static_cast<std::size_t>(options.trials_per_block);
  study::Study study;
  study.name = fmt::format("simulated {} (seed {})", options.scene.name(), options.seed);
  study.scene = options.scene;
  study.frame_rate = options.frame_rate;
  study.participants.resize(participants);
  struct Job {
    std::size_t participant, block, trial;
    TrialSpec spec;
  };
  std::vector<Job> jobs;
  for (std::size_t p = 0; p < participants; ++p) {
    study.participants[p].id = models[p].id;
    study.participants[p].blocks.resize(kBlockOrder.size());
    for (std::size_t b = 0; b < kBlockOrder.size(); ++b) {
      study.participants[p].blocks[b].type = kBlockOrder[b];
      study.participants[p].blocks[b].trials.resize(per_block);
      Rng order_rng(StreamSeed(options.seed, 2, p, b));
      std::vector<std::size_t> order;
      while (order.size() < per_block) {
        std::vector<std::size_t> round(pairs);
        for (std::size_t i = 0; i < pairs; ++i) round[i] = i;
        Shuffle(round, order_rng);
        order.insert(order.end(), round.begin(), round.end());
      }
      for (std::size_t i = 0; i < per_block; ++i) {
        TrialSpec spec;
        spec.block = kBlockOrder[b];
        spec.index = static_cast<int>(i);
        spec.pick = order[i] / layout.placeables.size();
        spec.place = order[i] % layout.placeables.size();
        spec.cue_color = kCueColors[order_rng.Index(kCueColors.size())];
        spec.seed = StreamSeed(options.seed, 3, p, b, i);
        jobs.push_back({p, b, i, std::move(spec)});
      }
    }
  }
  ParallelFor(jobs.size(), options.threads, [&](std::size_t j, unsigned) {
    const Job& job = jobs[j];
    study.participants[job.participant].blocks[job.block].trials[job.trial] =
        SimulateTrial(context, models[job.participant], job.spec);
  });
  return study;
}

std::filesystem::path DefaultScenePath() {
  constexpr const char* kFile = "pick-place-12.json";
  std::vector<std::filesystem::path> candidates;
  if (const char* dir = std::getenv("INTENTSCOPE_RESOURCE_DIR"); dir && *dir)
    candidates.push_back(std::filesystem::path(dir) / "scenes" / kFile);
  candidates.push_back(std::filesystem::path(INTENTSCOPE_SIM_INSTALL_DATA_DIR) / "scenes" / kFile);
  candidates.push_back(std::filesystem::path(INTENTSCOPE_SIM_SOURCE_RESOURCE_DIR) / "scenes" / kFile);
  for (const auto& path : candidates)
    if (std::filesystem::exists(path)) return path;
  std::string tried;
  for (const auto& path : candidates) tried += (tried.empty() ? "" : ", ") + path.string();
  throw InputError(kFile, 0, 0, "", fmt::format("default scene not found (looked in {})", tried));
}

scene::Scene LoadDefaultScene(const std::filesystem::path& path) { return scene::LoadScene(path); }

}  // namespace intentscope::sim
