#pragma once

#include <optional>

#include <QChartView>
#include <QColor>
#include <QList>
#include <QPen>
#include <QPixmap>
#include <QPointF>
#include <QStringList>

class QCategoryAxis;
class QGraphicsRectItem;
class QGraphicsSimpleTextItem;
class QGraphicsTextItem;
class QLineSeries;

namespace intentscope::widgets {

/// One named curve over trial time.
struct TimelineSeries {
  /// What the curve is about; the panel groups legend entries by it.
  enum class Kind { kOther, kPickable, kPlaceable, kHand };

  QString name;  ///< full name: the QLineSeries' name and the legend's tooltip ("a3", "pick a3")
  QColor color;
  QList<QPointF> points;               ///< (t [s], value), t increasing
  Qt::PenStyle style = Qt::SolidLine;  ///< solid, dashed or dotted; the legend shows the same pen
  Kind kind = Kind::kOther;
  QString group;  ///< legend heading the entry is listed under (empty: none)
  QString label;  ///< legend text (empty: `name`)
};

/// The pen of `series`' curve, also drawn as its legend sample.
QPen timelinePen(const TimelineSeries& series);

/// A time interval drawn as a coloured band: a labeled segment (under the
/// curves, its name in the label strip: `text`, else `shortText`, else
/// `shortText` elided — the band's tooltip has the whole) or a stretch of one
/// predicted label (along the top). `pattern` fills the band (prediction stretches of place
/// candidates are dotted, as their curves are dashed).
struct TimelineBand {
  double start = 0.0;
  double end = 0.0;
  QColor color;
  QString text;
  Qt::BrushStyle pattern = Qt::SolidPattern;
  QString shortText;  ///< shown instead of `text` where that does not fit (e.g. "a3 R" for "pick a3 R")
};

/// A stretch of trial time in which some curve lies outside the value range
/// and is drawn at its edge (setClipToValueRange).
struct ClipStretch {
  double start = 0.0;
  double end = 0.0;
  bool above = true;  ///< beyond the top (else the bottom) of the range
};

/// One timeline (Qt Charts) over a trial: curves, an optional threshold line,
/// labeled segments as bands under the curves, a predicted-label band along
/// the top and the shared time cursor. Clicking the plot area requests a seek.
/// A view only: the panel feeds it from the timeline models.
///
/// Layout of the plot area, top to bottom: the predicted-label band (if
/// reserved), the strip of segment names, the clip marks (if clipping), the
/// curves' value range, the bottom clip marks. No curve enters the strips, so
/// nothing hides a segment name. Ticks are multiples of a nice step
/// (timeline_ticks.h), as many as fit. The legend is a separate widget
/// (TimelineLegend) over legendEntries(); the built-in Qt Charts legend,
/// which shows as many entries as one column holds, is not used.
///
/// The chart is rendered into a cached pixmap whenever its scene changes and
/// the cursor is drawn over that pixmap, so moving the cursor (every frame
/// of a replay) repaints two thin strips instead of every curve.
class TimelinePlot : public QChartView {
  Q_OBJECT

 public:
  /// One legend row: a curve (index < lineSeries().size()) or the threshold (last).
  struct LegendEntry {
    QString group;
    QString text;
    QString toolTip;
    QPen pen;
    bool shown = true;
  };

  explicit TimelinePlot(const QString& title, QWidget* parent = nullptr);

  void setTitle(const QString& title);
  void setTimeRange(double start, double end);
  /// The curves' value range [low, high] (the axis adds the strips above and
  /// below); ticks are `tickAnchor + k · step`.
  void setValueRange(double low, double high, const QString& unit, double tickAnchor = 0.0);
  /// Curves beyond the value range are drawn at its edge, the stretches
  /// marked by hatched strips and the edge ticks labelled "≥ high" / "≤ low".
  void setClipToValueRange(bool clip);
  void setSeries(const QList<TimelineSeries>& series);
  void setThreshold(std::optional<double> value);
  void setSegments(const QList<TimelineBand>& segments);
  /// Keeps room for the predicted-label band at the top of the plot area.
  void reservePredictionBand(bool reserve);
  void setPredictionBand(const QList<TimelineBand>& band);
  /// Shown in the plot area while there are no curves (why they are missing).
  void setPlaceholder(const QString& text);
  void setCursorTime(double seconds);
  /// The "time [s]" title under the time axis (the panel shows it once, under the last plot).
  void setTimeAxisTitleVisible(bool visible);
  /// Extra space left and right of the plot area, so stacked plots line up
  /// (the panel sets it; pixels, fractional).
  void setExtraInsets(qreal left, qreal right);
  qreal extraLeftInset() const { return m_extraLeft; }
  qreal extraRightInset() const { return m_extraRight; }
  /// The insets changed and the chart has not been laid out with them yet.
  bool isLayoutPending() const { return m_layoutPending; }

