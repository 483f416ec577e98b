#include "engine/study/label_edits.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace intentscope::study {
namespace {

bool InRange(const std::vector<Segment>& segments, std::size_t index) { return index < segments.size(); }

}  // namespace

std::string_view ToString(SnapKind kind) {
  switch (kind) {
    case SnapKind::kFrame:
      return "frame";
    case SnapKind::kTriggerPress:
      return "trigger press";
    case SnapKind::kTriggerRelease:
      return "trigger release";
    case SnapKind::kGazeOnTarget:
      return "gaze on target";
  }
  return "?";
}

std::vector<SnapPoint> TriggerSnapPoints(const Trial& trial, Hand hand) {
  std::vector<SnapPoint> points;
  const auto& samples = trial.hands[Index(hand)];
  const std::size_t n = std::min(samples.size(), trial.time.size());
  for (std::size_t f = 1; f < n; ++f)
    if (samples[f].trigger != samples[f - 1].trigger)
      points.push_back({trial.time[f], samples[f].trigger ? SnapKind::kTriggerPress : SnapKind::kTriggerRelease});
  return points;
}

std::optional<SnapPoint> GazeOnTargetPoint(const Trial& trial, std::span<const double> aoi, double threshold) {
  const std::size_t n = std::min(aoi.size(), trial.time.size());
  for (std::size_t f = 0; f < n; ++f)
    if (aoi[f] > threshold) return SnapPoint{trial.time[f], SnapKind::kGazeOnTarget};
  return std::nullopt;
}

double NearestFrameTime(const Trial& trial, double t) {
  const std::vector<double>& time = trial.time;
  if (time.empty()) return t;
  const auto after = std::lower_bound(time.begin(), time.end(), t);
  if (after == time.begin()) return time.front();
  if (after == time.end()) return time.back();
  const double later = *after, earlier = *(after - 1);
  return t - earlier <= later - t ? earlier : later;
}

SnapPoint Snap(const Trial& trial, double t, std::span<const SnapPoint> points, double tolerance) {
  SnapPoint best{NearestFrameTime(trial, t), SnapKind::kFrame};
  double bestDistance = std::numeric_limits<double>::infinity();
  for (const SnapPoint& p : points) {
    const double d = std::abs(p.time - t);
    if (d <= tolerance && d < bestDistance) {
      best = p;
      bestDistance = d;
    }
  }
  return best;
}

std::optional<std::vector<Segment>> SplitSegment(std::vector<Segment> segments, std::size_t index, double t) {
  if (!InRange(segments, index)) return std::nullopt;
  Segment& s = segments[index];
  if (!(t > s.start && t < s.end)) return std::nullopt;
  Segment second = s;
  s.end = t;
  second.start = t;
  segments.push_back(second);
  return segments;
}

std::optional<std::size_t> MergeNeighbour(const std::vector<Segment>& segments, std::size_t index) {
  if (!InRange(segments, index)) return std::nullopt;
  const Segment& s = segments[index];
  std::optional<std::size_t> next, previous;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const Segment& o = segments[i];
    if (i == index || o.hand != s.hand) continue;
    if (o.start >= s.start && (!next || o.start < segments[*next].start)) next = i;
    if (o.start < s.start && (!previous || o.start > segments[*previous].start)) previous = i;
  }
  return next ? next : previous;
}

std::optional<std::vector<Segment>> MergeSegment(std::vector<Segment> segments, std::size_t index) {
  const auto other = MergeNeighbour(segments, index);
  if (!other) return std::nullopt;
  Segment& s = segments[index];
  s.start = std::min(s.start, segments[*other].start);
  s.end = std::max(s.end, segments[*other].end);
  segments.erase(segments.begin() + static_cast<std::ptrdiff_t>(*other));
  return segments;
}

std::optional<std::vector<Segment>> DeleteSegment(std::vector<Segment> segments, std::size_t index) {
  if (!InRange(segments, index)) return std::nullopt;
  segments.erase(segments.begin() + static_cast<std::ptrdiff_t>(index));
  return segments;
}

std::optional<std::vector<Segment>> SetBounds(std::vector<Segment> segments, std::size_t index, double start,
                                              double end) {
  if (!InRange(segments, index)) return std::nullopt;
  segments[index].start = start;
  segments[index].end = end;
  return segments;
}

std::optional<std::vector<Segment>> ShiftSegment(const Trial& trial, std::vector<Segment> segments, std::size_t index,
                                                 long frames) {
  const std::vector<double>& time = trial.time;
  const long n = static_cast<long>(time.size());
  if (!InRange(segments, index) || n < 2) return std::nullopt;
  const double step = (time.back() - time.front()) / static_cast<double>(n - 1);
  const auto frameOf = [&](double t) {
    return static_cast<long>(std::lower_bound(time.begin(), time.end(), NearestFrameTime(trial, t)) - time.begin());
  };
  const auto timeOf = [&](long i) {
    return i >= 0 && i < n ? time[static_cast<std::size_t>(i)] : time.front() + step * static_cast<double>(i);
  };
  Segment& s = segments[index];
  s.start = timeOf(frameOf(s.start) + frames);
  s.end = timeOf(frameOf(s.end) + frames);
  return segments;
}

std::optional<std::vector<Segment>> MoveSegmentTo(const Trial& trial, std::vector<Segment> segments, std::size_t index,
                                                  double t) {
  if (!InRange(segments, index)) return std::nullopt;
  Segment& s = segments[index];
  const double shift = NearestFrameTime(trial, t) - s.start;
  s.start += shift;
  s.end += shift;
  return segments;
}

std::optional<std::vector<Segment>> SetTarget(std::vector<Segment> segments, std::size_t index, std::string target) {
  if (!InRange(segments, index)) return std::nullopt;
  segments[index].target = std::move(target);
  return segments;
}

std::optional<std::vector<Segment>> TogglePhase(std::vector<Segment> segments, std::size_t index) {
  if (!InRange(segments, index)) return std::nullopt;
  Phase& phase = segments[index].phase;
  phase = phase == Phase::kPick ? Phase::kPlace : Phase::kPick;
  return segments;
}

std::optional<std::vector<Segment>> SwapHand(std::vector<Segment> segments, std::size_t index) {
  if (!InRange(segments, index)) return std::nullopt;
  segments[index].hand = Other(segments[index].hand);
  return segments;
}

std::vector<std::string> TargetCandidates(const scene::Scene& scene, Hand hand, Phase phase) {
  std::vector<std::string> ids;
  for (std::size_t k = 0; k < scene.size(); ++k)
    if (IsValidTarget(scene, scene.object(k).id, hand, phase)) ids.push_back(scene.object(k).id);
  return ids;
}

}  // namespace intentscope::study
