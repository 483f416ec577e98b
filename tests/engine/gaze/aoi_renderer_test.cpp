#include "engine/gaze/aoi_renderer.h"

#include <cmath>
#include <iostream>
#include <map>
#include <numbers>
#include <random>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/common/input_error.h"
#include "engine/gaze/trial_poses.h"
#include "engine/scene/scene_json.h"
#include "engine/sim/layout.h"
#include "engine/sim/participant_model.h"
#include "engine/sim/simulate.h"
#include "tests/engine/gaze/brute_force_aoi.h"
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

// One participant of the simulated demo study (144 trials), simulated once.
const study::Study& DemoParticipant() {
  static const study::Study study = [] {
    sim::SimulationOptions options;
    options.scene = DemoScene();
    options.participants = 1;
    options.threads = 2;
    return sim::SimulateStudy(options);
  }();
  return study;
}

// Real frames: every `stride`-th frame with valid gaze of every trial of
// DemoParticipant(), each with the poses of that frame.
struct RecordedFrame {
  const study::Trial* trial;
  std::size_t index;
};
std::vector<RecordedFrame> RecordedFrames(std::size_t stride) {
  std::vector<RecordedFrame> frames;
  for (const auto& block : DemoParticipant().participants.at(0).blocks) {
    for (const study::Trial& t : block.trials) {
      for (std::size_t i = 0; i < t.FrameCount(); i += stride) {
        if (t.gaze[i].valid) frames.push_back({&t, i});
      }
    }
  }
  return frames;
}

