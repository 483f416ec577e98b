#include "widgets/timeline/timeline_plot.h"

#include <algorithm>

#include <QBrush>
#include <QChart>
#include <QGraphicsRectItem>
#include <QGraphicsSimpleTextItem>
#include <QGraphicsTextItem>
#include <QTextDocument>
#include <QTextOption>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QMouseEvent>
#include <QPainter>
#include <QPen>
#include <QValueAxis>

namespace intentscope::widgets {
namespace {
// Qt Charts draws its plot-area background at z 0, grid at 2 and series at
// 4: the bands sit between, under the grid and the curves.
constexpr qreal kBandZ = 1.0;
constexpr qreal kCursorZ = 10.0;
}  // namespace

TimelinePlot::TimelinePlot(const QString& title, QWidget* parent) : QChartView(parent) {
  auto* chart = new QChart;
  chart->setTitle(title);
  chart->setMargins(QMargins(4, 2, 4, 2));
  chart->legend()->setAlignment(Qt::AlignRight);
  chart->legend()->setShowToolTips(true);
  m_timeAxis = new QValueAxis;
  m_timeAxis->setTitleText(tr("time [s]"));
  m_timeAxis->setLabelFormat("%.1f");
  m_timeAxis->setRange(0.0, 1.0);
  m_valueAxis = new QValueAxis;
  m_valueAxis->setRange(0.0, 1.0);
  m_valueAxis->setTickCount(3);
  chart->addAxis(m_timeAxis, Qt::AlignBottom);
  chart->addAxis(m_valueAxis, Qt::AlignLeft);
  setChart(chart);
  setRenderHint(QPainter::Antialiasing);
  setMinimumHeight(110);
  setMouseTracking(false);

  m_placeholder = new QGraphicsTextItem(chart);
  m_placeholder->setDefaultTextColor(QColor(110, 110, 110));
  m_placeholder->setZValue(kCursorZ);
  QTextOption centred(Qt::AlignHCenter);
  centred.setWrapMode(QTextOption::WordWrap);
  m_placeholder->document()->setDefaultTextOption(centred);
  connect(chart, &QChart::plotAreaChanged, this, &TimelinePlot::layoutOverlays);
  connect(m_timeAxis, &QValueAxis::rangeChanged, this, &TimelinePlot::layoutOverlays);
  connect(m_valueAxis, &QValueAxis::rangeChanged, this, &TimelinePlot::layoutOverlays);
  // Any change of what the chart shows (curves, bands, legend, layout) makes
  // the cached rendering stale; the cursor is not part of the scene.
  connect(scene(), &QGraphicsScene::changed, this, [this] {
    m_cacheDirty = true;
    viewport()->update();
  });
}

void TimelinePlot::setTitle(const QString& title) { chart()->setTitle(title); }

void TimelinePlot::setTimeRange(double start, double end) {
  m_timeAxis->setRange(start, end > start ? end : start + 1.0);
}

void TimelinePlot::setValueRange(double low, double high, const QString& unit) {
  m_valueAxis->setRange(low, high);
  m_valueAxis->setTitleText(unit);
}

void TimelinePlot::setSeries(const QList<TimelineSeries>& series) {
  QChart* c = chart();
  // Reuse curves where possible: a trial switch replaces points, not items.
  while (m_series.size() > series.size()) {
    QLineSeries* s = m_series.takeLast();
    c->removeSeries(s);
    delete s;
  }
  for (qsizetype i = 0; i < series.size(); ++i) {
    QLineSeries* s = nullptr;
    if (i < m_series.size()) {
      s = m_series[i];
    } else {
      s = new QLineSeries;
      c->addSeries(s);
      s->attachAxis(m_timeAxis);
      s->attachAxis(m_valueAxis);
      s->setUseOpenGL(false);
      m_series.append(s);
    }
    s->setName(series[i].name);
    QPen pen(series[i].color, 1.6);
    pen.setStyle(series[i].style);
    s->setPen(pen);
    s->replace(series[i].points);
  }
  attachLegendToggles();
  m_placeholder->setVisible(series.isEmpty() && !m_placeholder->toPlainText().isEmpty());
}

void TimelinePlot::attachLegendToggles() {
  for (QLegendMarker* marker : chart()->legend()->markers()) {
    if (marker->series() == m_threshold) {
      marker->setVisible(false);
      continue;
    }
    marker->disconnect(this);
    connect(marker, &QLegendMarker::clicked, this, [marker] {
      QAbstractSeries* series = marker->series();
      series->setVisible(!series->isVisible());
      marker->setVisible(true);  // hiding a series hides its marker too; keep it clickable
      const float alpha = series->isVisible() ? 1.0f : 0.35f;
      QColor label = marker->labelBrush().color();
      label.setAlphaF(alpha);
      marker->setLabelBrush(label);
      QBrush brush = marker->brush();
      QColor fill = brush.color();
      fill.setAlphaF(alpha);
      brush.setColor(fill);
      marker->setBrush(brush);
    });
  }
}

void TimelinePlot::setThreshold(std::optional<double> value) {
  m_thresholdValue = value;
  if (!value) {
    if (m_threshold != nullptr) {
      chart()->removeSeries(m_threshold);
      delete m_threshold;
      m_threshold = nullptr;
    }
    return;
  }
  if (m_threshold == nullptr) {
    m_threshold = new QLineSeries;
    m_threshold->setName(tr("threshold"));
    QPen pen(QColor(90, 90, 90), 1.2, Qt::DashLine);
    m_threshold->setPen(pen);
    chart()->addSeries(m_threshold);
    m_threshold->attachAxis(m_timeAxis);
    m_threshold->attachAxis(m_valueAxis);
  }
  // Long enough for any trial; the axis clips it.
  m_threshold->replace({QPointF(-1e4, *value), QPointF(1e4, *value)});
  attachLegendToggles();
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
  layoutOverlays();
}

QString TimelinePlot::placeholder() const { return m_placeholder->toPlainText(); }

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
  const QRect area = mapFromScene(chart()->mapToScene(chart()->plotArea())).boundingRect();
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
  painter.drawPixmap(exposed, m_cache,
                     QRectF(QPointF(exposed.topLeft()) * dpr, QSizeF(exposed.size()) * dpr).toRect());
  if (const std::optional<int> x = cursorX()) {
    const QRect area = mapFromScene(chart()->mapToScene(chart()->plotArea())).boundingRect();
    painter.setPen(QPen(QColor(220, 30, 30), 1.5));
    painter.drawLine(QPointF(*x + 0.5, area.top()), QPointF(*x + 0.5, area.bottom()));
  }
}

