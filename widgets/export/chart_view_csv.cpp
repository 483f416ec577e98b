#include "widgets/export/chart_view_csv.h"

#include <algorithm>

#include <QChart>
#include <QChartView>
#include <QXYSeries>

#include "engine/common/csv_cell.h"

namespace intentscope::widgets {
namespace {

std::string Quoted(const QString& text) { return CsvCell(text.toStdString()); }

}  // namespace

std::string ChartViewsCsv(const QWidget* root) {
  QList<QChartView*> views = root->findChildren<QChartView*>();
  // Top to bottom, as the plots are stacked on screen.
  std::stable_sort(views.begin(), views.end(), [root](const QChartView* a, const QChartView* b) {
    return a->mapTo(root, QPoint()).y() < b->mapTo(root, QPoint()).y();
  });
  std::string out = "plot,series,x,y\n";
  for (const QChartView* view : views) {
    const QChart* chart = view->chart();
    const QString plot = chart->title().isEmpty() ? view->objectName() : chart->title();
    for (const QAbstractSeries* series : chart->series()) {
      const auto* xy = qobject_cast<const QXYSeries*>(series);
      if (xy == nullptr || !xy->isVisible()) continue;
      const std::string prefix = Quoted(plot) + "," + Quoted(xy->name()) + ",";
      for (const QPointF& p : xy->points())
        out += prefix + QString::number(p.x(), 'g', 10).toStdString() + "," +
               QString::number(p.y(), 'g', 10).toStdString() + "\n";
    }
  }
  return out;
}

}  // namespace intentscope::widgets
