#include "engine/motion/bhattacharyya.h"

#include <cmath>
#include <random>

#include <Eigen/LU>
#include <gtest/gtest.h>

namespace intentscope::motion {
namespace {

using Vector1d = Eigen::Matrix<double, 1, 1>;
using Matrix1d = Eigen::Matrix<double, 1, 1>;

Eigen::Matrix3d RandomSpd(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Matrix3d a;
  for (int i = 0; i < 9; ++i) a(i / 3, i % 3) = n(rng);
  return a * a.transpose() + 0.1 * Eigen::Matrix3d::Identity();
}

TEST(BhattacharyyaTest, IdenticalGaussiansAreAtZero) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix3d s = RandomSpd(rng);
    const Eigen::Vector3d m(0.3 * trial, -0.1, 2.0);
    EXPECT_NEAR(BhattacharyyaDistance<3>(m, s, m, s), 0.0, 1e-12);
  }
}

TEST(BhattacharyyaTest, OneDimensionalClosedForm) {
  // D_B = (μ1−μ2)² / (4(σ1²+σ2²)) + ½ ln((σ1²+σ2²) / (2σ1σ2)).
  const double m1 = 1.0, m2 = 3.5, v1 = 0.5, v2 = 2.0;
  const double expected =
      (m1 - m2) * (m1 - m2) / (4.0 * (v1 + v2)) + 0.5 * std::log((v1 + v2) / (2.0 * std::sqrt(v1 * v2)));
  EXPECT_NEAR(BhattacharyyaDistance<1>(Vector1d(m1), Matrix1d(v1), Vector1d(m2), Matrix1d(v2)), expected, 1e-14);
  // By hand: 6.25/10 + ½ ln(2.5/2) = 0.625 + 0.111571775657105 = 0.736571775657105.
  EXPECT_NEAR(expected, 0.736571775657105, 1e-12);
}

TEST(BhattacharyyaTest, DiagonalCaseIsTheSumOverAxes) {
  const Eigen::Vector3d m1(0.0, 1.0, -2.0), m2(0.5, -1.0, 0.0);
  const Eigen::Vector3d v1(0.1, 0.4, 1.0), v2(0.3, 0.4, 0.25);
  double expected = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double d = m1[i] - m2[i];
    expected += d * d / (4.0 * (v1[i] + v2[i])) + 0.5 * std::log((v1[i] + v2[i]) / (2.0 * std::sqrt(v1[i] * v2[i])));
  }
  EXPECT_NEAR(BhattacharyyaDistance<3>(m1, v1.asDiagonal().toDenseMatrix(), m2, v2.asDiagonal().toDenseMatrix()),
              expected, 1e-13);
  // Equal isotropic covariances: only the Mahalanobis term, |Δ|² / (8σ²).
  const Eigen::Matrix3d iso = 0.04 * Eigen::Matrix3d::Identity();
  EXPECT_NEAR(BhattacharyyaDistance<3>(m1, iso, m2, iso), (m1 - m2).squaredNorm() / (8.0 * 0.04), 1e-12);
}

TEST(BhattacharyyaTest, SymmetricNonNegativeAndConsistentWithPrecomputedLogDets) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Matrix3d s1 = RandomSpd(rng), s2 = RandomSpd(rng);
    const Eigen::Vector3d m1(n(rng), n(rng), n(rng)), m2(n(rng), n(rng), n(rng));
    const double d12 = BhattacharyyaDistance<3>(m1, s1, m2, s2);
    const double d21 = BhattacharyyaDistance<3>(m2, s2, m1, s1);
    EXPECT_NEAR(d12, d21, 1e-12 * (1.0 + d12));
    EXPECT_GE(d12, 0.0);
    const double with_log_dets =
        BhattacharyyaDistance<3>(m1, s1, std::log(s1.determinant()), m2, s2, std::log(s2.determinant()));
    EXPECT_NEAR(d12, with_log_dets, 1e-10 * (1.0 + d12));
  }
}

TEST(BhattacharyyaTest, FullCovarianceMatchesTheDeterminantFormula) {
  Eigen::Matrix3d s1;
  s1 << 2.0, 0.3, 0.1, 0.3, 1.0, -0.2, 0.1, -0.2, 0.5;
  Eigen::Matrix3d s2;
  s2 << 1.0, -0.4, 0.0, -0.4, 1.5, 0.3, 0.0, 0.3, 0.8;
  const Eigen::Vector3d m1(1.0, 2.0, 3.0), m2(0.0, 2.5, 2.0);
  const Eigen::Matrix3d s = 0.5 * (s1 + s2);
  const Eigen::Vector3d d = m1 - m2;
  // Textbook form with an explicit inverse, as an independent oracle.
  const double expected =
      0.125 * d.dot(s.inverse() * d) + 0.5 * std::log(s.determinant() / std::sqrt(s1.determinant() * s2.determinant()));
  EXPECT_NEAR(BhattacharyyaDistance<3>(m1, s1, m2, s2), expected, 1e-12);
}

}  // namespace
}  // namespace intentscope::motion
