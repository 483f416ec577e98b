#include "widgets/mainwindow/main_window.h"

#include <unistd.h>

#include <QAction>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QImage>
#include <QSignalSpy>
#include <QDataStream>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLineSeries>
#include <QMenuBar>
#include <QMessageBox>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeView>
#include <gtest/gtest.h>

#include "engine/sim/demo_study.h"
#include "tests/support/gui_test.h"
#include "tests/support/shared_data.h"
#include "tests/widgets/gui_test_support.h"
#include "tests/widgets/test_study.h"
#include "widgets/intent/model_files.h"
#include "widgets/intent/model_trainer.h"
#include "widgets/mainwindow/model_controller.h"
#include "widgets/playback/playback_bar.h"
#include "widgets/playback/playback_clock.h"
#include "widgets/replay/replay_session.h"
#include "widgets/sceneview/scene_view.h"
#include "widgets/study/study_browser.h"
#include "widgets/timeline/likelihood_model.h"
#include "widgets/timeline/segment_model.h"
#include "widgets/timeline/timeline_panel.h"

namespace intentscope::widgets {
namespace {

const auto* const kSettingsEnvironment = ::testing::AddGlobalTestEnvironment(new testing::IsolatedSettings);

MainWindow::Options TestOptions() {
  MainWindow::Options options;
  options.restoreSession = false;
  options.errorDialogs = true;  // dialogs are non-blocking; tests close them
  return options;
}

class MainWindowTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { study_dir_ = new std::filesystem::path(testing::SaveTestStudy("gui")); }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*study_dir_);
    delete study_dir_;
  }
  QString studyDir() const { return QString::fromStdString(study_dir_->string()); }

  /// A shown window with the test study open on its first trial.
  std::unique_ptr<MainWindow> OpenWindow() {
    auto window = std::make_unique<MainWindow>(TestOptions());
    window->show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(window.get()));
    EXPECT_TRUE(window->openStudyNow(studyDir())) << window->lastError().toStdString();
    EXPECT_TRUE(testing::WaitForAnalysis(*window->session()));
    window->activateWindow();
    (void)QTest::qWaitForWindowActive(window.get(), 2000);
    window->setFocus();
    return window;
  }

  /// Every view shows time `t`: the clock, the 3D view and every plot's cursor.
  static void ExpectSynchronized(MainWindow& window, double t) {
    EXPECT_NEAR(window.session()->clock()->time(), t, 1e-9);
    EXPECT_NEAR(window.sceneView()->time(), t, 1e-9);
    for (TimelinePlot* plot : window.timelines()->plots())
      EXPECT_NEAR(plot->cursorTime(), t, 1e-9) << plot->objectName().toStdString();
  }

  static std::filesystem::path* study_dir_;
};

std::filesystem::path* MainWindowTest::study_dir_ = nullptr;

TEST_F(MainWindowTest, HasMenusDocksA3dViewTimelinesAndAPlaybackBar) {
  MainWindow window(TestOptions());
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  QStringList menus;
  for (QAction* a : window.menuBar()->actions()) menus << a->text().remove('&');
  EXPECT_EQ(menus, QStringList({"File", "Edit", "Labels", "View", "Model", "Analysis", "Playback", "Help"}));
  EXPECT_TRUE(window.sceneView()->isVisible());
  EXPECT_TRUE(window.timelines()->isVisible());
  EXPECT_TRUE(window.studyBrowser()->isVisible());
  EXPECT_TRUE(window.playbackBar()->isVisible());
  EXPECT_EQ(window.timelines()->plots().size(), TimelinePanel::kPlotCount);
  // The application icon (resources/icons/intentscope.svg) renders: the SVG
  // icon engine is there and the file is compiled in.
  const QImage icon = window.windowIcon().pixmap(64, 64).toImage();
  ASSERT_FALSE(icon.isNull());
  EXPECT_NE(icon.pixelColor(32, 32), icon.pixelColor(0, 0)) << "a blank icon";
}

