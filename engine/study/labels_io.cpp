// The labels file (docs/FORMAT.md, "Labels"): one segment per CSV row.

#include "engine/study/study_io.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <fmt/format.h>

#include "engine/common/atomic_file.h"
#include "engine/common/input_error.h"
#include "engine/common/read_file.h"
#include "engine/study/csv_cells.h"
#include "engine/study/label_rules.h"
#include "engine/study/study_files.h"

namespace intentscope::study {

namespace fs = std::filesystem;
using detail::UsableAsFileName;

namespace {
constexpr const char* kLabelColumns[6] = {"trial", "hand", "phase", "start", "end", "target"};
}  // namespace

LabelsFile ReadLabelsUnchecked(const fs::path& path) {
  std::string text;
  ReadRegularFile(path, text, kMaxTableFileBytes);
  return LabelsFileFromCsv(text, path.string());
}

LabelsFile LabelsFileFromCsv(std::string_view text, const std::string& source) {
  LabelsFile result;
  result.file = source;
  const std::string& file = result.file;
  const CsvHeader csv_header = ReadCsvHeader(file, text);
  const std::vector<std::string_view>& header = csv_header.names;
  std::size_t col_of[6];
  std::fill(std::begin(col_of), std::end(col_of), std::size_t(-1));
  for (std::size_t c = 0; c < header.size(); ++c) {
    const auto it = std::find(std::begin(kLabelColumns), std::end(kLabelColumns), header[c]);
    if (it == std::end(kLabelColumns))
      throw InputError(file, 1, c + 1, std::string(header[c]),
                       fmt::format("unknown column '{}' (expected trial, hand, phase, start, end, "
                                   "target)",
                                   Excerpt(header[c])));
    std::size_t& slot = col_of[it - std::begin(kLabelColumns)];
    if (slot != std::size_t(-1))
      throw InputError(file, 1, c + 1, std::string(header[c]),
                       fmt::format("duplicate column '{}'", Excerpt(header[c])));
    slot = c;
  }
  for (int k = 0; k < 6; ++k)
    if (col_of[k] == std::size_t(-1))
      throw InputError(file, 1, 0, kLabelColumns[k], fmt::format("missing column '{}'", kLabelColumns[k]));
  for (int k = 0; k < 6; ++k) result.columns[static_cast<std::size_t>(k)] = col_of[k] + 1;

  CsvRows rows(file, text, csv_header.body, header.size());
  std::vector<std::string_view> cells;
  while (rows.Next(cells)) {
    const std::size_t line = rows.line();
    auto cell = [&](int k) { return TrimCell(cells[col_of[k]]); };
    auto fail = [&](int k, const std::string& problem) {
      throw InputError(file, line, col_of[k] + 1, kLabelColumns[k], problem);
    };
    Segment s;
    s.trial = std::string(cell(0));
    if (s.trial.empty()) fail(0, "empty cell (expected a trial id)");
    const auto hand = ParseHand(cell(1));
    if (!hand) fail(1, fmt::format("unknown hand '{}' (expected left or right)", Excerpt(cell(1))));
    s.hand = *hand;
    const auto phase = ParsePhase(cell(2));
    if (!phase) fail(2, fmt::format("unknown phase '{}' (expected pick or place)", Excerpt(cell(2))));
    s.phase = *phase;
    for (int k : {3, 4}) {
      double v = 0.0;
      const CellParse parsed = ParseNumberCell(cell(k), v);
      if (parsed != CellParse::kOk) fail(k, DescribeCellProblem(parsed, cell(k)));
      (k == 3 ? s.start : s.end) = v;
    }
    s.target = std::string(cell(5));
    if (s.target.empty()) fail(5, "empty cell (expected a scene object id)");
    result.labels.push_back(std::move(s));
    result.lines.push_back(line);
  }
  return result;
}

Labels LoadLabels(const fs::path& path, const Study& study) {
  std::string text;
  ReadRegularFile(path, text, kMaxTableFileBytes);
  return LabelsFromCsv(text, path.string(), study);
}

Labels LabelsFromCsv(std::string_view text, const std::string& source, const Study& study) {
  LabelsFile read = LabelsFileFromCsv(text, source);
  std::unordered_map<std::string_view, const Trial*> trials;
  for (const Participant& p : study.participants)
    for (const Block& b : p.blocks)
      for (const Trial& t : b.trials) trials.emplace(t.info.id, &t);
  for (std::size_t i = 0; i < read.labels.size(); ++i) {
    const Segment& s = read.labels[i];
    auto fail = [&](int k, const std::string& problem) {
      throw InputError(read.file, read.lines[i], read.columns[static_cast<std::size_t>(k)], kLabelColumns[k], problem);
    };
    const auto trial_it = trials.find(s.trial);
    if (trial_it == trials.end()) fail(0, fmt::format("no trial '{}' in the study", Excerpt(s.trial)));
    const Trial& trial = *trial_it->second;
    if (!IsValidTarget(study.scene, s.target, s.hand, s.phase))
      fail(5, fmt::format("unknown target '{}' (expected {})", Excerpt(s.target),
                          s.phase == Phase::kPick ? "a pickable object of the scene"
                                                  : "a placeable object of the scene or the other hand's gripper"));
    constexpr double kTolerance = 1e-6;  // s: the printed precision
    if (s.start < trial.time.front() - kTolerance)
      fail(3, fmt::format("start {} is before the trial's first frame at {} s", s.start, trial.time.front()));
    if (s.end > trial.time.back() + kTolerance)
      fail(4, fmt::format("end {} is after the trial's last frame at {} s", s.end, trial.time.back()));
    if (!(s.start < s.end))
      fail(4, fmt::format("end {} is not after start {} (a segment needs start < end)", s.end, s.start));
  }
  // The one rule left, as `labels check` reports it: duplicates and
  // contradicting segments of one hand (two targets at once) overlap.
  for (const LabelViolation& v : CheckLabels(study, read.labels)) {
    if (v.rule != LabelRule::kNoOverlap) continue;
    throw InputError(read.file, read.lines[v.index], read.columns[3], kLabelColumns[3],
                     fmt::format("{} {}: {}: {} (this segment and line {}; `intentscope-cli labels check` lists "
                                 "every broken rule)",
                                 Excerpt(v.trial), ToString(v.hand), ToString(v.rule), v.detail, read.lines[v.other]));
  }
  return std::move(read.labels);
}

std::string LabelsToCsv(const Labels& labels) {
  std::string out = "trial,hand,phase,start,end,target\n";
  for (const Segment& s : labels) {
    if (!UsableAsFileName(s.trial) || s.target.find_first_of(",\"\n\r") != std::string::npos ||
        !std::isfinite(s.start) || !std::isfinite(s.end)) {
      throw std::invalid_argument(fmt::format("labels: segment of trial '{}' cannot be written as CSV", s.trial));
    }
    out += s.trial;
    (out += ',') += ToString(s.hand);
    (out += ',') += ToString(s.phase);
    out += ',';
    AppendDecimal(out, s.start);
    out += ',';
    AppendDecimal(out, s.end);
    (out += ',') += s.target;
    out += '\n';
  }
  return out;
}

void SaveLabels(const Labels& labels, const fs::path& file) { WriteFileAtomically(file, LabelsToCsv(labels)); }

}  // namespace intentscope::study
