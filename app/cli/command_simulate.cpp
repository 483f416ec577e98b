// intentscope-cli simulate --out DIR [--participants N] [--seed S]: generate
// the simulated VR study (SPEC §3, docs/SIMULATION.md) and save it with its
// default labels.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "engine/sim/simulate.h"
#include "engine/study/labels.h"
#include "engine/study/study_io.h"

namespace intentscope::cli {

void AddSimulateCommand(CLI::App& app) {
  struct Args {
    std::string out;
    std::string scene;
    int participants = 10;
    int trials = 0;
    std::uint64_t seed = sim::kDefaultSeed;
    unsigned threads = 0;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("simulate", "Generate the simulated VR study and save it");
  cmd->add_option("--out", args->out, "Directory to write the study into")->required();
  cmd->add_option("--participants", args->participants, "Number of participants")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Random seed (same seed, same files)")->capture_default_str();
  cmd->add_option("--trials-per-block", args->trials, "Trials per block (0 = every pick target x every place target)")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  cmd->add_option("--scene", args->scene, "Scene JSON (default: the paper's pick-place-12 scene)");
  cmd->add_option("--threads", args->threads, "Worker threads (0 = all cores)")->capture_default_str();
  cmd->callback([args] {
    sim::SimulationOptions options;
    options.scene = args->scene.empty() ? sim::LoadDefaultScene() : sim::LoadDefaultScene(args->scene);
    options.participants = args->participants;
    options.trials_per_block = args->trials;
    options.seed = args->seed;
    options.threads = args->threads;
    const auto start = std::chrono::steady_clock::now();
    const study::Study study = sim::SimulateStudy(options);
    const study::Labels labels = study::DefaultLabels(study);
    study::SaveStudy(study, labels, args->out);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::size_t frames = 0;
    for (const auto& p : study.participants)
      for (const auto& b : p.blocks)
        for (const auto& t : b.trials) frames += t.FrameCount();
    std::cout << fmt::format("simulated {} participants, {} trials, {} frames at {} Hz (seed {}) in {:.1f} s -> {}\n",
                             study.participants.size(), study.TrialCount(), frames, study.frame_rate, options.seed,
                             seconds, args->out);
  });
}

}  // namespace intentscope::cli
