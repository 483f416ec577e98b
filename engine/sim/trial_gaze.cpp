// The simulated eyes and head: the gaze plan of a trial (colour-guided first
// saccade, obstacle checks between target fixations, the consistent target
// fixation, monitoring the held object, the coaster, the receiving hand)
// and its execution as saccades, fixations, drift, blinks and tracker error
// (docs/SIMULATION.md, "Gaze").

#include <algorithm>
#include <cmath>

#include "engine/sim/trial_builder.h"

namespace intentscope::sim::detail {

using study::Pose;

GazeTarget TrialBuilder::PickableTarget(std::size_t index) const {
  return {GazeTarget::Kind::kPickable, pm_.pickable_aim_offset[index], index};
}

GazeTarget TrialBuilder::HeldObjectTarget(double dz) const {
  return {GazeTarget::Kind::kPickable, Vector3d(0, 0, dz), spec_.pick};
}

GazeTarget TrialBuilder::CoasterTarget() const {
  return {GazeTarget::Kind::kPoint, coaster_.centre + Vector3d(0, 0, 0.002), 0};
}

double TrialBuilder::FixationDuration() { return std::clamp(rng_.GammaInt(4, pm_.fixation_mean / 4.0), 0.15, 0.40); }

// Fixations on one target from `from` until `to`, refixating within it
// every 150–400 ms (the first event is the primary saccade).
void TrialBuilder::Dwell(const GazeTarget& target, double from, double to, bool primary) {
  events_.push_back({from, target, !primary});
  for (double t = from + FixationDuration(); t < to - 0.12; t += FixationDuration())
    events_.push_back({t, target, true});
}

std::size_t TrialBuilder::RandomOther(std::size_t avoid1, std::size_t avoid2) {
  const std::size_t m = layout_.pickables.size();
  if (m <= 2) return avoid1 == spec_.pick ? (m > 1 ? 1 - spec_.pick : spec_.pick) : avoid1;
  for (;;) {
    const std::size_t k = static_cast<std::size_t>(rng_.Index(m));
    if (k != spec_.pick && k != avoid1 && k != avoid2) return k;
  }
}

// Obstacle-check candidate: a neighbour of the target, preferring those
// between the target and the hand (in front of it, on the hand's side).
std::optional<std::size_t> TrialBuilder::ObstacleNeighbour(std::size_t avoid) {
  std::vector<std::pair<double, std::size_t>> scored;
  const Vector3d rest = rest_[Index(picker_)];
  for (std::size_t j : target_.neighbours) {
    if (j == avoid) continue;
    const Vector3d d = layout_.pickables[j].centre - target_.centre;
    const Vector3d toward = rest - target_.centre;
    const double score = d.head<2>().normalized().dot(toward.head<2>().normalized()) + rng_.Uniform(0, 1.2);
    scored.emplace_back(-score, j);
  }
  if (scored.empty()) return std::nullopt;
  std::sort(scored.begin(), scored.end());
  return scored.front().second;
}

void TrialBuilder::PlanGaze() {
  const Vector3d start_point = layout_.pickable_centroid + Vector3d(0, 0.15, 0.28) +
                               Vector3d(rng_.Normal(0, 0.01), rng_.Normal(0, 0.01), rng_.Normal(0, 0.01));
  events_.push_back({-1.0, {GazeTarget::Kind::kPoint, start_point, 0}, false});
  const double t_press = press_[Index(picker_)];
  const double latency = rng_.ClampedNormal(pm_.latency_mean, 0.035, 0.12, 0.35);
  const double lead = rng_.ClampedNormal(pm_.lead_mean, 0.09, 0.22, 0.85);
  // Onset of the saccade that starts the consistent fixation (it lands
  // ≈ 45 ms later, `lead` before the press).
  const double t_consistent = t_press - lead - 0.045;
  // Colour-guided search (Findlay 1997): the colour word was read before
  // the scene appeared and the six colours are distinct, so the first
  // saccade goes to the target, or to one other cylinder (uniformly: the
  // colours are shuffled over the positions every trial) for one fixation
  // and then to the target. That fixation ends no later than 0.2 s before
  // the press (it only matters for the shortest picks).
  double t_arrive = latency;
  if (!rng_.Bernoulli(pm_.p_first_target)) {
    events_.push_back({latency, PickableTarget(RandomOther(spec_.pick, spec_.pick)), false});
    t_arrive = std::min(latency + FixationDuration(), std::max(latency + 0.1, t_press - 0.2));
  }
  // Obstacle checks while the hand reaches into the rows (paper §VII-A;
  // Johansson et al. 2001): from the arrival until the consistent fixation,
  // target fixations alternate with fixations on neighbours, as many as fit
  // (each pair two fixations of the participant's duration: a check is a
  // fixation, SPEC §3), and one whenever the time allows two shortest
  // fixations (150 ms); the target fixations share the remaining time,
  // so the last glance ends at t_consistent. Found too late for one, the
  // target is fixated from the arrival on.
  constexpr double kShortestFixation = 0.15, kShortestGlance = kShortestFixation;
  const double span = t_consistent - t_arrive;
  std::vector<std::pair<double, double>> checks;  // (target fixation, glance), s
  double used = 0.0;
  if (!target_.neighbours.empty()) {
    for (;;) {
      const double fixation = FixationDuration();
      const double glance = FixationDuration();
      if (used + fixation + glance > span) {
        if (checks.empty() && span >= kShortestFixation + kShortestGlance) {
          const double g = std::min(glance, span - kShortestFixation);
          checks.emplace_back(span - g, g);
          used = span;
        }
        break;
      }
      checks.emplace_back(fixation, glance);
      used += fixation + glance;
    }
  }
  const double stretch = checks.empty() ? 0.0 : (span - used) / static_cast<double>(checks.size());
  double t = t_arrive;
  std::size_t checked = spec_.pick;
  for (const auto& [fixation, glance] : checks) {
    Dwell(PickableTarget(spec_.pick), t, t + fixation + stretch);
    t += fixation + stretch;
    // A further check goes to another neighbour when there is one.
    checked = *ObstacleNeighbour(target_.neighbours.size() > 1 ? checked : spec_.pick);
    events_.push_back({t, PickableTarget(checked), false});
    t += glance;
  }
  // The consistent fixation: on the target until the press, no glance.
  Dwell(PickableTarget(spec_.pick), t, t_press);
  const double t_monitor = t_press + rng_.ClampedNormal(pm_.monitor_mean, 0.08, 0.15, 0.8);
  // Place: monitor the held object, then the destination well before the
  // hand, back to the object when it covers the coaster.
  const double t_return = contact_ - rng_.ClampedNormal(pm_.return_mean, 0.07, 0.2, 0.7);
  double t_coaster = t_monitor;
  if (picker_ == placer_) {
    Dwell(HeldObjectTarget(rng_.Uniform(-0.03, 0.03)), t_press + rng_.Uniform(0.03, 0.1), t_monitor, false);
  } else {
    // Hand-over: the eyes go to the receiving hand, and on to the
    // destination once it has the object.
    const double t_hand = std::max(t_press + 0.15, std::min(t_monitor, handover_ - 0.3));
    Dwell(HeldObjectTarget(rng_.Uniform(-0.03, 0.03)), t_press + rng_.Uniform(0.03, 0.1), t_hand, false);
    t_coaster = handover_ + rng_.Uniform(0.05, 0.2);
    Dwell({GazeTarget::Kind::kHand, Vector3d::Zero(), static_cast<std::size_t>(Index(placer_))}, t_hand, t_coaster);
  }
  const double t_back = std::max(t_return, t_coaster + 0.3);
  if (t_back - t_coaster > 1.1 && rng_.Bernoulli(pm_.p_mid_check)) {
    const double t_check = t_coaster + rng_.Uniform(0.4, t_back - t_coaster - 0.6);
    Dwell(CoasterTarget(), t_coaster, t_check);
    events_.push_back({t_check, HeldObjectTarget(0.0), false});
    Dwell(CoasterTarget(), t_check + rng_.Uniform(0.15, 0.3), t_back);
  } else {
    Dwell(CoasterTarget(), t_coaster, t_back);
  }
  Dwell(HeldObjectTarget(-0.06), t_back, end_time_ + 1.0);
  std::stable_sort(events_.begin(), events_.end(),
                   [](const GazeEvent& a, const GazeEvent& b) { return a.onset < b.onset; });
}

Vector3d TrialBuilder::TargetPoint(const GazeTarget& g, std::size_t frame) const {
  switch (g.kind) {
    case GazeTarget::Kind::kPoint:
      return g.point;
    case GazeTarget::Kind::kPickable: {
      const Pose& p = trial_.ObjectPose(frame, g.index);
      return p.position + p.orientation * g.point;
    }
    case GazeTarget::Kind::kHand: {
      const Pose& p = trial_.hands[g.index][frame].pose;
      return p.position + p.orientation * g.point;
    }
  }
  return g.point;
}

// Head: turns towards the current gaze target by head_gain of the gaze
// angle with a first-order lag, rotating about the neck, plus sway. The
// cyclopean eye sits 9 cm in front of and 11 cm above the neck pivot; the
// recorded head pose is the headset's, 6 cm in front of the eyes.
void TrialBuilder::RecordHeadAndGaze() {
  const std::size_t n = trial_.time.size();
  trial_.head.resize(n);
  trial_.gaze.resize(n);
  std::vector<Vector3d> eye(n);
  const Vector3d pivot_to_eye(0, 0.09, 0.11), eye_to_headset(0, 0.06, 0.02);
  auto head_rotation = [](double yaw, double pitch, double roll) {
    return Quaterniond(Eigen::AngleAxisd(-yaw, Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Vector3d::UnitX()) *
                       Eigen::AngleAxisd(roll, Vector3d::UnitY()));
  };
  auto angles = [&](const Vector3d& point) {
    const Vector3d d = point - pm_.eye;
    return Vector2d(std::atan2(d.x(), d.y()), std::atan2(d.z(), d.head<2>().norm()));
  };
  const Vector2d neutral = pm_.head_gain * angles(layout_.pickable_centroid);
  const Vector3d pivot = pm_.eye - head_rotation(neutral.x(), neutral.y(), 0) * pivot_to_eye;
  std::array<OrnsteinUhlenbeck, 3> sway{OrnsteinUhlenbeck(0.003, 1.2, dt_, rng_),
                                        OrnsteinUhlenbeck(0.003, 1.2, dt_, rng_),
                                        OrnsteinUhlenbeck(0.002, 1.2, dt_, rng_)};
  OrnsteinUhlenbeck roll(0.8 * kDeg, 1.0, dt_, rng_);
  Vector2d head = neutral;
  const double alpha = 1.0 - std::exp(-dt_ / pm_.head_lag);
  std::size_t e = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (e + 1 < events_.size() && events_[e + 1].onset <= trial_.time[i]) ++e;
    head += alpha * (pm_.head_gain * angles(TargetPoint(events_[e].target, i)) - head);
    const Quaterniond q = head_rotation(head.x(), head.y(), roll.Step(rng_));
    eye[i] = pivot + q * pivot_to_eye + Vector3d(sway[0].Step(rng_), sway[1].Step(rng_), sway[2].Step(rng_));
    trial_.head[i] = Pose{eye[i] + q * eye_to_headset, q};
  }

