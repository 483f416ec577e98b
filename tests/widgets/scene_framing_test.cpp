// How the 3D view frames the scene (docs/GUI.md "3D view", Camera, Labels,
// Motion overlay): the orbit camera's closed-form fit, every object and both
// grippers inside the view at two window sizes and after a resize, the
// participant's-eye view aimed at the table, the TPA cut of the spline
// ribbons, and labels that never cover each other.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <random>

#include <QAction>
#include <QOpenGLWidget>
#include <QOpenGLWindow>
#include <QWheelEvent>
#include <QTest>
#include <gtest/gtest.h>

#include "engine/sim/simulate.h"
#include "tests/support/gui_test.h"
#include "tests/support/shared_data.h"
#include "tests/widgets/gui_test_support.h"
#include "tests/widgets/test_study.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/replay/replay_session.h"
#include "widgets/sceneview/framing.h"
#include "widgets/sceneview/label_layer.h"
#include "widgets/sceneview/orbit_camera.h"
#include "widgets/sceneview/scene_view.h"

namespace intentscope::widgets {
namespace {

constexpr float kDegree = std::numbers::pi_v<float> / 180.0f;

/// Normalized device coordinates of `p` in a perspective view.
QVector3D Ndc(const QMatrix4x4& viewProjection, const QVector3D& p) {
  return (viewProjection * QVector4D(p, 1.0f)).toVector3DAffine();
}

TEST(OrbitCameraFrameTest, EveryPointLiesWithinTheFillAndTheTighterPairOfSidesTouches) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<float> coordinate(-0.6f, 0.6f);
  for (const auto& [yaw, pitch, aspect] : {std::tuple{0.0f, 38.0f, 0.78f}, std::tuple{30.0f, 60.0f, 1.6f},
                                           std::tuple{-120.0f, 10.0f, 1.0f}, std::tuple{200.0f, 85.0f, 0.5f}}) {
    std::vector<QVector3D> points;
    for (int i = 0; i < 50; ++i)
      points.emplace_back(coordinate(random), 0.4f + coordinate(random), 0.1f * coordinate(random));
    OrbitCamera camera;
    camera.orbit(-(yaw - camera.yaw()) / 0.3f, (pitch - camera.pitch()) / 0.3f);
    camera.frame(points, 45.0f, aspect, 0.9f);
    EXPECT_NEAR(camera.yaw(), yaw, 1e-3f);
    EXPECT_NEAR(camera.pitch(), pitch, 1e-3f);
    QMatrix4x4 projection;
    projection.perspective(45.0f, aspect, 0.01f, 20.0f);
    float widest = 0.0f, tallest = 0.0f;
    for (const QVector3D& p : points) {
      const QVector3D ndc = Ndc(projection * camera.view(), p);
      EXPECT_LE(std::abs(ndc.x()), 0.9f + 1e-4f) << "yaw " << yaw;
      EXPECT_LE(std::abs(ndc.y()), 0.9f + 1e-4f) << "yaw " << yaw;
      widest = std::max(widest, std::abs(ndc.x()));
      tallest = std::max(tallest, std::abs(ndc.y()));
    }
    EXPECT_NEAR(std::max(widest, tallest), 0.9f, 1e-4f) << "yaw " << yaw;
  }
}

TEST(FittingVerticalFovTest, IsTheClosedFormAngleOfTheOutermostPointClampedToItsRange) {
  // Camera at the origin looking along −z (identity view).
  const std::vector<QMatrix4x4> views{QMatrix4x4()};
  const float tan20 = std::tan(20.0f * kDegree);
  const std::vector<QVector3D> high{{0.0f, tan20, -1.0f}, {0.0f, 0.0f, 0.01f} /* behind: ignored */};
  EXPECT_NEAR(fittingVerticalFov(high, views, 1.0f, 0.8f, 10.0f, 120.0f), 2.0f * std::atan(tan20 / 0.8f) / kDegree,
              1e-3f);
  // A point 20° to the side in a view twice as wide as tall needs half the tangent vertically.
  const std::vector<QVector3D> side{{2.0f * tan20, 0.0f, -2.0f}};
  EXPECT_NEAR(fittingVerticalFov(side, views, 2.0f, 1.0f, 10.0f, 120.0f), 2.0f * std::atan(0.5f * tan20) / kDegree,
              1e-3f);
  EXPECT_EQ(fittingVerticalFov(high, views, 1.0f, 0.8f, 60.0f, 120.0f), 60.0f);
  EXPECT_EQ(fittingVerticalFov(high, views, 1.0f, 0.8f, 10.0f, 30.0f), 30.0f);
  EXPECT_EQ(fittingVerticalFov({}, views, 1.0f, 0.8f, 45.0f, 100.0f), 45.0f);
}

TEST(EyeElevationTest, IsTheMeanGazeElevationInTheHeadFrameAndTiltsTheHeadsView) {
  // The head turns 20° left and 10° down; the eyes look 30° further down in
  // the head, 5° to the left and to the right, and blink once.
  const Eigen::Quaterniond head = Eigen::AngleAxisd(20.0 * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(-10.0 * std::numbers::pi / 180.0, Eigen::Vector3d::UnitX());
  const auto inHead = [](double downDegrees, double leftDegrees) {
    return (Eigen::AngleAxisd(leftDegrees * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(-downDegrees * std::numbers::pi / 180.0, Eigen::Vector3d::UnitX()) *
            Eigen::Vector3d::UnitY())
        .eval();
  };
  study::Trial trial;
  for (int f = 0; f < 3; ++f) {
    trial.time.push_back(f / 120.0);
    trial.head.push_back({Eigen::Vector3d(0, -0.2, 0.5), head});
    study::GazeSample gaze;
    gaze.origin = Eigen::Vector3d(0.01, -0.25, 0.45);
    gaze.direction = head * inHead(30.0, f == 0 ? -5.0 : 5.0);
    gaze.valid = f < 2;  // frame 2 is a blink (its direction would be straight up)
    if (!gaze.valid) gaze.direction = Eigen::Vector3d::UnitZ();
    trial.gaze.push_back(gaze);
  }
  // Two unit vectors 30° down, ±5° aside: (∓sin 5° cos 30°, cos 5° cos 30°,
  // −sin 30°); their mean (0, cos 5° cos 30°, −sin 30°) lies atan2(sin 30°,
  // cos 5° cos 30°) = 30.0947° down.
  const double rad = std::numbers::pi / 180.0;
  const double down = std::atan2(std::sin(30 * rad), std::cos(5 * rad) * std::cos(30 * rad)) / rad;
  const float elevation = eyeElevationInHead(scene::Scene(), trial);
  EXPECT_NEAR(elevation, -down, 1e-4);

  // From the gaze origin when valid, else from the head; along head · Rx(elevation) · y.
  const EyePose valid = eyePoseAt(trial, 0, elevation), blink = eyePoseAt(trial, 2, elevation);
  EXPECT_NEAR((valid.eye - QVector3D(0.01f, -0.25f, 0.45f)).length(), 0.0f, 1e-6f);
  EXPECT_NEAR((blink.eye - QVector3D(0.0f, -0.2f, 0.5f)).length(), 0.0f, 1e-6f);
  const Eigen::Vector3d forward = head * inHead(down, 0.0);
  const Eigen::Vector3d up = head * Eigen::AngleAxisd(-down * rad, Eigen::Vector3d::UnitX()) * Eigen::Vector3d::UnitZ();
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(valid.forward[k], forward[k], 1e-5);
    EXPECT_NEAR(valid.up[k], up[k], 1e-5);
  }
  // The head does not roll here, so neither does the view: its right axis stays horizontal.
  EXPECT_NEAR(QVector3D::crossProduct(valid.forward, valid.up).z(), 0.0f, 1e-5f);
}

TEST(TargetPathOpacityTest, NothingBelowTheCutThenProportionalUpToOpaque) {
  EXPECT_EQ(targetPathOpacity(0.0), 0.0f);
  EXPECT_EQ(targetPathOpacity(0.0499), 0.0f);
  EXPECT_EQ(targetPathOpacity(std::nan("")), 0.0f);
  EXPECT_NEAR(targetPathOpacity(kMinDrawnTpa), 0.9f * kMinDrawnTpa / kOpaqueTpa, 1e-6f);
  EXPECT_NEAR(targetPathOpacity(0.15), 0.45f, 1e-6f);
  EXPECT_EQ(targetPathOpacity(kOpaqueTpa), 0.9f);
  EXPECT_EQ(targetPathOpacity(1.0), 0.9f);
}

TEST(PlaceLabelsTest, LaterLabelsGiveWayToEarlierOnesAndStayInTheView) {
  const QRectF view(0, 0, 400, 300);
  const SceneLabel first{"a4", QPointF(), Qt::white};
  const SceneLabel second{"AOI a4 0.83", QPointF(), Qt::green, true};
  const QPointF spot(100, 100), free(100, 60), outside(390, 100);
  const std::vector<SceneLabel> placed = placeLabels({{first, {spot}}, {second, {spot, outside, free}}}, view);
  ASSERT_EQ(placed.size(), 2u);
  EXPECT_EQ(placed[0].baseline, spot);
  EXPECT_EQ(placed[1].baseline, free);  // the spot is taken, the next candidate leaves the view
  EXPECT_FALSE(labelBounds(placed[0]).intersects(labelBounds(placed[1])));

  // Where every candidate collides, the one covering the least.
  const QRectF box = labelBounds({second.text, QPointF(), second.color, true});
  const QPointF half = spot + QPointF(0.5 * box.width(), 0);
  const std::vector<SceneLabel> crowded = placeLabels({{second, {spot}}, {second, {spot, half}}}, view);
  EXPECT_EQ(crowded[1].baseline, half);
}

/// The view's labels do not overlap and lie inside it.
void ExpectLabelsApart(const SceneView& view, const std::string& where) {
  const std::vector<SceneLabel> labels = view.labels();
  const QRectF area(QPointF(0, 0), QSizeF(view.size()));
  for (std::size_t i = 0; i < labels.size(); ++i) {
    EXPECT_TRUE(area.contains(labelBounds(labels[i]))) << where << ": " << labels[i].text.toStdString();
    for (std::size_t j = i + 1; j < labels.size(); ++j)
      EXPECT_FALSE(labelBounds(labels[i]).intersects(labelBounds(labels[j])))
          << where << ": '" << labels[i].text.toStdString() << "' covers '" << labels[j].text.toStdString() << "'";
  }
}

/// Every corner of every scene object's box (grippers included) at the
/// current frame, projected: all inside the view. Returns the fraction of
/// the view's width and height their bounding rectangle spans.
QSizeF ExpectEverythingInside(const SceneView& view, const scene::Scene& scene, const std::string& where) {
  double left = view.width(), right = 0, top = view.height(), bottom = 0;
  for (std::size_t i = 0; i < scene.size(); ++i) {
    const scene::SceneObject& object = scene.object(i);
    const QMatrix4x4 pose = objectPoseAt(scene, view.trial(), view.frame(), i);
    const Eigen::Vector3d half = 0.5 * object.shape.size;
    for (int corner = 0; corner < 8; ++corner) {
      const QVector3D p = pose.map(QVector3D(static_cast<float>(corner & 1 ? half.x() : -half.x()),
                                             static_cast<float>(corner & 2 ? half.y() : -half.y()),
                                             static_cast<float>(corner & 4 ? half.z() : -half.z())));
      const std::optional<QPointF> at = view.project(p);
      EXPECT_TRUE(at.has_value()) << where << ": " << object.id << " is far outside the view";
      if (!at) continue;
      EXPECT_TRUE(at->x() >= 0 && at->x() <= view.width() && at->y() >= 0 && at->y() <= view.height())
          << where << ": " << object.id << " corner " << corner << " at (" << at->x() << ", " << at->y() << ") outside "
          << view.width() << "×" << view.height();
      left = std::min(left, at->x());
      right = std::max(right, at->x());
      top = std::min(top, at->y());
      bottom = std::max(bottom, at->y());
    }
  }
  return {std::max(0.0, right - left) / view.width(), std::max(0.0, bottom - top) / view.height()};
}

class SceneFramingTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { dir_ = new std::filesystem::path(testing::SaveTestStudy("framing")); }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*dir_);
    delete dir_;
  }

  static std::unique_ptr<MainWindow> OpenWindow(QSize size) {
    MainWindow::Options options;
    options.restoreSession = false;
    auto window = std::make_unique<MainWindow>(options);
    window->resize(size);
    window->show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(window.get()));
    EXPECT_TRUE(window->openStudyNow(QString::fromStdString(dir_->string())));
    EXPECT_TRUE(testing::WaitForAnalysis(*window->session()));
    QTest::qWait(50);  // the layout settles
    return window;
  }

  /// Resizes the window and waits until the 3D view has its new size.
  static void Resize(MainWindow& window, QSize size) {
    const QSize before = window.sceneView()->size();
    window.resize(size);
    EXPECT_TRUE(QTest::qWaitFor([&] { return window.sceneView()->size() != before; }, 3000));
    QTest::qWait(20);
  }

  static std::filesystem::path* dir_;
};
std::filesystem::path* SceneFramingTest::dir_ = nullptr;

