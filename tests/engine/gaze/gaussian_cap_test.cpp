#include "engine/gaze/gaussian_cap.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/common/input_error.h"

namespace intentscope::gaze {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Cartesian {
  Eigen::Vector3d operator()(double x, double y) const { return {x, y, 1.0}; }
};

// ∫∫ of the density over u ∈ [u0, u1], v ∈ [v0(u), v1(u)] by Gauss–Legendre
// products, where point(u, v) = (x, y, Jacobian): the area integral that the
// boundary integrals must reproduce.
template <typename Lower, typename Upper, typename Map = Cartesian>
double AreaIntegral(const GaussianCap& cap, double x0, double x1, Lower y0, Upper y1, Map point = {}) {
  constexpr int kPieces = 64;
  constexpr double kNodes[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
  constexpr double kWeights[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
  double sum = 0.0;
  const double hx = (x1 - x0) / kPieces;
  for (int i = 0; i < kPieces; ++i) {
    for (int a = 0; a < 4; ++a) {
      const double x = x0 + (i + 0.5 + 0.5 * kNodes[a]) * hx;
      const double lo = y0(x), hy = (y1(x) - lo) / kPieces;
      for (int j = 0; j < kPieces; ++j) {
        for (int b = 0; b < 4; ++b) {
          const Eigen::Vector3d p = point(x, lo + (j + 0.5 + 0.5 * kNodes[b]) * hy);
          sum += 0.25 * kWeights[a] * kWeights[b] * hx * hy * cap.Density(p.x(), p.y()) * p.z();
        }
      }
    }
  }
  return sum;
}

TEST(GaussianCapTest, MassWithinMatchesThePlanarGaussianForSmallSigma) {
  // For σ = 1° the sphere is flat to 1e-4 within 10σ, so M(θ) = 1 − exp(−θ²/2σ²).
  const GaussianCap cap(kDeg, 12);
  for (double k : {0.5, 1.0, 2.0, 3.0}) {
    EXPECT_NEAR(cap.MassWithin(k * kDeg), 1.0 - std::exp(-0.5 * k * k), 2e-4) << k;
  }
  EXPECT_NEAR(cap.cap_mass(), cap.MassWithin(cap.cap_angle()), 1e-7);
  EXPECT_NEAR(cap.half_width(), std::tan(3.0 * kDeg), 1e-15);
}

TEST(GaussianCapTest, TheRimHoldsTheCapMass) {
  const GaussianCap cap(2.0 * kDeg, 12);
  const double l = cap.half_width();
  const Eigen::Vector2d e(l, 0), n(0, l), w(-l, 0), s(0, -l);
  EXPECT_NEAR(cap.ArcMass(e, n) + cap.ArcMass(n, w) + cap.ArcMass(w, s) + cap.ArcMass(s, e), cap.cap_mass(), 1e-15);
}

// Green's theorem: boundary integrals give the area integral of the density,
// also for regions through the gaze centre and regions cut by the rim.
TEST(GaussianCapTest, BoundaryIntegralsEqualAreaIntegrals) {
  for (double sigma : {1.0 * kDeg, 2.5 * kDeg}) {
    const GaussianCap cap(sigma, 96);  // quadrature error below 1e-11
    const double l = cap.half_width();
    const double h = 0.3 * l;
    const std::vector<Eigen::Vector2d> square = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
    EXPECT_NEAR(cap.PolygonMass(square),
                AreaIntegral(
                    cap, -h, h, [h](double) { return -h; }, [h](double) { return h; }),
                1e-10);
    // A triangle off the centre: x ∈ [0.2 L, 0.7 L] below the line y = x − 0.2 L.
    const std::vector<Eigen::Vector2d> triangle = {{0.2 * l, 0.0}, {0.7 * l, 0.0}, {0.7 * l, 0.5 * l}};
    EXPECT_NEAR(cap.PolygonMass(triangle),
                AreaIntegral(
                    cap, 0.2 * l, 0.7 * l, [](double) { return 0.0; }, [l](double x) { return x - 0.2 * l; }),
                1e-10);
    // The part of the cap right of x = 0.4 L: down the chord, up the rim.
    const double c = std::sqrt(l * l - 0.16 * l * l);
    const Eigen::Vector2d bottom(0.4 * l, -c), top(0.4 * l, c);
    const double boundary = cap.SegmentMass(top, bottom) + cap.ArcMass(bottom, top);
    // Its area integral in polar coordinates (r dr dφ), smooth up to the rim.
    const double phi0 = std::acos(0.4);
    const double area = AreaIntegral(
        cap, -phi0, phi0, [l](double phi) { return 0.4 * l / std::cos(phi); }, [l](double) { return l; },
        [](double phi, double r) { return Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), r); });
    EXPECT_NEAR(boundary, area, 1e-10);
    // Near the flat, untruncated Gaussian's tail beyond 0.4 · 3σ.
    EXPECT_NEAR(boundary, 0.5 * std::erfc(1.2 / std::sqrt(2.0)), 1e-2);
  }
}

TEST(GaussianCapTest, QuadratureConvergesFast) {
  const GaussianCap coarse(kDeg, 6), standard(kDeg, 12), fine(kDeg, 96);
  const double l = coarse.half_width();
  const Eigen::Vector2d a(-0.9 * l, -0.1 * l), b(0.8 * l, 0.3 * l);
  EXPECT_NEAR(coarse.SegmentMass(a, b), fine.SegmentMass(a, b), 1e-7);
  EXPECT_NEAR(standard.SegmentMass(a, b), fine.SegmentMass(a, b), 1e-9);  // the renderer's default
  EXPECT_EQ(coarse.SegmentMass(a, 2.0 * a), 0.0);                         // along a ray from the centre
}

TEST(GaussianCapTest, RejectsBadParametersNamingTheField) {
  try {
    GaussianCap(0.0, 12);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "sigma");
  }
  try {
    GaussianCap(kDeg, 2);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "quadrature_steps");
    EXPECT_THAT(e.problem(), ::testing::HasSubstr("4 to 512"));
  }
}

}  // namespace
}  // namespace intentscope::gaze
