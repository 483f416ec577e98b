#include "widgets/mainwindow/main_window.h"

#include <cstdio>
#include <utility>

#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QIcon>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QProgressDialog>
#include <QStatusBar>
#include <QUndoStack>
#include <QUndoView>
#include <QVBoxLayout>

#include "engine/common/version.h"
#include "engine/sim/demo_study.h"
#include "widgets/labeling/label_document.h"
#include "widgets/labeling/segment_actions.h"
#include "widgets/labeling/segment_track.h"
#include "widgets/mainwindow/analysis_controller.h"
#include "widgets/mainwindow/label_controller.h"
#include "widgets/mainwindow/figure_controller.h"
#include "widgets/mainwindow/language_menu.h"
#include "widgets/mainwindow/model_controller.h"
#include "widgets/mainwindow/shortcuts_dialog.h"
#include "widgets/playback/playback_bar.h"
#include "widgets/playback/playback_clock.h"
#include "widgets/replay/hand_selector.h"
#include "widgets/replay/replay_session.h"
#include "widgets/replay/trial_features.h"
#include "widgets/sceneview/mesh.h"
#include "widgets/sceneview/scene_view.h"
#include "widgets/study/import_dialog.h"
#include "widgets/study/study_browser.h"
#include "widgets/study/study_loader.h"
#include "widgets/study/study_tree_model.h"
#include "widgets/timeline/timeline_panel.h"

namespace intentscope::widgets {
namespace {
// The largest extent of a user-chosen gripper mesh: the gripper box of SPEC §1.
constexpr float kGripperLength = 0.14f;

QString demoStudyDirectory() {
  try {
    return QFileInfo(QString::fromStdString(sim::DemoStudyDir().string())).absoluteFilePath();
  } catch (const std::exception&) {
    return {};  // no usable home directory: nothing is the demo study
  }
}
}  // namespace

MainWindow::MainWindow(Options options, QWidget* parent) : QMainWindow(parent), m_options(options) {
  setWindowTitle(tr("Intentscope"));
  setWindowIcon(QIcon(QStringLiteral(":/icons/intentscope.svg")));  // resources/icons, compiled in
  setObjectName("MainWindow");
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);

  m_session = new ReplaySession(this);
  m_loader = new StudyLoader(this);
  m_treeModel = new StudyTreeModel(this);

  auto* centre = new QWidget(this);
  auto* centreLayout = new QVBoxLayout(centre);
  centreLayout->setContentsMargins(0, 0, 0, 0);
  centreLayout->setSpacing(0);
  m_sceneView = new SceneView(centre, m_options.sceneHost);
  m_sceneView->setObjectName("sceneView");
  m_playbackBar = new PlaybackBar(m_session->clock(), centre);
  m_playbackBar->setObjectName("playbackBar");
  centreLayout->addWidget(m_sceneView, 1);
  centreLayout->addWidget(m_playbackBar);
  setCentralWidget(centre);

  m_browser = new StudyBrowser(m_treeModel, this);
  m_browser->setObjectName("studyBrowser");
  m_browserDock = new QDockWidget(tr("Study"), this);
  m_browserDock->setObjectName("studyDock");
  m_browserDock->setWidget(m_browser);
  addDockWidget(Qt::LeftDockWidgetArea, m_browserDock);

  auto* timelineBox = new QWidget(this);
  auto* timelineLayout = new QVBoxLayout(timelineBox);
  timelineLayout->setContentsMargins(0, 0, 0, 0);
  timelineLayout->setSpacing(0);
  m_handSelector = new HandSelector(timelineBox);
  m_handSelector->setObjectName("handSelector");
  m_timelines =
      new TimelinePanel(m_session->segments(), m_session->likelihoods(), m_session->featureCurves(), timelineBox);
  m_timelines->setObjectName("timelines");
  m_segmentTrack = new SegmentTrack(m_session->labelDocument(), timelineBox);
  m_segmentTrack->setObjectName("segmentTrack");
  m_segmentTrack->alignWith(m_timelines->plot(TimelinePanel::kLikelihood));
  timelineLayout->addWidget(m_handSelector);
  timelineLayout->addWidget(m_timelines, 1);
  timelineLayout->addWidget(m_segmentTrack);
  m_timelineDock = new QDockWidget(tr("Timelines"), this);
  m_timelineDock->setObjectName("timelineDock");
  m_timelineDock->setWidget(timelineBox);
  addDockWidget(Qt::RightDockWidgetArea, m_timelineDock);

