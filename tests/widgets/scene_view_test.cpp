// What the 3D view draws for the gaze: the ray's documented colours (white
// when valid, dashed grey when invalid) and the winning AOI's highlight.

#include <unistd.h>

#include <filesystem>

#include <QOpenGLWidget>
#include <QOpenGLWindow>
#include <QTest>
#include <gtest/gtest.h>

#include "tests/support/gui_test.h"
#include "tests/widgets/gui_test_support.h"
#include "tests/widgets/test_study.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/replay/trial_features.h"
#include "widgets/sceneview/scene_view.h"

namespace intentscope::widgets {
namespace {

enum class Tone { kWhite, kGrey, kOther };

/// The tone found in the 3×3 pixels around `at` (white wins over grey).
Tone ToneNear(const QImage& image, QPointF at) {
  Tone found = Tone::kOther;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const QPoint p(static_cast<int>(at.x()) + dx, static_cast<int>(at.y()) + dy);
      if (!image.rect().contains(p)) continue;
      const QColor c = image.pixelColor(p);
      if (c.red() > 225 && c.green() > 225 && c.blue() > 225) return Tone::kWhite;
      // The dashes are drawn opaque in (150, 150, 150); their edges blend.
      if (std::abs(c.red() - 150) < 20 && std::abs(c.green() - 150) < 20 && std::abs(c.blue() - 150) < 20)
        found = Tone::kGrey;
    }
  return found;
}

/// Tones at points every 5 mm along the ray of the current frame, from 10 cm
/// ahead of the eye up to `length` m.
std::map<Tone, int> TonesAlongGaze(SceneView& view, const study::GazeSample& gaze, double length) {
  const QImage image = view.grabFramebuffer();
  std::map<Tone, int> tones;
  for (double s = 0.10; s < length; s += 0.005) {
    const Eigen::Vector3d p = gaze.origin + s * gaze.direction.normalized();
    if (const auto at =
            view.project(QVector3D(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()))))
      ++tones[ToneNear(image, *at * image.devicePixelRatio())];
  }
  return tones;
}

class SceneViewTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { dir_ = new std::filesystem::path(testing::SaveTestStudy("sceneview")); }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*dir_);
    delete dir_;
  }
  static std::filesystem::path* dir_;
};
std::filesystem::path* SceneViewTest::dir_ = nullptr;

TEST_F(SceneViewTest, TheGazeRayIsWhiteWhenValidAndDashedGreyWhenInvalid) {
  INTENTSCOPE_REQUIRE_GL();
  MainWindow::Options options;
  options.restoreSession = false;
  MainWindow window(options);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ASSERT_TRUE(window.openStudyNow(QString::fromStdString(dir_->string())));
  ASSERT_TRUE(testing::WaitForAnalysis(*window.session()));
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.sceneView()->glReady(); }, 5000));
  const study::Trial& trial = *window.session()->trial();

  // t = 0.3 s: valid gaze from (0, −0.25, 0.45) at a3's centre, 0.68 m away.
  window.seek(0.3);
  const study::GazeSample valid = trial.gaze[window.sceneView()->frame()];
  ASSERT_TRUE(valid.valid);
  std::map<Tone, int> tones = TonesAlongGaze(*window.sceneView(), valid, 0.6);
  EXPECT_GT(tones[Tone::kWhite], 3 * (tones[Tone::kGrey] + tones[Tone::kOther]))
      << "white " << tones[Tone::kWhite] << ", grey " << tones[Tone::kGrey] << ", other " << tones[Tone::kOther];

  // t = 0.55 s: a blink; the held direction is drawn dashed grey, never white.
  window.seek(0.55);
  const study::GazeSample invalid = trial.gaze[window.sceneView()->frame()];
  ASSERT_FALSE(invalid.valid);
  tones = TonesAlongGaze(*window.sceneView(), invalid, 0.45);
  EXPECT_EQ(tones[Tone::kWhite], 0);
  EXPECT_GT(tones[Tone::kGrey], 10);
  EXPECT_GT(tones[Tone::kOther], 5);  // the gaps between the dashes
}

TEST_F(SceneViewTest, TheAoiHighlightIsTheWinningAoiWithItsValue) {
  MainWindow::Options options;
  options.restoreSession = false;
  MainWindow window(options);
  window.show();
  ASSERT_TRUE(window.openStudyNow(QString::fromStdString(dir_->string())));
  ASSERT_TRUE(testing::WaitForAnalysis(*window.session()));
  const TrialFeatures& features = *window.session()->features();
  const scene::Scene& scene = window.session()->study()->scene;
  int highlighted = 0;
  for (double t : {0.2, 0.4, 0.8, 1.5}) {
    window.seek(t);
    const std::size_t frame = window.sceneView()->frame();
    const std::optional<AoiHighlight> shown = window.sceneView()->aoiHighlight();
    const std::optional<AoiHighlight> expected = features.aoiWinnerAt(frame);
    ASSERT_EQ(shown.has_value(), expected.has_value()) << "t = " << t;
    if (!shown) continue;
    EXPECT_EQ(shown->sceneIndex, expected->sceneIndex);
    EXPECT_EQ(shown->probability, expected->probability);
    EXPECT_GT(shown->probability, 0.0);
    ++highlighted;
  }
  // The gaze fixates a3 before the grasp and b4 after it.
  EXPECT_GE(highlighted, 3);
  window.seek(0.2);
  ASSERT_TRUE(window.sceneView()->aoiHighlight().has_value());
  EXPECT_EQ(scene.object(window.sceneView()->aoiHighlight()->sceneIndex).id, "a3");
}

