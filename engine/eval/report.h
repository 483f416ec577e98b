#pragma once

// The evaluation report on disk (docs/REPORT.md documents every key):
// report.json (machine-readable), report.md (the ablation table beside the
// paper's figures, SPEC §9, and whether each of the paper's findings holds)
// and one SVG per figure of the paper's section VII.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "engine/eval/chart.h"
#include "engine/eval/evaluation.h"

namespace intentscope::eval {

nlohmann::json ReportToJson(const Report& report);
std::string ReportToMarkdown(const Report& report);

struct Figure {
  std::string name;  ///< file stem, e.g. "confusion_matrix"
  std::string svg;
};
std::vector<Figure> ReportFigures(const Report& report);
/// The same figures as data, to draw at another size or write as CSV
/// (chart.h); ReportFigures renders these at their default sizes.
std::vector<NamedChart> ReportCharts(const Report& report);

/// One of the paper's findings (SPEC §9), checked on this report under one
/// scoring rule.
struct Finding {
  intent::Scoring rule = intent::Scoring::kLikelihood;
  std::string claim;
  bool holds = false;
  std::string detail;
};
/// Under `likelihood`, for users and for hands folds: F1(all) ≥ F1(aoi+gs) −
/// 0.02; F1(aoi+gs) − F1(tpa+gs) ≥ 0.2; aoi+tpa has the highest
/// predictability; no pick↔place confusion with GS in the set. Under
/// `likelihood-ratio`: F1(all) above the likelihood rule's (users, hands), and
/// above the fixation baseline's at the baseline's predictability.
std::vector<Finding> CheckFindings(const Report& report);

/// Writes report.json, report.md and <figure>.svg into `dir` (created if
/// needed), each atomically. Returns the paths written.
std::vector<std::filesystem::path> WriteReport(const Report& report, const std::filesystem::path& dir);

}  // namespace intentscope::eval
