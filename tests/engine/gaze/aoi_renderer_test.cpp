#include "engine/gaze/aoi_renderer.h"

#include <cmath>
#include <numbers>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/common/input_error.h"
#include "engine/scene/scene_json.h"
#include "tests/engine/gaze/gaze_test_scenes.h"
#include "tests/support/shared_data.h"

namespace intentscope::gaze {
namespace {

using scene::ObjectKind;
using testing::Box;
using testing::Cylinder;
using testing::MakeScene;

constexpr double kDeg = std::numbers::pi / 180.0;

double Phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

double Sum(std::span<const double> v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s;
}

scene::Scene DemoScene() {
  return scene::LoadScene(intentscope::testing::ResourceDir() / "scenes" / "pick-place-12.json");
}

TEST(AoiRendererTest, AoiOrderIsPickablesPlaceablesThenGrippers) {
  const AoiRenderer renderer(DemoScene());
  EXPECT_THAT(renderer.aoi_ids(),
              ::testing::ElementsAre("a0", "a1", "a2", "a3", "a4", "a5", "b0", "b1", "b2", "b3",
                                     "b4", "b5", "hand_left", "hand_right"));
  EXPECT_EQ(renderer.AoiIndexOf("b2"), 8u);
  EXPECT_EQ(renderer.AoiIndexOf("table"), std::nullopt);
  EXPECT_EQ(renderer.aoi_scene_index(0), 1u);  // a0 follows the table in the file
}

TEST(AoiRendererTest, LoneBoxStraightAheadGetsAllTheMass) {
  // A 0.2 m box 1 m ahead subtends ±5.7°, beyond the 3σ cap.
  AoiRenderer renderer(MakeScene({Box("a", ObjectKind::kPickable, {0, 1, 0}, {0.2, 0.2, 0.2})}));
  const AoiFrame f = renderer.Render(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY());
  ASSERT_EQ(f.probability.size(), 1u);
  EXPECT_NEAR(renderer.pattern().cap_mass(), 1.0 - std::exp(-4.5), 1e-3);
  EXPECT_DOUBLE_EQ(f.probability[0], 1.0);
  EXPECT_NEAR(f.mass[0], renderer.pattern().cap_mass(), 1e-12);
  EXPECT_DOUBLE_EQ(f.miss_mass, 0.0);
}

TEST(AoiRendererTest, GazeOnTheEdgeBetweenTwoEqualTouchingBoxesSplitsEvenly) {
  AoiRenderer renderer(MakeScene({Box("l", ObjectKind::kPickable, {-0.1, 1, 0}, {0.2, 0.2, 0.2}),
                                  Box("r", ObjectKind::kPickable, {0.1, 1, 0}, {0.2, 0.2, 0.2})}));
  const AoiFrame f = renderer.Render(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY());
  EXPECT_NEAR(f.probability[0], 0.5, 5e-3);
  EXPECT_NEAR(f.probability[1], 0.5, 5e-3);
  EXPECT_NEAR(Sum(f.probability), 1.0, 1e-12);
}

TEST(AoiRendererTest, BoxFullyBehindAnotherGetsNothing) {
  AoiRenderer renderer(
      MakeScene({Box("hidden", ObjectKind::kPickable, {0, 2, 0}, {0.2, 0.2, 0.2}),
                 Box("front", ObjectKind::kPlaceable, {0, 1, 0}, {0.3, 0.1, 0.3})}));
  const AoiFrame f = renderer.Render(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY());
  EXPECT_EQ(f.probability[0], 0.0);
  EXPECT_EQ(f.probability[1], 1.0);
}

TEST(AoiRendererTest, OccluderInFrontHidesEverythingAndLeavesAllZeros) {
  AoiRenderer renderer(MakeScene({Box("a", ObjectKind::kPickable, {0, 2, 0}, {0.2, 0.2, 0.2}),
                                  Box("wall", ObjectKind::kOccluder, {0, 1, 0}, {1, 0.1, 1})}));
  const AoiFrame f = renderer.Render(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY());
  EXPECT_EQ(f.probability[0], 0.0);
  EXPECT_NEAR(f.occluder_mass, renderer.pattern().cap_mass(), 1e-12);
}

TEST(AoiRendererTest, GazeIntoEmptySpaceGivesAllZeros) {
  AoiRenderer renderer(DemoScene());
  const AoiFrame f = renderer.Render({0, -0.25, 0.45}, {0, 0.2, 1});  // up, past the table
  EXPECT_EQ(Sum(f.probability), 0.0);
  EXPECT_EQ(Sum(f.mass), 0.0);
  EXPECT_NEAR(f.miss_mass, renderer.pattern().cap_mass(), 1e-12);
}

TEST(AoiRendererTest, ObjectContainingTheEyeIsInvisible) {
  AoiRenderer renderer(MakeScene({Box("around", ObjectKind::kPlaceable, {0, 0, 0}, {0.2, 0.2, 0.2}),
                                  Box("a", ObjectKind::kPickable, {0, 1, 0}, {0.2, 0.2, 0.2})}));
  const AoiFrame f = renderer.Render(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY());
  EXPECT_EQ(f.probability[0], 1.0);  // pickable "a" is AOI 0
}

// The share of a large box facing the eye whose straight edge lies at angle d
// from the gaze is the Gaussian tail Φ(d/σ); a large occluder behind takes the rest.
void ExpectEdgeShareIsGaussianTail(double sigma, AoiShapes shapes) {
  AoiOptions options;
  options.sigma = sigma;
  options.shapes = shapes;
  AoiRenderer renderer(
      MakeScene({Box("box", ObjectKind::kPickable, {1.0, 1.05, 0}, {2.0, 0.1, 2.0}),
                 Box("background", ObjectKind::kOccluder, {0, 3, 0}, {20, 0.1, 20})}),
      options);
  for (double k = -2.0; k <= 2.0 + 1e-9; k += 0.25) {
    const double d = k * sigma;
    // Edge plane x = 0 contains the eye; the gaze is d into the box's side.
    const AoiFrame f = renderer.Render(Eigen::Vector3d::Zero(), {std::sin(d), std::cos(d), 0});
    const double share = f.mass[0] / (f.mass[0] + f.occluder_mass);
    EXPECT_NEAR(share, Phi(k), 1e-2) << "d = " << k << " σ";
    EXPECT_DOUBLE_EQ(f.miss_mass, 0.0);
  }
}

TEST(AoiRendererTest, SigmaIsHonouredAtAStraightEdge) {
  ExpectEdgeShareIsGaussianTail(1.0 * kDeg, AoiShapes::kBoundingBoxes);
  ExpectEdgeShareIsGaussianTail(2.5 * kDeg, AoiShapes::kBoundingBoxes);
}

TEST(AoiRendererTest, ExactCylinderSilhouetteIsAStraightEdge) {
  // A tall cylinder seen from the side: its silhouette generator and the eye
  // span a plane at asin(r/D) from the centre direction.
  AoiOptions options;
  options.shapes = AoiShapes::kExact;
  const double sigma = options.sigma;
  AoiRenderer exact(
      MakeScene({Cylinder("c", ObjectKind::kPickable, {0, 2, 0}, 0.5, 6.0),
                 Box("background", ObjectKind::kOccluder, {0, 5, 0}, {20, 0.1, 20})}),
      options);
  options.shapes = AoiShapes::kBoundingBoxes;
  AoiRenderer boxes(
      MakeScene({Cylinder("c", ObjectKind::kPickable, {0, 2, 0}, 0.5, 6.0),
                 Box("background", ObjectKind::kOccluder, {0, 5, 0}, {20, 0.1, 20})}),
      options);
  const double edge = std::asin(0.5 / 2.0);
  for (double k : {-1.5, -1.0, 0.0, 1.0, 1.5}) {
    const double angle = edge - k * sigma;  // k σ inside the silhouette
    const Eigen::Vector3d gaze(std::sin(angle), std::cos(angle), 0);
    const AoiFrame f = exact.Render(Eigen::Vector3d::Zero(), gaze);
    EXPECT_NEAR(f.mass[0] / (f.mass[0] + f.occluder_mass), Phi(k), 1e-2) << k;
    // The bounding box's silhouette (its front corner) lies further out.
    const AoiFrame g = boxes.Render(Eigen::Vector3d::Zero(), gaze);
    EXPECT_GT(g.mass[0] / (g.mass[0] + g.occluder_mass), 0.99) << k;
  }
}

// Masses always; normalized values where at least 10 % of the gaze mass lies on
// AOIs — below that, P = mass / Σ mass magnifies any change by 1 / Σ mass
// (docs/AOI.md, "Accuracy": the worst such frame changes by 1.56e-3 at Σ = 0.05).
TEST(AoiRendererTest, DoublingTheRayCountChangesNoValueByMoreThan1e3) {
  const scene::Scene scene = DemoScene();
  AoiOptions options;
  AoiRenderer base(scene, options);
  // (G+1)² rays: G = 45 → 2116, G = 64 → 4225.
  ASSERT_EQ(options.grid_cells, 45);
  options.grid_cells = 64;
  AoiRenderer doubled(scene, options);
  // Gaze at random points around every AOI from a seated eye.
  std::mt19937_64 rng(20240601);
  std::normal_distribution<double> jitter(0.0, 0.03);
  const Eigen::Vector3d eye(0.02, -0.25, 0.45);
  double worst_mass = 0.0, worst_probability = 0.0;
  int conditioned = 0;
  for (int rep = 0; rep < 15; ++rep) {
    for (std::size_t k = 0; k < base.aoi_count(); ++k) {
      const Eigen::Vector3d target = scene.object(base.aoi_scene_index(k)).pose.position +
                                     Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng));
      const AoiFrame a = base.Render(eye, target - eye);
      const std::vector<double> pa(a.probability.begin(), a.probability.end());
      const std::vector<double> ma(a.mass.begin(), a.mass.end());
      const AoiFrame b = doubled.Render(eye, target - eye);
      const bool well_conditioned = Sum(ma) >= 0.1;
      conditioned += well_conditioned;
      for (std::size_t o = 0; o < base.aoi_count(); ++o) {
        worst_mass = std::max(worst_mass, std::abs(ma[o] - b.mass[o]));
        if (well_conditioned) {
          worst_probability = std::max(worst_probability, std::abs(pa[o] - b.probability[o]));
        }
      }
    }
  }
  EXPECT_GT(conditioned, 150);
  EXPECT_LE(worst_mass, 1e-3);
  EXPECT_LE(worst_probability, 1e-3);
}

