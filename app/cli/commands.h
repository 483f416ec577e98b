#pragma once

// Each subcommand of intentscope-cli lives in its own command_<name>.cpp and
// exposes one function that adds it to the CLI11 app. The callback it sets
// runs the command; failures are thrown as exceptions and turned into a
// message on stderr and a non-zero exit code by main().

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

}  // namespace intentscope::cli
