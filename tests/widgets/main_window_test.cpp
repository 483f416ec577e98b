#include "widgets/mainwindow/main_window.h"

#include <QMenuBar>
#include <QTest>
#include <gtest/gtest.h>

#include "tests/support/gui_test.h"
#include "widgets/sceneview/scene_view.h"
#include "widgets/timeline/timeline_view.h"

namespace intentscope::widgets {
namespace {

TEST(MainWindowTest, OpensWithMenusA3dViewAndATimeline) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));

  QStringList menus;
  for (QAction* a : window.menuBar()->actions()) menus << a->text().remove('&');
  EXPECT_TRUE(menus.contains("File")) << menus.join(",").toStdString();
  EXPECT_TRUE(menus.contains("View"));
  EXPECT_TRUE(menus.contains("Help"));
  ASSERT_NE(window.sceneView(), nullptr);
  ASSERT_NE(window.timeline(), nullptr);
  EXPECT_TRUE(window.sceneView()->isVisible());
  EXPECT_TRUE(window.timeline()->isVisible());
}

TEST(MainWindowTest, SceneViewGetsAnOpenGl33CoreContext) {
  INTENTSCOPE_REQUIRE_GL();
  MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  QTest::qWait(50);
  EXPECT_TRUE(window.sceneView()->glReady()) << window.sceneView()->glError().toStdString();
}

}  // namespace
}  // namespace intentscope::widgets