TEST(GlHostTest, AutoTakesTheWidgetUnlessTheRendererIsSoftwareAndTheVariableOverrides) {
  EXPECT_TRUE(isSoftwareRenderer("llvmpipe (LLVM 15.0.6, 256 bits)"));
  EXPECT_TRUE(isSoftwareRenderer("softpipe"));
  EXPECT_TRUE(isSoftwareRenderer("Google SwiftShader"));
  EXPECT_FALSE(isSoftwareRenderer("NVIDIA GeForce RTX 3080/PCIe/SSE2"));
  EXPECT_FALSE(isSoftwareRenderer("Mesa Intel(R) UHD Graphics 620 (KBL GT2)"));
  EXPECT_FALSE(isSoftwareRenderer("AMD Radeon RX 6800 (radeonsi, navi21, LLVM 15.0.6, DRM 3.49)"));

  const QByteArray saved = qgetenv("INTENTSCOPE_GL_HOST");
  qunsetenv("INTENTSCOPE_GL_HOST");
  const QString renderer = probeGlRenderer();
  const GlHost expected = renderer.isEmpty()             ? GlHost::kNone
                          : isSoftwareRenderer(renderer) ? GlHost::kNativeWindow
                                                         : GlHost::kWidget;
  EXPECT_EQ(resolveGlHost(GlHost::kAuto), expected) << "renderer: " << renderer.toStdString();
  qputenv("INTENTSCOPE_GL_HOST", "widget");
  EXPECT_EQ(resolveGlHost(GlHost::kAuto), GlHost::kWidget);
  qputenv("INTENTSCOPE_GL_HOST", "window");
  EXPECT_EQ(resolveGlHost(GlHost::kAuto), GlHost::kNativeWindow);
  EXPECT_EQ(resolveGlHost(GlHost::kWidget), GlHost::kWidget);  // an explicit request wins
  if (saved.isNull()) {
    qunsetenv("INTENTSCOPE_GL_HOST");
  } else {
    qputenv("INTENTSCOPE_GL_HOST", saved);
  }
}

/// Both GL surfaces (GlHost): the view is drawn on screen, the screenshot
/// shows it, and the playback keys work while the view has the focus.
class SceneHostTest : public SceneViewTest, public ::testing::WithParamInterface<GlHost> {};

TEST_P(SceneHostTest, ShowsTheSceneAndTakesThePlaybackKeys) {
  INTENTSCOPE_REQUIRE_GL();
  MainWindow::Options options;
  options.restoreSession = false;
  options.sceneHost = GetParam();
  MainWindow window(options);
  window.resize(1200, 800);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ASSERT_TRUE(window.openStudyNow(QString::fromStdString(dir_->string())));
  ASSERT_TRUE(testing::WaitForAnalysis(*window.session()));
  window.activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&window));
  SceneView* view = window.sceneView();
  ASSERT_EQ(view->host(), GetParam());
  ASSERT_TRUE(QTest::qWaitFor([&] { return view->glReady(); }, 5000)) << view->glError().toStdString();

  // The surface is the one asked for: a QOpenGLWidget, or a native child window.
  const QList<QOpenGLWindow*> windows = window.windowHandle()->findChildren<QOpenGLWindow*>();
  EXPECT_EQ(view->findChildren<QOpenGLWidget*>().size(), GetParam() == GlHost::kWidget ? 1 : 0);
  EXPECT_EQ(windows.size(), GetParam() == GlHost::kNativeWindow ? 1 : 0);

  window.seek(0.4);
  QTest::qWait(50);
  const QString file = QString::fromStdString(
      (std::filesystem::temp_directory_path() / ("intentscope-host-" + std::to_string(::getpid()) + ".png")).string());
  ASSERT_TRUE(window.saveScreenshot(file)) << window.lastError().toStdString();
  const QImage image(file);
  std::filesystem::remove(file.toStdString());
  ASSERT_FALSE(image.isNull());
  const QRect area(view->mapTo(&window, QPoint(0, 0)), view->size());
  EXPECT_GT(testing::GreyVariance(image, area), 100.0);  // a cleared GL area has variance 0

  // With the keyboard focus in the 3D view the main window's shortcuts
  // must still see the keys (for a native window they go to that window).
  window.seek(0.0);
  view->findChild<QWidget*>("sceneSurface")->setFocus();  // what a click does
  QWindow* target = window.windowHandle();
  if (GetParam() == GlHost::kNativeWindow) {
    ASSERT_EQ(windows.size(), 1);
    target = windows.front();
    ASSERT_TRUE(QTest::qWaitFor([&] { return QGuiApplication::focusWindow() == target; }, 2000))
        << "focus window: "
        << (QGuiApplication::focusWindow() ? QGuiApplication::focusWindow()->objectName().toStdString() : "none");
    QTest::keyClick(target, Qt::Key_Right);
  } else {
    ASSERT_TRUE(QTest::qWaitFor([&] { return view->findChild<QWidget*>("sceneSurface")->hasFocus(); }, 2000));
    QTest::keyClick(view->findChild<QWidget*>("sceneSurface"), Qt::Key_Right);
  }
  EXPECT_EQ(view->frame(), 1u);
  if (GetParam() == GlHost::kNativeWindow) {
    QTest::keyClick(target, Qt::Key_End);
  } else {
    QTest::keyClick(view->findChild<QWidget*>("sceneSurface"), Qt::Key_End);
  }
  EXPECT_NEAR(view->time(), testing::kTestTrialSeconds, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(BothSurfaces, SceneHostTest, ::testing::Values(GlHost::kWidget, GlHost::kNativeWindow),
                         [](const ::testing::TestParamInfo<GlHost>& surface) {
                           return surface.param == GlHost::kWidget ? "QOpenGLWidget" : "QOpenGLWindow";
                         });

}  // namespace
}  // namespace intentscope::widgets