  auto* history = new QUndoView(m_session->labelDocument()->undoStack(), this);
  history->setObjectName("undoView");
  history->setEmptyLabel(tr("<labels as opened>"));
  m_historyDock = new QDockWidget(tr("Edit History"), this);
  m_historyDock->setObjectName("historyDock");
  m_historyDock->setWidget(history);
  addDockWidget(Qt::LeftDockWidgetArea, m_historyDock);
  tabifyDockWidget(m_browserDock, m_historyDock);
  m_browserDock->raise();

  connect(m_sceneView, &SceneView::glFailed, this,
          [this](const QString& message) { reportError(tr("3D view unavailable"), message); });
  connect(m_browser, &StudyBrowser::trialSelected, this, [this](const QString& id) { m_session->selectTrial(id); });
  connect(this, &MainWindow::studyOpened, m_browser, &StudyBrowser::setStudyDirectory);  // its import record
  ModelController::Options modelOptions;
  modelOptions.directory = m_options.modelDirectory;
  modelOptions.trainDemoModel = m_options.trainDemoModel;
  modelOptions.progressDialogs = m_options.errorDialogs;
  modelOptions.labelsProvenance = [this] { return m_labels->provenance(); };
  m_models = new ModelController(m_session, this, modelOptions);
  connect(m_models, &ModelController::errorOccurred, this, &MainWindow::reportError);
  connect(m_models, &ModelController::statusMessage, this,
          [this](const QString& message, int timeoutMs) { showStatus(message, timeoutMs); });

  AnalysisController::Options analysisOptions;
  analysisOptions.dialogs = m_options.errorDialogs;
  analysisOptions.lastOptions = &m_settings.evaluateOptions;
  m_analysis = new AnalysisController(m_session, m_models, this, analysisOptions);
  addDockWidget(Qt::BottomDockWidgetArea, m_analysis->dock());
  connect(m_analysis, &AnalysisController::errorOccurred, this, &MainWindow::reportError);
  connect(m_analysis, &AnalysisController::statusMessage, this,
          [this](const QString& message, int timeoutMs) { showStatus(message, timeoutMs); });
  connect(m_analysis, &AnalysisController::replayRequested, this,
          [this](const QString& trial, double seconds, int hand) {
            if (!selectTrial(trial)) return;
            setHandSelection(hand == Index(Hand::kLeft) ? HandSelection::kLeft : HandSelection::kRight);
            seek(seconds);
            m_timelineDock->show();
            m_timelineDock->raise();
          });
  m_figures = new FigureController(this, m_timelines, m_sceneView, m_analysis->panel());
  connect(m_figures, &FigureController::statusMessage, this,
          [this](const QString& message, int timeoutMs) { showStatus(message, timeoutMs); });

  LabelController::Options labelOptions;
  labelOptions.dialogs = m_options.errorDialogs;
  labelOptions.autosaveMs = m_options.labelAutosaveMs;
  labelOptions.recovery =
      m_options.errorDialogs                                        ? LabelController::Recovery::kAsk
      : m_options.labelRecovery == Options::LabelRecovery::kRestore ? LabelController::Recovery::kRestore
      : m_options.labelRecovery == Options::LabelRecovery::kDiscard ? LabelController::Recovery::kDiscard
                                                                    : LabelController::Recovery::kKeep;
  m_labels = new LabelController(m_session, this, labelOptions);
  connect(m_labels, &LabelController::errorOccurred, this, &MainWindow::reportError);
  connect(m_labels, &LabelController::statusMessage, this,
          [this](const QString& message, int timeoutMs) { showStatus(message, timeoutMs); });
  connect(m_labels, &LabelController::versionsChanged, this,
          [this](const QStringList& versions, const QString& active) {
            m_browser->setLabelVersions(versions, active);
            if (!m_session->directory().isEmpty()) m_settings.labelVersions[m_session->directory()] = active;
          });
  connect(m_browser, &StudyBrowser::labelVersionChosen, m_labels, &LabelController::useVersion);
  connect(m_session->labelDocument(), &LabelDocument::modifiedChanged, this, &QWidget::setWindowModified);

