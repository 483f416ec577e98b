#include "widgets/timeline/timeline_plot.h"

#include <algorithm>
#include <cmath>

#include <QBrush>
#include <QCategoryAxis>
#include <QChart>
#include <QFontMetricsF>
#include <QGraphicsLayout>
#include <QGraphicsRectItem>
#include <QGraphicsSimpleTextItem>
#include <QGraphicsTextItem>
#include <QLegend>
#include <QLineSeries>
#include <QLocale>
#include <QMouseEvent>
#include <QPainter>
#include <QTextDocument>
#include <QTextOption>

#include "widgets/timeline/timeline_ticks.h"

namespace intentscope::widgets {
namespace {
// Qt Charts draws its plot-area background at z 0, grid at 2 and series at
// 4: the bands sit between, under the grid and the curves.
constexpr qreal kBandZ = 1.0;
constexpr qreal kCursorZ = 10.0;
constexpr qreal kPredictionBand = 6.0;        // px, the predicted-label band
constexpr qreal kClipMark = 4.0;              // px, a hatched strip beyond each clipped edge
constexpr qreal kMinTimeTickSpacing = 60.0;   // px between time ticks, at least
constexpr qreal kMinValueTickSpacing = 26.0;  // px between value ticks, at least
constexpr double kClipTolerance = 1e-9;

QFont segmentFont(const QFont& base) {
  QFont font = base;
  font.setPointSizeF(std::max(7.0, base.pointSizeF() * 0.85));
  return font;
}

/// Replaces `axis`' categories by one per tick, labelled at its value.
void setTicks(QCategoryAxis* axis, const QList<double>& values, const QStringList& labels) {
  bool same = axis->categoriesLabels() == labels;
  for (qsizetype i = 0; same && i < values.size(); ++i) same = axis->endValue(labels[i]) == values[i];
  if (same) return;
  const QStringList old = axis->categoriesLabels();
  for (qsizetype i = old.size() - 1; i >= 0; --i) axis->remove(old[i]);
  if (values.isEmpty()) return;
  // Labels sit on each category's upper end; the first category starts one
  // step below the first tick, outside the range, so only ticks are drawn.
  const double step = values.size() > 1 ? values[1] - values[0] : 1.0;
  axis->setStartValue(values[0] - step);
  for (qsizetype i = 0; i < values.size(); ++i) axis->append(labels[i], values[i]);
}

/// Merges overlapping or touching intervals (sorted by start).
QList<ClipStretch> merged(QList<ClipStretch> stretches) {
  std::sort(stretches.begin(), stretches.end(), [](const ClipStretch& a, const ClipStretch& b) {
    return a.above != b.above ? a.above : a.start < b.start;
  });
  QList<ClipStretch> result;
  for (const ClipStretch& s : stretches) {
    if (!result.isEmpty() && result.back().above == s.above && s.start <= result.back().end + 1e-9)
      result.back().end = std::max(result.back().end, s.end);
    else
      result.append(s);
  }
  return result;
}

}  // namespace

QPen timelinePen(const TimelineSeries& series) {
  QPen pen(series.color, 1.8);
  if (series.style != Qt::SolidLine) pen.setCapStyle(Qt::FlatCap);  // dashes as long as the pattern says
  switch (series.style) {
    case Qt::DashLine:
      pen.setDashPattern({3.5, 2.5});
      break;  // 6.3 px dashes, 4.5 px gaps
    case Qt::DotLine:
      pen.setDashPattern({1.0, 2.0});
      break;
    case Qt::DashDotLine:
      pen.setDashPattern({3.5, 2.0, 1.0, 2.0});
      break;
    default:
      pen.setStyle(series.style);
      break;
  }
  return pen;
}

TimelinePlot::TimelinePlot(const QString& title, QWidget* parent) : QChartView(parent) {
  auto* chart = new QChart;
  chart->setTitle(title);
  chart->setMargins(QMargins(4, 2, 4, 2));
  chart->legend()->hide();  // TimelineLegend shows every entry; this one shows what fits in a column
  m_timeAxis = new QCategoryAxis;
  m_timeAxis->setLabelsPosition(QCategoryAxis::AxisLabelsPositionOnValue);
  m_timeAxis->setTitleText(tr("time [s]"));
  m_timeAxis->setRange(0.0, 1.0);
  m_valueAxis = new QCategoryAxis;
  m_valueAxis->setLabelsPosition(QCategoryAxis::AxisLabelsPositionOnValue);
  m_valueAxis->setRange(0.0, 1.0);
  chart->addAxis(m_timeAxis, Qt::AlignBottom);
  chart->addAxis(m_valueAxis, Qt::AlignLeft);
  // An explicit minimum: the chart's own grows with its axes' labels, and
  // QChartView only ever raises its minimum to the chart's, so one long
  // tick row would widen the dock for good.
  chart->setMinimumSize(QSizeF(160.0, 100.0));
  // QChartView made a chart of its own and gives up its ownership here: it
  // must be deleted (LeakSanitizer found four per window, one per plot).
  QChart* previous = this->chart();
  setChart(chart);
  delete previous;
  if (QGraphicsLayout* layout = chart->layout())
    layout->getContentsMargins(&m_baseMargins[0], &m_baseMargins[1], &m_baseMargins[2], &m_baseMargins[3]);
  setRenderHint(QPainter::Antialiasing);
  setMinimumHeight(110);
  setMouseTracking(false);

  m_placeholderPanel = new QGraphicsRectItem(chart);
  m_placeholderPanel->setPen(Qt::NoPen);
  m_placeholderPanel->setBrush(QColor(255, 255, 255, 235));
  m_placeholderPanel->setZValue(kCursorZ + 1);
  m_placeholder = new QGraphicsTextItem(chart);
  m_placeholder->setDefaultTextColor(QColor(110, 110, 110));
  m_placeholder->setZValue(kCursorZ + 2);
  QTextOption centred(Qt::AlignHCenter);
  centred.setWrapMode(QTextOption::WordWrap);
  m_placeholder->document()->setDefaultTextOption(centred);
  connect(chart, &QChart::plotAreaChanged, this, [this] {
    m_layoutPending = false;
    layoutOverlays();
    emit plotAreaChanged();
  });
  connect(m_timeAxis, &QValueAxis::rangeChanged, this, &TimelinePlot::layoutOverlays);
  // Any change of what the chart shows (curves, bands, layout) makes the
  // cached rendering stale; the cursor is not part of the scene.
  connect(scene(), &QGraphicsScene::changed, this, [this] {
    m_cacheDirty = true;
    viewport()->update();
  });
}

void TimelinePlot::setTitle(const QString& title) { chart()->setTitle(title); }

void TimelinePlot::setTimeRange(double start, double end) {
  m_timeAxis->setRange(start, end > start ? end : start + 1.0);
}

void TimelinePlot::setValueRange(double low, double high, const QString& unit, double tickAnchor) {
  m_low = low;
  m_high = high > low ? high : low + 1.0;
  m_tickAnchor = tickAnchor;
  m_valueAxis->setTitleText(unit);
  applyCurves();
}

void TimelinePlot::setClipToValueRange(bool clip) {
  m_clip = clip;
  applyCurves();
}

void TimelinePlot::setTimeAxisTitleVisible(bool visible) { m_timeAxis->setTitleVisible(visible); }

void TimelinePlot::reservePredictionBand(bool reserve) {
  m_reservePrediction = reserve;
  layoutOverlays();
}

void TimelinePlot::setExtraInsets(qreal left, qreal right) {
  if (std::abs(left - m_extraLeft) < 1e-6 && std::abs(right - m_extraRight) < 1e-6) return;
  m_extraLeft = left;
  m_extraRight = right;
  m_layoutPending = true;
  if (QGraphicsLayout* layout = chart()->layout())
    layout->setContentsMargins(m_baseMargins[0] + left, m_baseMargins[1], m_baseMargins[2] + right, m_baseMargins[3]);
}

void TimelinePlot::setSeries(const QList<TimelineSeries>& series) {
  QChart* c = chart();
  // A curve hidden from the legend stays hidden on the next trial or hand.
  QStringList hidden;
  for (qsizetype i = 0; i < m_data.size() && i < m_series.size(); ++i)
    if (!m_series[i]->isVisible()) hidden.append(m_data[i].name);
  m_data = series;
  // Reuse curves where possible: a trial switch replaces points, not items.
  while (m_series.size() > series.size()) {
    QLineSeries* s = m_series.takeLast();
    c->removeSeries(s);
    delete s;
  }
  while (m_series.size() < series.size()) {
    auto* s = new QLineSeries;
    c->addSeries(s);
    s->attachAxis(m_timeAxis);
    s->attachAxis(m_valueAxis);
    s->setUseOpenGL(false);
    m_series.append(s);
  }
  for (qsizetype i = 0; i < series.size(); ++i) {
    m_series[i]->setName(series[i].name);
    m_series[i]->setPen(timelinePen(series[i]));
    m_series[i]->setVisible(!hidden.contains(series[i].name));
  }
  applyCurves();
  m_placeholder->setVisible(series.isEmpty() && !m_placeholder->toPlainText().isEmpty());
  m_placeholderPanel->setVisible(m_placeholder->isVisible());
  emit legendChanged();
}

void TimelinePlot::applyCurves() {
  QList<ClipStretch> clips;
  for (qsizetype i = 0; i < m_data.size() && i < m_series.size(); ++i) {
    const QList<QPointF>& points = m_data[i].points;
    if (!m_clip) {
      m_series[i]->replace(points);
      continue;
    }
    QList<QPointF> clamped;
    clamped.reserve(points.size());
    std::optional<ClipStretch> run;
    for (const QPointF& p : points) {
      const bool above = p.y() > m_high + kClipTolerance, below = p.y() < m_low - kClipTolerance;
      clamped.append(QPointF(p.x(), std::clamp(p.y(), m_low, m_high)));
      if (run && (run->above ? !above : !below)) {
        clips.append(*run);
        run.reset();
      }
      if (above || below) {
        if (!run) run = ClipStretch{p.x(), p.x(), above};
        run->end = p.x();
      }
    }
    if (run) clips.append(*run);
    m_series[i]->replace(clamped);
  }
  m_clips = merged(clips);
  layoutOverlays();
}

QList<TimelinePlot::LegendEntry> TimelinePlot::legendEntries() const {
  QList<LegendEntry> entries;
  for (qsizetype i = 0; i < m_data.size() && i < m_series.size(); ++i) {
    const TimelineSeries& s = m_data[i];
    entries.append(
        {s.group, s.label.isEmpty() ? s.name : s.label, s.name, m_series[i]->pen(), m_series[i]->isVisible()});
  }
  if (m_threshold != nullptr) {
    const QString value = QLocale().toString(*m_thresholdValue);
    entries.append({QString(), tr("threshold"), tr("A candidate is predicted when its score exceeds %1.").arg(value),
                    m_threshold->pen(), m_threshold->isVisible()});
  }
  return entries;
}

void TimelinePlot::toggleLegendEntry(int index) {
  QLineSeries* series = index >= 0 && index < m_series.size() ? m_series[index]
                        : index == m_series.size()            ? m_threshold
                                                              : nullptr;
  if (series == nullptr) return;
  series->setVisible(!series->isVisible());
  emit legendChanged();
}

void TimelinePlot::setThreshold(std::optional<double> value) {
  m_thresholdValue = value;
  if (!value) {
    if (m_threshold != nullptr) {
      chart()->removeSeries(m_threshold);
      delete m_threshold;
      m_threshold = nullptr;
      emit legendChanged();
    }
    return;
  }
  if (m_threshold == nullptr) {
    m_threshold = new QLineSeries;
    m_threshold->setName(tr("threshold"));
    // Thin, solid, grey and level: unlike every candidate's curve (coloured,
    // or dotted / dash-dotted for a hand-over).
    m_threshold->setPen(QPen(QColor(90, 90, 90), 1.0));
    chart()->addSeries(m_threshold);
    m_threshold->attachAxis(m_timeAxis);
    m_threshold->attachAxis(m_valueAxis);
  }
  // Long enough for any trial; the axis clips it.
  m_threshold->replace({QPointF(-1e4, *value), QPointF(1e4, *value)});
  emit legendChanged();
}

void TimelinePlot::setSegments(const QList<TimelineBand>& segments) {
  m_segments = segments;
  layoutOverlays();
}

void TimelinePlot::setPredictionBand(const QList<TimelineBand>& band) {
  m_prediction = band;
  layoutOverlays();
}

void TimelinePlot::setPlaceholder(const QString& text) {
  m_placeholder->setPlainText(text);
  m_placeholder->setVisible(m_series.isEmpty() && !text.isEmpty());
  m_placeholderPanel->setVisible(m_placeholder->isVisible());
  layoutOverlays();
}

QString TimelinePlot::placeholder() const { return m_placeholder->toPlainText(); }

QStringList TimelinePlot::segmentLabels() const {
  QStringList labels;
  for (const QGraphicsSimpleTextItem* text : m_segmentTexts)
    if (text->isVisible()) labels.append(text->text());
  return labels;
}

QList<QRect> TimelinePlot::segmentLabelRects() const {
  QList<QRect> rects;
  for (const QGraphicsSimpleTextItem* text : m_segmentTexts)
    if (text->isVisible()) rects.append(mapFromScene(text->sceneBoundingRect()).boundingRect());
  return rects;
}

QRectF TimelinePlot::plotAreaInViewport() const {
  return mapFromScene(chart()->mapToScene(chart()->plotArea())).boundingRect();
}

QRectF TimelinePlot::curveAreaInViewport() const {
  const QRectF area = chart()->plotArea();
  const QRectF curves(QPointF(area.left(), yOf(m_high)), QPointF(area.right(), yOf(m_low)));
  return mapFromScene(chart()->mapToScene(curves)).boundingRect();
}

QRectF TimelinePlot::placeholderRectInViewport() const {
  if (!m_placeholderPanel->isVisible()) return {};
  return mapFromScene(m_placeholderPanel->mapToScene(m_placeholderPanel->rect())).boundingRect();
}

QStringList TimelinePlot::timeTickLabels() const { return m_timeAxis->categoriesLabels(); }
QStringList TimelinePlot::valueTickLabels() const { return m_valueAxis->categoriesLabels(); }

void TimelinePlot::setCursorTime(double seconds) {
  const std::optional<int> before = cursorX();
  m_cursorTime = seconds;
  const std::optional<int> after = cursorX();
  if (before == after) return;
  updateCursorStrip(before);
  updateCursorStrip(after);
}

std::optional<int> TimelinePlot::cursorX() const {
  if (m_cursorTime < m_timeAxis->min() || m_cursorTime > m_timeAxis->max()) return std::nullopt;
  return positionOfTime(m_cursorTime).x();
}

void TimelinePlot::updateCursorStrip(std::optional<int> x) {
  if (!x) return;
  const QRect area = plotAreaInViewport().toAlignedRect();
  viewport()->update(QRect(*x - 2, area.top() - 1, 5, area.height() + 2));
}

void TimelinePlot::resizeEvent(QResizeEvent* event) {
  m_cacheDirty = true;
  QChartView::resizeEvent(event);
}

void TimelinePlot::paintEvent(QPaintEvent* event) {
  const qreal dpr = viewport()->devicePixelRatioF();
  const QSize size = viewport()->size();
  if (m_cacheDirty || m_cache.deviceIndependentSize().toSize() != size) {
    m_cache = QPixmap(size * dpr);
    m_cache.setDevicePixelRatio(dpr);
    m_cache.fill(palette().color(QPalette::Base));
    QPainter cache(&m_cache);
    cache.setRenderHints(renderHints());
    render(&cache, QRectF(QPointF(0, 0), QSizeF(size)), viewport()->rect());
    m_cacheDirty = false;
  }
  QPainter painter(viewport());
  const QRect exposed = event->rect();
  painter.drawPixmap(exposed, m_cache, QRectF(QPointF(exposed.topLeft()) * dpr, QSizeF(exposed.size()) * dpr).toRect());
  if (const std::optional<int> x = cursorX()) {
    const QRectF area = plotAreaInViewport();
    painter.setPen(QPen(QColor(220, 30, 30), 1.5));
    painter.drawLine(QPointF(*x + 0.5, area.top()), QPointF(*x + 0.5, area.bottom()));
  }
}

qreal TimelinePlot::xOf(double t) const {
  const QRectF area = chart()->plotArea();
  const double span = m_timeAxis->max() - m_timeAxis->min();
  return area.left() + (t - m_timeAxis->min()) / span * area.width();
}

qreal TimelinePlot::yOf(double value) const {
  const QRectF area = chart()->plotArea();
  const double span = m_valueAxis->max() - m_valueAxis->min();
  return area.bottom() - (value - m_valueAxis->min()) / span * area.height();
}

double TimelinePlot::timeAt(qreal chartX) const {
  const QRectF area = chart()->plotArea();
  return m_timeAxis->min() + (chartX - area.left()) / area.width() * (m_timeAxis->max() - m_timeAxis->min());
}

QPoint TimelinePlot::positionOfTime(double seconds) const {
  const QPointF chartPoint(xOf(seconds), chart()->plotArea().center().y());
  return mapFromScene(chart()->mapToScene(chartPoint));
}

qreal TimelinePlot::topReserve() const {
  return (m_reservePrediction ? kPredictionBand + 1.0 : 0.0) + std::ceil(QFontMetricsF(segmentFont(font())).height()) +
         2.0 + (m_clip ? kClipMark : 0.0);
}

qreal TimelinePlot::bottomReserve() const { return m_clip ? kClipMark : 0.0; }

void TimelinePlot::updateAxes() {
  const QRectF area = chart()->plotArea();
  if (area.width() <= 1.0 || area.height() <= 1.0) return;

  const double t0 = m_timeAxis->min(), t1 = m_timeAxis->max();
  const double timeStep = niceStep(t1 - t0, std::max(1, static_cast<int>(area.width() / kMinTimeTickSpacing)));
  m_timeTicks = tickValues(t0, t1, timeStep);
  QStringList timeLabels;
  for (double t : m_timeTicks) timeLabels.append(tickLabel(t, timeStep));
  setTicks(m_timeAxis, m_timeTicks, timeLabels);

  // The value range maps to the plot area without its strips.
  const qreal top = topReserve(), bottom = bottomReserve();
  const qreal curvePx = std::max<qreal>(area.height() - top - bottom, 8.0);
  const double perPx = (m_high - m_low) / curvePx;
  const double min = m_low - bottom * perPx, max = m_high + top * perPx;
  if (std::abs(min - m_valueAxis->min()) > 1e-9 * (m_high - m_low) ||
      std::abs(max - m_valueAxis->max()) > 1e-9 * (m_high - m_low))
    m_valueAxis->setRange(min, max);

  double step = niceStep(m_high - m_low, std::max(1, static_cast<int>(curvePx / kMinValueTickSpacing)));
  if (m_clip) {
    // The clipped edges are ticks themselves, labelled "≥" / "≤".
    const auto divides = [&](double s) {
      const double up = (m_high - m_tickAnchor) / s, down = (m_tickAnchor - m_low) / s;
      return std::abs(up - std::round(up)) < 1e-6 && std::abs(down - std::round(down)) < 1e-6;
    };
    for (int i = 0; i < 8 && !divides(step); ++i) step = niceCeil(step * 1.01);
  }
  m_valueTicks = tickValues(m_low, m_high, step, m_tickAnchor);
  const bool clippedAbove = std::any_of(m_clips.begin(), m_clips.end(), [](const ClipStretch& c) { return c.above; });
  const bool clippedBelow = std::any_of(m_clips.begin(), m_clips.end(), [](const ClipStretch& c) { return !c.above; });
  QStringList valueLabels;
  for (double v : m_valueTicks) {
    QString label = tickLabel(v, step);
    if (clippedAbove && std::abs(v - m_high) < 1e-9 * step) label = tr("≥ %1").arg(label);
    if (clippedBelow && std::abs(v - m_low) < 1e-9 * step) label = tr("≤ %1").arg(label);
    valueLabels.append(label);
  }
  setTicks(m_valueAxis, m_valueTicks, valueLabels);
}

void TimelinePlot::layoutOverlays() {
  if (m_laying) return;  // axis changes below re-enter through rangeChanged
  m_laying = true;
  updateAxes();
  QChart* c = chart();
  const QRectF area = c->plotArea();
  const auto clampedX = [&](double t) { return std::clamp(xOf(t), area.left(), area.right()); };
  const auto ensure = [c](QList<QGraphicsRectItem*>& items, qsizetype count) {
    while (items.size() > count) delete items.takeLast();
    while (items.size() < count) {
      auto* item = new QGraphicsRectItem(c);
      item->setPen(Qt::NoPen);
      item->setZValue(kBandZ);
      items.append(item);
    }
  };

  const QFont font = segmentFont(this->font());
  const QFontMetricsF metrics(font);
  const qreal labelTop = area.top() + (m_reservePrediction ? kPredictionBand + 1.0 : 0.0);
  ensure(m_segmentItems, m_segments.size());
  while (m_segmentTexts.size() > m_segments.size()) delete m_segmentTexts.takeLast();
  while (m_segmentTexts.size() < m_segments.size()) {
    auto* text = new QGraphicsSimpleTextItem(c);
    text->setZValue(kBandZ + 0.1);
    text->setFont(font);
    m_segmentTexts.append(text);
  }
  for (qsizetype i = 0; i < m_segments.size(); ++i) {
    const TimelineBand& band = m_segments[i];
    const qreal left = clampedX(band.start), right = clampedX(band.end);
    QColor fill = band.color;
    fill.setAlpha(45);
    m_segmentItems[i]->setBrush(fill);
    m_segmentItems[i]->setRect(left, area.top(), std::max<qreal>(right - left, 0.0), area.height());
    m_segmentItems[i]->setToolTip(band.text);
    // In the label strip, which no curve enters; elided to its band.
    const qreal room = right - left - 6.0;
    const QString text = metrics.horizontalAdvance(band.text) <= room || band.shortText.isEmpty()
                             ? metrics.elidedText(band.text, Qt::ElideRight, room)
                             : metrics.elidedText(band.shortText, Qt::ElideRight, room);
    m_segmentTexts[i]->setText(text);
    m_segmentTexts[i]->setBrush(band.color.darker(150));
    m_segmentTexts[i]->setPos(left + 3, labelTop + 1.0);
    m_segmentTexts[i]->setVisible(!text.isEmpty() && text != QStringLiteral("…"));
  }

  ensure(m_predictionItems, m_prediction.size());
  for (qsizetype i = 0; i < m_prediction.size(); ++i) {
    const TimelineBand& band = m_prediction[i];
    const qreal left = clampedX(band.start), right = clampedX(band.end);
    m_predictionItems[i]->setBrush(QBrush(band.color, band.pattern));
    m_predictionItems[i]->setPen(band.pattern == Qt::SolidPattern ? QPen(Qt::NoPen) : QPen(band.color, 1.0));
    m_predictionItems[i]->setToolTip(band.text);
    m_predictionItems[i]->setZValue(kCursorZ - 1);
    m_predictionItems[i]->setRect(left, area.top(), std::max<qreal>(right - left, 0.0), kPredictionBand);
  }

  ensure(m_clipItems, m_clips.size());
  for (qsizetype i = 0; i < m_clips.size(); ++i) {
    const ClipStretch& clip = m_clips[i];
    const qreal left = clampedX(clip.start), right = std::max(clampedX(clip.end), left + 2.0);
    const qreal y = clip.above ? yOf(m_high) - kClipMark : yOf(m_low);
    m_clipItems[i]->setBrush(QBrush(QColor(90, 90, 90), Qt::BDiagPattern));
    m_clipItems[i]->setPen(QPen(QColor(90, 90, 90), 0.8));
    m_clipItems[i]->setZValue(kCursorZ - 1);
    m_clipItems[i]->setRect(left, y, right - left, kClipMark);
    const QString bound = QLocale().toString(clip.above ? m_high : m_low);
    m_clipItems[i]->setToolTip(clip.above ? tr("Off the scale: curves above %1 are drawn at %1.").arg(bound)
                                          : tr("Off the scale: curves below %1 are drawn at %1.").arg(bound));
  }
  m_placeholder->setTextWidth(std::max<qreal>(area.width() - 16.0, 40.0));  // wraps long reasons
  // At the top of the curves' range, on a panel of its own: a small plot's
  // wrapped text would otherwise run into the threshold line and the cursor.
  const qreal curvesTop = yOf(m_high);
  const QRectF text = m_placeholder->boundingRect();
  m_placeholder->setPos(area.center().x() - text.width() / 2, curvesTop + 2.0);
  m_placeholderPanel->setRect(
      m_placeholder->mapRectToParent(text).intersected(area.adjusted(1.0, 1.0, -1.0, -1.0)).adjusted(2.0, 0, -2.0, 0));
  m_laying = false;
}

void TimelinePlot::mousePressEvent(QMouseEvent* event) {
  const QPointF chartPos = chart()->mapFromScene(mapToScene(event->position().toPoint()));
  if (event->button() == Qt::LeftButton && chart()->plotArea().contains(chartPos)) {
    emit seekRequested(timeAt(chartPos.x()));
    event->accept();
    return;
  }
  QChartView::mousePressEvent(event);
}

void TimelinePlot::mouseMoveEvent(QMouseEvent* event) {
  const QPointF chartPos = chart()->mapFromScene(mapToScene(event->position().toPoint()));
  if ((event->buttons() & Qt::LeftButton) && chart()->plotArea().contains(chartPos)) {
    emit seekRequested(timeAt(chartPos.x()));  // drag to scrub
    event->accept();
    return;
  }
  QChartView::mouseMoveEvent(event);
}

}  // namespace intentscope::widgets
