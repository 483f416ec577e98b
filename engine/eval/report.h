#pragma once

// The evaluation report on disk (docs/REPORT.md documents every key):
// report.json (machine-readable), report.md (the ablation table beside the
// paper's figures, SPEC §9, and whether each of the paper's findings holds)
// and one SVG per figure of the paper's section VII.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "engine/eval/evaluation.h"

namespace intentscope::eval {

nlohmann::json ReportToJson(const Report& report);
std::string ReportToMarkdown(const Report& report);

struct Figure {
  std::string name;  ///< file stem, e.g. "confusion_matrix"
  std::string svg;
};
std::vector<Figure> ReportFigures(const Report& report);

/// One of the paper's findings, checked on this report.
struct Finding {
  std::string claim;
  bool holds = false;
  std::string detail;
};
std::vector<Finding> CheckFindings(const Report& report);

/// Writes report.json, report.md and <figure>.svg into `dir` (created if
/// needed), each atomically. Returns the paths written.
std::vector<std::filesystem::path> WriteReport(const Report& report, const std::filesystem::path& dir);

}  // namespace intentscope::eval
