// intentscope-cli features STUDY --out FILE.csv [--hand left|right|acting]:
// compute the per-frame raw features (GS, AOI, TPA) of every trial of a study
// and write them as one CSV (docs/FORMAT.md, "Feature CSV").

#include <chrono>
#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/study_argument.h"
#include "engine/features/feature_csv.h"
#include "engine/features/study_features.h"
#include "engine/study/study_io.h"

namespace intentscope::cli {

namespace {

struct FeaturesArgs {
  std::string study;
  std::string out;
  std::string hand = "acting";
  gaze::AoiShapes aoi_shapes = features::StudyFeaturesOptions{}.features.aoi.shapes;  // the engine's default
  unsigned threads = 0;
};

}  // namespace

void AddFeaturesCommand(CLI::App& app) {
  auto args = std::make_shared<FeaturesArgs>();
  CLI::App* cmd =
      app.add_subcommand("features", "Compute per-frame GS, AOI and TPA features of a study and write them as CSV");
  cmd->add_option("study", args->study, kStudyHelp)->required();
  cmd->add_option("--out", args->out, "CSV file to write")->required();
  cmd->add_option("--hand", args->hand,
                  "Hand whose features to write: left, right, or acting (the picking hand "
                  "until its pick ends, then the placing hand)")
      ->check(CLI::IsMember({"left", "right", "acting"}));
  AddAoiShapesOption(cmd, args->aoi_shapes);
  cmd->add_option("--threads", args->threads, "Worker threads (0 = all cores)");
  cmd->callback([args] {
    const auto start = std::chrono::steady_clock::now();
    const study::LoadedStudy loaded = study::LoadStudy(ResolveStudy(args->study), {args->threads});
    features::StudyFeaturesOptions options;
    options.threads = args->threads;
    options.features.aoi.shapes = args->aoi_shapes;
    const features::StudyFeatures result =
        features::ComputeStudyFeatures(loaded.study, *features::ParseHandChoice(args->hand), &loaded.labels, options);
    features::WriteFeatureCsv(result.tables, args->out);
    std::size_t rows = 0;
    for (const features::FeatureTable& t : result.tables) rows += static_cast<std::size_t>(t.FrameCount());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << fmt::format("features ({} hand) of {} trials, {} rows, {} columns in {:.1f} s -> {}\n", args->hand,
                             result.tables.size(), rows,
                             result.tables.empty() ? 0 : result.tables.front().columns.size() + 2,  // + trial, hand
                             seconds, args->out);
  });
}

}  // namespace intentscope::cli
