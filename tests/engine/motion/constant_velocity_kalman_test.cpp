#include "engine/motion/constant_velocity_kalman.h"

#include <random>

#include <Eigen/Eigenvalues>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/common/input_error.h"

namespace intentscope::motion {
namespace {

TEST(ConstantVelocityKalmanTest, ConvergesOnConstantVelocityInput) {
  ConstantVelocityKalman kf;
  std::mt19937_64 rng(42);
  std::normal_distribution<double> noise(0.0, 0.002);
  const Eigen::Vector3d p0(0.1, 0.05, 0.2), v(0.4, 0.3, -0.1);
  const double dt = 1.0 / 120.0;
  for (int k = 0; k < 240; ++k) {
    const Eigen::Vector3d z = p0 + v * (k * dt) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    if (k == 0) {
      kf.Initialize(z);
    } else {
      kf.Predict(dt);
      kf.Update(z);
    }
  }
  const Eigen::Vector3d truth = p0 + v * (239 * dt);
  // Errors within 4 standard deviations of the filter's own uncertainty...
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(std::abs(kf.position()[i] - truth[i]), 4.0 * std::sqrt(kf.covariance()(i, i))) << i;
    EXPECT_LT(std::abs(kf.velocity()[i] - v[i]), 4.0 * std::sqrt(kf.covariance()(3 + i, 3 + i))) << i;
  }
  // ...which has shrunk far below the prior (0.5 m/s) and the measurement
  // noise (2 mm), and reached its steady state.
  EXPECT_LT(std::sqrt(kf.covariance()(3, 3)), 0.12);
  EXPECT_LT(std::sqrt(kf.covariance()(0, 0)), 0.002);
  const ConstantVelocityKalman::Matrix6d settled = kf.covariance();
  for (int k = 0; k < 240; ++k) {
    kf.Predict(dt);
    kf.Update(p0 + v * ((240 + k) * dt));
  }
  EXPECT_TRUE(kf.covariance().isApprox(settled, 1e-6));
}

TEST(ConstantVelocityKalmanTest, NoiseFreeInputIsTrackedExactlyInTheLimit) {
  ConstantVelocityKalman kf;
  const Eigen::Vector3d v(-0.2, 0.5, 0.0);
  const double dt = 1.0 / 120.0;
  kf.Initialize(Eigen::Vector3d::Zero());
  for (int k = 1; k < 1200; ++k) {
    kf.Predict(dt);
    kf.Update(v * (k * dt));
  }
  EXPECT_LT((kf.velocity() - v).norm(), 1e-6);
}

TEST(ConstantVelocityKalmanTest, PredictionCovarianceGrowsMonotonically) {
  ConstantVelocityKalman kf;
  const double dt = 1.0 / 120.0;
  kf.Initialize(Eigen::Vector3d::Zero());
  for (int k = 1; k < 60; ++k) {
    kf.Predict(dt);
    kf.Update(Eigen::Vector3d(0.3 * k * dt, 0.0, 0.0));
  }
  Eigen::Matrix3d previous = kf.PredictedPositionCovariance(0.0);
  EXPECT_TRUE(previous.isApprox(kf.covariance().topLeftCorner<3, 3>()));
  for (int j = 1; j <= 8; ++j) {
    const Eigen::Matrix3d current = kf.PredictedPositionCovariance(0.1 * j);
    // Loewner order: current − previous is positive definite.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(current - previous);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0) << "step " << j;
    EXPECT_GT(current.trace(), previous.trace());
    previous = current;
  }
}

TEST(ConstantVelocityKalmanTest, ClosedFormPredictionEqualsRepeatedTimeUpdates) {
  ConstantVelocityKalman kf;
  kf.Initialize(Eigen::Vector3d(1.0, 2.0, 3.0));
  kf.Predict(0.01);
  kf.Update(Eigen::Vector3d(1.005, 2.0, 2.998));
  const double tau = 0.4;
  ConstantVelocityKalman stepped = kf;
  for (int k = 0; k < 8; ++k) stepped.Predict(tau / 8);
  const Eigen::Matrix3d stepped_cov = stepped.covariance().topLeftCorner<3, 3>();
  EXPECT_TRUE(stepped_cov.isApprox(kf.PredictedPositionCovariance(tau), 1e-12));
  EXPECT_TRUE(stepped.position().isApprox(kf.PredictedPosition(tau), 1e-12));
}

TEST(ConstantVelocityKalmanTest, RejectsNonPositiveNoise) {
  KalmanNoise noise;
  noise.measurement_std = 0.0;
  try {
    ConstantVelocityKalman kf(noise);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "measurement_std");
    EXPECT_THAT(e.what(), ::testing::HasSubstr("positive"));
  }
}

}  // namespace
}  // namespace intentscope::motion