  double cursorTime() const { return m_cursorTime; }
  QList<QLineSeries*> lineSeries() const { return m_series; }
  std::optional<double> threshold() const { return m_thresholdValue; }
  double valueLow() const { return m_low; }
  double valueHigh() const { return m_high; }
  /// The text shown while there are no curves (empty when none).
  QString placeholder() const;
  int segmentCount() const { return static_cast<int>(m_segments.size()); }
  /// The names shown in the label strip (elided to their band) and where, in viewport pixels.
  QStringList segmentLabels() const;
  QList<QRect> segmentLabelRects() const;
  /// The plot area in viewport pixels, and the part of it the curves' value range spans.
  QRectF plotAreaInViewport() const;
  QRectF curveAreaInViewport() const;
  /// Where the placeholder's panel lies, in viewport pixels (empty when hidden).
  QRectF placeholderRectInViewport() const;
  QList<double> timeTicks() const { return m_timeTicks; }
  QStringList timeTickLabels() const;
  QList<double> valueTicks() const { return m_valueTicks; }
  QStringList valueTickLabels() const;
  QList<ClipStretch> clipStretches() const { return m_clips; }
  /// Widget coordinates of trial time `seconds` at mid-height of the plot area.
  QPoint positionOfTime(double seconds) const;

  QList<LegendEntry> legendEntries() const;
  /// Shows or hides the curve (or threshold) of legend entry `index`.
  void toggleLegendEntry(int index);

 signals:
  void seekRequested(double seconds);
  void legendChanged();
  void plotAreaChanged();

 protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  void applyCurves();
  void layoutOverlays();
  void updateAxes();
  qreal topReserve() const;
  qreal bottomReserve() const;
  qreal xOf(double t) const;  ///< chart coordinates
  qreal yOf(double value) const;
  double timeAt(qreal chartX) const;
  /// The cursor's x in viewport pixels, or nothing when off the time axis.
  std::optional<int> cursorX() const;
  void updateCursorStrip(std::optional<int> x);

  QCategoryAxis* m_timeAxis;
  QCategoryAxis* m_valueAxis;
  QList<QLineSeries*> m_series;
  QList<TimelineSeries> m_data;
  QLineSeries* m_threshold = nullptr;
  std::optional<double> m_thresholdValue;
  double m_low = 0.0, m_high = 1.0, m_tickAnchor = 0.0;
  bool m_clip = false;
  bool m_reservePrediction = false;
  QList<ClipStretch> m_clips;
  QList<double> m_timeTicks, m_valueTicks;
  QList<TimelineBand> m_segments;
  QList<TimelineBand> m_prediction;
  QList<QGraphicsRectItem*> m_segmentItems;
  QList<QGraphicsSimpleTextItem*> m_segmentTexts;
  QList<QGraphicsRectItem*> m_predictionItems;
  QList<QGraphicsRectItem*> m_clipItems;
  QGraphicsTextItem* m_placeholder;
  QGraphicsRectItem* m_placeholderPanel;  // under the text, over the lines: nothing strikes it through
  qreal m_extraLeft = 0.0, m_extraRight = 0.0;
  qreal m_baseMargins[4] = {0, 0, 0, 0};  ///< the chart layout's own contents margins
  bool m_laying = false;
  bool m_layoutPending = false;
  double m_cursorTime = 0.0;
  QPixmap m_cache;  ///< the chart without the cursor
  bool m_cacheDirty = true;
};

}  // namespace intentscope::widgets
