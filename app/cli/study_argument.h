#pragma once

// The STUDY argument of the CLI's commands: a study directory, or "demo" for
// the built-in simulated study in the user's data directory (generated on
// first use, docs/SIMULATION.md).

#include <filesystem>
#include <string>

#include "engine/sim/demo_study.h"

namespace intentscope::cli {

inline std::filesystem::path ResolveStudy(const std::string& argument) {
  if (argument == "demo") return sim::EnsureDemoStudy();
  return argument;
}

inline constexpr const char* kStudyHelp =
    "Study directory (docs/FORMAT.md), or 'demo' for the built-in simulated study";

}  // namespace intentscope::cli
