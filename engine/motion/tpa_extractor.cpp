#include "engine/motion/tpa_extractor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Cholesky>
#include <fmt/format.h>

#include "engine/common/input_error.h"
#include "engine/motion/bhattacharyya.h"

namespace intentscope::motion {
namespace {

constexpr const char* kSource = "<tpa parameters>";

void RequirePositive(double value, const char* field) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw InputError(kSource, 0, 0, field, fmt::format("expected a finite positive number, got {}", value));
  }
}

void Validate(const TpaParams& p) {
  RequirePositive(p.temperature, "temperature");
  RequirePositive(p.still_speed, "still_speed");
  RequirePositive(p.horizon_min_speed, "horizon_min_speed");
  RequirePositive(p.horizon_min, "horizon_min");
  RequirePositive(p.horizon_max, "horizon_max");
  RequirePositive(p.sigma_target, "sigma_target");
  RequirePositive(p.sigma_hand, "sigma_hand");
  RequirePositive(p.max_coast, "max_coast");
  if (p.horizon_max < p.horizon_min) {
    throw InputError(kSource, 0, 0, "horizon_max",
                     fmt::format("expected horizon_max >= horizon_min ({}), got {}", p.horizon_min, p.horizon_max));
  }
  if (!std::isfinite(p.held_object_margin) || p.held_object_margin < 1.0) {
    throw InputError(kSource, 0, 0, "held_object_margin",
                     fmt::format("expected a finite number >= 1, got {}", p.held_object_margin));
  }
  if (!std::isfinite(p.tension) || p.tension < 0.75) {
    throw InputError(kSource, 0, 0, "tension", fmt::format("expected a tension of at least 0.75, got {}", p.tension));
  }
}

// Half height, in world z, of an oriented box: the top of its world bounding box.
double WorldHalfHeight(const scene::Pose& pose, const Eigen::Vector3d& half_extents) {
  const Eigen::Matrix3d r = pose.orientation.toRotationMatrix();
  return r.row(2).cwiseAbs().dot(half_extents);
}

}  // namespace

TpaExtractor::TpaExtractor(const scene::Scene& scene, Hand hand, const TpaParams& params)
    : hand_(hand), params_(params), filter_(params.kalman) {
  Validate(params_);
  target_of_scene_.assign(scene.size(), std::nullopt);
  for (std::size_t i = 0; i < scene.size(); ++i) {
    const scene::SceneObject& o = scene.object(i);
    const bool is_target = o.kind == scene::ObjectKind::kPickable || o.kind == scene::ObjectKind::kPlaceable ||
                           (o.kind == scene::ObjectKind::kHand && o.hand == Other(hand));
    if (!is_target) continue;
    target_of_scene_[i] = target_ids_.size();
    if (o.kind == scene::ObjectKind::kHand) {
      other_hand_target_ = target_ids_.size();
      other_hand_position_ = o.pose.position;
    }
    target_ids_.push_back(o.id);
    target_scene_indices_.push_back(i);
    scene_poses_.push_back(o.pose);
    half_extents_.push_back(o.shape.HalfExtents());
  }
  if (target_ids_.empty()) {
    throw InputError("<scene " + scene.name() + ">", 0, 0, "objects",
                     "expected at least one pickable, placeable or other-hand object as a TPA target");
  }
  column_of_target_.assign(target_ids_.size(), -1);
  z_.assign(target_ids_.size(), 0.0);
  tpa_.assign(target_ids_.size(), 0.0);
  paths_.assign(target_ids_.size(), TpaTargetPath{});
  approaches_.resize(kApproachKinds * target_ids_.size());
  segments_.resize(approaches_.size());
  tables_.resize(approaches_.size());
}

std::optional<std::size_t> TpaExtractor::TargetOf(std::size_t scene_index) const {
  return scene_index < target_of_scene_.size() ? target_of_scene_[scene_index] : std::nullopt;
}

void TpaExtractor::Reset(std::span<const std::string> object_columns) {
  filter_.Reset();
  last_time_.reset();
  last_valid_time_ = 0.0;
  has_prediction_ = false;
  std::fill(z_.begin(), z_.end(), 0.0);
  std::fill(tpa_.begin(), tpa_.end(), 0.0);
  for (TpaTargetPath& p : paths_) p.valid = false;
  if (other_hand_target_) other_hand_position_ = scene_poses_[*other_hand_target_].position;
  for (std::size_t t = 0; t < target_ids_.size(); ++t) {
    column_of_target_[t] = -1;
    for (std::size_t c = 0; c < object_columns.size(); ++c) {
      if (object_columns[c] == target_ids_[t]) column_of_target_[t] = static_cast<int>(c);
    }
  }
}

