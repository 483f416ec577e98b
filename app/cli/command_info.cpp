// intentscope-cli info STUDY: summarize a study directory (docs/FORMAT.md) or the demo:
// participants, trials per block type, frame counts, and each participant's
// median pick and place durations from the study's labels (or the default
// labels when it has no labels file).

#include <algorithm>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/study_argument.h"
#include "engine/study/study_io.h"

namespace intentscope::cli {
namespace {

using study::BlockType;

// Median of a non-empty sample (mean of the middle two for an even count).
double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string MedianCell(const std::vector<double>& v) {
  return v.empty() ? std::string("-") : fmt::format("{:.3f}", Median(v));
}

void PrintInfo(const std::string& dir, unsigned threads) {
  const study::LoadedStudy loaded = study::LoadStudy(dir, {threads});
  const study::Study& s = loaded.study;

  std::unordered_map<std::string, std::size_t> participant_of_trial;
  std::map<BlockType, std::size_t> trials_per_block;
  std::vector<std::size_t> frames_per_trial;
  std::size_t total_frames = 0;
  for (std::size_t p = 0; p < s.participants.size(); ++p)
    for (const study::Block& b : s.participants[p].blocks)
      for (const study::Trial& t : b.trials) {
        participant_of_trial[t.info.id] = p;
        ++trials_per_block[b.type];
        frames_per_trial.push_back(t.FrameCount());
        total_frames += t.FrameCount();
      }

  std::cout << fmt::format("study '{}' in {}\n", s.name, dir);
  std::cout << fmt::format("scene '{}': {} objects ({} pickable, {} placeable)\n", s.scene.name(), s.scene.size(),
                           s.scene.pickables().size(), s.scene.placeables().size());
  std::cout << fmt::format("{} participants, {} trials, {} frames at {:g} Hz ({:.1f} s)\n", s.participants.size(),
                           s.TrialCount(), total_frames, s.frame_rate,
                           static_cast<double>(total_frames) / s.frame_rate);
  if (!frames_per_trial.empty()) {
    std::vector<double> f(frames_per_trial.begin(), frames_per_trial.end());
    std::cout << fmt::format("frames per trial: min {}, median {:g}, max {}\n",
                             *std::min_element(frames_per_trial.begin(), frames_per_trial.end()), Median(f),
                             *std::max_element(frames_per_trial.begin(), frames_per_trial.end()));
  }
  std::cout << "trials per block type:\n";
  for (BlockType type :
       {BlockType::kRight, BlockType::kLeft, BlockType::kHandoverRightToLeft, BlockType::kHandoverLeftToRight}) {
    std::cout << fmt::format("  {:<12} {}\n", study::ToString(type), trials_per_block[type]);
  }

  std::vector<std::vector<double>> pick(s.participants.size()), place(s.participants.size());
  for (const study::Segment& seg : loaded.labels) {
    const auto it = participant_of_trial.find(seg.trial);
    if (it == participant_of_trial.end()) continue;  // LoadStudy validated labels; cannot happen
    (seg.phase == study::Phase::kPick ? pick : place)[it->second].push_back(seg.end - seg.start);
  }
  std::cout << fmt::format("labels: {} segments\n", loaded.labels.size());
  std::cout << fmt::format("{:<12} {:>7} {:>9} {:>16} {:>17}\n", "participant", "trials", "frames", "median pick (s)",
                           "median place (s)");
  for (std::size_t p = 0; p < s.participants.size(); ++p) {
    std::size_t trials = 0, frames = 0;
    for (const study::Block& b : s.participants[p].blocks)
      for (const study::Trial& t : b.trials) {
        ++trials;
        frames += t.FrameCount();
      }
    std::cout << fmt::format("{:<12} {:>7} {:>9} {:>16} {:>17}\n", s.participants[p].id, trials, frames,
                             MedianCell(pick[p]), MedianCell(place[p]));
  }
}

}  // namespace

void AddInfoCommand(CLI::App& app) {
  auto study = std::make_shared<std::string>();
  auto threads = std::make_shared<unsigned>(0);
  CLI::App* cmd = app.add_subcommand(
      "info", "Summarize a study: participants, trials per block, frames, median pick/place durations");
  cmd->add_option("study", *study, kStudyHelp)->required();
  cmd->add_option("--threads", *threads, "Worker threads for loading (0 = all cores)");
  cmd->callback([study, threads] { PrintInfo(ResolveStudy(*study).string(), *threads); });
}

}  // namespace intentscope::cli
