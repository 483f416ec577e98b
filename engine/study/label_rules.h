#pragma once

// Checking and comparing label sets (issue 19): the rules a segment must keep
// (SPEC §2, docs/FORMAT.md "Labels"), and the differences between two
// versions of a study's labels. Both report values; neither throws for a
// broken rule or a difference.

#include <cstddef>
#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "engine/common/hand.h"
#include "engine/study/labels.h"
#include "engine/study/study.h"

namespace intentscope::study {

/// The rules of a segment, in the order CheckLabels tests them.
enum class LabelRule {
  kTrialExists,     ///< `trial` is a trial of the study
  kStartBeforeEnd,  ///< start < end
  kInsideTrial,     ///< [start, end] within the trial's frame times, ± tolerance
  kTargetExists,    ///< `target` is an object of the scene
  kTargetFitsPhase,  ///< IsValidTarget: pick → a pickable; place → a placeable or the other hand's gripper (SPEC §10)
  kNoOverlap,        ///< no two segments of one hand in one trial overlap (touching is fine)
};

/// "trial exists", "start before end", "inside trial", "target exists",
/// "target fits phase", "no overlap".
std::string_view ToString(LabelRule rule);

struct LabelViolation {
  std::size_t index = 0;  ///< of the segment in the checked Labels
  std::string trial;
  Hand hand = Hand::kRight;
  LabelRule rule = LabelRule::kTrialExists;
  std::string detail;  ///< e.g. "end 1.2 is not after start 1.5"
  static constexpr std::size_t kNoOther = std::size_t(-1);
  std::size_t other = kNoOther;  ///< kNoOverlap: index of the segment it overlaps
};

struct CheckOptions {
  /// Slack (in frames) outside the trial's first and last frame times that
  /// kInsideTrial allows. Half a frame: a boundary that snaps to the frame
  /// grid is inside. (LoadLabels itself allows only 1 µs.)
  double inside_tolerance_frames = 0.5;
};

/// Every broken rule of every segment, ordered by segment index, then rule.
/// A segment of an unknown trial gets only kTrialExists (and the target
/// rules); kNoOverlap is reported once per overlapping pair, on the segment
/// that starts later (ties: the later index), with the other's index in
/// `other`. Two segments overlap when the shared
/// interval exceeds 1 µs (the printed precision), so touching ones (pick
/// end = place start) do not.
std::vector<LabelViolation> CheckLabels(const Study& study, const Labels& labels, const CheckOptions& options = {});

/// A labels CSV read for checking: the syntax of LoadLabels (columns, hand,
/// phase, numbers; InputError with file, line, column, field) but none of its
/// rules against the study, so that CheckLabels can report all of them.
/// LoadLabels is this plus the rules against the study.
struct LabelsFile {
  std::string file;
  Labels labels;
  std::vector<std::size_t> lines;  ///< CSV line of each segment (header = 1)
  /// 1-based CSV column of trial, hand, phase, start, end, target (for errors).
  std::array<std::size_t, 6> columns{};
};
LabelsFile ReadLabelsUnchecked(const std::filesystem::path& path);
/// ReadLabelsUnchecked of text already in memory; `source` names it in errors.
LabelsFile LabelsFileFromCsv(std::string_view text, const std::string& source);

/// What changed from labels `a` to labels `b`.
enum class LabelChange {
  kAdded,       ///< only in b
  kRemoved,     ///< only in a
  kRetargeted,  ///< matched, another target (boundaries may also have moved)
  kMoved,       ///< matched, same target, a boundary shifted by more than 1 µs
};
std::string_view ToString(LabelChange change);  ///< "added", "removed", "retargeted", "moved"

struct LabelDifference {
  LabelChange change = LabelChange::kAdded;
  std::size_t a_index = 0;  ///< into a (not for kAdded)
  std::size_t b_index = 0;  ///< into b (not for kRemoved)
  /// (b − a) × frame_rate, for kMoved and kRetargeted; 0 otherwise.
  double start_shift_frames = 0.0;
  double end_shift_frames = 0.0;
};

struct LabelsDiff {
  /// Removed, retargeted and moved in a's order, then added in b's order.
  std::vector<LabelDifference> differences;
  std::size_t unchanged = 0;  ///< matched pairs with the same target and boundaries
};

/// Matches segments of `a` and `b` one to one, separately for every
/// (trial, hand, phase), in two greedy passes:
///  1. pairs with the same target, best first by the signed overlap
///     min(end) − max(start) (negative: the gap between them), so a segment
///     pairs with the same-target segment it overlaps most or lies nearest;
///  2. of the rest, pairs with another target that overlap by more than 1 µs,
///     most overlap first.
/// Ties go to the lower index in a, then in b. A pass-1 pair is unchanged
/// if both boundaries agree to 1 µs, else moved; a pass-2 pair is
/// retargeted; what stays unmatched is removed (a) or added (b).
/// `frame_rate` (Hz, > 0) converts the shifts to frames.
LabelsDiff DiffLabels(const Labels& a, const Labels& b, double frame_rate);

}  // namespace intentscope::study