TEST_F(MainWindowTest, OpeningAStudyFillsTheBrowserAndSelectsTheFirstTrial) {
  auto window = OpenWindow();
  QTreeView* tree = window->studyBrowser()->tree();
  ASSERT_EQ(tree->model()->rowCount(), 1);
  ASSERT_NE(window->session()->trial(), nullptr);
  EXPECT_EQ(window->session()->trial()->info.id, testing::kFirstTestTrial);
  EXPECT_EQ(window->sceneView()->trial(), window->session()->trial());
  // The default labels of the trial (pick, place) are drawn under every plot.
  EXPECT_EQ(window->session()->segments()->rowCount(), 2);
  for (TimelinePlot* plot : window->timelines()->plots()) EXPECT_EQ(plot->segmentCount(), 2);
  // Without an intention model the log-likelihood plot shows the 0 threshold only.
  EXPECT_EQ(window->timelines()->plot(TimelinePanel::kLikelihood)->threshold().value_or(-1.0), 0.0);
}

TEST_F(MainWindowTest, SelectingATrialInTheBrowserReplaysIt) {
  auto window = OpenWindow();
  QTreeView* tree = window->studyBrowser()->tree();
  const QModelIndex participant = tree->model()->index(0, 0);
  const QModelIndex leftBlock = tree->model()->index(1, 0, participant);
  const QModelIndex trial = tree->model()->index(1, 0, leftBlock);
  tree->expand(participant);
  tree->expand(leftBlock);
  tree->scrollTo(trial);
  const QRect rect = tree->visualRect(trial);
  ASSERT_TRUE(rect.isValid());
  QTest::mouseClick(tree->viewport(), Qt::LeftButton, {}, rect.center());
  ASSERT_NE(window->session()->trial(), nullptr);
  EXPECT_EQ(window->session()->trial()->info.id, "P01-left-01");
  EXPECT_EQ(window->sceneView()->trial()->info.id, "P01-left-01");
  ExpectSynchronized(*window, 0.0);
  EXPECT_TRUE(window->selectTrial("P01-right-01"));
  EXPECT_EQ(window->session()->trial()->info.id, "P01-right-01");
}

TEST_F(MainWindowTest, PlaysInRealTimeAndKeepsEveryViewOnTheCursor) {
  INTENTSCOPE_REQUIRE_GL();  // without OpenGL the 3D view's failure dialog comes first
  auto window = OpenWindow();
  PlaybackClock* clock = window->session()->clock();
  QElapsedTimer wall;
  QTest::keyClick(window.get(), Qt::Key_Space);
  wall.start();
  ASSERT_TRUE(clock->isPlaying());
  QTest::qWait(300);
  QTest::keyClick(window.get(), Qt::Key_Space);
  const double elapsed = static_cast<double>(wall.elapsed()) / 1000.0;
  EXPECT_FALSE(clock->isPlaying());
  // Driven by the wall clock: the replay advanced by the elapsed time at 1×.
  EXPECT_GT(clock->time(), 0.25);
  EXPECT_LE(clock->time(), elapsed + 0.02);
  ExpectSynchronized(*window, clock->time());
}

TEST_F(MainWindowTest, KeysStepFramesHundredMillisecondsAndJumpToTheEnds) {
  INTENTSCOPE_REQUIRE_GL();  // without OpenGL the 3D view's failure dialog comes first
  auto window = OpenWindow();
  PlaybackClock* clock = window->session()->clock();
  const study::Trial* trial = window->session()->trial();
  QTest::keyClick(window.get(), Qt::Key_Right);
  ExpectSynchronized(*window, trial->time[1]);
  EXPECT_EQ(window->sceneView()->frame(), 1u);
  QTest::keyClick(window.get(), Qt::Key_Right, Qt::ShiftModifier);
  EXPECT_NEAR(clock->time(), trial->time[1] + 0.1, 1e-9);
  QTest::keyClick(window.get(), Qt::Key_Left);
  EXPECT_EQ(window->sceneView()->frame(), 12u);  // frame 13 (t = 0.1083) back by one
  QTest::keyClick(window.get(), Qt::Key_End);
  ExpectSynchronized(*window, testing::kTestTrialSeconds);
  QTest::keyClick(window.get(), Qt::Key_Left, Qt::ShiftModifier);
  EXPECT_NEAR(clock->time(), testing::kTestTrialSeconds - 0.1, 1e-9);
  QTest::keyClick(window.get(), Qt::Key_Home);
  ExpectSynchronized(*window, 0.0);
}

