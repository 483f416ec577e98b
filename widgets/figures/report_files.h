#pragma once

// The files of an evaluation report (docs/REPORT.md): eval::WriteReport's
// report.json, report.md and SVGs, and each figure as a 300 dpi PNG and a
// vector PDF — what `intentscope-cli evaluate --out DIR` writes and the
// desktop tool's Analysis → Export Report… writes, from this one function.

#include <filesystem>
#include <vector>

#include "engine/eval/evaluation.h"

namespace intentscope::figures {

/// Writes the report into `dir` (created if needed), every file atomically;
/// `rasters` false: the SVGs only. Returns the paths written. Throws
/// std::runtime_error naming the file on failure.
std::vector<std::filesystem::path> WriteReportFiles(const eval::Report& report, const std::filesystem::path& dir,
                                                    bool rasters = true);

}  // namespace intentscope::figures
