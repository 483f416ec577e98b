#pragma once

#include <QMainWindow>

namespace intentscope::widgets {

class SceneView;
class TimelineView;

/// The application window: composes the views and routes actions. It owns no
/// algorithm and no file format.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);

  SceneView* sceneView() const { return m_sceneView; }
  TimelineView* timeline() const { return m_timeline; }

 private:
  void createMenus();

  SceneView* m_sceneView = nullptr;
  TimelineView* m_timeline = nullptr;
};

}  // namespace intentscope::widgets