  connect(m_session, &ReplaySession::trialChanged, this, &MainWindow::showTrial);
  connect(m_session, &ReplaySession::analysisChanged, this, [this] { showFeatures(false); });
  connect(m_session, &ReplaySession::shownHandChanged, this, [this] { showFeatures(true); });
  connect(m_handSelector, &HandSelector::selectionChanged, this, &MainWindow::setHandSelection);
  connect(m_session->clock(), &PlaybackClock::timeChanged, this, &MainWindow::showTime);
  connect(m_timelines, &TimelinePanel::seekRequested, m_session->clock(), &PlaybackClock::seek);
  connect(m_segmentTrack, &SegmentTrack::seekRequested, m_session->clock(), &PlaybackClock::seek);
  connect(m_segmentTrack, &SegmentTrack::editRefused, this, [this](const QString& why) { showStatus(why, 10000); });
  connect(m_session, &ReplaySession::shownHandChanged, m_segmentTrack, &SegmentTrack::setCurrentHand);
  connect(m_loader, &StudyLoader::loaded, this, &MainWindow::adoptStudy);
  connect(m_loader, &StudyLoader::failed, this, [this](const QString&, const QString& message) {
    m_openingDemo = false;
    reportError(tr("Cannot open study"), message);
  });

  createMenus();
  resize(1400, 860);
  // Default layout (replaced by the saved one below): a readable browser and
  // timelines as wide as the 3D view's half.
  resizeDocks({m_browserDock, m_timelineDock}, {300, 560}, Qt::Horizontal);
  showStatus(tr("Open a study with File → Open Study…"));

  if (m_options.restoreSession) {
    m_settings = AppSettings::load();
    restoreGeometry(m_settings.windowGeometry);
    restoreState(m_settings.windowState);
    m_session->clock()->setSpeed(m_settings.playbackSpeed);
    if (!m_settings.gripperMesh.isEmpty()) loadGripperMesh(m_settings.gripperMesh);
    setHandSelection(parseHandSelection(m_settings.timelineHand).value_or(HandSelection::kActing));
    if (!m_settings.modelFile.isEmpty()) loadModel(m_settings.modelFile);
    if (m_options.reopenLastStudy && !m_settings.lastStudy.isEmpty()) {
      m_trialToRestore = m_settings.lastTrial;
      openStudy(m_settings.lastStudy);
    } else if (m_options.reopenLastStudy && m_settings.recentStudies.isEmpty()) {
      openDemoStudy();  // first launch
    }
  }
}

