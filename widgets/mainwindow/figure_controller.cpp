#include "widgets/mainwindow/figure_controller.h"

#include <cmath>

#include <QAction>
#include <QApplication>
#include <QImage>
#include <QMainWindow>
#include <QMenu>
#include <QSaveFile>

#include "widgets/analysis/analysis_panel.h"
#include "widgets/export/chart_view_csv.h"
#include "widgets/export/figure_export_dialog.h"
#include "widgets/sceneview/scene_view.h"
#include "widgets/timeline/timeline_panel.h"

namespace intentscope::widgets {

FigureController::FigureController(QMainWindow* window, TimelinePanel* timelines, SceneView* scene,
                                   AnalysisPanel* analysis)
    : QObject(window), m_window(window), m_timelines(timelines), m_scene(scene), m_analysis(analysis) {
  // Right-click on the timelines or the 3D view: export that one first.
  const auto contextExport = [this](QWidget* widget, int which) {
    auto* action = new QAction(tr("Export Figure…"), widget);
    action->setObjectName(QStringLiteral("exportFigureAction"));
    connect(action, &QAction::triggered, this, [this, which] { chooseExport(which); });
    widget->addAction(action);
    widget->setContextMenuPolicy(Qt::ActionsContextMenu);
  };
  contextExport(m_timelines, 0);
  contextExport(m_scene, 1);
}

void FigureController::populateFileMenu(QMenu* menu) {
  QAction* action = menu->addAction(tr("Export &Figure…"), this, [this] { chooseExport(); });
  action->setObjectName(QStringLiteral("exportFigureMenuAction"));
  action->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E));
}

FigureSource FigureController::timelineSource() const {
  return WidgetSource(m_timelines, tr("Timelines (as shown)"), QStringLiteral("timelines"),
                      [timelines = m_timelines] { return ChartViewsCsv(timelines); });
}

FigureSource FigureController::sceneSource() const {
  FigureSource s;
  s.title = tr("3D view (current frame)");
  s.stem = QStringLiteral("scene");
  s.defaultMm = QSizeF(88.9, 0);
  s.vector = false;
  s.write = [scene = m_scene](const QString& file, const ExportOptions& o) -> std::optional<QString> {
    const int width = static_cast<int>(std::lround(o.widthMm / 25.4 * o.dpi));
    QImage image = scene->renderImage(width);
    if (image.isNull()) return tr("%1: the 3D view cannot render %2 pixels wide").arg(file).arg(width);
    image.setDotsPerMeterX(static_cast<int>(std::lround(o.dpi / 0.0254)));
    image.setDotsPerMeterY(image.dotsPerMeterX());
    QSaveFile out(file);
    if (!out.open(QIODevice::WriteOnly) || !image.save(&out, "PNG") || !out.commit())
      return tr("%1: cannot write: %2").arg(file, out.errorString());
    return std::nullopt;
  };
  return s;
}

QList<FigureSource> FigureController::sources(int* current) const {
  QList<FigureSource> list = {timelineSource(), sceneSource()};
  int analysisCurrent = -1;
  const QList<FigureSource> analysis = m_analysis->figureSources(&analysisCurrent);
  const bool analysisFocused = m_analysis->isAncestorOf(QApplication::focusWidget()) || m_analysis->underMouse();
  if (current != nullptr) *current = analysisFocused && analysisCurrent >= 0 ? 2 + analysisCurrent : 0;
  list += analysis;
  return list;
}

void FigureController::chooseExport(int preferred) {
  int current = 0;
  const QList<FigureSource> list = sources(&current);
  FigureExportDialog dialog(list, preferred >= 0 ? preferred : current, m_window);
  if (dialog.exec() == QDialog::Accepted)
    emit statusMessage(tr("Exported %1").arg(dialog.written().join(QStringLiteral(", "))), 8000);
}

}  // namespace intentscope::widgets
