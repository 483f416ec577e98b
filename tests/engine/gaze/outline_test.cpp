#include "engine/gaze/outline.h"

#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "engine/gaze/convex_shape.h"

namespace intentscope::gaze {
namespace {

// A random rotation (object → tangent frame) and an eye position around
// the shape; returns the vertices in the tangent frame and the eye in the
// object frame, as AoiRenderer::View computes them.
struct View {
  std::vector<Eigen::Vector3d> tangent;
  Eigen::Vector3d eye_local;
};

View RandomView(const ConvexShape& shape, std::mt19937_64& rng, double distance) {
  std::normal_distribution<double> n(0.0, 1.0);
  const Eigen::Quaterniond q = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
  const Eigen::Matrix3d basis = q.toRotationMatrix();  // object_from_tangent
  const Eigen::Vector3d eye_local = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized() * distance;
  View v;
  v.eye_local = eye_local;
  for (const Eigen::Vector3d& p : shape.vertices()) v.tangent.push_back(basis.transpose() * (p - eye_local));
  return v;
}

void ExpectSameOutline(const Outline& a, const Outline& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.vertex(i), b.vertex(i)) << "corner " << i;
    ASSERT_EQ(a.edge_line(i), b.edge_line(i)) << "edge " << i;
  }
  EXPECT_EQ(a.min_y(), b.min_y());
  EXPECT_EQ(a.max_x(), b.max_x());
}

// The silhouette's loop is the monotone chain's hull: the same corners from
// the same start, bit for bit, from any side (and near enough for the near
// plane to cut the shape, where it falls back to the hull).
TEST(OutlineTest, SilhouetteLoopIsTheHullOfTheProjectedCorners) {
  const std::vector<ConvexShape> shapes = {ConvexShape::Box(Eigen::Vector3d(0.04, 0.04, 0.07)),
                                           ConvexShape::Prism(0.05, 0.1, 128), ConvexShape::Prism(0.05, 0.0025, 128),
                                           ConvexShape::Prism(0.05, 0.1, 5)};
  std::mt19937_64 rng(7);
  int compared = 0;
  for (const ConvexShape& shape : shapes) {
    Outline hull(shape.vertices().size(), shape.edges().size());
    Outline silhouette(shape.vertices().size(), shape.edges().size());
    for (int i = 0; i < 2000; ++i) {
      const View v = RandomView(shape, rng, i % 10 == 0 ? 0.12 : 0.6);
      hull.Build(v.tangent, shape.edges());
      silhouette.BuildFromSilhouette(v.tangent, shape, v.eye_local);
      ExpectSameOutline(silhouette, hull);
      if (HasFailure()) return;
      compared += !hull.empty();
    }
  }
  EXPECT_GT(compared, 4000);
}

TEST(OutlineTest, EveryEdgeKnowsItsTwoFaces) {
  for (const ConvexShape& shape : {ConvexShape::Box(Eigen::Vector3d(1, 2, 3)), ConvexShape::Prism(1, 1, 9)}) {
    for (std::size_t e = 0; e < shape.edges().size(); ++e) {
      const auto [left, right] = shape.edge_faces(e);
      ASSERT_GE(left, 0);
      ASSERT_GE(right, 0);
      EXPECT_NE(left, right);
    }
  }
}

}  // namespace
}  // namespace intentscope::gaze
