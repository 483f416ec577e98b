#include "engine/importers/grasp_derivation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace intentscope::importers {
namespace {

double Distance(const Eigen::Vector3d& wrist, const TrackedObject& o, std::size_t frame) {
  const scene::Pose& pose = o.poses[frame];
  if (!o.half_extents) return (wrist - pose.position).norm();
  const Eigen::Vector3d local = pose.orientation.conjugate() * (wrist - pose.position);
  return (local.cwiseAbs() - *o.half_extents).cwiseMax(0.0).norm();
}

bool Inside(const PlaceRegion& r, const Eigen::Vector3d& p) {
  const Eigen::Vector3d local = r.pose.orientation.conjugate() * (p - r.pose.position);
  return ((local.cwiseAbs() - 0.5 * r.size).array() <= 0.0).all();
}

void Check(double value, const char* name) {
  if (!(value >= 0.0) || !std::isfinite(value))
    throw std::invalid_argument(fmt::format("grasp rule: {} must be a finite value ≥ 0, got {}", name, value));
}

}  // namespace

std::string DescribeRule(const GraspRule& r) {
  return fmt::format(
      "held = the object moves (speed over {} s > {} m/s; pauses < {} s joined, motions < {} s ignored) with the "
      "wrist within {} m; pick = up to {} s before the grasp; place = grasp to the wrist beyond {} m after the "
      "object rests in a place region",
      r.speed_window, r.moving_speed, r.rest_duration, r.min_motion_duration, r.grasp_distance, r.max_pick_duration,
      r.release_distance);
}

