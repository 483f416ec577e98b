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
    (s.phase == study::Phase::kPick ? d.pick : d.place)[participant_of[s.trial]].push_back(s.end - s.start);
  return d;
}

/// First hit distance of a ray with an upright capped cylinder (own
/// implementation: slab in z, quadratic in the table plane).
inline std::optional<double> HitCylinder(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                         const Eigen::Vector3d& centre, double radius, double height) {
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
inline double HiddenFraction(const scene::Scene& scene, std::size_t target, const Eigen::Vector3d& eye) {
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
inline bool SegmentHitsBox(const Eigen::Vector3d& from, const Eigen::Vector3d& to, const Eigen::Isometry3d& pose,
                           const Eigen::Vector3d& half) {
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

/// Time of the picking hand's trigger press (its first rising edge).
inline std::optional<double> PressTime(const study::Trial& trial) {
  const Hand picker = study::PickingHand(trial.info.block);
  for (std::size_t i = 1; i < trial.FrameCount(); ++i)
    if (trial.hand(picker, i).trigger && !trial.hand(picker, i - 1).trigger) return trial.time[i];
  return std::nullopt;
}

/// "Is the gaze within θ of the pick target?", measured on the target's
/// shape, not its centre: a gaze ray is within θ when it hits the target
/// cylinder (its recorded pose) or passes within θ of a densely sampled
/// point of its surface (4 mm spacing, side and both caps). With
/// `occlusion` (the default), only what the eye can see counts, as for an
/// AOI (SPEC §4): a ray that hits another pickable first is not "on" the
/// target, and a surface point hidden from the gaze origin by another
/// pickable is skipped — else a glance at the near-row cylinder in front of
/// a far-row target would pass through the target's hidden lower half and
/// count as on it.
class TargetShape {
 public:
  TargetShape(const scene::Scene& scene, const study::Trial& trial, bool occlusion = true)
      : trial_(trial), occlusion_(occlusion) {
    for (std::size_t k = 0; k < trial.object_ids.size(); ++k) {
      const auto index = scene.IndexOf(trial.object_ids[k]);
      if (!index || scene.object(*index).kind != scene::ObjectKind::kPickable ||
          scene.object(*index).shape.type != scene::ShapeType::kCylinder)
        continue;
      const scene::Shape& shape = scene.object(*index).shape;
      cylinders_.push_back({k, shape.radius(), shape.height()});
      if (trial.object_ids[k] == trial.info.pick_target) target_ = cylinders_.size() - 1;
    }
    if (!target_) return;
    const Cylinder& c = cylinders_[*target_];
    constexpr double kSpacing = 0.004;
    const int around = static_cast<int>(std::ceil(2 * M_PI * c.radius / kSpacing));
    const int up = static_cast<int>(std::ceil(c.height / kSpacing));
    for (int i = 0; i < around; ++i) {
      const double a = 2 * M_PI * i / around;
      for (int j = 0; j <= up; ++j)
        surface_.emplace_back(c.radius * std::cos(a), c.radius * std::sin(a), c.height * (j / double(up) - 0.5));
    }
    for (double r = kSpacing; r < c.radius; r += kSpacing) {
      const int n = static_cast<int>(std::ceil(2 * M_PI * r / kSpacing));
      for (int i = 0; i < n; ++i)
        for (double z : {-0.5 * c.height, 0.5 * c.height})
          surface_.emplace_back(r * std::cos(2 * M_PI * i / n), r * std::sin(2 * M_PI * i / n), z);
    }
    for (double z : {-0.5 * c.height, 0.5 * c.height}) surface_.emplace_back(0.0, 0.0, z);
  }

  bool HasTarget() const { return target_.has_value(); }

  /// Whether the valid gaze sample at `frame` is within `threshold_deg`.
  bool Within(std::size_t frame, double threshold_deg = 2.0) const {
    const study::GazeSample& g = trial_.gaze[frame];
    const Cylinder& target = cylinders_[*target_];
    // On the target: the first cylinder the ray hits (or any hit, without occlusion).
    std::optional<double> own = Hit(target, frame, g.origin, g.direction);
    if (own) {
      if (!occlusion_) return true;
      bool first = true;
      for (std::size_t k = 0; k < cylinders_.size() && first; ++k) {
        if (k == *target_) continue;
        const auto other = Hit(cylinders_[k], frame, g.origin, g.direction);
        first = !(other && *other < *own);
      }
      if (first) return true;
    }
    const study::Pose& pose = trial_.ObjectPose(frame, target.column);
    const Eigen::Vector3d to_centre = pose.position - g.origin;
    const double distance = to_centre.norm();
    const double bound = std::asin(std::min(1.0, std::hypot(target.radius, 0.5 * target.height) / distance));
    const double threshold = threshold_deg * M_PI / 180.0;
    if (std::acos(std::clamp(g.direction.dot(to_centre / distance), -1.0, 1.0)) > bound + threshold) return false;
    const double cos_threshold = std::cos(threshold);
    for (const Eigen::Vector3d& local : surface_) {
      const Eigen::Vector3d v = pose.position + pose.orientation * local - g.origin;
      const double length = v.norm();
      if (g.direction.dot(v) < cos_threshold * length) continue;
      if (!occlusion_ || Visible(frame, g.origin, v / length, length)) return true;
    }
    return false;
  }

 private:
  struct Cylinder {
    std::size_t column;
    double radius, height;
  };
  // Ray hit distance with a cylinder at its recorded pose (in its own frame).
  std::optional<double> Hit(const Cylinder& c, std::size_t frame, const Eigen::Vector3d& o,
                            const Eigen::Vector3d& d) const {
    const study::Pose& pose = trial_.ObjectPose(frame, c.column);
    const Eigen::Quaterniond inv = pose.orientation.conjugate();
    return HitCylinder(inv * (o - pose.position), inv * d, Eigen::Vector3d::Zero(), c.radius, c.height);
  }
  bool Visible(std::size_t frame, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double length) const {
    for (std::size_t k = 0; k < cylinders_.size(); ++k) {
      if (k == *target_) continue;
      const auto other = Hit(cylinders_[k], frame, o, d);
      if (other && *other < length - 1e-6) return false;
    }
    return true;
  }

  const study::Trial& trial_;
  bool occlusion_;
  std::vector<Cylinder> cylinders_;
  std::optional<std::size_t> target_;
  std::vector<Eigen::Vector3d> surface_;  // target frame
};

/// The gaze on the pick target in the pick phase, measured on the raw
/// samples with TargetShape (2°):
/// - consistent lead: press minus the start of the last uninterrupted run
///   of valid samples within 2° before the press (invalid samples neither
///   break nor start a run; the run must reach the last valid sample at or
///   before the press, else the dwell is not found);
/// - first-arrival lead: press minus the first valid sample within 2°;
/// - first saccade on target: the first fixation after the first saccade
///   after cue off (a valid sample > 4° from the mean direction of
///   0–0.1 s), taken as the valid samples 70–120 ms after that departure
///   (the saccade has landed, the next one is ≥ 150 ms away), is on the
///   target when most of them are within 2°; nullopt with fewer than 3 valid
///   samples there.
struct PickGaze {
  std::optional<double> consistent_lead, first_arrival_lead;
  std::optional<bool> first_saccade_on_target;
};
inline PickGaze MeasurePickGaze(const scene::Scene& scene, const study::Trial& trial, bool occlusion = true) {
  PickGaze result;
  const auto press = PressTime(trial);
  const TargetShape shape(scene, trial, occlusion);
  if (!press || !shape.HasTarget()) return result;
  std::size_t last = 0;
  while (last + 1 < trial.FrameCount() && trial.time[last + 1] <= *press) ++last;
  std::optional<std::size_t> start;
  for (std::size_t i = last + 1; i-- > 0;) {
    if (!trial.gaze[i].valid) continue;
    if (!shape.Within(i)) break;
    start = i;
  }
  if (start && *start <= last) {
    // Found only if no valid sample after the run (up to the press) was outside.
    bool reaches = true;
    for (std::size_t i = *start; i <= last; ++i) reaches = reaches && (!trial.gaze[i].valid || shape.Within(i));
    if (reaches) result.consistent_lead = *press - trial.time[*start];
  }
  for (std::size_t i = 0; i <= last; ++i)
    if (trial.gaze[i].valid && shape.Within(i)) {
      result.first_arrival_lead = *press - trial.time[i];
      break;
    }
  Eigen::Vector3d reference = Eigen::Vector3d::Zero();
  std::size_t i = 0;
  for (; i < trial.FrameCount() && trial.time[i] < 0.1; ++i)
    if (trial.gaze[i].valid) reference += trial.gaze[i].direction;
  if (reference.squaredNorm() == 0) return result;
  reference.normalize();
  const double departure_cos = std::cos(4.0 * M_PI / 180.0);
  for (; i <= last; ++i) {
    if (!trial.gaze[i].valid || trial.gaze[i].direction.dot(reference) >= departure_cos) continue;
    const double t0 = trial.time[i];
    int valid = 0, on = 0;
    for (std::size_t j = i; j < trial.FrameCount() && trial.time[j] <= t0 + 0.12; ++j)
      if (trial.time[j] >= t0 + 0.07 && trial.gaze[j].valid) ++valid, on += shape.Within(j);
    if (valid >= 3) result.first_saccade_on_target = 2 * on > valid;
    break;
  }
  return result;
}

}  // namespace intentscope::sim::testing
