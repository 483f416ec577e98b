#include "engine/gaze/gaze_ray_pattern.h"

#include <cmath>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/common/input_error.h"

namespace intentscope::gaze {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(GaussianRayPatternTest, MassWithinMatchesThePlanarGaussianForSmallSigma) {
  // For σ = 1° the sphere is flat to 1e-4 within 10σ, so M(θ) = 1 − exp(−θ²/2σ²).
  const GaussianRayPattern pattern(kDeg, 16);
  for (double k : {0.5, 1.0, 2.0, 3.0}) {
    EXPECT_NEAR(pattern.MassWithin(k * kDeg), 1.0 - std::exp(-0.5 * k * k), 2e-4) << k;
  }
}

TEST(GaussianRayPatternTest, CellMassesIntegrateTheGaussianOverTheCap) {
  const GaussianRayPattern pattern(2.0 * kDeg, 24);
  // Σ cells = mass of the 3σ cap; the four central cells hold the mass of a
  // square of side 2h, ≈ (2Φ(h/σ) − 1)² in the flat approximation.
  EXPECT_NEAR(pattern.cap_mass(), pattern.MassWithin(pattern.cap_angle()), 2e-3);
  const double h = pattern.cell_size();
  const double centre = pattern.CellMass(11, 11) + pattern.CellMass(11, 12) +
                        pattern.CellMass(12, 11) + pattern.CellMass(12, 12);
  const double side = std::erf(h / (pattern.sigma() * std::sqrt(2.0)));
  EXPECT_NEAR(centre, side * side, 2e-3);
  EXPECT_EQ(pattern.CellMass(0, 0), 0.0);  // a corner cell lies beyond 3σ
}

TEST(GaussianRayPatternTest, RaysGoThroughTheGridCorners) {
  const GaussianRayPattern pattern(kDeg, 20);
  ASSERT_EQ(pattern.size(), 21u * 21u);
  for (int r = 0; r <= 20; ++r) {
    for (int c = 0; c <= 20; ++c) {
      const auto i = static_cast<std::size_t>(pattern.Slot(r, c));
      const double x = pattern.x()[i], y = pattern.y()[i], z = pattern.z()[i];
      EXPECT_NEAR(x * x + y * y + z * z, 1.0, 1e-6);
      // Gnomonic: the direction's tangent-plane point is the corner.
      EXPECT_NEAR(x / z, pattern.Corner(r, c).x(), 1e-6);
      EXPECT_NEAR(y / z, pattern.Corner(r, c).y(), 1e-6);
      EXPECT_NEAR(pattern.theta()[i], std::atan(pattern.Corner(r, c).norm()), 1e-12);
    }
  }
  // The centre corner (10, 10) is the gaze itself; the grid reaches 3σ on its axes.
  EXPECT_NEAR(pattern.theta()[static_cast<std::size_t>(pattern.Slot(10, 10))], 0.0, 1e-12);
  EXPECT_NEAR(pattern.theta()[static_cast<std::size_t>(pattern.Slot(10, 20))], 3.0 * kDeg, 1e-12);
}

TEST(GaussianRayPatternTest, RejectsBadParametersNamingTheField) {
  try {
    GaussianRayPattern(0.0, 32);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "sigma");
  }
  try {
    GaussianRayPattern(kDeg, 2);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "grid_cells");
    EXPECT_THAT(e.problem(), ::testing::HasSubstr("4 to 512"));
  }
}

}  // namespace
}  // namespace intentscope::gaze
