#pragma once

// The simulator of one trial, split by what it plans (internal to
// engine/sim; SimulateTrial is the entry point, docs/SIMULATION.md the
// model): trial_simulator.cpp builds the trial, trial_hands.cpp plans and
// records the hands and the held object, trial_gaze.cpp the eyes and the
// head. All draw from one random stream in a fixed order — hands, objects,
// gaze — so a trial is deterministic in (context, participant, spec).

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "engine/sim/minimum_jerk.h"
#include "engine/sim/random.h"
#include "engine/sim/trial_simulator.h"

namespace intentscope::sim::detail {

using Eigen::Quaterniond;
using Eigen::Vector2d;
using Eigen::Vector3d;

inline constexpr double kDeg = M_PI / 180.0;
inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kMeetY = 0.18;  // m, mean depth of the hand-over meeting point

inline double Side(Hand hand) { return hand == Hand::kRight ? 1.0 : -1.0; }

/// Gripper orientation whose local z (the fingers) points along `approach`.
Quaterniond FromApproach(const Vector3d& approach);
/// Small rotation of a unit direction by angles (a, b) (rad) about the
/// tangent axes u = d × z (rightwards) and v = u × d (upwards).
Vector3d Deflect(const Vector3d& d, double a, double b);
/// Tangent-plane coordinates (rad) of direction `x` relative to `d`.
Vector2d TangentCoordinates(const Vector3d& d, const Vector3d& x);
double AngleBetween(const Vector3d& a, const Vector3d& b);
Vector3d SlerpDirection(const Vector3d& a, const Vector3d& b, double s);

/// A scalar Ornstein–Uhlenbeck process sampled at fixed steps: stationary SD
/// `sd`, correlation time `tau`.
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

/// One planned hand movement: a minimum-jerk path and an orientation turn.
struct Move {
  double t0 = 0, t1 = 0;
  MinimumJerkPath path;
  Quaterniond q0 = Quaterniond::Identity(), q1 = Quaterniond::Identity();
  double turn_end = 1.0;  // fraction of [t0, t1] by which the orientation is q1
};

/// A hand's planned motion: rest until the first move, each move from the
/// end of the previous one.
class HandTimeline {
 public:
  HandTimeline(const Vector3d& rest, const Quaterniond& rest_q) : rest_(rest), rest_q_(rest_q) {}

  /// Adds a move through `points` at `times`, turning from the current end
  /// orientation to `q1` by `turn_end` of the move.
  void Add(std::vector<Vector3d> points, std::vector<double> times, const Quaterniond& q1, double turn_end = 1.0);
  Vector3d EndPosition() const { return moves_.empty() ? rest_ : moves_.back().path.Position(kInf); }
  Quaterniond EndOrientation() const { return moves_.empty() ? rest_q_ : moves_.back().q1; }
  Vector3d Position(double t) const;
  Quaterniond Orientation(double t) const;

 private:
  Vector3d rest_;
  Quaterniond rest_q_;
  std::vector<Move> moves_;
};

/// Where the eyes go: a world point, or a point on a pickable or a gripper.
struct GazeTarget {
  enum class Kind { kPoint, kPickable, kHand };
  Kind kind = Kind::kPoint;
  Vector3d point = Vector3d::Zero();  // world point, or offset in the object's/hand's frame
  std::size_t index = 0;              // pickable (layout order) or Index(Hand)
};

struct GazeEvent {
  double onset = 0;  // saccade onset, s
  GazeTarget target;
  bool refixation = false;  // a small saccade within the same object (no undershoot)
};

class TrialBuilder {
 public:
  TrialBuilder(const StudyContext& context, const ParticipantModel& participant, const TrialSpec& spec);
  study::Trial Build();

 private:
  // Hands (trial_hands.cpp).
  double Factor(Hand hand) const;
  Vector3d RestPosition(Hand hand);
  Quaterniond RestOrientation(Hand hand) const;
  double Wobble(Hand hand);
  Vector3d WobbleVector(Hand hand);
  double MaxPickableTop() const;
  double ClearanceBottom(const Vector3d& a, const Vector3d& b, double base);
  Vector3d PlanPickReach(Hand hand, double t_on, double t_arrive);
  void PlanCarry(Hand hand, const std::vector<Vector3d>& object_points, const std::vector<double>& times,
                 const Vector3d& offset);
  void PlanRetract(Hand hand, double t0, double duration, bool to_rest);
  void PlanPlace(Hand hand, const Vector3d& start, double t0, double t_contact, const Vector3d& offset,
                 bool lift_from_table);
  double PlaceDuration(Hand hand, const Vector3d& from, double reference);
  void PlanHands();
  void RecordHands();
  study::HandSample& HandSampleAt(Hand hand, std::size_t i);
  void RecordObjects();

  // Gaze and head (trial_gaze.cpp).
  GazeTarget PickableTarget(std::size_t index) const;
  GazeTarget HeldObjectTarget(double dz) const;
  GazeTarget CoasterTarget() const;
  double FixationDuration();
  void Dwell(const GazeTarget& target, double from, double to, bool primary = true);
  std::size_t RandomOther(std::size_t avoid1, std::size_t avoid2);
  std::optional<std::size_t> ObstacleNeighbour(std::size_t avoid);
  void PlanGaze();
  Vector3d TargetPoint(const GazeTarget& g, std::size_t frame) const;
  void RecordHeadAndGaze();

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

}  // namespace intentscope::sim::detail
