#include "widgets/mainwindow/main_window.h"

#include <QApplication>
#include <QMenuBar>
#include <QMessageBox>
#include <QSplitter>

#include "engine/common/version.h"
#include "widgets/sceneview/scene_view.h"
#include "widgets/timeline/timeline_view.h"

namespace intentscope::widgets {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("Intentscope"));
  setObjectName("MainWindow");

  auto* splitter = new QSplitter(Qt::Vertical, this);
  m_sceneView = new SceneView(splitter);
  m_sceneView->setObjectName("sceneView");
  m_timeline = new TimelineView(tr("Timeline"), splitter);
  m_timeline->setObjectName("timeline");
  splitter->setStretchFactor(0, 3);
  splitter->setStretchFactor(1, 1);
  setCentralWidget(splitter);

  connect(m_sceneView, &SceneView::glFailed, this, [this](const QString& message) {
    QMessageBox::critical(this, tr("3D view unavailable"), message);
  });
  createMenus();
  resize(1280, 800);
}

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->setObjectName("fileMenu");
  QAction* quit = file->addAction(tr("&Quit"), qApp, &QApplication::quit);
  quit->setShortcut(QKeySequence::Quit);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->setObjectName("viewMenu");

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->setObjectName("helpMenu");
  help->addAction(tr("&About Intentscope"), this, [this] {
    QMessageBox::about(this, tr("About Intentscope"),
                       tr("Intentscope %1\nIntention estimation from gaze and hand motion.")
                           .arg(QString::fromUtf8(EngineVersion().data(),
                                                  static_cast<int>(EngineVersion().size()))));
  });
}

}  // namespace intentscope::widgets