TEST_F(SceneFramingTest, EveryObjectAndBothGrippersAreInViewAtTwoWindowSizesAndAfterAResize) {
  for (const QSize size : {QSize(1600, 1000), QSize(1400, 860)}) {
    auto window = OpenWindow(size);
    SceneView& view = *window->sceneView();
    const scene::Scene& scene = window->session()->study()->scene;
    ASSERT_TRUE(view.autoFraming());
    for (double t : {0.0, 1.0, testing::kTestTrialSeconds}) {
      window->seek(t);
      const std::string where =
          std::to_string(size.width()) + "×" + std::to_string(size.height()) + " window, t = " + std::to_string(t);
      const QSizeF spanned = ExpectEverythingInside(view, scene, where);
      // Framed, not merely inside: the scene spans the binding extent (the
      // width, in the portrait 3D view of these windows) up to the margin.
      EXPECT_GT(std::max(spanned.width(), spanned.height()), 0.85) << where;
    }
  }

  // A resize re-frames: larger and smaller, both directions.
  auto window = OpenWindow(QSize(1600, 1000));
  SceneView& view = *window->sceneView();
  const scene::Scene& scene = window->session()->study()->scene;
  for (const QSize size : {QSize(1400, 860), QSize(1000, 900), QSize(1600, 700), QSize(1600, 1000)}) {
    Resize(*window, size);
    const std::string where = "resized to " + std::to_string(size.width()) + "×" + std::to_string(size.height());
    const QSizeF spanned = ExpectEverythingInside(view, scene, where);
    // (0.8: where the height binds, the labels above the objects take the rest.)
    EXPECT_GT(std::max(spanned.width(), spanned.height()), 0.8) << where;
  }
}

