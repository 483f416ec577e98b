#include "engine/sim/trial_simulator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "engine/sim/minimum_jerk.h"
#include "engine/sim/random.h"

namespace intentscope::sim {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector2d;
using Eigen::Vector3d;
using study::BlockType;
using study::Pose;

constexpr double kDeg = M_PI / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMeetY = 0.18;  // m, mean depth of the hand-over meeting point

double Side(Hand hand) { return hand == Hand::kRight ? 1.0 : -1.0; }

// Gripper orientation whose local z (the fingers) points along `approach`.
Quaterniond FromApproach(const Vector3d& approach) {
  const Vector3d a = approach.normalized();
  const Vector3d up = std::abs(a.z()) > 0.95 ? Vector3d::UnitY() : Vector3d::UnitZ();
  const Vector3d y = (up - up.dot(a) * a).normalized();
  Eigen::Matrix3d r;
  r.col(0) = y.cross(a);
  r.col(1) = y;
  r.col(2) = a;
  return Quaterniond(r).normalized();
}

// Small rotation of a unit direction by angles (a, b) (rad) about the
// tangent axes u = d × z (rightwards) and v = u × d (upwards).
Vector3d Deflect(const Vector3d& d, double a, double b) {
  Vector3d u = d.cross(Vector3d::UnitZ());
  if (u.squaredNorm() < 1e-12) u = Vector3d::UnitX();
  u.normalize();
  const Vector3d v = u.cross(d);
  return (d + std::tan(a) * u + std::tan(b) * v).normalized();
}

// Tangent-plane coordinates (rad) of direction `x` relative to `d`.
Vector2d TangentCoordinates(const Vector3d& d, const Vector3d& x) {
  Vector3d u = d.cross(Vector3d::UnitZ());
  if (u.squaredNorm() < 1e-12) u = Vector3d::UnitX();
  u.normalize();
  const Vector3d v = u.cross(d);
  const double c = std::max(x.dot(d), 1e-6);
  return Vector2d(std::atan2(x.dot(u), c), std::atan2(x.dot(v), c));
}

double AngleBetween(const Vector3d& a, const Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

Vector3d SlerpDirection(const Vector3d& a, const Vector3d& b, double s) {
  const double angle = AngleBetween(a, b);
  if (angle < 1e-9) return b;
  const double sa = std::sin(angle);
  return (std::sin((1 - s) * angle) / sa * a + std::sin(s * angle) / sa * b).normalized();
}

// A scalar Ornstein–Uhlenbeck process sampled at fixed steps: stationary SD
// `sd`, correlation time `tau`.
class OrnsteinUhlenbeck {
 public:
  OrnsteinUhlenbeck(double sd, double tau, double dt, Rng& rng)
      : decay_(std::exp(-dt / tau)), kick_(sd * std::sqrt(1 - decay_ * decay_)), sd_(sd) {
    x_ = sd * rng.Normal();
  }
  double Step(Rng& rng) {
    x_ = decay_ * x_ + kick_ * rng.Normal();
    return x_;
  }
  void Reset(double x) { x_ = x; }
  double sd() const { return sd_; }

 private:
  double decay_, kick_, sd_, x_ = 0;
};

// ---------------------------------------------------------------- hands ---

struct Move {
  double t0 = 0, t1 = 0;
  MinimumJerkPath path;
  Quaterniond q0 = Quaterniond::Identity(), q1 = Quaterniond::Identity();
  double turn_end = 1.0;  // fraction of [t0, t1] by which the orientation is q1
};

class HandTimeline {
 public:
  HandTimeline(const Vector3d& rest, const Quaterniond& rest_q) : rest_(rest), rest_q_(rest_q) {}

  // Adds a move through `points` at `times`, turning from the current end
  // orientation to `q1` by `turn_end` of the move.
  void Add(std::vector<Vector3d> points, std::vector<double> times, const Quaterniond& q1,
           double turn_end = 1.0) {
    Move m;
    m.t0 = times.front();
    m.t1 = times.back();
    m.path = MinimumJerkPath(points, times);
    m.q0 = EndOrientation();
    m.q1 = q1;
    m.turn_end = turn_end;
    moves_.push_back(std::move(m));
  }
  Vector3d EndPosition() const { return moves_.empty() ? rest_ : moves_.back().path.Position(kInf); }
  Quaterniond EndOrientation() const { return moves_.empty() ? rest_q_ : moves_.back().q1; }

  Vector3d Position(double t) const {
    for (auto it = moves_.rbegin(); it != moves_.rend(); ++it)
      if (t >= it->t0) return it->path.Position(t);
    return rest_;
  }
  Quaterniond Orientation(double t) const {
    for (auto it = moves_.rbegin(); it != moves_.rend(); ++it)
      if (t >= it->t0) {
        const double u = (t - it->t0) / ((it->t1 - it->t0) * it->turn_end);
        return it->q0.slerp(MinimumJerkProfile(u), it->q1);
      }
    return rest_q_;
  }

 private:
  Vector3d rest_;
  Quaterniond rest_q_;
  std::vector<Move> moves_;
};

// ---------------------------------------------------------------- gaze ----

struct GazeTarget {
  enum class Kind { kPoint, kPickable, kHand };
  Kind kind = Kind::kPoint;
  Vector3d point = Vector3d::Zero();  // world point, or offset in the object's/hand's frame
  std::size_t index = 0;              // pickable (layout order) or Index(Hand)
};

struct GazeEvent {
  double onset = 0;   // saccade onset, s
  GazeTarget target;
  bool refixation = false;  // a small saccade within the same object (no undershoot)
};

class TrialBuilder {
 public:
  TrialBuilder(const StudyContext& context, const ParticipantModel& participant,
               const TrialSpec& spec)
      : ctx_(context),
        layout_(*context.layout),
        pm_(participant),
        spec_(spec),
        rng_(spec.seed),
        dt_(1.0 / context.frame_rate),
        target_(layout_.pickables[spec.pick]),
        coaster_(layout_.placeables[spec.place]),
        picker_(study::PickingHand(spec.block)),
        placer_(study::PlacingHand(spec.block)),
        timelines_{HandTimeline(RestPosition(Hand::kLeft), RestOrientation(Hand::kLeft)),
                   HandTimeline(RestPosition(Hand::kRight), RestOrientation(Hand::kRight))} {}

  study::Trial Build() {
    PlanHands();
    const std::size_t frames = static_cast<std::size_t>(std::floor(end_time_ / dt_)) + 1;
    trial_.info.id = fmt::format("{}-{}-{:02d}", pm_.id, study::ToString(spec_.block), spec_.index);
    trial_.info.participant = pm_.id;
    trial_.info.block = spec_.block;
    trial_.info.index = spec_.index;
    trial_.info.pick_target = target_.id;
    trial_.info.place_target = coaster_.id;
    trial_.info.cue_color = spec_.cue_color;
    trial_.time.resize(frames);
    for (std::size_t i = 0; i < frames; ++i) trial_.time[i] = static_cast<double>(i) * dt_;
    RecordHands();
    RecordObjects();
    PlanGaze();
    RecordHeadAndGaze();
    return std::move(trial_);
  }

 private:
  double Factor(Hand hand) const {
    return hand == Hand::kLeft ? std::sqrt(pm_.left_slowdown) : 1.0 / std::sqrt(pm_.left_slowdown);
  }
  Vector3d RestPosition(Hand hand) {
    rest_[Index(hand)] = pm_.hand_rest[Index(hand)] +
                         Vector3d(rng_.Normal(0, 0.005), rng_.Normal(0, 0.005), rng_.Normal(0, 0.004));
    return rest_[Index(hand)];
  }
  Quaterniond RestOrientation(Hand hand) const {
    return FromApproach(Vector3d(-Side(hand) * 0.15, std::cos(35 * kDeg), -std::sin(35 * kDeg)));
  }
  double Wobble(Hand hand) { return rng_.Normal(0.0, pm_.path_wobble[Index(hand)]); }
  Vector3d WobbleVector(Hand hand) {
    return Vector3d(Wobble(hand), Wobble(hand), 0.5 * Wobble(hand));
  }
  double MaxPickableTop() const {
    double top = layout_.table_top;
    for (const PickableInfo& p : layout_.pickables) top = std::max(top, p.Top());
    return top;
  }
  // Object-bottom height that clears every other pickable near the straight
  // table-plane line from a to b (with a margin), or `base` if none is near.
  double ClearanceBottom(const Vector3d& a, const Vector3d& b, double base) {
    double bottom = base;
    const Vector2d a2 = a.head<2>(), ab = b.head<2>() - a2;
    for (std::size_t k = 0; k < layout_.pickables.size(); ++k) {
      if (k == spec_.pick) continue;
      const PickableInfo& q = layout_.pickables[k];
      const double s = ab.squaredNorm() > 0
                           ? std::clamp((q.centre.head<2>() - a2).dot(ab) / ab.squaredNorm(), 0.0, 1.0)
                           : 0.0;
      const double dist = (a2 + s * ab - q.centre.head<2>()).norm();
      if (dist < q.radius + target_.radius + 0.03)
        bottom = std::max(bottom, q.Top() + rng_.Uniform(0.03, 0.06));
    }
    return bottom;
  }

  // The reach of `hand` from rest, starting at t_on and arriving at
  // t_arrive at the grasp pose. Returns the grasp position.
  Vector3d PlanPickReach(Hand hand, double t_on, double t_arrive) {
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
    const Vector3d generic(0.7 * rest.x() + 0.3 * p.centre.x(), front - 0.10,
                           p.top_grasp ? MaxPickableTop() + rng_.Uniform(0.09, 0.12)
                                       : p.centre.z() + rng_.Uniform(0.06, 0.10));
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
  void PlanCarry(Hand hand, const std::vector<Vector3d>& object_points,
                 const std::vector<double>& times, const Vector3d& offset) {
    std::vector<Vector3d> hand_points;
    for (const Vector3d& o : object_points) hand_points.push_back(o - offset);
    HandTimeline& tl = timelines_[Index(hand)];
    tl.Add(hand_points, times, tl.EndOrientation());
  }

  void PlanRetract(Hand hand, double t0, double duration, bool to_rest) {
    HandTimeline& tl = timelines_[Index(hand)];
    const Vector3d e = tl.EndPosition();
    if (to_rest) {
      const Vector3d rest = rest_[Index(hand)];
      tl.Add({e, e + Vector3d(Side(hand) * 0.05, -0.05, 0.03), rest},
             {t0, t0 + 0.45 * duration, t0 + duration}, RestOrientation(hand));
    } else {
      tl.Add({e, e + Vector3d(0, -0.03, 0.07)}, {t0, t0 + duration}, tl.EndOrientation());
    }
  }

  // Object centre path to the coaster from `start` (object centre), beginning
  // at t0 and touching down at t_contact.
  void PlanPlace(Hand hand, const Vector3d& start, double t0, double t_contact,
                 const Vector3d& offset, bool lift_from_table) {
    const double half = 0.5 * target_.height;
    const Vector3d c = coaster_.centre;
    Vector3d above(c.x() + 0.15 * (start.x() - c.x()), c.y() + 0.15 * (start.y() - c.y()),
                   coaster_.top_z + half + rng_.Uniform(0.05, 0.08));
    above.head<2>() += Vector2d(Wobble(hand), Wobble(hand)) * 0.5;
    const Vector3d end(c.x() + rng_.Normal(0, 0.005), c.y() + rng_.Normal(0, 0.005),
                       coaster_.top_z + half);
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

  double PlaceDuration(Hand hand, const Vector3d& from, double reference) {
    const double d = (from.head<2>() - coaster_.centre.head<2>()).norm();
    return pm_.place_median * Factor(hand) * std::pow(d / reference, 0.3) *
           rng_.LogNormal(1.0, 0.07);
  }

  void PlanHands() {
    const Hand picker = picker_;
    // Pick: the trigger press ends it.
    const double d_pick = (rest_[Index(picker)].head<2>() - target_.centre.head<2>()).norm();
    press_[Index(picker)] = pm_.pick_median * Factor(picker) *
                            std::pow(d_pick / ctx_.pick_reference, 0.35) *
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
      PlanRetract(placer_, release_[Index(placer_)] + rng_.Uniform(0.03, 0.08),
                  rng_.Uniform(0.3, 0.45), false);
      end_time_ = release_[Index(placer_)] + rng_.Uniform(0.3, 0.5);
      return;
    }

    // Hand-over: the giver carries the object to a meeting point near the
    // midline, the receiver grasps it there, the giver lets go.
    const Hand giver = picker_, receiver = placer_;
    const double half = 0.5 * target_.height;
    const Vector3d meet(rng_.Normal(0.0, 0.02), rng_.Uniform(kMeetY - 0.04, kMeetY + 0.04),
                        rng_.Uniform(0.26, 0.32));
    const double t_carry = t_press + rng_.Uniform(0.08, 0.16);
    const double carry = rng_.Uniform(0.75, 1.0) * Factor(giver) * rng_.LogNormal(1.0, 0.06);
    const double bottom =
        ClearanceBottom(target_.centre, meet, layout_.table_top + rng_.Uniform(0.05, 0.09));
    Vector3d lift = target_.centre + 0.15 * (meet - target_.centre);
    lift.z() = std::max(bottom + half, lift.z());
    const double t_meet_giver = t_carry + carry;
    PlanCarry(giver, {target_.centre, lift + WobbleVector(giver), meet},
              {t_carry, t_carry + rng_.Uniform(0.3, 0.4) * carry, t_meet_giver}, offset);

    const double sr = Side(receiver);
    const Vector3d receive = meet + Vector3d(sr * 0.025, 0.0, grasp_top_ ? -0.04 : 0.06);
    const Vector3d receive_pre = receive + Vector3d(sr * rng_.Uniform(0.08, 0.12), -0.03, 0.02);
    const double t_r_on = t_press + rng_.Uniform(0.10, 0.35);
    const double t_meet_r =
        std::max(t_meet_giver + rng_.Uniform(0.03, 0.2), t_r_on + 0.6 * Factor(receiver));
    const Vector3d rest_r = rest_[Index(receiver)];
    const Vector3d via_r = 0.5 * (rest_r + receive_pre) + Vector3d(0, 0, 0.03) + WobbleVector(receiver);
    const double rr = t_meet_r - t_r_on;
    timelines_[Index(receiver)].Add(
        {rest_r, via_r, receive_pre, receive},
        {t_r_on, t_r_on + 0.4 * rr, t_r_on + 0.75 * rr, t_meet_r},
        FromApproach(Vector3d(-sr, 0.2, -0.1)), 0.75);
    const double t_press_r = t_meet_r + rng_.Uniform(0.04, 0.10);
    press_[Index(receiver)] = t_press_r;
    release_[Index(giver)] = t_press_r + rng_.Uniform(0.12, 0.3);
    handover_ = t_press_r;
    PlanRetract(giver, release_[Index(giver)] + rng_.Uniform(0.04, 0.1),
                rng_.Uniform(0.6, 0.8) * Factor(giver), true);

    const double place = PlaceDuration(receiver, meet, ctx_.handover_reference);
    const double hold = release_[Index(giver)] - t_press_r + rng_.Uniform(0.04, 0.1);
    const double release_delay = rng_.Uniform(0.02, 0.06);
    const double t_contact = t_press_r + hold + std::max(place - hold - release_delay, 0.9);
    PlanPlace(receiver, meet, t_press_r + hold, t_contact, meet - receive, false);
    release_[Index(receiver)] = t_contact + release_delay;
    contact_ = t_contact;
    PlanRetract(receiver, release_[Index(receiver)] + rng_.Uniform(0.03, 0.08),
                rng_.Uniform(0.3, 0.45), false);
    end_time_ = release_[Index(receiver)] + rng_.Uniform(0.3, 0.5);
  }

  // Tracked hand poses: the planned motion plus physiological sway and
  // tracker jitter; the non-acting hand rests with a slower, larger drift.
  void RecordHands() {
    const std::size_t n = trial_.time.size();
    const bool one_handed = picker_ == placer_;
    for (Hand hand : kBothHands) {
      const bool idle = one_handed && hand != picker_;
      auto& samples = trial_.hands[Index(hand)];
      samples.resize(n);
      std::array<OrnsteinUhlenbeck, 3> sway{
          OrnsteinUhlenbeck(idle ? 0.003 : 0.0015, idle ? 1.5 : 0.4, dt_, rng_),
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
        const Quaterniond q =
            (tl.Orientation(t) * Quaterniond(Eigen::AngleAxisd(w.norm(), w.normalized()))).normalized();
        HandSampleAt(hand, i) = {Pose{p, w.norm() > 0 ? q : tl.Orientation(t)},
                                 t >= press_[Index(hand)] && t < release_[Index(hand)], true};
      }
    }
  }
  study::HandSample& HandSampleAt(Hand hand, std::size_t i) { return trial_.hands[Index(hand)][i]; }

  // Object poses: every pickable stands still except the target, which
  // follows the hand holding it with the offset it had at the press (the
  // VR physics attaches it to the gripper), is never pushed into the table
  // (the hand is lifted instead, keeping the offset), and settles upright on
  // its support at the release.
  void RecordObjects() {
    const std::size_t n = trial_.time.size();
    const std::size_t m = layout_.pickables.size();
    for (const PickableInfo& p : layout_.pickables) trial_.object_ids.push_back(p.id);
    trial_.object_poses.resize(n * m);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < m; ++k) trial_.object_poses[i * m + k] = Pose{layout_.pickables[k].centre, Quaterniond::Identity()};

    auto first_frame = [&](double t) {
      return static_cast<std::size_t>(
          std::lower_bound(trial_.time.begin(), trial_.time.end(), t) - trial_.time.begin());
    };
    struct Hold { Hand hand; std::size_t from, to; };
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
    const bool on_coaster =
        (pose.position.head<2>() - coaster_.centre.head<2>()).norm() < target_.radius + 0.05;
    const Pose rest{Vector3d(pose.position.x(), pose.position.y(),
                             (on_coaster ? coaster_.top_z : layout_.table_top) + half),
                    Quaterniond(Eigen::AngleAxisd(yaw, Vector3d::UnitZ()))};
    for (std::size_t i = settle; i < n; ++i) trial_.object_poses[i * m + k] = rest;
  }

  // ------------------------------------------------------------- gaze ----

  GazeTarget PickableTarget(std::size_t index) const {
    return {GazeTarget::Kind::kPickable, pm_.pickable_aim_offset[index], index};
  }
  GazeTarget HeldObjectTarget(double dz) const {
    return {GazeTarget::Kind::kPickable, Vector3d(0, 0, dz), spec_.pick};
  }
  GazeTarget CoasterTarget() const {
    return {GazeTarget::Kind::kPoint, coaster_.centre + Vector3d(0, 0, 0.002), 0};
  }
  double FixationDuration() {
    return std::clamp(rng_.GammaInt(4, pm_.fixation_mean / 4.0), 0.15, 0.40);
  }
  // Fixations on one target from `from` until `to`, refixating within it
  // every 150–400 ms (the first event is the primary saccade).
  void Dwell(const GazeTarget& target, double from, double to, bool primary = true) {
    events_.push_back({from, target, !primary});
    for (double t = from + FixationDuration(); t < to - 0.12; t += FixationDuration())
      events_.push_back({t, target, true});
  }
  std::size_t RandomOther(std::size_t avoid1, std::size_t avoid2) {
    const std::size_t m = layout_.pickables.size();
    if (m <= 2) return avoid1 == spec_.pick ? (m > 1 ? 1 - spec_.pick : spec_.pick) : avoid1;
    for (;;) {
      const std::size_t k = static_cast<std::size_t>(rng_.Index(m));
      if (k != spec_.pick && k != avoid1 && k != avoid2) return k;
    }
  }
  // Obstacle-check candidate: a neighbour of the target, preferring those
  // between the target and the hand (in front of it, on the hand's side).
  std::optional<std::size_t> ObstacleNeighbour(std::size_t avoid) {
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

  void PlanGaze() {
    const Vector3d start_point = layout_.pickable_centroid + Vector3d(0, 0.15, 0.28) +
                                 Vector3d(rng_.Normal(0, 0.01), rng_.Normal(0, 0.01), rng_.Normal(0, 0.01));
    events_.push_back({-1.0, {GazeTarget::Kind::kPoint, start_point, 0}, false});
    const double t_press = press_[Index(picker_)];
    const double latency = rng_.ClampedNormal(pm_.latency_mean, 0.035, 0.12, 0.35);
    const double lead = rng_.ClampedNormal(pm_.lead_mean, 0.09, 0.22, 0.85);
    const double t_target = std::max(latency, t_press - lead - 0.045);
    // Search: fill [latency, t_target) with fixations elsewhere.
    const double gap = t_target - latency;
    if (gap >= 0.15) {
      const int lo = std::max(1, static_cast<int>(std::ceil(gap / 0.40)));
      const int hi = std::max(lo, static_cast<int>(std::floor(gap / 0.15)));
      const int count = std::clamp(static_cast<int>(std::lround(gap / pm_.fixation_mean)), lo, hi);
      std::vector<double> w(static_cast<std::size_t>(count));
      double sum = 0;
      for (double& x : w) sum += (x = rng_.Uniform(0.75, 1.25));
      double t = latency;
      std::size_t last = spec_.pick, before_last = spec_.pick;
      for (int i = 0; i < count; ++i) {
        GazeTarget g;
        if (i == 0 && rng_.Bernoulli(pm_.p_global_first)) {
          g = {GazeTarget::Kind::kPoint,
               0.5 * (target_.centre + layout_.pickable_centroid) + Vector3d(0, 0, 0.02), 0};
        } else if (i == 0 && rng_.Bernoulli(pm_.p_wrong_first)) {
          last = RandomOther(last, before_last);
          g = PickableTarget(last);
        } else if (auto nb = ObstacleNeighbour(last); nb && !rng_.Bernoulli(0.2)) {
          before_last = last;
          last = *nb;
          g = PickableTarget(last);
        } else {
          before_last = last;
          last = RandomOther(last, before_last);
          g = PickableTarget(last);
        }
        events_.push_back({t, g, false});
        t += gap * w[static_cast<std::size_t>(i)] / sum;
      }
    }
    // On the target until the press, with an optional obstacle glance.
    double t_glance = kInf, glance = 0;
    if (t_press - t_target > 0.55 && rng_.Bernoulli(pm_.p_obstacle_glance)) {
      t_glance = t_target + rng_.Uniform(0.17, 0.25);
      glance = rng_.Uniform(0.12, 0.2);
      if (t_glance + glance > t_press - 0.18) t_glance = kInf;
    }
    const double t_monitor = t_press + rng_.ClampedNormal(pm_.monitor_mean, 0.08, 0.15, 0.8);
    if (std::isfinite(t_glance)) {
      Dwell(PickableTarget(spec_.pick), t_target, t_glance);
      if (auto nb = ObstacleNeighbour(spec_.pick)) events_.push_back({t_glance, PickableTarget(*nb), false});
      Dwell(PickableTarget(spec_.pick), t_glance + glance, t_press);
    } else {
      Dwell(PickableTarget(spec_.pick), t_target, t_press);
    }
    // Place: monitor the held object, then the destination well before the
    // hand, back to the object when it covers the coaster.
    const double t_return =
        contact_ - rng_.ClampedNormal(pm_.return_mean, 0.07, 0.2, 0.7);
    double t_coaster = t_monitor;
    if (picker_ == placer_) {
      Dwell(HeldObjectTarget(rng_.Uniform(-0.03, 0.03)), t_press + rng_.Uniform(0.03, 0.1), t_monitor,
            false);
    } else {
      // Hand-over: the eyes go to the receiving hand, and on to the
      // destination once it has the object.
      const double t_hand = std::max(t_press + 0.15, std::min(t_monitor, handover_ - 0.3));
      Dwell(HeldObjectTarget(rng_.Uniform(-0.03, 0.03)), t_press + rng_.Uniform(0.03, 0.1), t_hand,
            false);
      t_coaster = handover_ + rng_.Uniform(0.05, 0.2);
      Dwell({GazeTarget::Kind::kHand, Vector3d::Zero(), static_cast<std::size_t>(Index(placer_))},
            t_hand, t_coaster);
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

  Vector3d TargetPoint(const GazeTarget& g, std::size_t frame) const {
    switch (g.kind) {
      case GazeTarget::Kind::kPoint: return g.point;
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
  void RecordHeadAndGaze() {
    const std::size_t n = trial_.time.size();
    trial_.head.resize(n);
    trial_.gaze.resize(n);
    std::vector<Vector3d> eye(n);
    const Vector3d pivot_to_eye(0, 0.09, 0.11), eye_to_headset(0, 0.06, 0.02);
    auto head_rotation = [](double yaw, double pitch, double roll) {
      return Quaterniond(Eigen::AngleAxisd(-yaw, Vector3d::UnitZ()) *
                         Eigen::AngleAxisd(pitch, Vector3d::UnitX()) *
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

  const StudyContext& ctx_;
  const SceneLayout& layout_;
  const ParticipantModel& pm_;
  const TrialSpec& spec_;
  Rng rng_;
  double dt_;
  const PickableInfo& target_;
  const PlaceableInfo& coaster_;
  Hand picker_, placer_;
  std::array<Vector3d, 2> rest_;
  std::array<HandTimeline, 2> timelines_;
  std::array<double, 2> press_{kInf, kInf};
  std::array<double, 2> release_{kInf, kInf};
  double contact_ = 0, handover_ = 0, end_time_ = 0;
  bool grasp_top_ = false;
  std::vector<GazeEvent> events_;
  study::Trial trial_;
};

}  // namespace

StudyContext MakeStudyContext(const SceneLayout& layout, double frame_rate) {
  StudyContext ctx;
  ctx.layout = &layout;
  ctx.frame_rate = frame_rate;
  std::vector<double> pick, place, handover;
  for (const PlaceableInfo& c : layout.placeables)
    handover.push_back((c.centre.head<2>() - Eigen::Vector2d(0.0, kMeetY)).norm());
  for (const PickableInfo& p : layout.pickables) {
    for (const Eigen::Vector3d& rest : layout.hand_rest) pick.push_back((rest - p.centre).head<2>().norm());
    for (const PlaceableInfo& c : layout.placeables) place.push_back((c.centre - p.centre).head<2>().norm());
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  };
  ctx.pick_reference = std::max(median(pick), 0.05);
  ctx.place_reference = std::max(median(place), 0.05);
  ctx.handover_reference = std::max(median(handover), 0.05);
  return ctx;
}

study::Trial SimulateTrial(const StudyContext& context, const ParticipantModel& participant,
                           const TrialSpec& spec) {
  return TrialBuilder(context, participant, spec).Build();
}

}  // namespace intentscope::sim