TEST_F(MainWindowTest, ScrubbingTheSliderAndClickingAPlotSeek) {
  auto window = OpenWindow();
  QSlider* slider = window->playbackBar()->slider();
  slider->setValue(1250);  // milliseconds
  ExpectSynchronized(*window, 1.25);
  EXPECT_EQ(window->sceneView()->frame(), 150u);

  TimelinePlot* plot = window->timelines()->plot(TimelinePanel::kGs);
  QTest::mouseClick(plot->viewport(), Qt::LeftButton, {}, plot->positionOfTime(0.5));
  const double t = window->session()->clock()->time();
  EXPECT_NEAR(t, 0.5, 0.03);  // a pixel is ~5 ms here
  ExpectSynchronized(*window, t);
  EXPECT_EQ(slider->value(), static_cast<int>(std::lround(t * 1000)));
}

TEST_F(MainWindowTest, SpeedBoxSetsTheReplaySpeedWithinItsRange) {
  auto window = OpenWindow();
  QDoubleSpinBox* speed = window->playbackBar()->speedBox();
  speed->setValue(2.5);
  EXPECT_DOUBLE_EQ(window->session()->clock()->speed(), 2.5);
  speed->setValue(9.0);
  EXPECT_DOUBLE_EQ(window->session()->clock()->speed(), 4.0);
  speed->setValue(0.0);
  EXPECT_NEAR(window->session()->clock()->speed(), 0.1, 1e-12);
}

TEST_F(MainWindowTest, ScreenshotShowsTheSceneInThe3dArea) {
  INTENTSCOPE_REQUIRE_GL();
  auto window = OpenWindow();
  QTest::qWait(50);
  ASSERT_TRUE(window->sceneView()->glReady()) << window->sceneView()->glError().toStdString();
  window->seek(0.4);
  const QString file = QString::fromStdString(
      (std::filesystem::temp_directory_path() / ("intentscope-shot-" + std::to_string(::getpid()) + ".png")).string());
  ASSERT_TRUE(window->saveScreenshot(file)) << window->lastError().toStdString();
  QImage image(file);
  ASSERT_FALSE(image.isNull());
  const QRect scene(window->sceneView()->mapTo(window.get(), QPoint(0, 0)), window->sceneView()->size());
  // A blank (cleared) GL area has variance 0; the table, cylinders and coasters give plenty.
  EXPECT_GT(testing::GreyVariance(image, scene), 100.0);
  std::filesystem::remove(file.toStdString());
}

TEST_F(MainWindowTest, ParticipantsEyeViewChangesTheCamera) {
  INTENTSCOPE_REQUIRE_GL();
  auto window = OpenWindow();
  window->seek(0.3);
  const QImage orbit = window->sceneView()->grabFramebuffer();
  window->findChild<QAction*>("eyeViewAction")->setChecked(true);
  EXPECT_EQ(window->sceneView()->cameraMode(), SceneView::CameraMode::kParticipantEye);
  const QImage eye = window->sceneView()->grabFramebuffer();
  EXPECT_NE(orbit, eye);
  EXPECT_GT(testing::GreyVariance(eye, eye.rect()), 100.0);
}

