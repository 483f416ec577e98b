// What the 3D view draws for the gaze: the ray's documented colours (white
// when valid, dashed grey when invalid) and the winning AOI's highlight.

#include <QTest>
#include <QOpenGLWindow>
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
    if (const auto at = view.project(QVector3D(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                               static_cast<float>(p.z()))))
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
  EXPECT_GT(tones[Tone::kWhite], 3 * (tones[Tone::kGrey] + tones[Tone::kOther])) << "white " << tones[Tone::kWhite]
      << ", grey " << tones[Tone::kGrey] << ", other " << tones[Tone::kOther];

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

TEST_F(SceneViewTest, PlaybackKeysWorkWhileThe3dViewHasFocus) {
  INTENTSCOPE_REQUIRE_GL();
  MainWindow::Options options;
  options.restoreSession = false;
  MainWindow window(options);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ASSERT_TRUE(window.openStudyNow(QString::fromStdString(dir_->string())));
  window.activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&window));
  // The 3D view is a native child window; with the keyboard focus in it the
  // main window's shortcuts must still see the keys.
  const QList<QOpenGLWindow*> children = window.windowHandle()->findChildren<QOpenGLWindow*>();
  ASSERT_EQ(children.size(), 1);
  QWindow* scene = children.front();
  window.sceneView()->findChild<QWidget*>("sceneWindowContainer")->setFocus();  // what a click does
  ASSERT_TRUE(QTest::qWaitFor([&] { return QGuiApplication::focusWindow() == scene; }, 2000))
      << "focus window: " << (QGuiApplication::focusWindow() ? QGuiApplication::focusWindow()->objectName().toStdString() : "none");
  QTest::keyClick(scene, Qt::Key_Right);
  EXPECT_EQ(window.sceneView()->frame(), 1u);
  QTest::keyClick(scene, Qt::Key_End);
  EXPECT_NEAR(window.sceneView()->time(), testing::kTestTrialSeconds, 1e-9);
}

}  // namespace
}  // namespace intentscope::widgets