TEST_F(SceneFramingTest, ZoomingStopsTheAutoFramingAndFrameAllBringsItBack) {
  INTENTSCOPE_REQUIRE_GL();
  auto window = OpenWindow(QSize(1400, 860));
  SceneView& view = *window->sceneView();
  const scene::Scene& scene = window->session()->study()->scene;
  QAction* frameAll = window->findChild<QAction*>("frameAllAction");
  ASSERT_NE(frameAll, nullptr);
  EXPECT_EQ(frameAll->shortcut(), QKeySequence(Qt::Key_F));
  EXPECT_TRUE(window->actions().contains(frameAll));  // the key works with the 3D view focused

  // Five wheel notches on the GL surface, as the user turns the wheel.
  QObject* surface = view.host() == GlHost::kNativeWindow
                         ? static_cast<QObject*>(window->windowHandle()->findChild<QOpenGLWindow*>())
                         : static_cast<QObject*>(view.findChild<QOpenGLWidget*>());
  ASSERT_NE(surface, nullptr);
  const float framed = view.camera().distance();
  QWheelEvent wheel(QPointF(100, 100), view.mapToGlobal(QPointF(100, 100)), QPoint(), QPoint(0, 5 * 120), Qt::NoButton,
                    Qt::NoModifier, Qt::NoScrollPhase, false);
  QCoreApplication::sendEvent(surface, &wheel);
  const float zoomed = view.camera().distance();
  EXPECT_LT(zoomed, 0.5f * framed);
  EXPECT_FALSE(view.autoFraming());
  // The view is the user's now: a resize keeps it.
  Resize(*window, QSize(1200, 800));
  EXPECT_EQ(view.camera().distance(), zoomed);

  frameAll->trigger();
  EXPECT_TRUE(view.autoFraming());
  const QSizeF spanned = ExpectEverythingInside(view, scene, "after Frame All");
  EXPECT_GT(std::max(spanned.width(), spanned.height()), 0.85);
}

