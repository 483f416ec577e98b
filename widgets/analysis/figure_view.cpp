#include "widgets/analysis/figure_view.h"

#include <QAction>
#include <QMouseEvent>
#include <QPaintEvent>
#include <QPainter>
#include <QSvgRenderer>

#include "widgets/export/figure_export_dialog.h"

namespace intentscope::widgets {
namespace {

constexpr int kOutlinePx = 2;  ///< the hovered mark's outline

}  // namespace

FigureView::FigureView(QWidget* parent) : QWidget(parent), m_renderer(new QSvgRenderer(this)) {
  setMouseTracking(true);
  setMinimumSize(200, 150);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  auto* exportAction = new QAction(tr("Export Figure…"), this);
  exportAction->setObjectName("exportFigureAction");
  connect(exportAction, &QAction::triggered, this, &FigureView::chooseExport);
  addAction(exportAction);
  setContextMenuPolicy(Qt::ActionsContextMenu);
}

FigureSource FigureView::source() const {
  return ChartSource(m_chart, QString::fromStdString(eval::ChartTitle(m_chart.chart)));
}

std::optional<QString> FigureView::exportTo(const QString& file, std::optional<ExportOptions> options) const {
  if (m_svg.empty()) return tr("There is no figure to export.");
  ExportOptions o;
  o.widthMm = m_chart.style.width_in * 25.4;  // the report's own size: the report's bytes
  o.heightMm = m_chart.style.height_in * 25.4;
  return ExportFigure(source(), file, options.value_or(o));
}

void FigureView::chooseExport() {
  if (m_svg.empty()) return;
  FigureExportDialog dialog({source()}, 0, this);
  dialog.exec();
}

void FigureView::setChart(const eval::NamedChart& chart) {
  m_chart = chart;
  m_svg = eval::RenderSvg(chart.chart, chart.style);
  m_name = QString::fromStdString(chart.name);
  m_renderer->load(QByteArray::fromStdString(m_svg));
  m_hits.clear();
  m_hovered.clear();
  m_rendered = QPixmap();
  updateGeometry();
  update();
}

void FigureView::setHitIds(const QStringList& ids) {
  m_hits.clear();
  for (const QString& id : ids) {
    if (!m_renderer->elementExists(id)) continue;
    // Bounds are in the element's own coordinates; its parents' transforms map them.
    m_hits.insert(id, m_renderer->transformForElement(id).mapRect(m_renderer->boundsOnElement(id)));
  }
}

QRectF FigureView::target() const {
  const QSizeF figure = m_renderer->viewBoxF().size();
  if (figure.isEmpty()) return {};
  const QSizeF size = figure.scaled(QSizeF(this->size()), Qt::KeepAspectRatio);
  return QRectF(QPointF((width() - size.width()) / 2, (height() - size.height()) / 2), size);
}

QRectF FigureView::elementRect(const QString& id) const {
  const auto it = m_hits.constFind(id);
  const QRectF box = m_renderer->viewBoxF(), to = target();
  if (it == m_hits.constEnd() || box.isEmpty()) return {};
  const double sx = to.width() / box.width(), sy = to.height() / box.height();
  return QRectF(to.left() + (it->left() - box.left()) * sx, to.top() + (it->top() - box.top()) * sy, it->width() * sx,
                it->height() * sy);
}

QString FigureView::elementAt(QPointF pos) const {
  for (auto it = m_hits.constBegin(); it != m_hits.constEnd(); ++it)
    if (elementRect(it.key()).contains(pos)) return it.key();
  return {};
}

QSize FigureView::sizeHint() const {
  const QSizeF figure = m_renderer->viewBoxF().size();
  return figure.isEmpty() ? QSize(480, 360) : (figure * 1.6).toSize();  // pt → px at ~115 dpi
}

QRect FigureView::outlineRect(const QString& id) const {
  if (id.isEmpty()) return {};
  const QRectF r = elementRect(id);
  if (r.isEmpty()) return {};
  return r.adjusted(-kOutlinePx, -kOutlinePx, kOutlinePx, kOutlinePx).toAlignedRect();
}

void FigureView::paintEvent(QPaintEvent* event) {
  QPainter painter(this);
  painter.fillRect(event->rect(), Qt::white);
  if (!m_renderer->isValid()) return;
  const QRectF to = target();
  const QRect covered = to.toAlignedRect();
  const qreal ratio = devicePixelRatioF();
  if (m_rendered.isNull() || m_rendered.size() != covered.size() * ratio || m_rendered.devicePixelRatio() != ratio) {
    // Rendered where the figure falls within its whole pixels, so the
    // pixmap is what rendering at `to` directly would draw.
    m_rendered = QPixmap(covered.size() * ratio);
    m_rendered.setDevicePixelRatio(ratio);
    m_rendered.fill(Qt::white);
    QPainter into(&m_rendered);
    m_renderer->render(&into, to.translated(-covered.topLeft()));
  }
  painter.drawPixmap(covered.topLeft(), m_rendered);
  if (!m_hovered.isEmpty()) {
    painter.setPen(QPen(QColor(0, 0, 0), kOutlinePx));
    painter.drawRect(elementRect(m_hovered));
  }
}

void FigureView::resizeEvent(QResizeEvent* event) {
  // A new size may move the figure within its pixels though its pixmap's size stays.
  m_rendered = QPixmap();
  QWidget::resizeEvent(event);
}

void FigureView::mouseMoveEvent(QMouseEvent* event) {
  const QString id = elementAt(event->position());
  if (id != m_hovered) {
    update(outlineRect(m_hovered));
    m_hovered = id;
    update(outlineRect(m_hovered));
  }
  if (!id.isEmpty()) emit hovered(id, event->globalPosition().toPoint());
}

void FigureView::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return QWidget::mousePressEvent(event);
  const QString id = elementAt(event->position());
  if (!id.isEmpty()) emit clicked(id);
}

}  // namespace intentscope::widgets
