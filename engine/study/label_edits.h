#pragma once

// Editing one trial's segments (issue 19): where a dragged boundary snaps to,
// and the edits the desktop tool offers (split, merge, move, retarget, …) as
// pure functions from a trial's segments to its new segments. None checks
// the label rules (label_rules.h): the caller does, on the result, so an edit
// is applied whole or refused whole.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/common/hand.h"
#include "engine/study/labels.h"
#include "engine/study/study.h"

namespace intentscope::study {

enum class SnapKind { kFrame, kTriggerPress, kTriggerRelease, kGazeOnTarget };
std::string_view ToString(SnapKind kind);  ///< "frame", "trigger press", "trigger release", "gaze on target"

struct SnapPoint {
  double time = 0.0;
  SnapKind kind = SnapKind::kFrame;
};

/// `hand`'s trigger presses and releases: the times of the frames where its
/// trigger changes state.
std::vector<SnapPoint> TriggerSnapPoints(const Trial& trial, Hand hand);
/// The first frame at which `aoi` (one value per frame: the P(AOI) of a
/// segment's target) exceeds `threshold`, as a kGazeOnTarget point.
std::optional<SnapPoint> GazeOnTargetPoint(const Trial& trial, std::span<const double> aoi, double threshold = 0.5);
/// The frame time nearest `t` (clamped to the trial's first and last frame).
double NearestFrameTime(const Trial& trial, double t);
/// Where a boundary dragged to `t` lands: the nearest of `points` within
/// `tolerance` seconds, else the nearest frame (the grid always applies).
SnapPoint Snap(const Trial& trial, double t, std::span<const SnapPoint> points, double tolerance);

// The edits. `segments` are one trial's; `index` selects one of them. Each
// returns the trial's new segments (order not significant); an edit that
// cannot apply (index out of range, a split outside the segment, no
// neighbour to merge with) returns nothing.

/// Segment `index` cut at `t` (start < t < end) into two with its hand, phase and target.
std::optional<std::vector<Segment>> SplitSegment(std::vector<Segment> segments, std::size_t index, double t);
/// The segment of the same hand that follows `index` (else the one before it).
std::optional<std::size_t> MergeNeighbour(const std::vector<Segment>& segments, std::size_t index);
/// Segment `index` and its neighbour (MergeNeighbour) joined into one from
/// the earlier start to the later end, with `index`'s phase and target.
std::optional<std::vector<Segment>> MergeSegment(std::vector<Segment> segments, std::size_t index);
std::optional<std::vector<Segment>> DeleteSegment(std::vector<Segment> segments, std::size_t index);
/// Segment `index` with new boundaries (a drag of either or both).
std::optional<std::vector<Segment>> SetBounds(std::vector<Segment> segments, std::size_t index, double start,
                                              double end);
/// Segment `index` moved by `frames` frames of `trial`, its boundaries
/// taken to their nearest frames first (the keyboard's drag of its body).
/// Past the trial's first or last frame the times run on along the mean
/// frame interval, so that the label rules refuse the move and say which
/// rule, as they do for a drag, instead of the edit clamping it.
std::optional<std::vector<Segment>> ShiftSegment(const Trial& trial, std::vector<Segment> segments, std::size_t index,
                                                 long frames);
/// Segment `index` moved, its length kept, to start at the frame nearest `t`.
std::optional<std::vector<Segment>> MoveSegmentTo(const Trial& trial, std::vector<Segment> segments, std::size_t index,
                                                  double t);
std::optional<std::vector<Segment>> SetTarget(std::vector<Segment> segments, std::size_t index, std::string target);
/// Pick ↔ place; the target stays (the caller's check refuses a misfit).
std::optional<std::vector<Segment>> TogglePhase(std::vector<Segment> segments, std::size_t index);
/// Segment `index` carried out by the other hand.
std::optional<std::vector<Segment>> SwapHand(std::vector<Segment> segments, std::size_t index);

/// The objects a segment of `hand` and `phase` may target (IsValidTarget), in scene order.
std::vector<std::string> TargetCandidates(const scene::Scene& scene, Hand hand, Phase phase);

}  // namespace intentscope::study
