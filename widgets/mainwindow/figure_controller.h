#pragma once

#include <QList>
#include <QObject>

#include "widgets/export/figure_export.h"

class QMainWindow;
class QMenu;

namespace intentscope::widgets {

class AnalysisPanel;
class SceneView;
class TimelinePanel;

/// File → Export Figure… and the figures' context menus (issue 20): the
/// timelines as the screen shows them (with their curves as CSV), the 3D
/// view's frame as a PNG at the chosen resolution, and every analysis figure
/// laid out again at the chosen size.
class FigureController : public QObject {
  Q_OBJECT

 public:
  FigureController(QMainWindow* window, TimelinePanel* timelines, SceneView* scene, AnalysisPanel* analysis);

  void populateFileMenu(QMenu* menu);
  /// What the window can export now, and the one to offer first: the
  /// analysis tab's figure when the Analysis dock has the focus, else the
  /// timelines.
  QList<FigureSource> sources(int* current = nullptr) const;
  /// The timelines' and the 3D view's sources.
  FigureSource timelineSource() const;
  FigureSource sceneSource() const;
  void chooseExport(int preferred = -1);

 signals:
  void statusMessage(const QString& message, int timeoutMs);

 private:
  QMainWindow* m_window;
  TimelinePanel* m_timelines;
  SceneView* m_scene;
  AnalysisPanel* m_analysis;
};

}  // namespace intentscope::widgets
