#pragma once

#include <optional>

#include <QChartView>
#include <QColor>
#include <QList>
#include <QPixmap>
#include <QPointF>

class QGraphicsRectItem;
class QGraphicsSimpleTextItem;
class QGraphicsTextItem;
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
///
/// The chart is rendered into a cached pixmap whenever its scene changes and
/// the cursor is drawn over that pixmap, so moving the cursor (every frame
/// of a replay) repaints two thin strips instead of every curve.
class TimelinePlot : public QChartView {
  Q_OBJECT

 public:
  explicit TimelinePlot(const QString& title, QWidget* parent = nullptr);

  void setTitle(const QString& title);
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
  /// The text shown while there are no curves (empty when none).
  QString placeholder() const;
  int segmentCount() const { return static_cast<int>(m_segments.size()); }
  /// Widget coordinates of trial time `seconds` at mid-height of the plot area.
  QPoint positionOfTime(double seconds) const;

 signals:
  void seekRequested(double seconds);

 protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  void layoutOverlays();
  void attachLegendToggles();
  /// The cursor's x in viewport pixels, or nothing when off the time axis.
  std::optional<int> cursorX() const;
  void updateCursorStrip(std::optional<int> x);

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
  QGraphicsTextItem* m_placeholder;
  double m_cursorTime = 0.0;
  QPixmap m_cache;          ///< the chart without the cursor
  bool m_cacheDirty = true;
};

}  // namespace intentscope::widgets
