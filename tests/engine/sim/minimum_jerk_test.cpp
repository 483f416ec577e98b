#include "engine/sim/minimum_jerk.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace intentscope::sim {
namespace {

using Eigen::Vector3d;

TEST(MinimumJerkPathTest, OneSegmentIsTheClassicQuintic) {
  const std::vector<Vector3d> points{Vector3d(0, 0, 0), Vector3d(0.3, -0.2, 0.1)};
  const std::vector<double> times{0.5, 1.5};
  const MinimumJerkPath path(points, times);
  for (double u : {0.0, 0.1, 0.25, 0.5, 0.8, 1.0}) {
    const double s = 10 * u * u * u - 15 * u * u * u * u + 6 * u * u * u * u * u;
    EXPECT_LT((path.Position(0.5 + u) - s * points[1]).norm(), 1e-12) << u;
    const double ds = 30 * u * u - 60 * u * u * u + 30 * u * u * u * u;
    if (u > 0 && u < 1) {
      EXPECT_LT((path.Velocity(0.5 + u) - ds * points[1]).norm(), 1e-10) << u;
    }
  }
  EXPECT_EQ(path.Position(0.0), points[0]);
  EXPECT_TRUE(path.Position(9.0).isApprox(points[1], 1e-12));
  EXPECT_DOUBLE_EQ(path.start_time(), 0.5);
  EXPECT_DOUBLE_EQ(path.end_time(), 1.5);
}

TEST(MinimumJerkPathTest, PassesViaPointsSmoothlyAndStartsAndEndsAtRest) {
  const std::vector<Vector3d> points{Vector3d(0.25, 0.05, 0.2), Vector3d(0.1, 0.15, 0.3), Vector3d(0.04, 0.39, 0.33),
                                     Vector3d(0.04, 0.4, 0.22)};
  const std::vector<double> times{0.3, 0.7, 1.0, 1.25};
  const MinimumJerkPath path(points, times);
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_LT((path.Position(times[i]) - points[i]).norm(), 1e-10) << i;
  // Rest: zero velocity and acceleration at both ends (acceleration by a
  // one-sided difference, error O(h · jerk)).
  const double h = 1e-6, eps = 1e-9;
  EXPECT_LT(path.Velocity(times.front() + h).norm(), 1e-8);
  EXPECT_LT(path.Velocity(times.back() - h).norm(), 1e-8);
  EXPECT_LT(path.Velocity(times.front() + h).norm() / h, 1e-2);
  EXPECT_LT(path.Velocity(times.back() - h).norm() / h, 1e-2);
  // Smooth at via points: one-sided velocities and accelerations agree, and
  // the hand does not stop there.
  for (std::size_t i = 1; i + 1 < times.size(); ++i) {
    const double t = times[i];
    EXPECT_LT((path.Velocity(t - eps) - path.Velocity(t + eps)).norm(), 1e-6) << i;
    const Vector3d a_left = (path.Velocity(t - eps) - path.Velocity(t - h - eps)) / h;
    const Vector3d a_right = (path.Velocity(t + h + eps) - path.Velocity(t + eps)) / h;
    EXPECT_LT((a_left - a_right).norm(), 1e-2) << i;
    EXPECT_GT(path.Velocity(t).norm(), 0.05) << i;
  }
  // Velocity is the derivative of position.
  for (double t = 0.31; t < 1.25; t += 0.07)
    EXPECT_LT(((path.Position(t + h) - path.Position(t - h)) / (2 * h) - path.Velocity(t)).norm(), 1e-5);
}

TEST(MinimumJerkPathTest, ViaPointAtTheStraightLineMidpointGivesTheStraightPath) {
  // By symmetry, the minimum-jerk path through the midpoint at the mid time
  // is the one-segment path.
  const Vector3d a(0, 0, 0), b(1, 2, 3);
  const std::vector<Vector3d> two{a, b}, three{a, 0.5 * (a + b), b};
  const MinimumJerkPath direct(two, std::vector<double>{0, 1});
  const MinimumJerkPath via(three, std::vector<double>{0, 0.5, 1});
  for (double t = 0; t <= 1.0; t += 0.05) EXPECT_LT((direct.Position(t) - via.Position(t)).norm(), 1e-10);
}

TEST(MinimumJerkPathTest, RejectsBadTimes) {
  const std::vector<Vector3d> points{Vector3d::Zero(), Vector3d::Ones()};
  EXPECT_THROW(MinimumJerkPath(points, std::vector<double>{1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(MinimumJerkPath(points, std::vector<double>{0.0}), std::invalid_argument);
  const std::vector<Vector3d> many(7, Vector3d::Zero());
  EXPECT_THROW(MinimumJerkPath(many, std::vector<double>{0, 1, 2, 3, 4, 5, 6}), std::invalid_argument);
}

}  // namespace
}  // namespace intentscope::sim
