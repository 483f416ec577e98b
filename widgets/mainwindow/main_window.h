#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>

#include <QMainWindow>

#include "widgets/mainwindow/app_settings.h"
#include "widgets/replay/hand_selection.h"
#include "widgets/sceneview/gl_host.h"
#include "widgets/study/study_loader.h"

class QDockWidget;
class QMenu;

namespace intentscope::study {
struct LoadedStudy;
struct Trial;
}  // namespace intentscope::study

namespace intentscope::widgets {

class AnalysisController;
class FigureController;
class HandSelector;
class LabelController;
class ModelController;
class PlaybackBar;
class ReplaySession;
class SegmentTrack;
class SceneView;
class StudyBrowser;
class StudyTreeModel;
class TimelinePanel;

/// The application window (SPEC §11): the study browser and the timelines in
/// docks around the 3D replay and its playback bar. It composes the widgets
/// and routes actions; models and engine calls live in ReplaySession and the
/// widgets' models, files in the engine.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  struct Options {
    /// Restore layout, last study (or the demo study on first launch) and
    /// save them again on close. Off for --screenshot runs and tests.
    bool restoreSession = true;
    /// With restoreSession: reopen the last study. Off when the command line
    /// names a study.
    bool reopenLastStudy = true;
    /// Show errors as dialogs; otherwise they go to stderr only.
    bool errorDialogs = true;
    /// Produces the demo study's directory (runs off the GUI thread); empty
    /// means sim::EnsureDemoStudy(), the full simulated study.
    std::function<std::filesystem::path()> demoStudy;
    /// Where trained intention models are saved and the demo study's model
    /// is cached; empty = the app's data location (docs/GUI.md).
    QString modelDirectory;
    /// Train the demo study's model in the background when it is not cached
    /// (off for --screenshot runs, which never wait for a training).
    bool trainDemoModel = true;
    /// The 3D view's GL surface (kAuto: a QOpenGLWidget unless the driver is
    /// a software rasterizer; docs/GUI.md, "3D view").
    GlHost sceneHost = GlHost::kAuto;
    /// What to do with autosaved labels a crashed session left, when no
    /// dialog may ask (errorDialogs off); with dialogs the researcher is asked.
    enum class LabelRecovery { kKeep, kRestore, kDiscard };
    LabelRecovery labelRecovery = LabelRecovery::kKeep;
    int labelAutosaveMs = 30000;  ///< docs/LABELING.md
  };

  MainWindow() : MainWindow(Options{}) {}
  explicit MainWindow(Options options, QWidget* parent = nullptr);
  ~MainWindow() override;

  /// Opens a study directory off the GUI thread (progress dialog, cancel).
  void openStudy(const QString& dir);
  /// Runs `prepare` (which returns a study directory) and opens the result,
  /// both off the GUI thread, with a progress dialog showing the stage and
  /// its steps, whose Cancel stops `prepare` (an import) and the load.
  void openPrepared(StudyLoader::Prepare prepare, const QString& what);
  /// File → Import Recording…: the import dialog, then the import and the
  /// imported study's opening off the GUI thread (progress, Cancel).
  void chooseImport();
  /// Opens the simulated demo study, generating it on first use (off the GUI
  /// thread; engine/sim/demo_study.h says where it lives).
  void openDemoStudy();
  /// Opens a study on the calling thread; reports and returns false on error.
  bool openStudyNow(const QString& dir);
  /// Opens the demo study on the calling thread, generating it first if
  /// needed (what `intentscope --open demo` and the CLI's `demo` do);
  /// reports and returns false on error.
  bool openDemoStudyNow();
  /// Selects a trial of the open study; reports and returns false if unknown.
  bool selectTrial(const QString& id);
  void seek(double seconds);
  /// Loads a gripper mesh (OBJ/STL/COLLADA/glTF, fitted to the gripper box);
  /// reports and keeps the current mesh on error.
  bool loadGripperMesh(const QString& file);
  /// Renders the whole window into a PNG; reports and returns false on error.
  bool saveScreenshot(const QString& file);
  /// Loads an intention model file (`intentscope-cli train` output) for the
  /// likelihood timeline; reports (file and field named) and keeps the
  /// previous model on error.
  bool loadModel(const QString& file);
  /// Left, right or acting hand for the timelines and the motion overlay.
  void setHandSelection(HandSelection selection);

  ReplaySession* session() const { return m_session; }
  SceneView* sceneView() const { return m_sceneView; }
  TimelinePanel* timelines() const { return m_timelines; }
  SegmentTrack* segmentTrack() const { return m_segmentTrack; }
  PlaybackBar* playbackBar() const { return m_playbackBar; }
  StudyBrowser* studyBrowser() const { return m_browser; }
  StudyLoader* loader() const { return m_loader; }
  ModelController* models() const { return m_models; }
  LabelController* labelController() const { return m_labels; }
  AnalysisController* analysis() const { return m_analysis; }
  FigureController* figures() const { return m_figures; }
  HandSelector* handSelector() const { return m_handSelector; }
  QString lastError() const { return m_lastError; }

 signals:
  void studyOpened(const QString& dir);
  /// Every reported problem, also when dialogs are off.
  void errorReported(const QString& message);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void createMenus();
  void createPlaybackActions(QMenu* menu);
  void createEditMenus();
  void rebuildRecentMenu();
  void chooseStudy();
  void chooseGripperMesh();
  void adoptStudy(const QString& dir, std::shared_ptr<study::LoadedStudy> loaded);
  void showTrial(const study::Trial* trial);
  /// Feature curves of the shown hand (all plots, or only the hand's).
  void showFeatures(bool handPlotsOnly);
  void showTime(double seconds);
  void showOverlays();
  void reportError(const QString& title, const QString& message);
  /// Every status-bar message goes through here (timeout 0: until replaced).
  void showStatus(const QString& message, int timeoutMs = 0);
  /// Options::demoStudy, or sim::EnsureDemoStudy().
  std::function<std::filesystem::path()> demoStudyPreparer() const;

  Options m_options;
  AppSettings m_settings;
  QString m_lastError;
  ReplaySession* m_session = nullptr;
  StudyLoader* m_loader = nullptr;
  StudyTreeModel* m_treeModel = nullptr;
  StudyBrowser* m_browser = nullptr;
  SceneView* m_sceneView = nullptr;
  PlaybackBar* m_playbackBar = nullptr;
  TimelinePanel* m_timelines = nullptr;
  SegmentTrack* m_segmentTrack = nullptr;
  QDockWidget* m_historyDock = nullptr;
  QDockWidget* m_browserDock = nullptr;
  QDockWidget* m_timelineDock = nullptr;
  QMenu* m_recentMenu = nullptr;
  ModelController* m_models = nullptr;
  LabelController* m_labels = nullptr;
  AnalysisController* m_analysis = nullptr;
  FigureController* m_figures = nullptr;
  HandSelector* m_handSelector = nullptr;
  QString m_trialToRestore;
  bool m_openingDemo = false;  ///< the pending load is the demo study
  /// The status bar shows "computing features of …" (a state, not its
  /// translated text, decides when it goes).
  bool m_statusShowsAnalysis = false;
  QString m_statusBeforeAnalysis;  ///< the message "computing features" replaced; it comes back after
};

}  // namespace intentscope::widgets
