#include "engine/study/label_rules.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <tuple>
#include <unordered_map>

#include <fmt/format.h>

#include "engine/common/input_error.h"
#include "engine/study/csv_cells.h"
#include "engine/study/study_files.h"

namespace intentscope::study {
namespace {

constexpr double kMicrosecond = 1e-6;  // s: the printed precision of label times

double Overlap(const Segment& x, const Segment& y) { return std::min(x.end, y.end) - std::max(x.start, y.start); }

// Segments grouped by (trial, hand, phase), indices in input order.
using GroupKey = std::tuple<std::string, int, int>;
GroupKey KeyOf(const Segment& s) { return {s.trial, Index(s.hand), static_cast<int>(s.phase)}; }

}  // namespace

std::string_view ToString(LabelRule rule) {
  switch (rule) {
    case LabelRule::kTrialExists:
      return "trial exists";
    case LabelRule::kStartBeforeEnd:
      return "start before end";
    case LabelRule::kInsideTrial:
      return "inside trial";
    case LabelRule::kTargetExists:
      return "target exists";
    case LabelRule::kTargetFitsPhase:
      return "target fits phase";
    case LabelRule::kNoOverlap:
      return "no overlap";
  }
  return "?";
}

std::string_view ToString(LabelChange change) {
  switch (change) {
    case LabelChange::kAdded:
      return "added";
    case LabelChange::kRemoved:
      return "removed";
    case LabelChange::kRetargeted:
      return "retargeted";
    case LabelChange::kMoved:
      return "moved";
  }
  return "?";
}

std::vector<LabelViolation> CheckLabels(const Study& study, const Labels& labels, const CheckOptions& options) {
  std::unordered_map<std::string_view, const Trial*> trials;
  for (const Participant& p : study.participants)
    for (const Block& b : p.blocks)
      for (const Trial& t : b.trials) trials.emplace(t.info.id, &t);

  // Per segment, its violations in rule order; merged at the end.
  std::vector<std::vector<LabelViolation>> found(labels.size());
  auto report = [&](std::size_t i, LabelRule rule, std::string detail, std::size_t other = LabelViolation::kNoOther) {
    found[i].push_back({i, labels[i].trial, labels[i].hand, rule, std::move(detail), other});
  };
  const double slack = options.inside_tolerance_frames / study.frame_rate;

  for (std::size_t i = 0; i < labels.size(); ++i) {
    const Segment& s = labels[i];
    const auto it = trials.find(s.trial);
    if (it == trials.end()) report(i, LabelRule::kTrialExists, fmt::format("no trial '{}' in the study", s.trial));
    if (!(s.start < s.end))
      report(i, LabelRule::kStartBeforeEnd, fmt::format("end {} is not after start {}", s.end, s.start));
    if (it != trials.end() && !it->second->time.empty()) {
      const double first = it->second->time.front(), last = it->second->time.back();
      if (s.start < first - slack)
        report(i, LabelRule::kInsideTrial,
               fmt::format("start {} is before the trial's first frame at {} s", s.start, first));
      else if (s.end > last + slack)
        report(i, LabelRule::kInsideTrial, fmt::format("end {} is after the trial's last frame at {} s", s.end, last));
    }
    if (!study.scene.IndexOf(s.target))
      report(i, LabelRule::kTargetExists, fmt::format("no object '{}' in the scene", s.target));
    else if (!IsValidTarget(study.scene, s.target, s.hand, s.phase))
      report(i, LabelRule::kTargetFitsPhase,
             fmt::format(
                 "'{}' cannot be the target of a {} of the {} hand (expected {})", s.target, ToString(s.phase),
                 ToString(s.hand),
                 s.phase == Phase::kPick ? "a pickable object" : "a placeable object or the other hand's gripper"));
  }

  // Overlap, per (trial, hand), in order of start.
  std::map<std::pair<std::string, int>, std::vector<std::size_t>> by_hand;
  for (std::size_t i = 0; i < labels.size(); ++i) by_hand[{labels[i].trial, Index(labels[i].hand)}].push_back(i);
  for (auto& [key, members] : by_hand) {
    std::stable_sort(members.begin(), members.end(),
                     [&](std::size_t x, std::size_t y) { return labels[x].start < labels[y].start; });
    for (std::size_t m = 1; m < members.size(); ++m) {
      const std::size_t later = members[m];
      for (std::size_t k = 0; k < m; ++k) {
        const std::size_t earlier = members[k];
        const Segment& e = labels[earlier];
        const Segment& l = labels[later];
        if (!(e.start < e.end) || !(l.start < l.end)) continue;  // already reported
        if (Overlap(e, l) > kMicrosecond)
          report(later, LabelRule::kNoOverlap,
                 fmt::format("overlaps the {} {} [{}, {}]", ToString(e.phase), e.target, e.start, e.end), earlier);
      }
    }
  }

  std::vector<LabelViolation> out;
  for (auto& v : found) std::move(v.begin(), v.end(), std::back_inserter(out));
  return out;
}

LabelsDiff DiffLabels(const Labels& a, const Labels& b, double frame_rate) {
  std::map<GroupKey, std::pair<std::vector<std::size_t>, std::vector<std::size_t>>> groups;
  for (std::size_t i = 0; i < a.size(); ++i) groups[KeyOf(a[i])].first.push_back(i);
  for (std::size_t j = 0; j < b.size(); ++j) groups[KeyOf(b[j])].second.push_back(j);

  constexpr std::size_t kNone = std::size_t(-1);
  std::vector<std::size_t> partner_of_a(a.size(), kNone);
  std::vector<bool> b_matched(b.size(), false);
  std::vector<bool> retarget(a.size(), false);

  struct Pair {
    double overlap;
    std::size_t i, j;
  };
  for (const auto& [key, members] : groups) {
    const auto& [in_a, in_b] = members;
    for (int pass = 1; pass <= 2; ++pass) {
      std::vector<Pair> pairs;
      for (std::size_t i : in_a) {
        if (partner_of_a[i] != kNone) continue;
        for (std::size_t j : in_b) {
          if (b_matched[j]) continue;
          const bool same_target = a[i].target == b[j].target;
          const double overlap = Overlap(a[i], b[j]);
          if (pass == 1 ? same_target : (!same_target && overlap > kMicrosecond)) pairs.push_back({overlap, i, j});
        }
      }
      std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) {
        if (x.overlap != y.overlap) return x.overlap > y.overlap;
        return std::tie(x.i, x.j) < std::tie(y.i, y.j);
      });
      for (const Pair& p : pairs) {
        if (partner_of_a[p.i] != kNone || b_matched[p.j]) continue;
        partner_of_a[p.i] = p.j;
        b_matched[p.j] = true;
        retarget[p.i] = pass == 2;
      }
    }
  }

  LabelsDiff diff;
  for (std::size_t i = 0; i < a.size(); ++i) {
    LabelDifference d;
    d.a_index = i;
    const std::size_t j = partner_of_a[i];
    if (j == kNone) {
      d.change = LabelChange::kRemoved;
      diff.differences.push_back(d);
      continue;
    }
    d.b_index = j;
    const double ds = b[j].start - a[i].start, de = b[j].end - a[i].end;
    const bool moved = std::abs(ds) > kMicrosecond || std::abs(de) > kMicrosecond;
    if (!retarget[i] && !moved) {
      ++diff.unchanged;
      continue;
    }
    d.change = retarget[i] ? LabelChange::kRetargeted : LabelChange::kMoved;
    d.start_shift_frames = ds * frame_rate;
    d.end_shift_frames = de * frame_rate;
    diff.differences.push_back(d);
  }
  for (std::size_t j = 0; j < b.size(); ++j)
    if (!b_matched[j]) diff.differences.push_back({LabelChange::kAdded, 0, j, 0.0, 0.0});
  return diff;
}

}  // namespace intentscope::study
