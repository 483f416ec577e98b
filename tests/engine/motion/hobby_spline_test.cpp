#include "engine/motion/hobby_spline.h"

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/common/input_error.h"
#include "tests/support/shared_data.h"

namespace intentscope::motion {
namespace {

// One line of tests/data/hobby/hobby_reference.txt (see its README).
struct ReferenceCase {
  int line = 0;
  bool free_end = false;
  Eigen::Vector2d z0, d0, z1, d1 = Eigen::Vector2d::Zero();
  double curl = 1.0;
  HobbyTension tension;
  Eigen::Vector2d c0, c1;
};

std::vector<ReferenceCase> LoadReference() {
  const auto path = testing::SourceDir() / "tests/data/hobby/hobby_reference.txt";
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::vector<ReferenceCase> cases;
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    if (text == "EOF") break;
    std::istringstream s(text);
    std::string kind;
    ReferenceCase c;
    c.line = line;
    s >> kind >> c.z0.x() >> c.z0.y() >> c.d0.x() >> c.d0.y() >> c.z1.x() >> c.z1.y();
    c.free_end = kind == "curl";
    if (c.free_end) {
      s >> c.curl;
    } else {
      s >> c.d1.x() >> c.d1.y();
    }
    int at_least_start = 0, at_least_end = 0;
    s >> c.tension.start >> at_least_start >> c.tension.end >> at_least_end;
    c.tension.start_at_least = at_least_start == 1;
    c.tension.end_at_least = at_least_end == 1;
    s >> c.c0.x() >> c.c0.y() >> c.c1.x() >> c.c1.y();
    EXPECT_FALSE(s.fail()) << "line " << line << ": " << text;
    cases.push_back(c);
  }
  return cases;
}

CubicBezier2d Solve2d(const ReferenceCase& c) {
  return c.free_end ? HobbySegmentFreeEnd(c.z0, c.d0, c.z1, c.curl, c.tension)
                    : HobbySegment(c.z0, c.d0, c.z1, c.d1, c.tension);
}

TEST(HobbySplineTest, ReproducesMetaPostControlPoints) {
  const std::vector<ReferenceCase> cases = LoadReference();
  ASSERT_EQ(cases.size(), 110u);
  int at_least_binding = 0;
  for (const ReferenceCase& c : cases) {
    const CubicBezier2d b = Solve2d(c);
    EXPECT_NEAR((b.c0 - c.c0).lpNorm<Eigen::Infinity>(), 0.0, 1e-9) << "line " << c.line;
    EXPECT_NEAR((b.c1 - c.c1).lpNorm<Eigen::Infinity>(), 0.0, 1e-9) << "line " << c.line;
    EXPECT_EQ(b.p0, c.z0);
    EXPECT_EQ(b.p1, c.z1);
    if (c.tension.start_at_least || c.tension.end_at_least) {
      HobbyTension plain = c.tension;
      plain.start_at_least = plain.end_at_least = false;
      ReferenceCase relaxed = c;
      relaxed.tension = plain;
      if ((Solve2d(relaxed).c0 - b.c0).norm() > 1e-6 || (Solve2d(relaxed).c1 - b.c1).norm() > 1e-6) {
        ++at_least_binding;
      }
    }
  }
  // The reference exercises the bounding triangle, not just the flag.
  EXPECT_GE(at_least_binding, 3);
}

Eigen::Vector3d Embed(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& offset, const Eigen::Vector2d& v,
                      bool is_point) {
  return rotation * Eigen::Vector3d(v.x(), v.y(), 0.0) + (is_point ? offset : Eigen::Vector3d::Zero());
}

TEST(HobbySplineTest, CoplanarThreeDimensionalInputEqualsTheTwoDimensionalResult) {
  const std::vector<ReferenceCase> cases = LoadReference();
  const Eigen::Matrix3d rotation =
      (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, -2.0, 0.5).normalized())).toRotationMatrix();
  const Eigen::Vector3d offset(0.3, -1.2, 2.0);
  for (const ReferenceCase& c : cases) {
    const CubicBezier2d b2 = Solve2d(c);
    const Eigen::Vector3d z0 = Embed(rotation, offset, c.z0, true);
    const Eigen::Vector3d z1 = Embed(rotation, offset, c.z1, true);
    const Eigen::Vector3d d0 = Embed(rotation, offset, c.d0, false);
    const CubicBezier3d b3 = c.free_end ? HobbySegmentFreeEnd(z0, d0, z1, c.curl, c.tension)
                                        : HobbySegment(z0, d0, z1, Embed(rotation, offset, c.d1, false), c.tension);
    EXPECT_NEAR((b3.c0 - Embed(rotation, offset, b2.c0, true)).norm(), 0.0, 1e-9) << "line " << c.line;
    EXPECT_NEAR((b3.c1 - Embed(rotation, offset, b2.c1, true)).norm(), 0.0, 1e-9) << "line " << c.line;
  }
}

