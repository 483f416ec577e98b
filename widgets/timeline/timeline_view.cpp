#include "widgets/timeline/timeline_view.h"

#include <QChart>
#include <QValueAxis>

namespace intentscope::widgets {

TimelineView::TimelineView(const QString& title, QWidget* parent) : QChartView(parent) {
  auto* chart = new QChart;
  chart->setTitle(title);
  chart->legend()->setVisible(false);
  auto* time = new QValueAxis;
  time->setTitleText(tr("time [s]"));
  time->setRange(0.0, 1.0);
  auto* value = new QValueAxis;
  value->setRange(0.0, 1.0);
  chart->addAxis(time, Qt::AlignBottom);
  chart->addAxis(value, Qt::AlignLeft);
  setChart(chart);
  setRenderHint(QPainter::Antialiasing);
  setMinimumHeight(120);
}

}  // namespace intentscope::widgets
