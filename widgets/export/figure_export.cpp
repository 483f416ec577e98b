#include "widgets/export/figure_export.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QGraphicsLayout>
#include <QGraphicsView>
#include <QGraphicsWidget>
#include <QImage>
#include <QLayout>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <QSvgGenerator>
#include <QWidget>

#include "engine/common/atomic_file.h"
#include "engine/eval/chart.h"
#include "widgets/figures/svg_raster.h"

namespace intentscope::widgets {
namespace {

constexpr double kMmPerInch = 25.4;

QString suffixOf(const QString& file) { return QFileInfo(file).suffix().toLower(); }

std::optional<QString> unknownSuffix(const QString& file) {
  return QCoreApplication::translate("FigureExport", "%1: the file name must end in .png, .svg or .pdf").arg(file);
}

// Paints `widget` scaled to fit `deviceLogical` into `painter`. QWidget::render
// draws a graphics view (the timelines' charts) from its viewport's pixmap,
// so each is left out of it and drawn from its scene instead: vector lines
// and text in SVG and PDF, full resolution in PNG.
void paintWidget(QWidget* widget, QPainter& painter, QSizeF deviceLogical) {
  const QSizeF drawn = widget->size();
  const double scale = std::min(deviceLogical.width() / drawn.width(), deviceLogical.height() / drawn.height());
  painter.scale(scale, scale);
  QRegion rest(widget->rect());
  QList<QGraphicsView*> views;
  for (QGraphicsView* view : widget->findChildren<QGraphicsView*>()) {
    if (!view->isVisibleTo(widget)) continue;
    views << view;
    rest -= QRect(view->viewport()->mapTo(widget, QPoint()), view->viewport()->size());
  }
  widget->render(&painter, QPoint(), rest, QWidget::DrawWindowBackground | QWidget::DrawChildren);
  for (QGraphicsView* view : views) {
    const QRect target(view->viewport()->mapTo(widget, QPoint()), view->viewport()->size());
    painter.save();
    painter.setClipRect(target);
    view->render(&painter, QRectF(target), view->viewport()->rect());
    painter.restore();
  }
}

// Lays `widget` out at `logical` pixels for the duration of `draw`, then
// gives it back its size. Charts lay themselves out on posted layout
// requests, hence the posted events are delivered (no input, no timers).
void relayout(QWidget* widget, QSize size) {
  widget->resize(size);
  for (int pass = 0; pass < 8; ++pass) {
    if (widget->layout() != nullptr) widget->layout()->activate();
    for (QGraphicsView* view : widget->findChildren<QGraphicsView*>())
      for (QGraphicsItem* item : view->items())
        if (item->isWidget() && static_cast<QGraphicsWidget*>(item)->layout() != nullptr)
          static_cast<QGraphicsWidget*>(item)->layout()->activate();
    QCoreApplication::sendPostedEvents();
  }
}

template <typename Draw>
void atSize(QWidget* widget, QSize logical, Draw draw) {
  const QSize old = widget->size();
  relayout(widget, logical);
  draw();
  relayout(widget, old);
}

std::optional<QString> writeWidget(QWidget* widget, const QString& file, const ExportOptions& options) {
  const double dpi = widget->logicalDpiX();
  const double heightMm =
      options.heightMm > 0 ? options.heightMm : options.widthMm * widget->height() / std::max(1, widget->width());
  const QSize logical(static_cast<int>(std::lround(options.widthMm / kMmPerInch * dpi)),
                      static_cast<int>(std::lround(heightMm / kMmPerInch * dpi)));
  if (logical.width() < 8 || logical.height() < 8)
    return QCoreApplication::translate("FigureExport", "%1: the figure is too small to draw").arg(file);
  QSaveFile out(file);
  if (!out.open(QIODevice::WriteOnly))
    return QCoreApplication::translate("FigureExport", "%1: cannot write: %2").arg(file, out.errorString());
  const QString suffix = suffixOf(file);
  bool drawn = false;
  atSize(widget, logical, [&] {
    if (suffix == "svg") {
      QSvgGenerator svg;
      svg.setOutputDevice(&out);
      svg.setSize(logical);
      svg.setViewBox(QRect(QPoint(), logical));
      svg.setResolution(static_cast<int>(std::lround(dpi)));
      svg.setTitle(widget->windowTitle());
      QPainter painter(&svg);
      paintWidget(widget, painter, logical);
      drawn = painter.end();
    } else if (suffix == "pdf") {
      QPdfWriter pdf(&out);
      pdf.setPageSize(QPageSize(QSizeF(options.widthMm, heightMm), QPageSize::Millimeter));
      pdf.setPageMargins(QMarginsF());
      pdf.setResolution(static_cast<int>(std::lround(dpi)));  // 1 device px = 1 logical px
      QPainter painter(&pdf);
      paintWidget(widget, painter, logical);
      drawn = painter.end();
    } else if (suffix == "png") {
      const QSize pixels(static_cast<int>(std::lround(options.widthMm / kMmPerInch * options.dpi)),
                         static_cast<int>(std::lround(heightMm / kMmPerInch * options.dpi)));
      QImage image(pixels, QImage::Format_RGB32);
      image.fill(Qt::white);
      image.setDotsPerMeterX(static_cast<int>(std::lround(options.dpi / 0.0254)));
      image.setDotsPerMeterY(image.dotsPerMeterX());
      QPainter painter(&image);
      painter.setRenderHint(QPainter::Antialiasing);
      painter.setRenderHint(QPainter::TextAntialiasing);
      painter.scale(options.dpi / dpi, options.dpi / dpi);
      paintWidget(widget, painter, logical);
      painter.end();
      drawn = image.save(&out, "PNG");
    }
  });
  if (suffix != "svg" && suffix != "pdf" && suffix != "png") {
    out.cancelWriting();
    return unknownSuffix(file);
  }
  if (!drawn || !out.commit())
    return QCoreApplication::translate("FigureExport", "%1: cannot write: %2").arg(file, out.errorString());
  return std::nullopt;
}

}  // namespace

QString CsvPathFor(const QString& file) {
  const QFileInfo info(file);
  return info.dir().filePath(info.completeBaseName() + QStringLiteral(".csv"));
}

std::optional<QString> ExportFigure(const FigureSource& source, const QString& file, const ExportOptions& options) {
  if (options.widthMm <= 0 || options.heightMm < 0 || options.dpi <= 0)
    return QCoreApplication::translate("FigureExport", "%1: width, height and dpi must be positive").arg(file);
  if (!source.vector && suffixOf(file) != "png")
    return QCoreApplication::translate("FigureExport", "%1: this figure exports as PNG only").arg(file);
  if (auto error = source.write(file, options)) return error;
  if (options.csv && source.csv) {
    try {
      WriteFileAtomically(CsvPathFor(file).toStdString(), source.csv());
    } catch (const std::exception& e) {
      return QString::fromUtf8(e.what());
    }
  }
  return std::nullopt;
}

FigureSource ChartSource(const eval::NamedChart& chart, const QString& title) {
  FigureSource s;
  s.title = title;
  s.stem = QString::fromStdString(chart.name);
  s.defaultMm = QSizeF(chart.style.width_in * kMmPerInch, chart.style.height_in * kMmPerInch);
  s.write = [c = chart](const QString& file, const ExportOptions& options) -> std::optional<QString> {
    eval::FigureStyle style = c.style;
    style.width_in = options.widthMm / kMmPerInch;
    style.height_in = options.heightMm / kMmPerInch;
    const std::string svg = eval::RenderSvg(c.chart, style);
    const QString suffix = suffixOf(file);
    try {
      if (suffix == "svg")
        WriteFileAtomically(file.toStdString(), svg);
      else if (suffix == "png")
        figures::SvgToPng(svg, file.toStdString(), options.dpi);
      else if (suffix == "pdf")
        figures::SvgToPdf(svg, file.toStdString());
      else
        return unknownSuffix(file);
    } catch (const std::exception& e) {
      return QString::fromUtf8(e.what());
    }
    return std::nullopt;
  };
  s.csv = [c = chart] { return eval::ChartToCsv(c.chart); };
  return s;
}

FigureSource WidgetSource(QWidget* widget, const QString& title, const QString& stem,
                          std::function<std::string()> csv) {
  FigureSource s;
  s.title = title;
  s.stem = stem;
  s.defaultMm = QSizeF(181.9, 0);  // IEEE two columns (7.16 in), the on-screen aspect
  s.write = [widget](const QString& file, const ExportOptions& options) { return writeWidget(widget, file, options); };
  s.csv = std::move(csv);
  return s;
}

}  // namespace intentscope::widgets