TEST(HobbySplineTest, ThreeDimensionalSegmentIsInvariantUnderRigidMotion) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 30; ++trial) {
    const Eigen::Vector3d z0(n(rng), n(rng), n(rng)), z1(n(rng), n(rng), n(rng));
    const Eigen::Vector3d d0(n(rng), n(rng), n(rng)), d1(n(rng), n(rng), n(rng));
    const Eigen::Matrix3d r = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
    const Eigen::Vector3d t(n(rng), n(rng), n(rng));
    const CubicBezier3d a = HobbySegment(z0, d0, z1, d1);
    const CubicBezier3d b = HobbySegment(Eigen::Vector3d(r * z0 + t), Eigen::Vector3d(r * d0),
                                         Eigen::Vector3d(r * z1 + t), Eigen::Vector3d(r * d1));
    EXPECT_NEAR((r * a.c0 + t - b.c0).norm(), 0.0, 1e-9);
    EXPECT_NEAR((r * a.c1 + t - b.c1).norm(), 0.0, 1e-9);
  }
}

TEST(HobbySplineTest, ThreeDimensionalSShapeDiffersFromItsMirroredC) {
  // Tangents on opposite sides of the chord (S) must not be treated like the
  // C with the same unsigned angles: that is what −p0·p1 preserves. (With
  // θ = φ the velocity does not depend on the sign, so use unequal angles.)
  const Eigen::Vector3d z0(0, 0, 0), z1(1, 0, 0);
  const Eigen::Vector3d d0(1, 1, 0);
  const double c10 = std::cos(0.3), s10 = std::sin(0.3);
  const CubicBezier3d s = HobbySegment(z0, d0, z1, Eigen::Vector3d(c10, s10, 0));
  const CubicBezier3d c = HobbySegment(z0, d0, z1, Eigen::Vector3d(c10, -s10, 0));
  const double r_s = (s.c0 - z0).norm(), r_c = (c.c0 - z0).norm();
  EXPECT_GT(std::abs(r_s - r_c), 0.01);
  // The same S and C as 2D MetaPost-equivalent segments.
  EXPECT_NEAR(
      r_s,
      (HobbySegment(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), Eigen::Vector2d(1, 0), Eigen::Vector2d(c10, s10)).c0)
          .norm(),
      1e-12);
  // Tangents in orthogonal planes through the chord: p0·p1 = 0, between S and C.
  const CubicBezier3d twisted = HobbySegment(z0, d0, z1, Eigen::Vector3d(c10, 0, s10));
  const double r_t = (twisted.c0 - z0).norm();
  EXPECT_GT(r_t, std::min(r_s, r_c));
  EXPECT_LT(r_t, std::max(r_s, r_c));
}

TEST(HobbySplineTest, StraightLineHasControlsAtThirds) {
  const CubicBezier3d b = HobbySegment(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 2), Eigen::Vector3d(0, 0, 3),
                                       Eigen::Vector3d(0, 0, 1));
  EXPECT_NEAR((b.c0 - Eigen::Vector3d(0, 0, 1)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((b.c1 - Eigen::Vector3d(0, 0, 2)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(HobbyVelocity(0.0, 1.0, 0.0, 1.0, 1.0), 1.0 / 3.0, 1e-16);
}

TEST(HobbySplineTest, ArcLengthSamplesAreEvenlySpaced) {
  const CubicBezier3d b = HobbySegment(Eigen::Vector3d(0, 0, 0.3), Eigen::Vector3d(1, 0.2, 0.1),
                                       Eigen::Vector3d(0.2, 0.4, 0.2), Eigen::Vector3d(0, 0, -1));
  std::array<Eigen::Vector3d, 8> points, tangents;
  const double length = SampleByArcLength<8>(b, points, tangents);
  EXPECT_EQ(points[7], b.p1);
  // Dense reference length.
  double dense = 0.0;
  for (int i = 1; i <= 10000; ++i) dense += (b.Evaluate(i / 10000.0) - b.Evaluate((i - 1) / 10000.0)).norm();
  EXPECT_NEAR(length, dense, 2e-3 * dense);
  Eigen::Vector3d previous = b.p0;
  for (int j = 0; j < 8; ++j) {
    EXPECT_NEAR((points[j] - previous).norm(), dense / 8, 0.05 * dense / 8) << j;
    EXPECT_NEAR(tangents[j].norm(), 1.0, 1e-12);
    previous = points[j];
  }
  EXPECT_NEAR(tangents[7].dot(Eigen::Vector3d(0, 0, -1)), 1.0, 1e-9);
}

TEST(HobbySplineTest, RejectsBadInputWithTheFieldNamed) {
  try {
    HobbySegment(Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 0));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "d0");
    EXPECT_THAT(e.what(), ::testing::HasSubstr("non-zero direction"));
  }
  try {
    HobbySegment(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 0),
                 HobbyTension{0.5, 1.0, false, false});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "tension");
    EXPECT_THAT(e.what(), ::testing::HasSubstr("0.75"));
  }
  EXPECT_THROW(HobbySegmentFreeEnd(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 0), -1.0),
               InputError);
}

}  // namespace
}  // namespace intentscope::motion
