#include "engine/motion/constant_velocity_kalman.h"

#include <cassert>
#include <cmath>
#include <string>

#include <Eigen/Cholesky>

#include "engine/common/input_error.h"

namespace intentscope::motion {
namespace {

void RequirePositive(double value, const char* field) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw InputError("<kalman noise>", 0, 0, field, "expected a finite positive number, got " + std::to_string(value));
  }
}

}  // namespace

ConstantVelocityKalman::ConstantVelocityKalman(const KalmanNoise& noise) : noise_(noise) {
  RequirePositive(noise.acceleration_psd, "acceleration_psd");
  RequirePositive(noise.measurement_std, "measurement_std");
  RequirePositive(noise.initial_velocity_std, "initial_velocity_std");
}

void ConstantVelocityKalman::Reset() {
  initialized_ = false;
  state_.setZero();
  covariance_.setIdentity();
}

void ConstantVelocityKalman::Initialize(const Eigen::Vector3d& z) {
  state_.head<3>() = z;
  state_.tail<3>().setZero();
  covariance_.setZero();
  const double r = noise_.measurement_std * noise_.measurement_std;
  const double v = noise_.initial_velocity_std * noise_.initial_velocity_std;
  covariance_.topLeftCorner<3, 3>().diagonal().setConstant(r);
  covariance_.bottomRightCorner<3, 3>().diagonal().setConstant(v);
  initialized_ = true;
}

void ConstantVelocityKalman::Predict(double dt) {
  assert(initialized_ && dt > 0.0);
  state_.head<3>() += dt * state_.tail<3>();
  // P' = F P Fᵀ + Q, written blockwise (F = [I dt·I; 0 I]).
  const Eigen::Matrix3d pp = covariance_.topLeftCorner<3, 3>();
  const Eigen::Matrix3d pv = covariance_.topRightCorner<3, 3>();
  const Eigen::Matrix3d vp = covariance_.bottomLeftCorner<3, 3>();
  const Eigen::Matrix3d vv = covariance_.bottomRightCorner<3, 3>();
  const double q = noise_.acceleration_psd;
  const Eigen::Matrix3d eye = Eigen::Matrix3d::Identity();
  covariance_.topLeftCorner<3, 3>() = pp + dt * (pv + vp) + dt * dt * vv + (q * dt * dt * dt / 3.0) * eye;
  covariance_.topRightCorner<3, 3>() = pv + dt * vv + (q * dt * dt / 2.0) * eye;
  covariance_.bottomLeftCorner<3, 3>() = vp + dt * vv + (q * dt * dt / 2.0) * eye;
  covariance_.bottomRightCorner<3, 3>() = vv + (q * dt) * eye;
}

void ConstantVelocityKalman::Update(const Eigen::Vector3d& z) {
  assert(initialized_);
  const double r = noise_.measurement_std * noise_.measurement_std;
  // H = [I 0]: S = P_pp + R, K = P Hᵀ S⁻¹ (6×3), by a Cholesky solve.
  const Eigen::Matrix3d s = covariance_.topLeftCorner<3, 3>() + r * Eigen::Matrix3d::Identity();
  const Eigen::LLT<Eigen::Matrix3d> llt(s);
  const Eigen::Matrix<double, 3, 6> pht_t = covariance_.topRows<3>();  // (P Hᵀ)ᵀ = H P
  const Eigen::Matrix<double, 6, 3> gain = llt.solve(pht_t).transpose();
  state_ += gain * (z - state_.head<3>());
  // Joseph form: P = (I − K H) P (I − K H)ᵀ + K R Kᵀ.
  Matrix6d i_kh = Matrix6d::Identity();
  i_kh.leftCols<3>() -= gain;
  covariance_ = i_kh * covariance_ * i_kh.transpose() + r * gain * gain.transpose();
  covariance_ = 0.5 * (covariance_ + covariance_.transpose()).eval();
}

Eigen::Matrix3d ConstantVelocityKalman::PredictedPositionCovariance(double tau) const {
  const Eigen::Matrix3d pv = covariance_.topRightCorner<3, 3>();
  return covariance_.topLeftCorner<3, 3>() + tau * (pv + pv.transpose()) +
         tau * tau * covariance_.bottomRightCorner<3, 3>() +
         (noise_.acceleration_psd * tau * tau * tau / 3.0) * Eigen::Matrix3d::Identity();
}

}  // namespace intentscope::motion
