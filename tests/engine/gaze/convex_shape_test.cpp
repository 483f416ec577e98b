#include "engine/gaze/convex_shape.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace intentscope::gaze {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The definition: the ray is inside the shape where it is inside every
// face's half-space n·x ≤ c.
double EveryFace(const ConvexShape& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double near = -kInf, far = kInf;
  for (std::size_t f = 0; f < s.face_count(); ++f) {
    const double nd = s.normal(f).dot(d), room = s.offset(f) - s.normal(f).dot(o);
    if (nd > 0.0) {
      far = std::min(far, room / nd);
    } else if (nd < 0.0) {
      near = std::max(near, room / nd);
    } else if (room < 0.0) {
      return kInf;
    }
  }
  return near <= far && near > 0.0 ? near : kInf;
}

TEST(ConvexShapeTest, BoxEntryIsTheDistanceToTheNearFace) {
  const ConvexShape box = ConvexShape::Box(Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_DOUBLE_EQ(box.Entry(Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(1, 0, 0)), 0.9);
  EXPECT_EQ(box.Entry(Eigen::Vector3d(-1, 0.5, 0), Eigen::Vector3d(1, 0, 0)), kInf);  // passes beside
  EXPECT_EQ(box.Entry(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0)), kInf);     // starts inside
  EXPECT_EQ(box.Entry(Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(-1, 0, 0)), kInf);   // points away
}

TEST(ConvexShapeTest, PrismEntryOfACylinderSeenFromAboveAndTheSide) {
  const ConvexShape prism = ConvexShape::Prism(0.05, 0.1, 128);
  const double apothem = 0.05 * std::cos(std::numbers::pi / 128);
  EXPECT_DOUBLE_EQ(prism.Entry(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, -1)), 0.9);  // the top
  // Side on, towards the middle of side face 0 (normal at angle π/128).
  const Eigen::Vector3d n(std::cos(std::numbers::pi / 128), std::sin(std::numbers::pi / 128), 0);
  EXPECT_NEAR(prism.Entry(n, -n), 1.0 - apothem, 1e-15);
}

// The prism's shortcut (a few faces found from where the line meets the
// circumscribed circle) must give the every-face number exactly, whatever
// the ray: from any side, from above the footprint, nearly along the axis,
// through corners and grazing them, missing.
void ExpectPrismMatchesEveryFace(int sides, std::uint32_t seed) {
  const double radius = 0.05, half_height = 0.1;
  const ConvexShape prism = ConvexShape::Prism(radius, half_height, sides);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int hits = 0, count = 0;
  auto check = [&](const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
    const double expected = EveryFace(prism, o, d), got = prism.Entry(o, d);
    ASSERT_EQ(got, expected) << "sides " << sides << " o " << o.transpose() << " d " << d.transpose();
    hits += std::isfinite(expected);
    ++count;
  };
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d o = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.6;
    // Towards a point in and around the prism, so that most rays come close.
    const Eigen::Vector3d aim(1.3 * radius * u(rng), 1.3 * radius * u(rng), 1.3 * half_height * u(rng));
    check(o, aim - o);
    // Through a corner of the side faces, and a hair beside it.
    const int k = static_cast<int>(std::floor((u(rng) + 1.0) * 0.5 * sides)) % sides;
    const double a = 2.0 * std::numbers::pi * k / sides;
    const Eigen::Vector3d corner(radius * std::cos(a), radius * std::sin(a), half_height * u(rng));
    check(o, corner - o);
    check(o, corner * (1.0 + 1e-12) - o);
    // Nearly along the axis, from above.
    check(Eigen::Vector3d(radius * u(rng), radius * u(rng), 0.5), Eigen::Vector3d(1e-7 * u(rng), 1e-7 * u(rng), -1));
  }
  EXPECT_EQ(count, 80000);
  EXPECT_GT(hits, count / 4);  // the rays do come close
}

TEST(ConvexShapeTest, PrismEntryEqualsTheEveryFaceEntryBitForBit) {
  ExpectPrismMatchesEveryFace(128, 1);
  ExpectPrismMatchesEveryFace(48, 2);
  ExpectPrismMatchesEveryFace(7, 3);
  ExpectPrismMatchesEveryFace(3, 4);
}

}  // namespace
}  // namespace intentscope::gaze