std::span<const double> TpaExtractor::Update(const TpaFrame& frame) {
  if (!std::isfinite(frame.time) || (last_time_ && !(frame.time > *last_time_))) {
    throw InputError("<tpa frame>", 0, 0, "time",
                     fmt::format("expected a finite time after {} s, got {} s", last_time_.value_or(0.0), frame.time));
  }
  if (frame.hand_valid && !frame.hand_position.allFinite()) {
    throw InputError("<tpa frame>", 0, 0, "hand_position", "expected finite coordinates");
  }
  const double dt = last_time_ ? frame.time - *last_time_ : 0.0;
  last_time_ = frame.time;
  if (frame.other_hand_valid && frame.other_hand_position.allFinite()) {
    other_hand_position_ = frame.other_hand_position;
  }

  if (frame.hand_valid) {
    if (!filter_.initialized()) {
      filter_.Initialize(frame.hand_position);
    } else {
      filter_.Predict(dt);
      filter_.Update(frame.hand_position);
    }
    last_valid_time_ = frame.time;
  } else if (filter_.initialized()) {
    if (frame.time - last_valid_time_ > params_.max_coast) {
      filter_.Reset();
    } else {
      filter_.Predict(dt);
    }
  }

  has_prediction_ = filter_.initialized();
  if (!has_prediction_) {
    std::fill(z_.begin(), z_.end(), 0.0);
    std::fill(tpa_.begin(), tpa_.end(), 0.0);
    for (TpaTargetPath& p : paths_) p.valid = false;
    return tpa_;
  }
  ComputeDistances(frame);

  // Place-phase rule, then the softmax over normalized distances.
  const std::optional<std::size_t> held =
      frame.held_object ? TargetOf(*frame.held_object) : std::optional<std::size_t>{};
  if (held) {
    double max_other = 0.0;
    for (std::size_t t = 0; t < z_.size(); ++t) {
      if (t != *held) max_other = std::max(max_other, z_[t]);
    }
    z_[*held] = params_.held_object_margin * max_other;
  }
  const double z_max = *std::max_element(z_.begin(), z_.end());
  if (!(z_max > 0.0)) {
    std::fill(tpa_.begin(), tpa_.end(), 1.0 / static_cast<double>(tpa_.size()));
    return tpa_;
  }
  // softmax(−z̃/T) = exp(−(z̃ − z̃_min)/T) / Σ …, shifted so the largest term is 1.
  const double z_min = *std::min_element(z_.begin(), z_.end());
  double sum = 0.0;
  for (std::size_t t = 0; t < z_.size(); ++t) {
    tpa_[t] = std::exp(-(z_[t] - z_min) / (z_max * params_.temperature));
    sum += tpa_[t];
  }
  for (double& v : tpa_) v /= sum;
  return tpa_;
}

