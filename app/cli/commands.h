#pragma once

// Each subcommand of intentscope-cli lives in its own command_<name>.cpp and
// exposes one function that adds it to the CLI11 app. The callback it sets
// runs the command; failures are thrown as exceptions and turned into a
// message on stderr and a non-zero exit code by main().

#include <string>

#include <CLI/CLI.hpp>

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
/// train; predict takes the model's): boxes or exact, into `value`; `extra`
/// ends the help text.
inline CLI::Option* AddAoiShapesOption(CLI::App* cmd, std::string& value, const std::string& extra = {}) {
  return cmd
      ->add_option("--aoi-shapes", value,
                   "AOI geometry: boxes (oriented bounding boxes, the paper's) or exact (cylinders and discs as "
                   "128-sided prisms; about 10x the AOI time; docs/AOI.md)" + extra)
      ->check(CLI::IsMember({"boxes", "exact"}));
}

}  // namespace intentscope::cli