TEST_F(MainWindowTest, AnUnreadableStudyIsReportedInADialogNamingIt) {
  INTENTSCOPE_REQUIRE_GL();  // without OpenGL the 3D view's failure dialog comes first
  MainWindow window(TestOptions());
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  const std::filesystem::path bad =
      std::filesystem::temp_directory_path() / ("intentscope-bad-" + std::to_string(::getpid()));
  std::filesystem::create_directories(bad);
  {
    std::FILE* f = std::fopen((bad / "study.json").c_str(), "w");
    std::fputs("{ \"schema_version\": 1, \"name\": ", f);
    std::fclose(f);
  }
  EXPECT_FALSE(window.openStudyNow(QString::fromStdString(bad.string())));
  EXPECT_TRUE(window.lastError().contains("study.json")) << window.lastError().toStdString();
  auto* dialog = window.findChild<QMessageBox*>("errorDialog");
  ASSERT_NE(dialog, nullptr);
  EXPECT_TRUE(dialog->text().contains("study.json"));
  dialog->close();
  EXPECT_EQ(window.session()->study(), nullptr);  // nothing half-loaded
  std::filesystem::remove_all(bad);
}

TEST_F(MainWindowTest, OpensAStudyOffTheGuiThread) {
  MainWindow window(TestOptions());
  window.show();
  QSignalSpy opened(&window, &MainWindow::studyOpened);
  window.openStudy(studyDir());
  ASSERT_TRUE(opened.wait(10000));
  ASSERT_NE(window.session()->trial(), nullptr);
}

TEST_F(MainWindowTest, AMissingMeshIsReportedAndTheGripperKept) {
  INTENTSCOPE_REQUIRE_GL();  // without OpenGL the 3D view's failure dialog comes first
  auto window = OpenWindow();
  const std::size_t triangles = window->sceneView()->gripperMesh().triangleCount();
  EXPECT_FALSE(window->loadGripperMesh("/nonexistent/hand.stl"));
  EXPECT_TRUE(window->lastError().contains("/nonexistent/hand.stl"));
  EXPECT_EQ(window->sceneView()->gripperMesh().triangleCount(), triangles);
  // reportError opens the dialog before loadGripperMesh returns: it is always there.
  auto* dialog = window->findChild<QMessageBox*>("errorDialog");
  ASSERT_NE(dialog, nullptr);
  EXPECT_TRUE(dialog->text().contains("/nonexistent/hand.stl")) << dialog->text().toStdString();
  dialog->close();
}

/// Writes a glTF 2.0 tetrahedron (unit legs along x, y and z) with its buffer
/// embedded as a base64 data: URI, so the one file is the whole mesh.
QString WriteTetrahedronGltf(const QString& dir) {
  QByteArray buffer;
  QDataStream out(&buffer, QIODevice::WriteOnly);
  out.setByteOrder(QDataStream::LittleEndian);  // glTF buffers are little-endian
  out.setFloatingPointPrecision(QDataStream::SinglePrecision);
  for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f}) out << v;          // 48 bytes
  for (quint16 i : std::initializer_list<quint16>{0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3}) out << i;  // 24 bytes
  const QString json = QStringLiteral(R"({
  "asset": {"version": "2.0"},
  "scene": 0,
  "scenes": [{"nodes": [0]}],
  "nodes": [{"mesh": 0}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "mode": 4}]}],
  "buffers": [{"byteLength": %1, "uri": "data:application/octet-stream;base64,%2"}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48, "target": 34962},
                  {"buffer": 0, "byteOffset": 48, "byteLength": 24, "target": 34963}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                 "min": [0, 0, 0], "max": [1, 1, 1]},
                {"bufferView": 1, "componentType": 5123, "count": 12, "type": "SCALAR"}]
})")
                           .arg(buffer.size())
                           .arg(QString::fromLatin1(buffer.toBase64()));
  const QString file = QDir(dir).filePath("tetrahedron.gltf");
  QFile f(file);
  EXPECT_TRUE(f.open(QIODevice::WriteOnly)) << file.toStdString();
  f.write(json.toUtf8());
  return file;
}