MainWindow::~MainWindow() = default;

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->setObjectName("fileMenu");
  QAction* open = file->addAction(tr("&Open Study…"), this, &MainWindow::chooseStudy);
  open->setObjectName("openStudyAction");
  open->setShortcut(QKeySequence::Open);
  QAction* demo = file->addAction(tr("Open &Demo Study"), this, &MainWindow::openDemoStudy);
  demo->setObjectName("openDemoAction");
  QAction* import = file->addAction(tr("&Import Recording…"), this, &MainWindow::chooseImport);
  import->setObjectName("importRecordingAction");
  m_recentMenu = file->addMenu(tr("Open &Recent"));
  m_recentMenu->setObjectName("recentMenu");
  connect(m_recentMenu, &QMenu::aboutToShow, this, &MainWindow::rebuildRecentMenu);
  file->addSeparator();
  m_labels->populateFileMenu(file);
  file->addSeparator();
  QAction* mesh = file->addAction(tr("Load &Gripper Mesh…"), this, &MainWindow::chooseGripperMesh);
  mesh->setObjectName("loadGripperMeshAction");
  file->addAction(tr("Use &Built-in Gripper Mesh"), this, [this] {
    m_sceneView->setGripperMesh(builtinGripperMesh());
    m_settings.gripperMesh.clear();
  });
  m_figures->populateFileMenu(file);
  m_analysis->populateFileMenu(file);
  file->addAction(tr("Save &Screenshot…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save screenshot"), {}, tr("PNG image (*.png)"));
    if (!path.isEmpty()) saveScreenshot(path);
  });
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  createEditMenus();

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->setObjectName("viewMenu");
  view->addAction(m_browserDock->toggleViewAction());
  view->addAction(m_timelineDock->toggleViewAction());
  view->addAction(m_historyDock->toggleViewAction());
  view->addSeparator();
  QAction* eye = view->addAction(tr("&Participant's-Eye View"));
  eye->setObjectName("eyeViewAction");
  eye->setCheckable(true);
  eye->setShortcut(Qt::Key_E);
  connect(eye, &QAction::toggled, this, [this](bool on) {
    m_sceneView->setCameraMode(on ? SceneView::CameraMode::kParticipantEye : SceneView::CameraMode::kOrbit);
  });
  addAction(eye);
  QAction* frameAll = view->addAction(tr("&Frame All"), m_sceneView, &SceneView::frameAll);
  frameAll->setObjectName("frameAllAction");
  frameAll->setShortcut(Qt::Key_F);
  addAction(frameAll);  // the key works while the 3D view has the focus, too
  view->addAction(tr("&Reset Camera"), m_sceneView, &SceneView::resetCamera);
  view->addSeparator();
  view->addMenu(createLanguageMenu(this, &m_settings.language, m_options.errorDialogs,
                                   [this](const QString& note) { showStatus(note, 15000); }));

  QMenu* model = menuBar()->addMenu(tr("&Model"));
  model->setObjectName("modelMenu");
  m_models->populateMenu(model);

  QMenu* analysis = menuBar()->addMenu(tr("&Analysis"));
  analysis->setObjectName("analysisMenu");
  m_analysis->populateMenu(analysis);

  QMenu* playback = menuBar()->addMenu(tr("&Playback"));
  playback->setObjectName("playbackMenu");
  createPlaybackActions(playback);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->setObjectName("helpMenu");
  QAction* shortcuts = help->addAction(tr("&Keyboard Shortcuts"), this, [this] {
    QDialog* dialog = createShortcutsDialog(this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->show();
  });
  shortcuts->setObjectName("keyboardShortcutsAction");
  help->addAction(tr("&About Intentscope"), this, [this] {
    QMessageBox::about(this, tr("About Intentscope"),
                       tr("Intentscope %1\nIntention estimation from gaze and hand motion.")
                           .arg(QString::fromUtf8(EngineVersion().data(), static_cast<int>(EngineVersion().size()))));
  });
}

void MainWindow::createEditMenus() {
  QUndoStack* undo = m_session->labelDocument()->undoStack();
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->setObjectName("editMenu");
  QAction* undoAction = undo->createUndoAction(this, tr("&Undo"));
  undoAction->setObjectName("undoAction");
  undoAction->setShortcuts(QKeySequence::Undo);
  QAction* redoAction = undo->createRedoAction(this, tr("&Redo"));
  redoAction->setObjectName("redoAction");
  redoAction->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
  edit->addAction(undoAction);
  edit->addAction(redoAction);
  addActions({undoAction, redoAction});

  QMenu* labels = menuBar()->addMenu(tr("&Labels"));
  labels->setObjectName("labelsMenu");
  const QList<QAction*> segmentActions = createSegmentActions(m_segmentTrack);
  labels->addActions(segmentActions);
  addActions(segmentActions);  // window-wide shortcuts, also with the menu bar hidden
}

void MainWindow::createPlaybackActions(QMenu* menu) {
  PlaybackClock* clock = m_session->clock();
  const auto add = [&](const QString& text, const QKeySequence& key, const char* name, auto slot) {
    QAction* action = menu->addAction(text);
    action->setObjectName(name);
    action->setShortcut(key);
    action->setShortcutContext(Qt::WindowShortcut);
    connect(action, &QAction::triggered, clock, slot);
    addAction(action);  // shortcuts work while the menu bar is hidden, too
    return action;
  };
  add(tr("Play / Pause"), Qt::Key_Space, "playPauseAction", [clock] { clock->togglePlay(); });
  menu->addSeparator();
  add(tr("Next Frame"), Qt::Key_Right, "nextFrameAction", [clock] { clock->stepFrames(1); });
  add(tr("Previous Frame"), Qt::Key_Left, "previousFrameAction", [clock] { clock->stepFrames(-1); });
  add(tr("Forward 100 ms"), Qt::SHIFT | Qt::Key_Right, "forwardAction", [clock] { clock->stepSeconds(0.1); });
  add(tr("Back 100 ms"), Qt::SHIFT | Qt::Key_Left, "backAction", [clock] { clock->stepSeconds(-0.1); });
  add(tr("Trial Start"), Qt::Key_Home, "startAction", [clock] { clock->toStart(); });
  add(tr("Trial End"), Qt::Key_End, "endAction", [clock] { clock->toEnd(); });
  menu->addSeparator();
  add(tr("Faster"), Qt::Key_BracketRight, "fasterAction", [clock] { clock->setSpeed(clock->speed() * 2.0); });
  add(tr("Slower"), Qt::Key_BracketLeft, "slowerAction", [clock] { clock->setSpeed(clock->speed() / 2.0); });
  add(tr("Real Time (1×)"), Qt::Key_1, "realTimeAction", [clock] { clock->setSpeed(1.0); });
}

