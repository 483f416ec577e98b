#pragma once

// Each subcommand of intentscope-cli lives in its own command_<name>.cpp and
// exposes one function that adds it to the CLI11 app. The callback it sets
// runs the command; failures are thrown as exceptions and turned into a
// message on stderr and a non-zero exit code by main().

#include <string>

#include <CLI/CLI.hpp>

#include "engine/gaze/aoi_renderer.h"

namespace intentscope::cli {

void AddSceneCommand(CLI::App& app);
void AddHmmCommand(CLI::App& app);
void AddInfoCommand(CLI::App& app);
void AddFeaturesCommand(CLI::App& app);
void AddSplineCommand(CLI::App& app);
void AddSimulateCommand(CLI::App& app);
void AddTrainCommand(CLI::App& app);
void AddPredictCommand(CLI::App& app);
void AddEvaluateCommand(CLI::App& app);
void AddLabelsCommand(CLI::App& app);
void AddImportCommand(CLI::App& app);

/// --aoi-shapes of the commands that compute features (features, evaluate,
/// train; predict takes the model's), parsed by the engine's ParseAoiShapes
/// into `value`, whose value on entry is the default --help shows; `extra`
/// ends the help text.
inline CLI::Option* AddAoiShapesOption(CLI::App* cmd, gaze::AoiShapes& value, const std::string& extra = {}) {
  std::string names;
  for (gaze::AoiShapes s : gaze::kAllAoiShapes) names += (names.empty() ? "" : " or ") + std::string(gaze::ToString(s));
  return cmd
      ->add_option_function<std::string>(
          "--aoi-shapes",
          [&value, names](const std::string& text) {
            const auto shapes = gaze::ParseAoiShapes(text);
            if (!shapes) throw CLI::ValidationError("--aoi-shapes", "expected " + names + ", got '" + text + "'");
            value = *shapes;
          },
          "AOI geometry: boxes (oriented bounding boxes, the paper's) or exact (cylinders and discs as "
          "128-sided prisms; about 10x the AOI time; docs/AOI.md)" +
              extra)
      ->default_str(std::string(gaze::ToString(value)));
}

}  // namespace intentscope::cli