GraspDerivation DeriveGrasps(const study::Trial& trial, const std::vector<TrackedObject>& objects,
                             const std::vector<PlaceRegion>& regions, const GraspRule& rule) {
  Check(rule.speed_window, "speed_window");
  Check(rule.moving_speed, "moving_speed");
  Check(rule.rest_duration, "rest_duration");
  Check(rule.min_motion_duration, "min_motion_duration");
  Check(rule.grasp_distance, "grasp_distance");
  Check(rule.release_distance, "release_distance");
  Check(rule.max_pick_duration, "max_pick_duration");
  const std::size_t n = trial.FrameCount();
  const std::vector<double>& t = trial.time;
  for (const TrackedObject& o : objects)
    if (o.poses.size() != n)
      throw std::invalid_argument(
          fmt::format("grasp rule: object '{}' has {} poses for {} frames", o.id, o.poses.size(), n));
  GraspDerivation out;
  for (auto& h : out.held) h.assign(n, false);
  if (n == 0) return out;
  const double rate = n > 1 ? static_cast<double>(n - 1) / (t.back() - t.front()) : 1.0;
  const auto k = static_cast<std::size_t>(std::max(1.0, std::round(rule.speed_window * rate / 2.0)));

  std::vector<DerivedGrasp> grasps;
  for (std::size_t oi = 0; oi < objects.size(); ++oi) {
    const TrackedObject& o = objects[oi];
    double moved = 0.0;
    for (const scene::Pose& p : o.poses) moved = std::max(moved, (p.position - o.poses.front().position).norm());
    out.moved.push_back(moved);

    // Moving frames → motions (runs joined across short pauses, short ones dropped).
    std::vector<std::pair<std::size_t, std::size_t>> motions;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t a = i >= k ? i - k : 0, b = std::min(n - 1, i + k);
      const double speed = b > a ? (o.poses[b].position - o.poses[a].position).norm() / (t[b] - t[a]) : 0.0;
      if (!(speed > rule.moving_speed)) continue;
      if (!motions.empty() && t[i] - t[motions.back().second] < rule.rest_duration)
        motions.back().second = i;
      else
        motions.emplace_back(i, i);
    }
    std::erase_if(motions, [&](const auto& m) { return t[m.second] - t[m.first] < rule.min_motion_duration; });

    for (const auto& [first, last] : motions) {
      std::array<std::size_t, 2> count{};
      std::array<double, 2> sum{};
      std::array<std::optional<std::size_t>, 2> first_near;
      for (std::size_t i = first; i <= last; ++i) {
        for (Hand h : kBothHands) {
          const study::HandSample& s = trial.hand(h, i);
          if (!s.valid) continue;
          const double d = Distance(s.pose.position, o, i);
          if (d > rule.grasp_distance) continue;
          ++count[Index(h)];
          sum[Index(h)] += d;
          if (!first_near[Index(h)]) first_near[Index(h)] = i;
        }
      }
      if (count[0] == 0 && count[1] == 0) {
        out.notes.push_back(fmt::format("{} moved from {:.3f} to {:.3f} s with no wrist within {} m: no grasp", o.id,
                                        t[first], t[last], rule.grasp_distance));
        continue;
      }
      // The hand near in more frames; a tie goes to the nearer on average.
      Hand holder = count[0] > count[1] ? Hand::kLeft : Hand::kRight;
      if (count[0] == count[1]) holder = sum[0] <= sum[1] ? Hand::kLeft : Hand::kRight;
      DerivedGrasp g;
      g.hand = holder;
      g.object = oi;
      g.start = *first_near[Index(holder)];
      g.release = last;
      g.leaves = n - 1;
      for (std::size_t i = last + 1; i < n; ++i) {
        const study::HandSample& s = trial.hand(holder, i);
        if (!s.valid || Distance(s.pose.position, o, i) > rule.release_distance) {
          g.leaves = i;
          break;
        }
      }
      const std::size_t rest = std::min(last + 1, n - 1);
      for (const PlaceRegion& r : regions)
        if (g.place_target.empty() && Inside(r, o.poses[rest].position)) g.place_target = r.id;
      grasps.push_back(std::move(g));
    }
  }
  std::sort(grasps.begin(), grasps.end(), [](const DerivedGrasp& a, const DerivedGrasp& b) {
    return a.start != b.start ? a.start < b.start : a.object < b.object;
  });

  // Segments, hand by hand in time order; a grasp that begins while the
  // same hand still holds (or has not left) an earlier one gets none.
  std::array<std::optional<std::size_t>, 2> busy_until;  // last frame of the hand's previous grasp's segments
  std::array<std::optional<std::size_t>, 2> held_until;
  for (DerivedGrasp& g : grasps) {
    const int h = Index(g.hand);
    const TrackedObject& o = objects[g.object];
    for (std::size_t i = g.start; i <= g.release; ++i) out.held[h][i] = true;
    if (held_until[h] && g.start <= *held_until[h]) {
      g.note = "the hand still holds an earlier object: no segments";
      out.notes.push_back(fmt::format("{} hand grasps {} at {:.3f} s while holding another object: no segments",
                                      ToString(g.hand), o.id, t[g.start]));
      held_until[h] = std::max(*held_until[h], g.release);
      continue;
    }
    held_until[h] = g.release;
    std::size_t pick_start = 0;
    while (pick_start < g.start && t[g.start] - t[pick_start] > rule.max_pick_duration + 1e-9) ++pick_start;
    if (busy_until[h]) pick_start = std::max(pick_start, *busy_until[h]);
    std::vector<std::string> missing;
    if (!o.labelable) {
      missing.push_back(fmt::format("{} is not a pickable scene object", o.id));
    } else {
      if (pick_start < g.start)
        g.pick = std::make_pair(pick_start, g.start);
      else
        missing.push_back("grasp under way at the trial start: no pick segment");
      if (g.release + 1 >= n)
        missing.push_back("still moving at the trial's end: no place segment");
      else if (g.place_target.empty())
        missing.push_back(regions.empty() ? "no place regions: no place segment"
                                          : "rests outside every place region: no place segment");
      else if (g.leaves > g.start)
        g.place = std::make_pair(g.start, g.leaves);
    }
    busy_until[h] = g.place ? g.place->second : g.release;
    for (const std::string& m : missing) g.note += (g.note.empty() ? "" : "; ") + m;
  }
  out.grasps = std::move(grasps);
  return out;
}

}  // namespace intentscope::importers