void MainWindow::rebuildRecentMenu() {
  m_recentMenu->clear();
  for (const QString& dir : m_settings.recentStudies) {
    // A folder that is gone (or on an unmounted drive) stays listed, greyed:
    // it may come back, and Clear Recent removes it for good.
    const bool exists = QFileInfo(dir).isDir();
    QString text = dir;
    text.replace(QLatin1Char('&'), QStringLiteral("&&"));
    QAction* action = m_recentMenu->addAction(exists ? text : tr("%1 (not found)").arg(text));
    action->setObjectName("recentStudyAction");
    action->setData(dir);
    action->setEnabled(exists);
    connect(action, &QAction::triggered, this, [this, dir] { openStudy(dir); });
  }
  if (m_settings.recentStudies.isEmpty()) m_recentMenu->addAction(tr("(none)"))->setEnabled(false);
  m_recentMenu->addSeparator();
  QAction* clear = m_recentMenu->addAction(tr("&Clear Recent"), this, [this] { m_settings.recentStudies.clear(); });
  clear->setObjectName("clearRecentAction");
  clear->setEnabled(!m_settings.recentStudies.isEmpty());
}

void MainWindow::chooseStudy() {
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Open study directory"), m_session->directory());
  if (!dir.isEmpty()) openStudy(dir);
}

void MainWindow::chooseGripperMesh() {
  const QString file = QFileDialog::getOpenFileName(this, tr("Load gripper mesh"), {},
                                                    tr("Meshes (*.obj *.stl *.STL *.dae *.gltf *.glb);;All files (*)"));
  if (!file.isEmpty()) loadGripperMesh(file);
}

void MainWindow::openStudy(const QString& dir) {
  m_openingDemo = false;
  openPrepared(StudyLoader::folder(dir), dir);
}

void MainWindow::chooseImport() {
  ImportDialog dialog(this);
  if (dialog.exec() != QDialog::Accepted || dialog.source().isEmpty() || dialog.output().isEmpty()) return;
  m_openingDemo = false;
  openPrepared(dialog.importer(), tr("the import of %1").arg(dialog.source()));
}

std::function<std::filesystem::path()> MainWindow::demoStudyPreparer() const {
  if (m_options.demoStudy) return m_options.demoStudy;
  return [] { return sim::EnsureDemoStudy(); };
}

void MainWindow::openDemoStudy() {
  openPrepared([prepare = demoStudyPreparer()](const StudyLoader::ProgressReport&,
                                               const std::atomic<bool>*) { return prepare(); },
               tr("the demo study"));
  m_openingDemo = true;
}

bool MainWindow::openDemoStudyNow() {
  std::filesystem::path dir;
  try {
    dir = demoStudyPreparer()();
  } catch (const std::exception& e) {
    reportError(tr("Cannot open study"), StudyLoader::describe(e, tr("the demo study")));
    return false;
  }
  return openStudyNow(QString::fromStdString(dir.string()));
}

void MainWindow::openPrepared(StudyLoader::Prepare prepare, const QString& what) {
  if (!m_labels->confirmClose()) return;
  auto* progress = new QProgressDialog(tr("Loading %1…").arg(what), tr("Cancel"), 0, 0, this);
  progress->setObjectName("loadProgress");
  progress->setWindowModality(Qt::WindowModal);
  progress->setMinimumDuration(300);
  progress->setAutoReset(false);  // a finished stage is not the end: the dialog closes on loaded or failed
  progress->setAutoClose(false);
  progress->setAttribute(Qt::WA_DeleteOnClose);
  connect(progress, &QProgressDialog::canceled, m_loader, &StudyLoader::cancel);
  connect(progress, &QProgressDialog::canceled, progress, &QWidget::close);  // a cancelled job delivers nothing
  connect(m_loader, &StudyLoader::progressed, progress, [progress, what](int done, int total, const QString& stage) {
    progress->setLabelText(tr("Loading %1…").arg(what) + QLatin1Char('\n') + stage);  // the bar shows the steps
    progress->setMaximum(total);
    progress->setValue(total > 0 ? done : 0);
  });
  connect(m_loader, &StudyLoader::loaded, progress, &QWidget::close);
  connect(m_loader, &StudyLoader::failed, progress, &QWidget::close);
  m_loader->loadPrepared(std::move(prepare), what);
}

