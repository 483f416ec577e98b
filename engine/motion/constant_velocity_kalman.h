#pragma once

// Constant-velocity Kalman filter on a tracked 3D point (the hand), SPEC §5
// "Hand prediction".
//
// State x = [p; v] (position m, velocity m/s, world frame), covariance P (6×6,
// blocks P_pp, P_pv, P_vp, P_vv in that order). Model, for a step of dt s:
//
//   x' = F x + w,  F = [I  dt·I; 0  I],
//   w ~ N(0, Q),   Q = q · [dt³/3·I  dt²/2·I; dt²/2·I  dt·I]
//
// — the continuous white-noise-acceleration model, q the acceleration's
// power spectral density (m²/s³). Its discretization is exact, so one
// prediction over τ equals k predictions over τ/k; `PredictedPositionCovariance`
// uses that closed form:
//
//   Σ_pp(τ) = P_pp + τ (P_pv + P_vp) + τ² P_vv + q τ³/3 · I,
//
// which grows monotonically with τ (the uncertainty of a point further ahead
// is larger). Measurement z = p + r, r ~ N(0, σ_m² I). Updates use the Joseph
// form with a Cholesky solve of the innovation covariance, so P stays
// symmetric positive definite. Fixed-size types only: no allocation.

#include <Eigen/Core>

namespace intentscope::motion {

/// Noise parameters (defaults in docs/FEATURES.md, "TPA").
struct KalmanNoise {
  double acceleration_psd = 0.5;      ///< q, m²/s³ (white acceleration)
  double measurement_std = 0.002;     ///< σ_m, m (VR tracker position noise)
  double initial_velocity_std = 0.5;  ///< σ_v0, m/s, velocity prior at the first fix
};

class ConstantVelocityKalman {
 public:
  using Vector6d = Eigen::Matrix<double, 6, 1>;
  using Matrix6d = Eigen::Matrix<double, 6, 6>;

  /// Throws intentscope::InputError when a noise parameter is not finite
  /// and positive (field names "acceleration_psd", "measurement_std",
  /// "initial_velocity_std").
  explicit ConstantVelocityKalman(const KalmanNoise& noise = {});

  /// Forgets the state (a new trial). `initialized()` becomes false.
  void Reset();
  bool initialized() const { return initialized_; }

  /// Starts the filter at a first measurement: p = z, v = 0,
  /// P = diag(σ_m² I, σ_v0² I).
  void Initialize(const Eigen::Vector3d& z);

  /// Time update by dt > 0 s (asserted). Precondition: initialized().
  void Predict(double dt);

  /// Measurement update with a measured position z (m). Precondition: initialized().
  void Update(const Eigen::Vector3d& z);

  Eigen::Vector3d position() const { return state_.head<3>(); }
  Eigen::Vector3d velocity() const { return state_.tail<3>(); }
  const Vector6d& state() const { return state_; }
  const Matrix6d& covariance() const { return covariance_; }
  const KalmanNoise& noise() const { return noise_; }

  /// Mean of the position τ ≥ 0 s ahead: p + τ v (the state is not changed).
  Eigen::Vector3d PredictedPosition(double tau) const { return position() + tau * velocity(); }
  /// Covariance (m²) of the position τ ≥ 0 s ahead: the position block of
  /// the filter's own prediction covariance, Σ_pp(τ) above.
  Eigen::Matrix3d PredictedPositionCovariance(double tau) const;

 private:
  KalmanNoise noise_;
  bool initialized_ = false;
  Vector6d state_ = Vector6d::Zero();
  Matrix6d covariance_ = Matrix6d::Identity();
};

}  // namespace intentscope::motion