TEST(AoiRendererTest, FarRowCylinderIsPartlyHiddenByTheNearRow) {
  const scene::Scene demo = DemoScene();
  std::vector<scene::SceneObject> far_only;
  for (const scene::SceneObject& o : demo.objects()) {
    if (o.id != "a1" && o.id != "a3" && o.id != "a5") far_only.push_back(o);
  }
  AoiRenderer full(demo);
  AoiRenderer without_near_row(MakeScene(far_only));
  const Eigen::Vector3d eye(0, -0.25, 0.45);
  const std::size_t a2 = *full.AoiIndexOf("a2");
  const std::size_t a3 = *full.AoiIndexOf("a3");
  const std::size_t a2_alone = *without_near_row.AoiIndexOf("a2");
  // Look at a2's lower half (centre and below) and at its top.
  for (double z : {0.05, 0.1}) {
    const Eigen::Vector3d target(0.04, 0.4, z);
    const double visible = full.Render(eye, target - eye).mass[a2];
    const double unoccluded = without_near_row.Render(eye, target - eye).mass[a2_alone];
    EXPECT_GT(unoccluded, 0.5) << z;
    EXPECT_LT(visible, 0.5 * unoccluded) << z;
    EXPECT_GT(full.Render(eye, target - eye).probability[a3], 0.5) << z;
  }
  const Eigen::Vector3d top(0.04, 0.4, 0.19);
  EXPECT_GT(full.Render(eye, top - eye).probability[a2], 0.5);
}

