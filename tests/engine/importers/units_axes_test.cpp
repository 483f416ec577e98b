#include "engine/importers/units_axes.h"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "engine/importers/aria.h"

namespace intentscope::importers {
namespace {

const double kDeg = std::numbers::pi / 180.0;

TEST(UnitsTest, KnownAndUnknownNames) {
  EXPECT_EQ(*TimeUnitDivisor("ms"), 1e3);
  EXPECT_EQ(*TimeUnitDivisor("ns"), 1e9);
  EXPECT_EQ(*LengthUnitDivisor("mm"), 1e3);
  EXPECT_EQ(*LengthUnitDivisor("cm"), 1e2);
  EXPECT_DOUBLE_EQ(*AngleUnitFactor("deg") * 180.0, std::numbers::pi);
  EXPECT_FALSE(TimeUnitDivisor("min"));
  EXPECT_FALSE(LengthUnitDivisor("inch"));
  EXPECT_FALSE(AngleUnitFactor("grad"));
}

TEST(AxisMapTest, PresetsPutForwardRightAndUpWhereTheStudyHasThem) {
  // Study: x right, y forward, z up.
  const AxisMap unity = *AxisMap::FromPreset("unity");  // x right, y up, z forward
  EXPECT_EQ(unity.Vector({0, 0, 1}), Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(unity.Vector({0, 1, 0}), Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(unity.determinant(), -1.0);
  const AxisMap ros = *AxisMap::FromPreset("ros");  // x forward, y left, z up
  EXPECT_EQ(ros.Vector({1, 0, 0}), Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(ros.Vector({0, 1, 0}), Eigen::Vector3d(-1, 0, 0));
  EXPECT_EQ(ros.determinant(), 1.0);
  const AxisMap gl = *AxisMap::FromPreset("opengl");  // x right, y up, z towards the viewer
  EXPECT_EQ(gl.Vector({0, 0, -1}), Eigen::Vector3d(0, 1, 0));
  EXPECT_FALSE(AxisMap::FromPreset("blender"));
  EXPECT_FALSE(AxisMap::FromSpec({"+x", "+x", "+z"}));
  EXPECT_FALSE(AxisMap::FromSpec({"+x", "w", "+z"}));
}

TEST(AxisMapTest, RotationsAreConjugatedExactly) {
  std::mt19937_64 rng(4);
  std::normal_distribution<double> n(0.0, 1.0);
  for (const char* preset : {"unity", "ros", "opengl"}) {
    const AxisMap a = *AxisMap::FromPreset(preset);
    for (int i = 0; i < 20; ++i) {
      const Eigen::Quaterniond q = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
      const Eigen::Matrix3d expected = a.matrix() * q.toRotationMatrix() * a.matrix().transpose();
      const Eigen::Quaterniond mapped = a.Rotation(q);
      EXPECT_NEAR(mapped.norm(), 1.0, 1e-15);
      EXPECT_TRUE(mapped.toRotationMatrix().isApprox(expected, 1e-12)) << preset;
      EXPECT_EQ(mapped.w(), q.w());  // the same sign: no flip to −q
      // A rotated vector maps to the mapped rotation of the mapped vector.
      const Eigen::Vector3d v(n(rng), n(rng), n(rng));
      EXPECT_TRUE(a.Vector(q * v).isApprox(mapped * a.Vector(v), 1e-12));
    }
  }
}

TEST(EulerTest, OrdersFollowScipysConvention) {
  EXPECT_TRUE(IsEulerOrder("zxy"));
  EXPECT_TRUE(IsEulerOrder("ZYX"));
  EXPECT_TRUE(IsEulerOrder("xyx"));
  EXPECT_FALSE(IsEulerOrder("xxy"));
  EXPECT_FALSE(IsEulerOrder("xYz"));
  EXPECT_FALSE(IsEulerOrder("xy"));
  const Eigen::Vector3d a(0.3, -0.7, 1.1);
  auto r = [](int axis, double angle) {
    return Eigen::AngleAxisd(angle, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
  };
  // Extrinsic zxy (Unity): R = Ry(a2)·Rx(a1)·Rz(a0).
  EXPECT_TRUE(EulerToQuaternion("zxy", a).toRotationMatrix().isApprox(r(1, a[2]) * r(0, a[1]) * r(2, a[0]), 1e-14));
  // Intrinsic ZYX: R = Rz(a0)·Ry(a1)·Rx(a2) = extrinsic xyz with the angles reversed (ROS roll-pitch-yaw).
  EXPECT_TRUE(EulerToQuaternion("ZYX", a).toRotationMatrix().isApprox(r(2, a[0]) * r(1, a[1]) * r(0, a[2]), 1e-14));
  EXPECT_TRUE(EulerToQuaternion("ZYX", a).isApprox(EulerToQuaternion("xyz", {a[2], a[1], a[0]}), 1e-14));
  // Unity's documented example: Quaternion.Euler(0, 90, 0) turns +z (forward) to +x (right).
  EXPECT_TRUE((EulerToQuaternion("zxy", {0, 0, 90 * kDeg}) * Eigen::Vector3d(0, 0, 1))
                  .isApprox(Eigen::Vector3d(1, 0, 0), 1e-14));
}

TEST(AriaTest, CpfToDeviceIsFormatMdsMatrix) {
  // ../shared/datasets/hot3d_sample/FORMAT.md §2, six decimals.
  Eigen::Matrix3d expected;
  expected << -0.031860, -0.998630, -0.041521,  //
      0.793353, 0.000000, -0.608761,            //
      0.607927, -0.052336, 0.792266;
  const Eigen::Isometry3d s = aria::DeviceFromCpf(AriaSubtype::kDvtS);
  EXPECT_LE((s.linear() - expected).cwiseAbs().maxCoeff(), 1e-6);
  const Eigen::Quaterniond q(s.linear());
  EXPECT_LE((q.coeffs() - Eigen::Quaterniond(0.663401, 0.209686, -0.244742, 0.675301).coeffs()).cwiseAbs().maxCoeff(),
            1e-6);
  EXPECT_TRUE(s.translation().isApprox(Eigen::Vector3d(0.004953, -0.049148, -0.049185)));
  const Eigen::Isometry3d l = aria::DeviceFromCpf(AriaSubtype::kDvtL);
  EXPECT_TRUE(l.linear().isApprox(s.linear()));
  EXPECT_NEAR((l.translation() - s.translation()).norm(), 0.0024356, 1e-7);
  // Head axes: right = −x_cpf, forward = +z_cpf, up = +y_cpf, a proper rotation.
  EXPECT_NEAR(aria::CpfFromHead().determinant(), 1.0, 1e-15);
  EXPECT_EQ(aria::CpfFromHead() * Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1));
}

TEST(AriaTest, CyclopeanDirectionThroughTheVergencePoint) {
  // FORMAT.md §4.1: the vergence point of the two eyes' rays.
  const double yl = 0.158, yr = 0.450, pitch = -0.448;
  const double z = 0.063 / (std::tan(yr) - std::tan(yl));
  const Eigen::Vector3d p(0.0315 + z * std::tan(yl), z * std::tan(pitch), z);
  EXPECT_TRUE(aria::CpfGazeDirection(yl, yr, pitch).isApprox(p.normalized(), 1e-14));
}

TEST(AriaTest, ClockOffsetIsTheMedianOfTheMatchedPoses) {
  // Poses held on a 1 kHz grid 5 s + 0.3 ms later.
  std::vector<std::int64_t> gt, cl;
  std::vector<Eigen::Vector3d> gp, cp;
  for (int i = 0; i < 10; ++i) {
    gt.push_back(1'000'000'000 + i * 33'333'333);
    gp.push_back(Eigen::Vector3d(0.01 * i, 0.5, 1.0));
  }
  for (std::int64_t us = 6'000'000; us < 6'400'000; ++us) {
    const std::int64_t ns = us * 1000 - 5'000'000'000;
    int k = -1;
    for (int i = 0; i < 10; ++i)
      if (gt[static_cast<std::size_t>(i)] + 300'000 <= ns) k = i;
    if (k < 0) continue;
    cl.push_back(us);
    cp.push_back(gp[static_cast<std::size_t>(k)]);
  }
  const auto o = aria::DeriveClockOffset(gt, gp, cl, cp, 1e-9);
  ASSERT_TRUE(o.has_value());
  EXPECT_EQ(o->matched, 10u);
  EXPECT_NEAR(static_cast<double>(o->offset_ns), 5'000'300'000.0, 1e6);  // within the 1 kHz grid
  EXPECT_LT(o->spread, 1e-3);
  EXPECT_FALSE(
      aria::DeriveClockOffset(gt, gp, cl, std::vector<Eigen::Vector3d>(cp.size(), Eigen::Vector3d(9, 9, 9)), 1e-9));
}

}  // namespace
}  // namespace intentscope::importers
