#pragma once

#include <QChartView>

namespace intentscope::widgets {

/// One timeline plot (Qt Charts) over trial time.
class TimelineView : public QChartView {
  Q_OBJECT

 public:
  explicit TimelineView(const QString& title, QWidget* parent = nullptr);
};

}  // namespace intentscope::widgets
