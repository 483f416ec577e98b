// intentscope-cli: the batch front end. It calls the same engine functions as
// the GUI; each subcommand is in its own command_<name>.cpp.

#include <exception>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "app/cli/commands.h"
#include "engine/common/version.h"

int main(int argc, char** argv) {
  CLI::App app{"intentscope-cli: intention estimation from gaze and hand motion, in batch"};
  app.set_version_flag("--version", std::string("intentscope-cli ") + std::string(intentscope::EngineVersion()));
  app.require_subcommand(1);
  // Every option's help shows its default (subcommands inherit this).
  app.option_defaults()->always_capture_default();

  intentscope::cli::AddSceneCommand(app);
  intentscope::cli::AddHmmCommand(app);
  intentscope::cli::AddInfoCommand(app);
  intentscope::cli::AddFeaturesCommand(app);
  intentscope::cli::AddSplineCommand(app);
  intentscope::cli::AddSimulateCommand(app);
  intentscope::cli::AddTrainCommand(app);
  intentscope::cli::AddPredictCommand(app);
  intentscope::cli::AddEvaluateCommand(app);
  intentscope::cli::AddLabelsCommand(app);
  intentscope::cli::AddImportCommand(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "intentscope-cli: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
