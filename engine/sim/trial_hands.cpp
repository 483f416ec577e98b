// The simulated hands: when and where each hand reaches, carries, hands
// over and places (minimum-jerk moves through via points), and what the
// trackers record of them and of the held object (docs/SIMULATION.md,
// "Hands").

#include <algorithm>
#include <cmath>

#include "engine/sim/trial_builder.h"

namespace intentscope::sim::detail {

using study::Pose;

void HandTimeline::Add(std::vector<Vector3d> points, std::vector<double> times, const Quaterniond& q1,
                       double turn_end) {
  Move m;
  m.t0 = times.front();
  m.t1 = times.back();
  m.path = MinimumJerkPath(points, times);
  m.q0 = EndOrientation();
  m.q1 = q1;
  m.turn_end = turn_end;
  moves_.push_back(std::move(m));
}

Vector3d HandTimeline::Position(double t) const {
  for (auto it = moves_.rbegin(); it != moves_.rend(); ++it)
    if (t >= it->t0) return it->path.Position(t);
  return rest_;
}

Quaterniond HandTimeline::Orientation(double t) const {
  for (auto it = moves_.rbegin(); it != moves_.rend(); ++it)
    if (t >= it->t0) {
      const double u = (t - it->t0) / ((it->t1 - it->t0) * it->turn_end);
      return it->q0.slerp(MinimumJerkProfile(u), it->q1);
    }
  return rest_q_;
}

double TrialBuilder::Factor(Hand hand) const {
  return hand == Hand::kLeft ? std::sqrt(pm_.left_slowdown) : 1.0 / std::sqrt(pm_.left_slowdown);
}

Vector3d TrialBuilder::RestPosition(Hand hand) {
  rest_[Index(hand)] =
      pm_.hand_rest[Index(hand)] + Vector3d(rng_.Normal(0, 0.005), rng_.Normal(0, 0.005), rng_.Normal(0, 0.004));
  return rest_[Index(hand)];
}

Quaterniond TrialBuilder::RestOrientation(Hand hand) const {
  return FromApproach(Vector3d(-Side(hand) * 0.15, std::cos(35 * kDeg), -std::sin(35 * kDeg)));
}

double TrialBuilder::Wobble(Hand hand) { return rng_.Normal(0.0, pm_.path_wobble[Index(hand)]); }

Vector3d TrialBuilder::WobbleVector(Hand hand) { return Vector3d(Wobble(hand), Wobble(hand), 0.5 * Wobble(hand)); }

double TrialBuilder::MaxPickableTop() const {
  double top = layout_.table_top;
  for (const PickableInfo& p : layout_.pickables) top = std::max(top, p.Top());
  return top;
}

// Object-bottom height that clears every other pickable near the straight
// table-plane line from a to b (with a margin), or `base` if none is near.
double TrialBuilder::ClearanceBottom(const Vector3d& a, const Vector3d& b, double base) {
  double bottom = base;
  const Vector2d a2 = a.head<2>(), ab = b.head<2>() - a2;
  for (std::size_t k = 0; k < layout_.pickables.size(); ++k) {
    if (k == spec_.pick) continue;
    const PickableInfo& q = layout_.pickables[k];
    const double s =
        ab.squaredNorm() > 0 ? std::clamp((q.centre.head<2>() - a2).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    const double dist = (a2 + s * ab - q.centre.head<2>()).norm();
    if (dist < q.radius + target_.radius + 0.03) bottom = std::max(bottom, q.Top() + rng_.Uniform(0.03, 0.06));
  }
  return bottom;
}

// The reach of `hand` from rest, starting at t_on and arriving at
// t_arrive at the grasp pose. Returns the grasp position.
Vector3d TrialBuilder::PlanPickReach(Hand hand, double t_on, double t_arrive) {
  const double s = Side(hand);
  const PickableInfo& p = target_;
  Vector3d approach, grasp, pre;
  if (p.top_grasp) {
    approach = Vector3d(-s * 0.08, 0.12, -1.0);
    grasp = Vector3d(p.centre.x() + rng_.Normal(0, 0.004), p.centre.y() + rng_.Normal(0, 0.004),
                     p.Top() + 0.02 + rng_.Normal(0, 0.003));
    pre = grasp + Vector3d(0, -0.01, rng_.Uniform(0.09, 0.13));
  } else {
    const double alpha = rng_.Uniform(5.0, 25.0) * kDeg;
    const Vector3d horizontal(-s * std::sin(alpha), std::cos(alpha), 0.0);
    approach = horizontal + Vector3d(0, 0, -0.05);
    grasp = p.centre - 0.02 * horizontal +
            Vector3d(rng_.Normal(0, 0.004), rng_.Normal(0, 0.004), rng_.Normal(-0.015, 0.006));
    pre = grasp - rng_.Uniform(0.08, 0.12) * horizontal + Vector3d(0, 0, rng_.Uniform(0.0, 0.03));
  }
  // Until late the path heads for a generic point in front of the rows on
  // this hand's side (low for a side grasp, above the front row for a grasp
  // from above; out of the line of sight), so the trajectory is compatible
  // with several targets.
  double front = kInf;
  for (const PickableInfo& q : layout_.pickables) front = std::min(front, q.centre.y() - q.radius);
  const Vector3d rest = rest_[Index(hand)];
  const Vector3d generic(
      0.7 * rest.x() + 0.3 * p.centre.x(), front - 0.10,
      p.top_grasp ? MaxPickableTop() + rng_.Uniform(0.09, 0.12) : p.centre.z() + rng_.Uniform(0.06, 0.10));
  const double beta = rng_.Uniform(0.2, 0.45);
  Vector3d via = (1 - beta) * generic + beta * pre + WobbleVector(hand);
  if (p.top_grasp) via.z() = std::max(via.z(), MaxPickableTop() + 0.09);
  const double r = t_arrive - t_on;
  const double f1 = rng_.Uniform(0.35, 0.45), f2 = rng_.Uniform(0.70, 0.80);
  timelines_[Index(hand)].Add({rest, via, pre, grasp}, {t_on, t_on + f1 * r, t_on + f2 * r, t_arrive},
                              FromApproach(approach), f2);
  grasp_top_ = p.top_grasp;
  return grasp;
}

// Moves the object (centre path `object_points`) held by `hand` with the
// planned centre offset `offset` (object centre − hand position).
void TrialBuilder::PlanCarry(Hand hand, const std::vector<Vector3d>& object_points, const std::vector<double>& times,
                             const Vector3d& offset) {
  std::vector<Vector3d> hand_points;
  for (const Vector3d& o : object_points) hand_points.push_back(o - offset);
  HandTimeline& tl = timelines_[Index(hand)];
  tl.Add(hand_points, times, tl.EndOrientation());
}

void TrialBuilder::PlanRetract(Hand hand, double t0, double duration, bool to_rest) {
  HandTimeline& tl = timelines_[Index(hand)];
  const Vector3d e = tl.EndPosition();
  if (to_rest) {
    const Vector3d rest = rest_[Index(hand)];
    tl.Add({e, e + Vector3d(Side(hand) * 0.05, -0.05, 0.03), rest}, {t0, t0 + 0.45 * duration, t0 + duration},
           RestOrientation(hand));
  } else {
    tl.Add({e, e + Vector3d(0, -0.03, 0.07)}, {t0, t0 + duration}, tl.EndOrientation());
  }
}

// Object centre path to the coaster from `start` (object centre), beginning
// at t0 and touching down at t_contact.
void TrialBuilder::PlanPlace(Hand hand, const Vector3d& start, double t0, double t_contact, const Vector3d& offset,
                             bool lift_from_table) {
  const double half = 0.5 * target_.height;
  const Vector3d c = coaster_.centre;
  Vector3d above(c.x() + 0.15 * (start.x() - c.x()), c.y() + 0.15 * (start.y() - c.y()),
                 coaster_.top_z + half + rng_.Uniform(0.05, 0.08));
  above.head<2>() += Vector2d(Wobble(hand), Wobble(hand)) * 0.5;
  const Vector3d end(c.x() + rng_.Normal(0, 0.005), c.y() + rng_.Normal(0, 0.005), coaster_.top_z + half);
  const double move = t_contact - t0;
  std::vector<Vector3d> points{start};
  std::vector<double> times{t0};
  if (lift_from_table) {
    const double bottom = ClearanceBottom(start, c, layout_.table_top + rng_.Uniform(0.05, 0.09));
    Vector3d lift = start + 0.1 * Vector3d(c.x() - start.x(), c.y() - start.y(), 0);
    lift.z() = bottom + half;
    points.push_back(lift);
    times.push_back(t0 + rng_.Uniform(0.20, 0.28) * move);
    if (bottom > layout_.table_top + 0.1) {  // crossing other cylinders: stay high
      Vector3d mid = 0.5 * (lift + above);
      mid.z() = lift.z();
      points.push_back(mid + WobbleVector(hand));
      times.push_back(t0 + rng_.Uniform(0.45, 0.52) * move);
    }
  } else {
    points.push_back(0.5 * (start + above) + Vector3d(0, 0, 0.02) + WobbleVector(hand));
    times.push_back(t0 + rng_.Uniform(0.38, 0.45) * move);
  }
  points.push_back(above);
  times.push_back(t0 + rng_.Uniform(0.70, 0.78) * move);
  points.push_back(end);
  times.push_back(t_contact);
  PlanCarry(hand, points, times, offset);
}

double TrialBuilder::PlaceDuration(Hand hand, const Vector3d& from, double reference) {
  const double d = (from.head<2>() - coaster_.centre.head<2>()).norm();
  return pm_.place_median * Factor(hand) * std::pow(d / reference, 0.3) * rng_.LogNormal(1.0, 0.07);
}

void TrialBuilder::PlanHands() {
  const Hand picker = picker_;
  // Pick: the trigger press ends it.
  const double d_pick = (rest_[Index(picker)].head<2>() - target_.centre.head<2>()).norm();
  press_[Index(picker)] = pm_.pick_median * Factor(picker) * std::pow(d_pick / ctx_.pick_reference, 0.35) *
                          (target_.top_grasp ? 1.04 : 0.96) * rng_.LogNormal(1.0, 0.09);
  const double close_delay = rng_.Uniform(0.04, 0.10);
  double t_on = rng_.ClampedNormal(pm_.onset_mean, 0.05, 0.15, 0.7);
  constexpr double kMinReach = 0.55;
  if (press_[Index(picker)] - close_delay - t_on < kMinReach)
    t_on = std::max(0.12, press_[Index(picker)] - close_delay - kMinReach);
  press_[Index(picker)] = std::max(press_[Index(picker)], t_on + kMinReach + close_delay);
  const double t_press = press_[Index(picker)];
  const Vector3d grasp = PlanPickReach(picker, t_on, t_press - close_delay);
  const Vector3d offset = target_.centre - grasp;

  if (picker_ == placer_) {
    const double place = PlaceDuration(placer_, target_.centre, ctx_.place_reference);
    const double hold = rng_.Uniform(0.08, 0.16), release_delay = rng_.Uniform(0.02, 0.06);
    const double t_contact = t_press + std::max(place - hold - release_delay, 0.9) + hold;
    PlanPlace(placer_, target_.centre, t_press + hold, t_contact, offset, true);
    release_[Index(placer_)] = t_contact + release_delay;
    contact_ = t_contact;
    PlanRetract(placer_, release_[Index(placer_)] + rng_.Uniform(0.03, 0.08), rng_.Uniform(0.3, 0.45), false);
    end_time_ = release_[Index(placer_)] + rng_.Uniform(0.3, 0.5);
    return;
  }

  // Hand-over: the giver carries the object to a meeting point near the
  // midline, the receiver grasps it there, the giver lets go.
  const Hand giver = picker_, receiver = placer_;
  const double half = 0.5 * target_.height;
  const Vector3d meet(rng_.Normal(0.0, 0.02), rng_.Uniform(kMeetY - 0.04, kMeetY + 0.04), rng_.Uniform(0.26, 0.32));
  const double t_carry = t_press + rng_.Uniform(0.08, 0.16);
  const double carry = rng_.Uniform(0.75, 1.0) * Factor(giver) * rng_.LogNormal(1.0, 0.06);
  const double bottom = ClearanceBottom(target_.centre, meet, layout_.table_top + rng_.Uniform(0.05, 0.09));
  Vector3d lift = target_.centre + 0.15 * (meet - target_.centre);
  lift.z() = std::max(bottom + half, lift.z());
  const double t_meet_giver = t_carry + carry;
  PlanCarry(giver, {target_.centre, lift + WobbleVector(giver), meet},
            {t_carry, t_carry + rng_.Uniform(0.3, 0.4) * carry, t_meet_giver}, offset);

  const double sr = Side(receiver);
  const Vector3d receive = meet + Vector3d(sr * 0.025, 0.0, grasp_top_ ? -0.04 : 0.06);
  const Vector3d receive_pre = receive + Vector3d(sr * rng_.Uniform(0.08, 0.12), -0.03, 0.02);
  const double t_r_on = t_press + rng_.Uniform(0.10, 0.35);
  const double t_meet_r = std::max(t_meet_giver + rng_.Uniform(0.03, 0.2), t_r_on + 0.6 * Factor(receiver));
  const Vector3d rest_r = rest_[Index(receiver)];
  const Vector3d via_r = 0.5 * (rest_r + receive_pre) + Vector3d(0, 0, 0.03) + WobbleVector(receiver);
  const double rr = t_meet_r - t_r_on;
  timelines_[Index(receiver)].Add({rest_r, via_r, receive_pre, receive},
                                  {t_r_on, t_r_on + 0.4 * rr, t_r_on + 0.75 * rr, t_meet_r},
                                  FromApproach(Vector3d(-sr, 0.2, -0.1)), 0.75);
  const double t_press_r = t_meet_r + rng_.Uniform(0.04, 0.10);
  press_[Index(receiver)] = t_press_r;
  release_[Index(giver)] = t_press_r + rng_.Uniform(0.12, 0.3);
  handover_ = t_press_r;
  PlanRetract(giver, release_[Index(giver)] + rng_.Uniform(0.04, 0.1), rng_.Uniform(0.6, 0.8) * Factor(giver), true);

  const double place = PlaceDuration(receiver, meet, ctx_.handover_reference);
  const double hold = release_[Index(giver)] - t_press_r + rng_.Uniform(0.04, 0.1);
  const double release_delay = rng_.Uniform(0.02, 0.06);
  const double t_contact = t_press_r + hold + std::max(place - hold - release_delay, 0.9);
  PlanPlace(receiver, meet, t_press_r + hold, t_contact, meet - receive, false);
  release_[Index(receiver)] = t_contact + release_delay;
  contact_ = t_contact;
  PlanRetract(receiver, release_[Index(receiver)] + rng_.Uniform(0.03, 0.08), rng_.Uniform(0.3, 0.45), false);
  end_time_ = release_[Index(receiver)] + rng_.Uniform(0.3, 0.5);
}

// Tracked hand poses: the planned motion plus physiological sway and
// tracker jitter; the non-acting hand rests with a slower, larger drift.
void TrialBuilder::RecordHands() {
  const std::size_t n = trial_.time.size();
  const bool one_handed = picker_ == placer_;
  for (Hand hand : kBothHands) {
    const bool idle = one_handed && hand != picker_;
    auto& samples = trial_.hands[Index(hand)];
    samples.resize(n);
    std::array<OrnsteinUhlenbeck, 3> sway{OrnsteinUhlenbeck(idle ? 0.003 : 0.0015, idle ? 1.5 : 0.4, dt_, rng_),
                                          OrnsteinUhlenbeck(idle ? 0.003 : 0.0015, idle ? 1.5 : 0.4, dt_, rng_),
                                          OrnsteinUhlenbeck(idle ? 0.002 : 0.0015, idle ? 1.5 : 0.4, dt_, rng_)};
    std::array<OrnsteinUhlenbeck, 3> wobble{OrnsteinUhlenbeck(0.6 * kDeg, 0.5, dt_, rng_),
                                            OrnsteinUhlenbeck(0.6 * kDeg, 0.5, dt_, rng_),
                                            OrnsteinUhlenbeck(0.6 * kDeg, 0.5, dt_, rng_)};
    const HandTimeline& tl = timelines_[Index(hand)];
    for (std::size_t i = 0; i < n; ++i) {
      const double t = trial_.time[i];
      Vector3d p = tl.Position(t);
      for (int k = 0; k < 3; ++k) p[k] += sway[k].Step(rng_) + rng_.Normal(0, 0.0003);
      Vector3d w;
      for (int k = 0; k < 3; ++k) w[k] = wobble[k].Step(rng_) + rng_.Normal(0, 0.1 * kDeg);
      const Quaterniond q = (tl.Orientation(t) * Quaterniond(Eigen::AngleAxisd(w.norm(), w.normalized()))).normalized();
      HandSampleAt(hand, i) = {Pose{p, w.norm() > 0 ? q : tl.Orientation(t)},
                               t >= press_[Index(hand)] && t < release_[Index(hand)], true};
    }
  }
}

study::HandSample& TrialBuilder::HandSampleAt(Hand hand, std::size_t i) { return trial_.hands[Index(hand)][i]; }

// Object poses: every pickable stands still except the target, which
// follows the hand holding it with the offset it had at the press (the
// VR physics attaches it to the gripper), is never pushed into the table
// (the hand is lifted instead, keeping the offset), and settles upright on
// its support at the release.
void TrialBuilder::RecordObjects() {
  const std::size_t n = trial_.time.size();
  const std::size_t m = layout_.pickables.size();
  for (const PickableInfo& p : layout_.pickables) trial_.object_ids.push_back(p.id);
  trial_.object_poses.resize(n * m);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < m; ++k)
      trial_.object_poses[i * m + k] = Pose{layout_.pickables[k].centre, Quaterniond::Identity()};

  auto first_frame = [&](double t) {
    return static_cast<std::size_t>(std::lower_bound(trial_.time.begin(), trial_.time.end(), t) - trial_.time.begin());
  };
  struct Hold {
    Hand hand;
    std::size_t from, to;
  };
  std::vector<Hold> holds;
  if (picker_ == placer_) {
    holds.push_back({picker_, first_frame(press_[Index(picker_)]), first_frame(release_[Index(picker_)])});
  } else {
    holds.push_back({picker_, first_frame(press_[Index(picker_)]), first_frame(press_[Index(placer_)])});
    holds.push_back({placer_, first_frame(press_[Index(placer_)]), first_frame(release_[Index(placer_)])});
  }
  const std::size_t k = spec_.pick;
  const double half = 0.5 * target_.height, r = target_.radius;
  Pose pose{target_.centre, Quaterniond::Identity()};
  for (const Hold& h : holds) {
    if (h.from >= n) break;
    const Eigen::Isometry3d hand0 = trial_.hands[Index(h.hand)][h.from].pose.ToIsometry();
    const Eigen::Isometry3d hand_from_object = hand0.inverse() * pose.ToIsometry();
    for (std::size_t i = h.from; i < std::min(h.to, n); ++i) {
      study::HandSample& hs = trial_.hands[Index(h.hand)][i];
      Eigen::Isometry3d object = hs.pose.ToIsometry() * hand_from_object;
      const double cz = std::clamp(object.linear()(2, 2), -1.0, 1.0);
      const double lowest = object.translation().z() - half * std::abs(cz) - r * std::sqrt(1 - cz * cz);
      if (lowest < layout_.table_top) {
        hs.pose.position.z() += layout_.table_top - lowest;
        object = hs.pose.ToIsometry() * hand_from_object;
      }
      pose = Pose{object.translation(), Quaterniond(object.linear()).normalized()};
      trial_.object_poses[i * m + k] = pose;
    }
  }
  // Settled after the release: upright, resting on the coaster (or table).
  const std::size_t settle = holds.back().to;
  const Vector3d x_axis = pose.orientation * Vector3d::UnitX();
  const double yaw = std::atan2(x_axis.y(), x_axis.x());
  const bool on_coaster = (pose.position.head<2>() - coaster_.centre.head<2>()).norm() < target_.radius + 0.05;
  const Pose rest{
      Vector3d(pose.position.x(), pose.position.y(), (on_coaster ? coaster_.top_z : layout_.table_top) + half),
      Quaterniond(Eigen::AngleAxisd(yaw, Vector3d::UnitZ()))};
  for (std::size_t i = settle; i < n; ++i) trial_.object_poses[i * m + k] = rest;
}

}  // namespace intentscope::sim::detail