bool MainWindow::openStudyNow(const QString& dir) {
  m_openingDemo = false;
  if (!m_labels->confirmClose()) return false;
  try {
    adoptStudy(dir, StudyLoader::loadNow(dir));
    return true;
  } catch (const std::exception& e) {
    reportError(tr("Cannot open study"), StudyLoader::describe(e, dir));
    return false;
  }
}

void MainWindow::adoptStudy(const QString& dir, std::shared_ptr<study::LoadedStudy> loaded) {
  const QString absolute = QFileInfo(dir).absoluteFilePath();
  m_session->setStudy(absolute, std::move(loaded));
  m_sceneView->setStudy(m_session->study());
  m_treeModel->setStudy(m_session->study());
  m_settings.lastStudy = absolute;
  m_settings.addRecentStudy(absolute);
  setWindowTitle(tr("%1[*] — Intentscope").arg(QString::fromStdString(m_session->study()->name)));
  setWindowModified(false);
  m_labels->studyOpened(absolute, m_settings.labelVersions.value(absolute));
  // The demo study opened from its menu entry, or reopened from its directory
  // (sim::EnsureDemoStudy marks it with .intentscope-demo, demo_study.h).
  const bool isDemo = std::exchange(m_openingDemo, false) || absolute == demoStudyDirectory() ||
                      QFileInfo::exists(QDir(absolute).filePath(QStringLiteral(".intentscope-demo")));
  m_models->studyOpened(isDemo);  // before the first trial, so it is scored at once
  // A model loaded before the study (--model, or kept from the last study)
  // stays named: this message would otherwise replace the one that named it.
  const QString opened = tr("Opened %1 (%2 trials)").arg(absolute).arg(m_session->study()->TrialCount());
  showStatus(m_session->model() && !m_session->modelSource().isEmpty()
                 ? tr("%1; scored with the intention model %2").arg(opened, m_session->modelSource())
                 : opened);
  // Restore the last trial once, else start on the first one.
  QString trial = m_trialToRestore;
  m_trialToRestore.clear();
  if (trial.isEmpty() || m_session->study()->FindTrial(trial.toStdString()) == nullptr) {
    const QModelIndex first = m_treeModel->index(0, 0, m_treeModel->index(0, 0, m_treeModel->index(0, 0)));
    trial = m_treeModel->data(first, StudyTreeModel::TrialIdRole).toString();
  }
  if (!trial.isEmpty()) m_browser->selectTrial(trial);
  emit studyOpened(absolute);
}

bool MainWindow::selectTrial(const QString& id) {
  if (!m_session->study() || !m_browser->selectTrial(id)) {
    reportError(tr("Unknown trial"), tr("The open study has no trial \"%1\".").arg(id));
    return false;
  }
  return m_session->selectTrial(id);
}

void MainWindow::seek(double seconds) { m_session->clock()->seek(seconds); }

bool MainWindow::loadGripperMesh(const QString& file) {
  try {
    Mesh mesh = loadMesh(file.toStdString());
    mesh.fitToBox(kGripperLength);
    m_sceneView->setGripperMesh(std::move(mesh));
    m_settings.gripperMesh = file;
    showStatus(tr("Gripper mesh: %1").arg(file));
    return true;
  } catch (const MeshError& e) {
    reportError(tr("Cannot load gripper mesh"), QString::fromUtf8(e.what()));
    return false;
  }
}

bool MainWindow::loadModel(const QString& file) { return m_models->loadModel(file); }

void MainWindow::setHandSelection(HandSelection selection) {
  m_handSelector->setSelection(selection);
  m_session->setHandSelection(selection);
  m_settings.timelineHand = toString(selection);
}

