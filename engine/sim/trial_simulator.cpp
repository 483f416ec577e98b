#include "engine/sim/trial_simulator.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "engine/sim/trial_builder.h"

namespace intentscope::sim {
namespace detail {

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

Vector3d Deflect(const Vector3d& d, double a, double b) {
  Vector3d u = d.cross(Vector3d::UnitZ());
  if (u.squaredNorm() < 1e-12) u = Vector3d::UnitX();
  u.normalize();
  const Vector3d v = u.cross(d);
  return (d + std::tan(a) * u + std::tan(b) * v).normalized();
}

Vector2d TangentCoordinates(const Vector3d& d, const Vector3d& x) {
  Vector3d u = d.cross(Vector3d::UnitZ());
  if (u.squaredNorm() < 1e-12) u = Vector3d::UnitX();
  u.normalize();
  const Vector3d v = u.cross(d);
  const double c = std::max(x.dot(d), 1e-6);
  return Vector2d(std::atan2(x.dot(u), c), std::atan2(x.dot(v), c));
}

double AngleBetween(const Vector3d& a, const Vector3d& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

Vector3d SlerpDirection(const Vector3d& a, const Vector3d& b, double s) {
  const double angle = AngleBetween(a, b);
  if (angle < 1e-9) return b;
  const double sa = std::sin(angle);
  return (std::sin((1 - s) * angle) / sa * a + std::sin(s * angle) / sa * b).normalized();
}

TrialBuilder::TrialBuilder(const StudyContext& context, const ParticipantModel& participant, const TrialSpec& spec)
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

// The order of the three parts is the order of the random stream's draws.
study::Trial TrialBuilder::Build() {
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

}  // namespace detail

StudyContext MakeStudyContext(const SceneLayout& layout, double frame_rate) {
  StudyContext ctx;
  ctx.layout = &layout;
  ctx.frame_rate = frame_rate;
  std::vector<double> pick, place, handover;
  for (const PlaceableInfo& c : layout.placeables)
    handover.push_back((c.centre.head<2>() - Eigen::Vector2d(0.0, detail::kMeetY)).norm());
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

study::Trial SimulateTrial(const StudyContext& context, const ParticipantModel& participant, const TrialSpec& spec) {
  return detail::TrialBuilder(context, participant, spec).Build();
}

}  // namespace intentscope::sim