TEST(AoiRendererTest, PosesMoveObjectsBetweenFrames) {
  AoiRenderer renderer(MakeScene({Box("a", ObjectKind::kPickable, {0, 1, 0}, {0.2, 0.2, 0.2})}));
  scene::Pose moved;
  moved.position = {1.0, 1.0, 0.0};
  renderer.SetPose(0, moved);
  EXPECT_EQ(renderer.Render(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY()).probability[0], 0.0);
  EXPECT_EQ(renderer.Render(Eigen::Vector3d::Zero(), {1, 1, 0}).probability[0], 1.0);
  // Turned 45° about z, the box's silhouette seen from the origin moves from
  // its front corner (6.3° off the y axis) to its side corner (8.0°).
  moved.position = {0.0, 1.0, 0.0};
  moved.orientation = Eigen::AngleAxisd(std::numbers::pi / 4, Eigen::Vector3d::UnitZ());
  renderer.SetPose(0, moved);
  const Eigen::Vector3d gaze(std::sin(7.5 * kDeg), std::cos(7.5 * kDeg), 0);
  EXPECT_NEAR(renderer.Render(Eigen::Vector3d::Zero(), gaze).mass[0], Phi(0.55), 0.03);
  renderer.ResetPoses();
  EXPECT_NEAR(renderer.Render(Eigen::Vector3d::Zero(), gaze).mass[0], Phi(-1.16), 0.03);
}

TEST(AoiRendererTest, RejectsNonFiniteOrZeroGaze) {
  AoiRenderer renderer(DemoScene());
  EXPECT_THROW(renderer.Render(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()), InputError);
  EXPECT_THROW(renderer.Render({0, std::nan(""), 0}, Eigen::Vector3d::UnitY()), InputError);
  try {
    renderer.Render(Eigen::Vector3d::Zero(), {0, INFINITY, 0});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "direction");
  }
}

}  // namespace
}  // namespace intentscope::gaze
