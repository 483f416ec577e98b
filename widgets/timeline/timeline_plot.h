#pragma once

#include <optional>

#include <QChartView>
#include <QColor>
#include <QList>
#include <QPointF>

class QGraphicsLineItem;
class QGraphicsRectItem;
class QGraphicsSimpleTextItem;
class QLineSeries;
class QValueAxis;

namespace intentscope::widgets {

/// One named curve over trial time.
struct TimelineSeries {
  QString name;
  QColor color;
  QList<QPointF> points;  ///< (t [s], value), t increasing
  Qt::PenStyle style = Qt::SolidLine;
};

/// A time interval drawn as a coloured band: a labeled segment (under the
/// curves) or a stretch of one predicted label (along the top).
struct TimelineBand {
  double start = 0.0;
  double end = 0.0;
  QColor color;
  QString text;
};

/// One timeline (Qt Charts) over a trial: curves, an optional threshold line,
/// labeled segments as bands under the curves, a predicted-label band along
/// the top and the shared time cursor. Clicking the plot area requests a seek;
/// clicking a legend entry shows or hides its curve. A view only: the panel
/// feeds it from the timeline models.
class TimelinePlot : public QChartView {
  Q_OBJECT

 public:
  explicit TimelinePlot(const QString& title, QWidget* parent = nullptr);

  void setTimeRange(double start, double end);
  void setValueRange(double low, double high, const QString& unit);
  void setSeries(const QList<TimelineSeries>& series);
  void setThreshold(std::optional<double> value);
  void setSegments(const QList<TimelineBand>& segments);
  void setPredictionBand(const QList<TimelineBand>& band);
  /// Shown in the plot area while there are no curves (why they are missing).
  void setPlaceholder(const QString& text);
  void setCursorTime(double seconds);

  double cursorTime() const { return m_cursorTime; }
  QList<QLineSeries*> lineSeries() const { return m_series; }
  std::optional<double> threshold() const { return m_thresholdValue; }
  int segmentCount() const { return static_cast<int>(m_segments.size()); }
  /// Widget coordinates of trial time `seconds` at mid-height of the plot area.
  QPoint positionOfTime(double seconds) const;

 signals:
  void seekRequested(double seconds);

 protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;

 private:
  void layoutOverlays();
  void attachLegendToggles();

  QValueAxis* m_timeAxis;
  QValueAxis* m_valueAxis;
  QList<QLineSeries*> m_series;
  QLineSeries* m_threshold = nullptr;
  std::optional<double> m_thresholdValue;
  QList<TimelineBand> m_segments;
  QList<TimelineBand> m_prediction;
  QList<QGraphicsRectItem*> m_segmentItems;
  QList<QGraphicsSimpleTextItem*> m_segmentTexts;
  QList<QGraphicsRectItem*> m_predictionItems;
  QGraphicsLineItem* m_cursor;
  QGraphicsSimpleTextItem* m_placeholder;
  double m_cursorTime = 0.0;
};

}  // namespace intentscope::widgets