  // Eyes: saccades between events (main sequence, minimum-jerk angle
  // profile), fixations with landing error and drift; then the tracker.
  const std::size_t lag_frames = static_cast<std::size_t>(std::lround(pm_.pursuit_lag / dt_));
  auto intended = [&](const GazeTarget& g, std::size_t frame) {
    const std::size_t f = g.kind == GazeTarget::Kind::kPoint ? frame : frame - std::min(frame, lag_frames);
    return (TargetPoint(g, f) - eye[frame]).normalized();
  };
  const double landing_sd = pm_.landing_sd_deg * kDeg;
  OrnsteinUhlenbeck drift_a(pm_.drift_sd_deg * kDeg, 0.3, dt_, rng_);
  OrnsteinUhlenbeck drift_b(pm_.drift_sd_deg * kDeg, 0.3, dt_, rng_);
  Vector2d landing(rng_.Normal(0, landing_sd), rng_.Normal(0, landing_sd));
  Vector3d current = Deflect(intended(events_[0].target, 0), landing.x(), landing.y());
  std::size_t active = 0;
  bool in_saccade = false;
  double s0 = 0, s1 = 0;
  Vector3d sacc_from = current, sacc_to = current;
  double correction_at = kInf;
  // Blinks: a Poisson process; the tracker also drops single samples.
  std::vector<std::pair<double, double>> blinks;
  for (double t = -std::log(1.0 - rng_.Uniform()) / pm_.blink_rate * 0.5; t < end_time_;
       t += -std::log(1.0 - rng_.Uniform()) / pm_.blink_rate) {
    const double duration = rng_.ClampedNormal(pm_.blink_mean, 0.025, 0.08, 0.3);
    blinks.emplace_back(t, t + duration);
    t += duration;
  }
  std::size_t blink = 0;
  const double noise = pm_.noise_deg * kDeg / std::sqrt(2.0);
  const Vector2d offset = pm_.offset_deg * kDeg * Vector2d(std::cos(pm_.offset_angle), std::sin(pm_.offset_angle));