void TpaExtractor::ComputeDistances(const TpaFrame& frame) {
  const Eigen::Vector3d p = filter_.position();
  const Eigen::Vector3d v = filter_.velocity();
  const double speed = v.norm();
  const bool moving = speed >= params_.still_speed;
  const Eigen::Vector3d v_unit = moving ? Eigen::Vector3d(v / speed) : Eigen::Vector3d::Zero();
  const Eigen::Vector3d v_horizontal(v.x(), v.y(), 0.0);
  const double horizontal_speed = v_horizontal.norm();
  const bool side_approach = horizontal_speed >= params_.still_speed;
  const double horizon_speed = std::max(speed, params_.horizon_min_speed);
  const HobbyTension tension{params_.tension, params_.tension, false, false};

  // Spline covariance σ_j² I, shrinking towards the approach point.
  std::array<double, kTpaPoints> spline_var;
  for (int j = 0; j < kTpaPoints; ++j) {
    const double s = params_.sigma_hand + (params_.sigma_target - params_.sigma_hand) * (j + 1) / kTpaPoints;
    spline_var[j] = s * s;
  }

  // The filter's covariance stays isotropic (P = P₂ ⊗ I₃) because its prior,
  // Q and R are; then every D_B has a scalar closed form (one log, no
  // factorization). Otherwise the general Cholesky form is used.
  const ConstantVelocityKalman::Matrix6d& cov = filter_.covariance();
  const double pp = cov(0, 0), pv = cov(0, 3), vv = cov(3, 3);
  const double q_third = params_.kalman.acceleration_psd / 3.0;
  const auto is_scalar_block = [&cov](int r, int c) {
    const Eigen::Matrix3d block = cov.block<3, 3>(r, c);
    const double scale = std::abs(block(0, 0)) + 1e-300;
    return (block - block(0, 0) * Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= 1e-12 * scale;
  };
  const bool isotropic =
      is_scalar_block(0, 0) && is_scalar_block(0, 3) && is_scalar_block(3, 0) && is_scalar_block(3, 3);

  // Every target's splines first, then their arc-length tables in one batch.
  std::size_t count = 0;
  for (std::size_t t = 0; t < target_ids_.size(); ++t) {
    scene::Pose pose = scene_poses_[t];
    if (column_of_target_[t] >= 0 && static_cast<std::size_t>(column_of_target_[t]) < frame.object_poses.size()) {
      pose = frame.object_poses[static_cast<std::size_t>(column_of_target_[t])];
    }
    if (other_hand_target_ && t == *other_hand_target_) pose.position = other_hand_position_;
    const Eigen::Vector3d centre = pose.position;
    for (int k = 0; k < kApproachKinds; ++k) {
      const auto kind = static_cast<ApproachKind>(k);
      Eigen::Vector3d goal = centre;
      Eigen::Vector3d arrive;
      if (kind == ApproachKind::kTop) {
        goal.z() += WorldHalfHeight(pose, half_extents_[t]);
        arrive = -Eigen::Vector3d::UnitZ();
      } else if (kind == ApproachKind::kSide) {
        if (!side_approach) continue;
        arrive = v_horizontal / horizontal_speed;
      } else {
        const Eigen::Vector3d to_goal = centre - p;
        const double d = to_goal.norm();
        arrive =
            d > 1e-9 ? Eigen::Vector3d(to_goal / d) : (moving ? v_unit : Eigen::Vector3d(-Eigen::Vector3d::UnitZ()));
      }
      Eigen::Vector3d depart = v_unit;
      if (!moving) {
        const Eigen::Vector3d to_goal = goal - p;
        const double d = to_goal.norm();
        depart = d > 1e-9 ? Eigen::Vector3d(to_goal / d) : arrive;
      }
      approaches_[count] = Approach{t, kind, depart};
      segments_[count] = HobbySegment(p, depart, goal, arrive, tension);
      ++count;
    }
  }
  ArcLengthTables(std::span(segments_).first(count), std::span(tables_).first(count));

  std::array<Eigen::Vector3d, kTpaPoints> points;
  std::array<Eigen::Vector3d, kTpaPoints> tangents;
  // The isotropic D_B's variance terms depend on the horizon alone, and every
  // target farther than horizon_max · horizon_min_speed from a still hand has
  // the clamped horizon: those terms (a log each) are computed once per
  // distinct horizon, in the same operations, so the values are unchanged.
  double terms_horizon = std::numeric_limits<double>::quiet_NaN();
  std::array<double, kTpaPoints> eight_s_mean{}, log_term{};
  std::size_t a = 0;
  for (std::size_t t = 0; t < target_ids_.size(); ++t) {
    double best = std::numeric_limits<double>::infinity();
    TpaTargetPath& path = paths_[t];
    path.valid = false;
    for (; a < count && approaches_[a].target == t; ++a) {
      const Eigen::Vector3d& depart = approaches_[a].depart;
      const CubicBezier3d& segment = segments_[a];
      const double length = SampleByArcLength<kTpaPoints>(segment, tables_[a], points, tangents);
      const double horizon = std::clamp(length / horizon_speed, params_.horizon_min, params_.horizon_max);

      if (isotropic && !(horizon == terms_horizon)) {
        // Σ_h = s_h I, Σ_p = s_p I: D_B = |Δ|²/(8 s̄) + 3/2 ln(s̄ / √(s_h s_p)), s̄ = (s_h + s_p)/2.
        for (int j = 0; j < kTpaPoints; ++j) {
          const double tau = horizon * (j + 1) / kTpaPoints;
          const double s_h = pp + tau * (2.0 * pv + tau * vv) + q_third * tau * tau * tau;
          const double s_p = spline_var[j];
          const double s_mean = 0.5 * (s_h + s_p);
          eight_s_mean[j] = 8.0 * s_mean;
          log_term[j] = 0.75 * std::log(s_mean * s_mean / (s_h * s_p));
        }
        terms_horizon = horizon;
      }
      double z = 0.0;
      for (int j = 0; j < kTpaPoints; ++j) {
        const double tau = horizon * (j + 1) / kTpaPoints;
        const Eigen::Vector3d hand_mean = p + tau * v;
        double db = 0.0;
        if (isotropic) {
          db = (hand_mean - points[j]).squaredNorm() / eight_s_mean[j] + log_term[j];
        } else {
          const Eigen::Matrix3d hand_cov = filter_.PredictedPositionCovariance(tau);
          const double hand_log_det = LogDetFromCholesky<3>(Eigen::LLT<Eigen::Matrix3d>(hand_cov));
          const Eigen::Matrix3d spline_cov = spline_var[j] * Eigen::Matrix3d::Identity();
          db = BhattacharyyaDistance<3>(hand_mean, hand_cov, hand_log_det, points[j], spline_cov,
                                        3.0 * std::log(spline_var[j]));
        }
        z += (2.0 - depart.dot(tangents[j])) * db;
      }
      if (z < best) {
        best = z;
        path.valid = true;
        path.approach = approaches_[a].kind;
        path.horizon = horizon;
        path.segment = segment;
        path.spline = points;
        path.tangent = tangents;
        path.hand_direction = depart;
        for (int j = 0; j < kTpaPoints; ++j) {
          path.hand[j] = filter_.PredictedPosition(horizon * (j + 1) / kTpaPoints);
        }
      }
    }
    z_[t] = std::isfinite(best) ? best : 0.0;
  }
}

}  // namespace intentscope::motion