/// The participant's-eye view of simulated trials, whose head turns only
/// part of each gaze shift (docs/SIMULATION.md): its centre ray meets the
/// table top, and every cylinder and coaster is inside it.
TEST(SceneEyeViewTest, TheCentreRayHitsTheTableAndEveryObjectIsInView) {
  sim::SimulationOptions options;
  options.scene = sim::LoadDefaultScene(testing::ResourceDir() / "scenes" / "pick-place-12.json");
  options.participants = 2;
  options.trials_per_block = 2;
  options.seed = 5;
  options.threads = 1;
  auto study = std::make_shared<const study::Study>(sim::SimulateStudy(options));
  const scene::Scene& scene = study->scene;
  const scene::SceneObject* table = nullptr;
  for (std::size_t i = 0; i < scene.size(); ++i)
    if (scene.object(i).kind == scene::ObjectKind::kOccluder) table = &scene.object(i);
  ASSERT_NE(table, nullptr);
  const Eigen::Vector3d tableMin = table->pose.position - 0.5 * table->shape.size;
  const Eigen::Vector3d tableMax = table->pose.position + 0.5 * table->shape.size;

  SceneView view(nullptr, GlHost::kNone);  // projection only: no GL needed
  view.resize(700, 900);
  view.setStudy(study);
  view.setCameraMode(SceneView::CameraMode::kParticipantEye);
  int trials = 0;
  for (const study::Participant& participant : study->participants)
    for (const study::Block& block : participant.blocks)
      for (const study::Trial& trial : block.trials) {
        view.setTrial(&trial);
        ++trials;
        EXPECT_GE(view.eyeFieldOfView(), 45.0f);
        EXPECT_LE(view.eyeFieldOfView(), 110.0f);
        for (std::size_t frame : {std::size_t{0}, trial.FrameCount() / 2, trial.FrameCount() - 1}) {
          view.setTime(trial.time[frame]);
          const std::string where = trial.info.id + " frame " + std::to_string(frame);
          const QMatrix4x4 inverse = view.viewProjection().inverted();
          const QVector3D near = inverse.map(QVector3D(0, 0, -1)), far = inverse.map(QVector3D(0, 0, 1));
          const QVector3D direction = (far - near).normalized();
          ASSERT_LT(direction.z(), -0.1f) << where << ": the view does not look down";
          const float s = (static_cast<float>(tableMax.z()) - near.z()) / direction.z();
          const QVector3D hit = near + s * direction;
          EXPECT_TRUE(hit.x() >= tableMin.x() && hit.x() <= tableMax.x() && hit.y() >= tableMin.y() &&
                      hit.y() <= tableMax.y())
              << where << ": the centre ray meets the table plane at (" << hit.x() << ", " << hit.y() << ")";
          // The head's own forward axis looks over the table: aiming is needed.
          if (frame == 0) {
            const Eigen::Vector3d headForward = trial.head[0].orientation * Eigen::Vector3d::UnitY();
            EXPECT_GT(headForward.z(), direction.z() + 0.1) << where;
          }
          for (std::size_t i = 0; i < scene.size(); ++i) {
            const scene::SceneObject& object = scene.object(i);
            if (object.kind != scene::ObjectKind::kPickable && object.kind != scene::ObjectKind::kPlaceable) continue;
            const QMatrix4x4 pose = objectPoseAt(scene, &trial, frame, i);
            const std::optional<QPointF> at = view.project(pose.map(QVector3D(0, 0, 0)));
            ASSERT_TRUE(at.has_value()) << where << ": " << object.id;
            EXPECT_TRUE(QRectF(0, 0, view.width(), view.height()).contains(*at)) << where << ": " << object.id;
          }
        }
      }
  EXPECT_EQ(trials, 16);
}