  for (std::size_t i = 0; i < n; ++i) {
    const double t = trial_.time[i];
    auto start_saccade = [&](const GazeTarget& g, bool small) {
      // Aim where the target will be when the eye lands (predictive).
      const Vector3d aim_now = intended(g, i);
      const double amplitude = AngleBetween(current, aim_now) / kDeg;
      const double duration = pm_.main_sequence_intercept + pm_.main_sequence_slope * amplitude;
      const std::size_t land = std::min(n - 1, i + static_cast<std::size_t>(std::lround(duration / dt_)));
      const Vector3d aim = intended(g, land);
      const Vector2d along = TangentCoordinates(aim, current);
      const double norm = along.norm();
      landing = Vector2d(rng_.Normal(0, landing_sd), rng_.Normal(0, landing_sd)) * (small ? 0.7 : 1.0);
      if (!small && norm > 0) landing += pm_.undershoot * along;  // undershoot: stays on the start side
      sacc_from = current;
      sacc_to = Deflect(aim, landing.x(), landing.y());
      s0 = t;
      s1 = t + duration;
      in_saccade = true;
      drift_a.Reset(0);
      drift_b.Reset(0);
      correction_at = (!small && landing.norm() > 1.2 * kDeg) ? s1 + rng_.Uniform(0.10, 0.16) : kInf;
    };
    while (active + 1 < events_.size() && events_[active + 1].onset <= t) {
      ++active;
      start_saccade(events_[active].target, events_[active].refixation);
    }
    if (!in_saccade && t >= correction_at) {
      if (active + 1 >= events_.size() || events_[active + 1].onset > t + 0.1)
        start_saccade(events_[active].target, true);
      correction_at = kInf;
    }
    if (in_saccade && t < s1) {
      current = SlerpDirection(sacc_from, sacc_to, MinimumJerkProfile((t - s0) / (s1 - s0)));
    } else {
      in_saccade = false;
      const Vector3d aim = intended(events_[active].target, i);
      current = Deflect(aim, landing.x() + drift_a.Step(rng_), landing.y() + drift_b.Step(rng_));
    }
    while (blink < blinks.size() && blinks[blink].second < t) ++blink;
    const bool blinking = blink < blinks.size() && blinks[blink].first <= t;
    study::GazeSample& g = trial_.gaze[i];
    g.origin = eye[i];
    if (blinking || rng_.Bernoulli(0.003)) {
      g.direction = Vector3d::UnitY();
      g.valid = false;
    } else {
      g.direction = Deflect(current, offset.x() + rng_.Normal(0, noise), offset.y() + rng_.Normal(0, noise));
      g.valid = true;
    }
  }
}

}  // namespace intentscope::sim::detail