TEST_F(MainWindowTest, LoadsAGltfGripperMeshAndDrawsIt) {
  INTENTSCOPE_REQUIRE_GL();
  auto window = OpenWindow();
  ASSERT_TRUE(QTest::qWaitFor([&] { return window->sceneView()->glReady(); }, 5000))
      << window->sceneView()->glError().toStdString();
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString file = WriteTetrahedronGltf(dir.path());
  // The empty mesh draws no gripper: the reference for "the gripper shows".
  window->sceneView()->setGripperMesh(Mesh{});
  const QImage empty = window->sceneView()->grabFramebuffer();
  // File → Load Gripper Mesh… and --gripper-mesh both end in loadGripperMesh.
  ASSERT_TRUE(window->loadGripperMesh(file)) << window->lastError().toStdString();
  const Mesh& mesh = window->sceneView()->gripperMesh();
  EXPECT_EQ(mesh.triangleCount(), 4u);
  // Fitted to the 0.14 m gripper box (the tetrahedron is 1 m along each axis).
  const QVector3D extent = mesh.boundsMax() - mesh.boundsMin();
  EXPECT_NEAR(extent.x(), 0.14f, 1e-5f);
  EXPECT_NEAR(extent.z(), 0.14f, 1e-5f);
  const QImage tetrahedron = window->sceneView()->grabFramebuffer();
  int changed = 0;
  for (int y = 0; y < empty.height(); ++y)
    for (int x = 0; x < empty.width(); ++x) changed += empty.pixel(x, y) != tetrahedron.pixel(x, y);
  EXPECT_GT(changed, 100) << "the glTF gripper did not show";
}

TEST_F(MainWindowTest, RestoresTheDockLayoutOnTheNextLaunch) {
  QSettings().clear();  // no saved layout: both docks start docked and shown
  MainWindow::Options persistent;
  persistent.restoreSession = true;
  persistent.reopenLastStudy = false;  // the layout alone; no study, no demo study
  {
    MainWindow first(persistent);
    first.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&first));
    auto* browser = first.findChild<QDockWidget*>("studyDock");
    auto* timelines = first.findChild<QDockWidget*>("timelineDock");
    ASSERT_NE(browser, nullptr);
    ASSERT_NE(timelines, nullptr);
    ASSERT_TRUE(browser->isVisible());
    ASSERT_FALSE(timelines->isFloating());
    browser->toggleViewAction()->trigger();  // View → Study
    timelines->setFloating(true);
    ASSERT_FALSE(browser->isVisible());
    first.close();  // saves the layout
  }
  MainWindow second(persistent);
  second.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&second));
  auto* browser = second.findChild<QDockWidget*>("studyDock");
  auto* timelines = second.findChild<QDockWidget*>("timelineDock");
  ASSERT_NE(browser, nullptr);
  ASSERT_NE(timelines, nullptr);
  EXPECT_FALSE(browser->isVisible());
  EXPECT_FALSE(browser->toggleViewAction()->isChecked());
  EXPECT_TRUE(timelines->isFloating());
  EXPECT_TRUE(timelines->isVisible());
  second.close();
  QSettings().clear();  // the hidden browser must not reach later tests
}