/// Changed pixels (any channel by more than 8) near the projected points of `path`.
int ChangedNear(const SceneView& view, const QImage& before, const QImage& after, const std::vector<QVector3D>& path) {
  int changed = 0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k)
    for (float s = 0.0f; s < 1.0f; s += 0.1f)
      if (const auto at = view.project(path[k] + s * (path[k + 1] - path[k]))) {
        const QPoint p = (*at * before.devicePixelRatio()).toPoint();
        for (int dy = -2; dy <= 2; ++dy)
          for (int dx = -2; dx <= 2; ++dx) {
            const QPoint q = p + QPoint(dx, dy);
            if (!before.rect().contains(q)) continue;
            const QColor a = before.pixelColor(q), b = after.pixelColor(q);
            if (std::abs(a.red() - b.red()) > 8 || std::abs(a.green() - b.green()) > 8 ||
                std::abs(a.blue() - b.blue()) > 8)
              ++changed;
          }
      }
  return changed;
}

TEST(SceneRibbonTest, SplinesBelowTheTpaCutAreNotDrawnAndFaintOnesFade) {
  INTENTSCOPE_REQUIRE_GL();
  auto study = std::make_shared<const study::Study>(testing::MakeTestStudy().study);
  SceneView view;
  view.resize(800, 700);
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  view.setStudy(study);
  view.setTrial(&study->participants[0].blocks[0].trials[0]);
  ASSERT_TRUE(QTest::qWaitFor([&] { return view.glReady(); }, 5000)) << view.glError().toStdString();
  const QImage bare = view.grabFramebuffer();

  // Three parallel splines across the table, 10 cm apart, 25 cm above it.
  const auto across = [](float y) {
    std::vector<QVector3D> points;
    for (int i = 0; i <= 7; ++i) points.emplace_back(-0.25f + 0.5f * static_cast<float>(i) / 7.0f, y, 0.25f);
    return points;
  };
  MotionOverlay overlay;
  overlay.targets = {{"b0", across(0.25f), 0.04}, {"b1", across(0.40f), 0.08}, {"b2", across(0.55f), 0.60}};
  view.setMotionOverlay(overlay);
  const QImage drawn = view.grabFramebuffer();
  const int below = ChangedNear(view, bare, drawn, overlay.targets[0].points);
  const int faint = ChangedNear(view, bare, drawn, overlay.targets[1].points);
  const int strong = ChangedNear(view, bare, drawn, overlay.targets[2].points);
  EXPECT_EQ(below, 0);
  EXPECT_GT(faint, 0);
  EXPECT_GT(strong, 3 * faint) << "faint " << faint << ", strong " << strong;
}