bool MainWindow::saveScreenshot(const QString& file) {
  QPixmap pixmap = grab();
  // grab() does not see a native GL window: paste the 3D view's frame.
  if (!pixmap.isNull() && m_sceneView->isVisible() && m_sceneView->host() == GlHost::kNativeWindow) {
    const QImage scene = m_sceneView->grabFramebuffer();
    if (!scene.isNull()) {
      QPainter painter(&pixmap);
      painter.drawImage(m_sceneView->mapTo(this, QPoint(0, 0)), scene);
    }
  }
  if (pixmap.isNull() || !pixmap.save(file, "PNG")) {
    reportError(tr("Cannot save screenshot"), tr("Cannot write the image %1").arg(file));
    return false;
  }
  return true;
}

void MainWindow::showTrial(const study::Trial* trial) {
  m_sceneView->setTrial(trial);
  m_timelines->setTrial(trial);
  m_segmentTrack->setTrial(trial);
  showFeatures(false);
  if (trial != nullptr) m_settings.lastTrial = QString::fromStdString(trial->info.id);
  showTime(m_session->clock()->time());
}

void MainWindow::showFeatures(bool handPlotsOnly) {
  // The feature plots follow the session's FeatureCurvesModel by themselves.
  const Hand hand = m_session->shownHand();
  if (const TrialFeatures* features = m_session->features())
    m_segmentTrack->setFeatures(features->trialId(), &features->columns(), &features->rows(Hand::kLeft));
  else
    m_segmentTrack->setFeatures({}, nullptr, nullptr);
  m_handSelector->setShownHand(hand);
  m_timelines->setShownHand(hand);
  if (!handPlotsOnly && m_session->features() == nullptr && m_session->isAnalysisPending()) {
    const QString replaced = m_statusShowsAnalysis ? m_statusBeforeAnalysis : statusBar()->currentMessage();
    showStatus(tr("computing features of %1…").arg(QString::fromStdString(m_session->trial()->info.id)));
    m_statusShowsAnalysis = true;
    m_statusBeforeAnalysis = replaced;
  }
  // The "computing features" message goes when they are there, unless another
  // message has replaced it meanwhile. The one it replaced comes back for a
  // while: "Opened … ; scored with the intention model …" said something.
  if (!m_session->isAnalysisPending() && m_statusShowsAnalysis) {
    constexpr int kRestoredStatusMs = 15000;
    if (m_statusBeforeAnalysis.isEmpty())
      statusBar()->clearMessage();
    else
      statusBar()->showMessage(m_statusBeforeAnalysis, kRestoredStatusMs);
    m_statusShowsAnalysis = false;
    m_statusBeforeAnalysis.clear();
  }
  showOverlays();
}

void MainWindow::showTime(double seconds) {
  m_sceneView->setTime(seconds);
  showOverlays();
  m_timelines->setCursorTime(seconds);
  m_segmentTrack->setCursorTime(seconds);
}

void MainWindow::showOverlays() {
  const TrialFeatures* features = m_session->features();
  if (features == nullptr) {
    m_sceneView->setMotionOverlay({});
    m_sceneView->setAoiHighlight(std::nullopt);
    return;
  }
  const std::size_t frame = m_sceneView->frame();
  m_sceneView->setMotionOverlay(features->overlayAt(m_session->shownHand(), frame));
  m_sceneView->setAoiHighlight(features->aoiWinnerAt(frame));
}

void MainWindow::showStatus(const QString& message, int timeoutMs) {
  m_statusShowsAnalysis = false;
  statusBar()->showMessage(message, timeoutMs);
}

void MainWindow::reportError(const QString& title, const QString& message) {
  m_lastError = message;
  emit errorReported(message);
  if (!m_options.errorDialogs) {
    std::fprintf(stderr, "intentscope: %s: %s\n", qPrintable(title), qPrintable(message));
    return;
  }
  auto* box = new QMessageBox(QMessageBox::Critical, title, message, QMessageBox::Ok, this);
  box->setObjectName("errorDialog");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();  // window-modal but not blocking: replay and tests keep running
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!m_labels->confirmClose()) {
    event->ignore();
    return;
  }
  if (m_options.restoreSession) {
    m_settings.windowGeometry = saveGeometry();
    m_settings.windowState = saveState();
    m_settings.playbackSpeed = m_session->clock()->speed();
    m_settings.modelFile = m_models->chosenFile();
    m_settings.save();
  }
  QMainWindow::closeEvent(event);
}

}  // namespace intentscope::widgets
