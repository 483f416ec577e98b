#pragma once

// Measurements on generated raw data, written independently of the
// generator (own ray casting, own edge detection) so the tests check what a
// researcher would measure in the recordings, not the generator's parameters.

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "engine/study/labels.h"
#include "engine/study/study.h"

namespace intentscope::sim::testing {

inline double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  if (v.empty()) return 0.0;
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

inline double Mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

/// Durations of DefaultLabels segments per participant and phase.
struct Durations {
  std::map<std::string, std::vector<double>> pick, place;
};
inline Durations SegmentDurations(const study::Study& study) {
  Durations d;
  std::map<std::string, std::string> participant_of;
  for (const auto& p : study.participants)
    for (const auto& b : p.blocks)
      for (const auto& t : b.trials) participant_of[t.info.id] = p.id;
  for (const study::Segment& s : study::DefaultLabels(study))
    (s.phase == study::Phase::kPick ? d.pick : d.place)[participant_of[s.trial]].push_back(s.end -
                                                                                         s.start);
  return d;
}

/// Gaze lead of a trial: trigger press of the picking hand minus the first
/// time a valid gaze ray passes within `threshold_deg` of the pick target's
/// centre (its recorded pose). nullopt if either never happens.
inline std::optional<double> GazeLead(const study::Trial& trial, double threshold_deg = 2.0) {
  const Hand picker = study::PickingHand(trial.info.block);
  const auto column = trial.ObjectColumn(trial.info.pick_target);
  if (!column) return std::nullopt;
  std::optional<double> press;
  for (std::size_t i = 1; i < trial.FrameCount() && !press; ++i)
    if (trial.hand(picker, i).trigger && !trial.hand(picker, i - 1).trigger) press = trial.time[i];
  if (!press) return std::nullopt;
  const double cos_threshold = std::cos(threshold_deg * M_PI / 180.0);
  for (std::size_t i = 0; i < trial.FrameCount() && trial.time[i] <= *press; ++i) {
    const study::GazeSample& g = trial.gaze[i];
    if (!g.valid) continue;
    const Eigen::Vector3d to = (trial.ObjectPose(i, *column).position - g.origin).normalized();
    if (to.dot(g.direction) >= cos_threshold) return *press - trial.time[i];
  }
  return std::nullopt;
}

/// First hit distance of a ray with an upright capped cylinder (own
/// implementation: slab in z, quadratic in the table plane).
inline std::optional<double> HitCylinder(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                         const Eigen::Vector3d& centre, double radius,
                                         double height) {
  const Eigen::Vector3d p = o - centre;
  double t_in = -1e300, t_out = 1e300;
  const double half = 0.5 * height;
  if (std::abs(d.z()) < 1e-15) {
    if (std::abs(p.z()) > half) return std::nullopt;
  } else {
    double a = (-half - p.z()) / d.z(), b = (half - p.z()) / d.z();
    if (a > b) std::swap(a, b);
    t_in = std::max(t_in, a);
    t_out = std::min(t_out, b);
  }
  const double qa = d.x() * d.x() + d.y() * d.y();
  const double qb = 2 * (p.x() * d.x() + p.y() * d.y());
  const double qc = p.x() * p.x() + p.y() * p.y() - radius * radius;
  if (qa < 1e-15) {
    if (qc > 0) return std::nullopt;
  } else {
    const double disc = qb * qb - 4 * qa * qc;
    if (disc < 0) return std::nullopt;
    const double s = std::sqrt(disc);
    t_in = std::max(t_in, (-qb - s) / (2 * qa));
    t_out = std::min(t_out, (-qb + s) / (2 * qa));
  }
  if (t_in > t_out || t_out <= 0) return std::nullopt;
  return t_in > 0 ? t_in : t_out;
}

/// Fraction of the silhouette of pickable `target` (scene object index) that
/// other pickables hide from `eye`: rays on a fine grid of angles over the
/// target's angular bounding box; a ray that hits the target counts as
/// hidden when another pickable is hit first.
inline double HiddenFraction(const scene::Scene& scene, std::size_t target,
                             const Eigen::Vector3d& eye) {
  const scene::SceneObject& t = scene.object(target);
  const Eigen::Vector3d c = t.pose.position;
  const double r = t.shape.radius(), h = t.shape.height();
  // Angular bounds from the 8 corners of the bounding box, in azimuth/elevation.
  double az_lo = 1e9, az_hi = -1e9, el_lo = 1e9, el_hi = -1e9;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d corner =
        c + Eigen::Vector3d((k & 1 ? r : -r), (k & 2 ? r : -r), (k & 4 ? 0.5 * h : -0.5 * h));
    const Eigen::Vector3d v = corner - eye;
    const double az = std::atan2(v.x(), v.y()), el = std::atan2(v.z(), std::hypot(v.x(), v.y()));
    az_lo = std::min(az_lo, az), az_hi = std::max(az_hi, az);
    el_lo = std::min(el_lo, el), el_hi = std::max(el_hi, el);
  }
  constexpr int kSteps = 80;
  int hits = 0, hidden = 0;
  for (int i = 0; i < kSteps; ++i) {
    for (int j = 0; j < kSteps; ++j) {
      const double az = az_lo + (az_hi - az_lo) * (i + 0.5) / kSteps;
      const double el = el_lo + (el_hi - el_lo) * (j + 0.5) / kSteps;
      // Equal-area weighting is unnecessary over a few degrees.
      const Eigen::Vector3d d(std::cos(el) * std::sin(az), std::cos(el) * std::cos(az), std::sin(el));
      const auto own = HitCylinder(eye, d, c, r, h);
      if (!own) continue;
      ++hits;
      for (std::size_t k : scene.pickables()) {
        if (k == target) continue;
        const scene::SceneObject& o = scene.object(k);
        const auto other = HitCylinder(eye, d, o.pose.position, o.shape.radius(), o.shape.height());
        if (other && *other < *own) {
          ++hidden;
          break;
        }
      }
    }
  }
  return hits ? static_cast<double>(hidden) / hits : 0.0;
}

/// Whether the segment from `from` to `to` passes through the box of half
/// extents `half` at `pose` (own slab test in the box's frame).
inline bool SegmentHitsBox(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                           const Eigen::Isometry3d& pose, const Eigen::Vector3d& half) {
  const Eigen::Isometry3d box_from_world = pose.inverse();
  const Eigen::Vector3d o = box_from_world * from, d = box_from_world * to - o;
  double t_in = 0.0, t_out = 1.0;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (std::abs(o[k]) > half[k]) return false;
      continue;
    }
    double a = (-half[k] - o[k]) / d[k], b = (half[k] - o[k]) / d[k];
    if (a > b) std::swap(a, b);
    t_in = std::max(t_in, a);
    t_out = std::min(t_out, b);
  }
  return t_in <= t_out;
}

}  // namespace intentscope::sim::testing