TEST_F(SceneFramingTest, LabelsNeverCoverEachOtherAndTheAoiLabelReplacesItsObjectsId) {
  for (const QSize size : {QSize(1600, 1000), QSize(1400, 860)}) {
    auto window = OpenWindow(size);
    SceneView& view = *window->sceneView();
    for (bool eye : {false, true}) {
      window->findChild<QAction*>("eyeViewAction")->setChecked(eye);
      int withAoi = 0;
      for (double t : {0.0, 0.2, 0.4, 0.8, 1.2, 1.5, 1.9}) {
        window->seek(t);
        const std::string where = std::to_string(size.width()) + "×" + std::to_string(size.height()) +
                                  (eye ? " eye view" : " orbit view") + ", t = " + std::to_string(t);
        ExpectLabelsApart(view, where);
        const std::vector<SceneLabel> labels = view.labels();
        if (const auto aoi = view.aoiHighlight()) {
          ++withAoi;
          const QString id = QString::fromStdString(window->session()->study()->scene.object(aoi->sceneIndex).id);
          EXPECT_EQ(std::count_if(labels.begin(), labels.end(),
                                  [&](const SceneLabel& l) { return l.text.startsWith("AOI " + id + " "); }),
                    1)
              << where;
          EXPECT_EQ(std::count_if(labels.begin(), labels.end(), [&](const SceneLabel& l) { return l.text == id; }), 0)
              << where;
        }
      }
      EXPECT_GE(withAoi, 4);
    }
  }
}

}  // namespace
}  // namespace intentscope::widgets