TEST(AoiRendererTest, AoiOrderIsPickablesPlaceablesThenGrippers) {
  const AoiRenderer renderer(DemoScene());
  EXPECT_THAT(renderer.aoi_ids(), ::testing::ElementsAre("a0", "a1", "a2", "a3", "a4", "a5", "b0", "b1", "b2", "b3",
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
  EXPECT_NEAR(renderer.cap().cap_mass(), 1.0 - std::exp(-4.5), 1e-3);
  EXPECT_DOUBLE_EQ(f.probability[0], 1.0);
  EXPECT_NEAR(f.mass[0], renderer.cap().cap_mass(), 1e-12);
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
  AoiRenderer renderer(MakeScene({Box("hidden", ObjectKind::kPickable, {0, 2, 0}, {0.2, 0.2, 0.2}),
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
  EXPECT_NEAR(f.occluder_mass, renderer.cap().cap_mass(), 1e-12);
}

TEST(AoiRendererTest, GazeIntoEmptySpaceGivesAllZeros) {
  AoiRenderer renderer(DemoScene());
  const AoiFrame f = renderer.Render({0, -0.25, 0.45}, {0, 0.2, 1});  // up, past the table
  EXPECT_EQ(Sum(f.probability), 0.0);
  EXPECT_EQ(Sum(f.mass), 0.0);
  EXPECT_NEAR(f.miss_mass, renderer.cap().cap_mass(), 1e-12);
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
  AoiRenderer renderer(MakeScene({Box("box", ObjectKind::kPickable, {1.0, 1.05, 0}, {2.0, 0.1, 2.0}),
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
  AoiRenderer exact(MakeScene({Cylinder("c", ObjectKind::kPickable, {0, 2, 0}, 0.5, 6.0),
                               Box("background", ObjectKind::kOccluder, {0, 5, 0}, {20, 0.1, 20})}),
                    options);
  options.shapes = AoiShapes::kBoundingBoxes;
  AoiRenderer boxes(MakeScene({Cylinder("c", ObjectKind::kPickable, {0, 2, 0}, 0.5, 6.0),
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

// Every value of every frame: masses, normalized values (also where little
// of the gaze lies on AOIs), occluder and miss mass. The integration is exact
// but for the Gauss–Legendre edge integrals, so "doubling the ray count" is
// doubling their nodes; measured ≤ 1e-8 (docs/AOI.md, "Accuracy").
TEST(AoiRendererTest, DoublingTheRayCountChangesNoValueByMoreThan1e3) {
  const scene::Scene scene = DemoScene();
  AoiOptions options;
  AoiRenderer base(scene, options);
  options.quadrature_steps *= 2;
  AoiRenderer doubled(scene, options);
  double worst = 0.0;
  std::size_t small_sums = 0;
  // Renders with both; the first frame's spans are copied before the second Render.
  auto compare = [&](const Eigen::Vector3d& eye, const Eigen::Vector3d& gaze) {
    const AoiFrame a = base.Render(eye, gaze);
    const std::vector<double> p(a.probability.begin(), a.probability.end());
    const std::vector<double> m(a.mass.begin(), a.mass.end());
    const double occluder = a.occluder_mass, miss = a.miss_mass;
    const AoiFrame b = doubled.Render(eye, gaze);
    for (std::size_t o = 0; o < base.aoi_count(); ++o) {
      worst = std::max({worst, std::abs(m[o] - b.mass[o]), std::abs(p[o] - b.probability[o])});
    }
    worst = std::max({worst, std::abs(occluder - b.occluder_mass), std::abs(miss - b.miss_mass)});
    const double sum = Sum(m);
    small_sums += sum > 0.0 && sum < 0.1;
  };
  // The scene's fixed cases: random points around every AOI from a seated eye.
  std::mt19937_64 rng(20240601);
  std::normal_distribution<double> jitter(0.0, 0.03);
  const Eigen::Vector3d eye(0.02, -0.25, 0.45);
  for (int rep = 0; rep < 15; ++rep) {
    for (std::size_t k = 0; k < base.aoi_count(); ++k) {
      const Eigen::Vector3d target =
          scene.object(base.aoi_scene_index(k)).pose.position + Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng));
      compare(eye, target - eye);
    }
  }
  // Real frames of the simulated study: moving hands, held cylinders.
  TrialPoses poses_a(scene), poses_b(scene);
  const study::Trial* bound = nullptr;
  std::size_t frames = 0;
  for (const RecordedFrame& f : RecordedFrames(25)) {
    if (f.trial != bound) {
      poses_a.Bind(*f.trial, &base);
      poses_b.Bind(*f.trial, &doubled);
      bound = f.trial;
    }
    poses_a.Apply(f.index, &base);
    poses_b.Apply(f.index, &doubled);
    compare(f.trial->gaze[f.index].origin, f.trial->gaze[f.index].direction);
    ++frames;
  }
  EXPECT_GT(frames, 2500u);
  EXPECT_GT(small_sums, 5u);  // frames where normalization magnifies errors are included
  EXPECT_LE(worst, 1e-3);
  EXPECT_LE(worst, 1e-6);  // what the quadrature actually achieves, with margin
}

// The renderer's exact integral against SPEC §4 taken literally (a dense
// grid of weighted rays, brute_force_aoi.h), on real frames of the simulated
// study and on a box interpenetrating a gripper.
void ExpectMatchesBruteForce(const scene::Scene& scene, AoiRenderer* renderer, const std::vector<scene::Pose>& poses,
                             const Eigen::Vector3d& eye, const Eigen::Vector3d& gaze, const std::string& what) {
  for (std::size_t j = 0; j < poses.size(); ++j) renderer->SetPose(j, poses[j]);
  const AoiFrame f = renderer->Render(eye, gaze);
  const std::vector<double> brute = testing::BruteForceMasses(scene, poses, renderer->cap(), eye, gaze, 800, 7);
  EXPECT_NEAR(f.miss_mass, brute[0], 1e-3) << what;
  double occluded = 0.0;
  for (std::size_t j = 0; j < scene.size(); ++j) {
    if (const auto k = renderer->AoiIndexOf(scene.object(j).id)) {
      EXPECT_NEAR(f.mass[*k], brute[j + 1], 1e-3) << what << " " << scene.object(j).id;
    } else {
      occluded += brute[j + 1];
    }
  }
  EXPECT_NEAR(f.occluder_mass, occluded, 1e-3) << what;
}

TEST(AoiRendererTest, AgreesWithBruteForceRayCasting) {
  const scene::Scene scene = DemoScene();
  AoiRenderer renderer(scene);
  TrialPoses poses(scene);
  const std::vector<RecordedFrame> frames = RecordedFrames(1);
  for (std::size_t n = 0; n < 12; ++n) {
    const RecordedFrame& f = frames[(n * 7919) % frames.size()];
    std::vector<scene::Pose> at(scene.size());
    for (std::size_t j = 0; j < scene.size(); ++j) at[j] = scene.object(j).pose;
    for (std::size_t c = 0; c < f.trial->object_ids.size(); ++c) {
      if (auto j = scene.IndexOf(f.trial->object_ids[c])) at[*j] = f.trial->ObjectPose(f.index, c);
    }
    for (Hand h : kBothHands) {
      if (f.trial->hand(h, f.index).valid) at[*scene.HandIndex(h)] = f.trial->hand(h, f.index).pose;
    }
    const study::GazeSample& g = f.trial->gaze[f.index];
    ExpectMatchesBruteForce(scene, &renderer, at, g.origin, g.direction,
                            f.trial->info.id + " frame " + std::to_string(f.index));
  }
}

TEST(AoiRendererTest, InterpenetratingObjectsMatchBruteForce) {
  // A tilted cylinder box through a gripper box, in front of a wall.
  scene::SceneObject gripper = Box("gripper", ObjectKind::kHand, {0.03, 1.0, 0.05}, {0.08, 0.08, 0.14});
  gripper.hand = Hand::kRight;
  const scene::Scene scene = MakeScene({Box("wall", ObjectKind::kOccluder, {0, 1.5, 0}, {3, 0.1, 3}),
                                        Box("held", ObjectKind::kPickable, {0, 1, 0}, {0.1, 0.1, 0.2}), gripper});
  AoiRenderer renderer(scene);
  std::vector<scene::Pose> poses(3);
  for (std::size_t j = 0; j < 3; ++j) poses[j] = scene.object(j).pose;
  // Axis-aligned first (parallel edges: a degenerate case of the overlap
  // test), then both turned.
  for (bool turned : {false, true}) {
    if (turned) {
      poses[1].orientation = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 0.3, 0.2).normalized());
      poses[2].orientation = Eigen::AngleAxisd(-0.3, Eigen::Vector3d(0.2, 1, 0.5).normalized());
    }
    for (const Eigen::Vector3d& target : {Eigen::Vector3d(0.03, 0.98, 0.05), Eigen::Vector3d(0.0, 1.0, 0.1),
                                          Eigen::Vector3d(0.06, 0.98, 0.0), Eigen::Vector3d(-0.04, 1.0, 0.09)}) {
      const Eigen::Vector3d eye(0.1, 0, 0.3);
      ExpectMatchesBruteForce(scene, &renderer, poses, eye, target - eye,
                              std::string(turned ? "turned" : "aligned") + ", gaze at " + std::to_string(target.x()) +
                                  ", " + std::to_string(target.z()));
    }
  }
}

// A gap of 0.05σ between two front boxes, 0.4σ from the gaze, shows the box
// behind with the Gaussian mass of that strip of the cap — far thinner than
// the 0.13σ cells a sampled grid of 2116 rays would need to see it.
TEST(AoiRendererTest, SliverNarrowerThanASampleSpacingGetsItsMass) {
  const double sigma = kDeg;
  const double a = 0.4 * sigma, w = 0.05 * sigma;  // m at 1 m
  AoiRenderer renderer(MakeScene({Box("left", ObjectKind::kOccluder, {a - 1.0, 1.0, 0}, {2.0, 0.002, 2.0}),
                                  Box("right", ObjectKind::kOccluder, {a + w + 1.0, 1.0, 0}, {2.0, 0.002, 2.0}),
                                  Box("behind", ObjectKind::kPickable, {0, 2.0, 0}, {4.0, 0.1, 4.0})}));
  const AoiFrame f = renderer.Render(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY());
  // The gap on the tangent plane: from the left box's front corner to the
  // right box's back corner; its mass by area quadrature over the cap.
  const GaussianCap& cap = renderer.cap();
  const double x0 = a / 0.999, x1 = (a + w) / 1.001, l = cap.half_width();
  double expected = 0.0;
  constexpr int kSteps = 400;
  for (int i = 0; i < kSteps; ++i) {
    const double x = x0 + (i + 0.5) * (x1 - x0) / kSteps;
    const double c = std::sqrt(l * l - x * x);
    for (int j = 0; j < kSteps; ++j) {
      const double t = (j + 0.5) / kSteps;  // y = −c cos(πt): dense near the rim
      const double y = -c * std::cos(std::numbers::pi * t);
      expected +=
          cap.Density(x, y) * c * std::numbers::pi * std::sin(std::numbers::pi * t) / kSteps * (x1 - x0) / kSteps;
    }
  }
  EXPECT_GT(expected, 0.015);
  EXPECT_NEAR(f.mass[0], expected, 1e-6);
  EXPECT_DOUBLE_EQ(f.probability[0], 1.0);
  EXPECT_NEAR(f.mass[0] + f.occluder_mass, cap.cap_mass(), 1e-12);
}

// The demo scene without the near-row cylinders: what the far row shows
// when nothing stands in front of it.
scene::Scene WithoutNearRow(const scene::Scene& demo) {
  std::vector<scene::SceneObject> kept;
  for (const scene::SceneObject& o : demo.objects()) {
    if (o.id != "a1" && o.id != "a3" && o.id != "a5") kept.push_back(o);
  }
  return MakeScene(kept);
}

TEST(AoiRendererTest, FarRowCylinderIsPartlyHiddenByTheNearRow) {
  const scene::Scene demo = DemoScene();
  AoiRenderer full(demo);
  AoiRenderer without_near_row(WithoutNearRow(demo));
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

// The same from every simulated participant's eye (its eye height is chosen
// so that the near row hides about the lower half of the far row, SPEC §1):
// gazes spread over the front of a far-row cylinder (a 5 × 5 grid across its
// width and height) put part of their mass on it behind the near row — at
// least a fifth hidden, at least a twentieth visible. Measured so, a4 is the
// most hidden (≈ 0.9 with boxes: from a central eye it lines up behind a5,
// the far row being shifted 4 cm to the right), a0 the least (≈ 0.6).
TEST(AoiRendererTest, FarRowIsPartlyHiddenFromEachSimulatedParticipantsEye) {
  const scene::Scene demo = DemoScene();
  AoiRenderer full(demo);
  AoiRenderer without_near_row(WithoutNearRow(demo));
  const sim::SceneLayout layout = sim::AnalyzeScene(demo);
  std::map<std::string, double> mean;
  for (int participant = 0; participant < 10; ++participant) {
    const Eigen::Vector3d eye = sim::DrawParticipant(layout, sim::kDefaultSeed, participant).eye;
    for (const char* id : {"a0", "a2", "a4"}) {
      const Eigen::Vector3d base = demo.object(*demo.IndexOf(id)).pose.position - Eigen::Vector3d(0, 0, 0.1);
      double visible = 0.0, unoccluded = 0.0;
      for (double x : {-0.04, -0.02, 0.0, 0.02, 0.04}) {
        for (double z : {0.02, 0.06, 0.10, 0.14, 0.18}) {
          const Eigen::Vector3d target = base + Eigen::Vector3d(x, -std::sqrt(0.05 * 0.05 - x * x), z);
          visible += full.Render(eye, target - eye).mass[*full.AoiIndexOf(id)];
          unoccluded += without_near_row.Render(eye, target - eye).mass[*without_near_row.AoiIndexOf(id)];
        }
      }
      const double hidden = 1.0 - visible / unoccluded;
      EXPECT_THAT(hidden, ::testing::AllOf(::testing::Gt(0.2), ::testing::Lt(0.95)))
          << id << " from participant " << participant + 1 << "'s eye " << eye.transpose();
      mean[id] += hidden / 10.0;
    }
  }
  std::cout << fmt::format(
      "[ AOI      ] hidden from the participants' eyes (mean of 10): a0 {:.2f}, a2 {:.2f}, a4 {:.2f}\n", mean["a0"],
      mean["a2"], mean["a4"]);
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
