#include "widgets/analysis/figure_view.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QMouseEvent>
#include <QPainter>
#include <QSvgRenderer>

#include "engine/common/atomic_file.h"
#include "widgets/figures/svg_raster.h"

namespace intentscope::widgets {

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

std::optional<QString> FigureView::exportTo(const QString& file) const {
  if (m_svg.empty()) return tr("There is no figure to export.");
  const QString suffix = QFileInfo(file).suffix().toLower();
  try {
    const std::filesystem::path path = file.toStdString();
    if (suffix == QLatin1String("svg")) WriteFileAtomically(path, m_svg);
    else if (suffix == QLatin1String("png")) figures::SvgToPng(m_svg, path);
    else if (suffix == QLatin1String("pdf")) figures::SvgToPdf(m_svg, path);
    else return tr("%1: choose a file ending in .svg, .png or .pdf").arg(file);
  } catch (const std::exception& e) {
    return QString::fromUtf8(e.what());
  }
  return std::nullopt;
}

void FigureView::chooseExport() {
  QString selected;
  const QString file = QFileDialog::getSaveFileName(
      this, tr("Export figure"), m_name + QStringLiteral(".pdf"),
      tr("PDF, vector (*.pdf);;SVG (*.svg);;PNG, 300 dpi (*.png)"), &selected);
  if (file.isEmpty()) return;
  if (const auto error = exportTo(file)) QMessageBox::warning(this, tr("Cannot export the figure"), *error);
}

void FigureView::setSvg(const std::string& svg, const QString& name) {
  m_svg = svg;
  m_name = name;
  m_renderer->load(QByteArray::fromStdString(svg));
  m_hits.clear();
  m_hovered.clear();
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
  return QRectF(to.left() + (it->left() - box.left()) * sx, to.top() + (it->top() - box.top()) * sy,
                it->width() * sx, it->height() * sy);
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

void FigureView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), Qt::white);
  if (!m_renderer->isValid()) return;
  m_renderer->render(&painter, target());
  if (!m_hovered.isEmpty()) {
    painter.setPen(QPen(QColor(0, 0, 0), 2));
    painter.drawRect(elementRect(m_hovered));
  }
}

void FigureView::mouseMoveEvent(QMouseEvent* event) {
  const QString id = elementAt(event->position());
  if (id != m_hovered) {
    m_hovered = id;
    update();
  }
  if (!id.isEmpty()) emit hovered(id, event->globalPosition().toPoint());
}

void FigureView::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return QWidget::mousePressEvent(event);
  const QString id = elementAt(event->position());
  if (!id.isEmpty()) emit clicked(id);
}

}  // namespace intentscope::widgets