QPoint TimelinePlot::positionOfTime(double seconds) const {
  const QRectF area = chart()->plotArea();
  const QPointF scenePoint(chart()->mapToPosition(QPointF(seconds, m_valueAxis->min())).x(),
                           area.center().y());
  return mapFromScene(chart()->mapToScene(scenePoint));
}

void TimelinePlot::layoutOverlays() {
  QChart* c = chart();
  const QRectF area = c->plotArea();
  const auto xOf = [&](double t) {
    return std::clamp(c->mapToPosition(QPointF(t, m_valueAxis->min())).x(), area.left(), area.right());
  };
  const auto ensure = [c](QList<QGraphicsRectItem*>& items, qsizetype count) {
    while (items.size() > count) delete items.takeLast();
    while (items.size() < count) {
      auto* item = new QGraphicsRectItem(c);
      item->setPen(Qt::NoPen);
      item->setZValue(kBandZ);
      items.append(item);
    }
  };
  ensure(m_segmentItems, m_segments.size());
  while (m_segmentTexts.size() > m_segments.size()) delete m_segmentTexts.takeLast();
  while (m_segmentTexts.size() < m_segments.size()) {
    auto* text = new QGraphicsSimpleTextItem(c);
    text->setZValue(kBandZ + 0.1);
    QFont font = text->font();
    font.setPointSizeF(7.5);
    text->setFont(font);
    m_segmentTexts.append(text);
  }
  for (qsizetype i = 0; i < m_segments.size(); ++i) {
    const TimelineBand& band = m_segments[i];
    const qreal left = xOf(band.start), right = xOf(band.end);
    QColor fill = band.color;
    fill.setAlpha(45);
    m_segmentItems[i]->setBrush(fill);
    m_segmentItems[i]->setRect(left, area.top(), std::max<qreal>(right - left, 0.0), area.height());
    m_segmentTexts[i]->setText(band.text);
    m_segmentTexts[i]->setBrush(band.color.darker(140));
    m_segmentTexts[i]->setPos(left + 3, area.bottom() - 14);
    m_segmentTexts[i]->setVisible(right - left > 30);
  }
  ensure(m_predictionItems, m_prediction.size());
  for (qsizetype i = 0; i < m_prediction.size(); ++i) {
    const TimelineBand& band = m_prediction[i];
    const qreal left = xOf(band.start), right = xOf(band.end);
    m_predictionItems[i]->setBrush(band.color);
    m_predictionItems[i]->setToolTip(band.text);
    m_predictionItems[i]->setZValue(kCursorZ - 1);
    m_predictionItems[i]->setRect(left, area.top(), std::max<qreal>(right - left, 0.0), 6.0);
  }
  m_placeholder->setTextWidth(std::max<qreal>(area.width() - 16.0, 40.0));  // wraps long reasons
  m_placeholder->setPos(area.center() - m_placeholder->boundingRect().center());
}

void TimelinePlot::mousePressEvent(QMouseEvent* event) {
  const QPointF scenePos = mapToScene(event->position().toPoint());
  const QPointF chartPos = chart()->mapFromScene(scenePos);
  if (event->button() == Qt::LeftButton && chart()->plotArea().contains(chartPos)) {
    emit seekRequested(chart()->mapToValue(chartPos).x());
    event->accept();
    return;
  }
  QChartView::mousePressEvent(event);  // the legend handles its own clicks
}

void TimelinePlot::mouseMoveEvent(QMouseEvent* event) {
  const QPointF chartPos = chart()->mapFromScene(mapToScene(event->position().toPoint()));
  if ((event->buttons() & Qt::LeftButton) && chart()->plotArea().contains(chartPos)) {
    emit seekRequested(chart()->mapToValue(chartPos).x());  // drag to scrub
    event->accept();
    return;
  }
  QChartView::mouseMoveEvent(event);
}

}  // namespace intentscope::widgets