TEST_F(MainWindowTest, RestoresTheLastStudyTrialAndLayoutFromSettings) {
  MainWindow::Options persistent;
  persistent.restoreSession = true;
  {
    AppSettings seeded;  // not a first launch: no demo study
    seeded.recentStudies = {studyDir()};
    seeded.save();
  }
  {
    MainWindow first(persistent);
    first.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&first));
    ASSERT_TRUE(first.openStudyNow(studyDir()));
    ASSERT_TRUE(first.selectTrial("P01-left-00"));
    first.session()->clock()->setSpeed(0.5);
    first.close();
  }
  MainWindow second(persistent);
  QSignalSpy opened(&second, &MainWindow::studyOpened);
  second.show();
  ASSERT_TRUE(opened.count() > 0 || opened.wait(10000));
  ASSERT_NE(second.session()->trial(), nullptr);
  EXPECT_EQ(second.session()->trial()->info.id, "P01-left-00");
  EXPECT_DOUBLE_EQ(second.session()->clock()->speed(), 0.5);
  auto* recent = second.findChild<QMenu*>("recentMenu");
  ASSERT_NE(recent, nullptr);
  emit recent->aboutToShow();
  ASSERT_FALSE(recent->actions().isEmpty());
  EXPECT_EQ(recent->actions().front()->text(), QFileInfo(studyDir()).absoluteFilePath());
  second.close();
}

}  // namespace
}  // namespace intentscope::widgets

namespace intentscope::widgets {
namespace {

TEST(MainWindowDemoTest, OpensTheSimulatedDemoStudyOnFirstLaunchAndTrainsItsModelOnce) {
  QSettings().clear();  // first launch: no last study, no recent studies
  const std::string tag = std::to_string(::getpid());
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("intentscope-demo-" + tag);
  const std::filesystem::path models = std::filesystem::temp_directory_path() / ("intentscope-demo-models-" + tag);
  MainWindow::Options options;
  options.restoreSession = true;
  options.modelDirectory = QString::fromStdString(models.string());
  // The real generator and demo-study cache, only smaller than the default for speed.
  options.demoStudy = [dir] {
    sim::SimulationOptions small;
    small.scene = sim::LoadDefaultScene(testing::ResourceDir() / "scenes" / "pick-place-12.json");
    small.participants = 1;
    small.trials_per_block = 2;
    return sim::EnsureDemoStudy(dir, small);
  };
  const QString cached = demoModelFile(options.modelDirectory);
  {
    MainWindow window(options);
    QSignalSpy opened(&window, &MainWindow::studyOpened);
    window.show();
    ASSERT_TRUE(opened.wait(60000)) << window.lastError().toStdString();
    ASSERT_NE(window.session()->study(), nullptr);
    EXPECT_EQ(window.session()->study()->TrialCount(), 8u);  // 4 blocks × 2
    ASSERT_NE(window.session()->trial(), nullptr);
    EXPECT_FALSE(window.session()->labels().empty());
    // A simulated trial has real AOI and TPA values to show.
    ASSERT_TRUE(testing::WaitForAnalysis(*window.session()));
    ASSERT_NE(window.session()->features(), nullptr);
    EXPECT_FALSE(window.timelines()->plot(TimelinePanel::kAoi)->lineSeries().isEmpty());
    // No model chosen: the demo study's model is trained in the background and
    // cached (on this tiny study the training may already be over).
    EXPECT_TRUE(window.session()->likelihoods()->status().contains("training") || window.session()->model() != nullptr)
        << window.session()->likelihoods()->status().toStdString();
    ASSERT_TRUE(QTest::qWaitFor([&] { return window.session()->model() != nullptr; }, 60000))
        << window.lastError().toStdString();
    EXPECT_EQ(window.session()->modelSource(), cached);
    EXPECT_TRUE(QFileInfo::exists(cached));
    EXPECT_TRUE(window.models()->chosenFile().isEmpty());  // automatic, not the researcher's choice
    window.close();
  }
  {
    // The next launch reuses the cached model without training.
    MainWindow window(options);
    QSignalSpy opened(&window, &MainWindow::studyOpened);
    window.show();
    ASSERT_TRUE(opened.wait(60000)) << window.lastError().toStdString();
    EXPECT_NE(window.session()->model(), nullptr);
    EXPECT_FALSE(window.models()->trainer()->isBusy());
    window.close();
  }
  QSettings().clear();
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(models);
}

}  // namespace
}  // namespace intentscope::widgets
