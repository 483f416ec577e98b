#include "widgets/figures/svg_raster.h"

#include <cmath>
#include <cstdlib>
#include <memory>
#include <stdexcept>

#include <QByteArray>
#include <QGuiApplication>
#include <QImage>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSvgRenderer>

namespace intentscope::figures {
namespace {

// Text rendering needs a QGuiApplication; the CLI has none of its own, so one
// is created on first use (the desktop tool has its QApplication), on the offscreen platform (no display needed).
void EnsureGuiApplication() {
  if (QGuiApplication::instance() != nullptr) return;
  if (std::getenv("QT_QPA_PLATFORM") == nullptr) setenv("QT_QPA_PLATFORM", "offscreen", 1);
  static int argc = 1;
  static char name[] = "intentscope-cli";
  static char* argv[] = {name, nullptr};
  static std::unique_ptr<QGuiApplication> app = std::make_unique<QGuiApplication>(argc, argv);
}

// The figure's physical size: the engine's viewBox is in pt; without one,
// QtSvg's default size counts 90 px per inch.
QSizeF FigureSizePt(const QSvgRenderer& renderer) {
  return renderer.viewBoxF().isEmpty() ? QSizeF(renderer.defaultSize()) * (72.0 / 90.0) : renderer.viewBoxF().size();
}

}  // namespace

void SvgToPng(const std::string& svg, const std::filesystem::path& png, double dpi) {
  EnsureGuiApplication();
  QSvgRenderer renderer(QByteArray::fromStdString(svg));
  if (!renderer.isValid()) throw std::runtime_error("cannot render figure " + png.string() + ": invalid SVG");
  const QSizeF inches = FigureSizePt(renderer) / 72.0;
  QImage image((inches * dpi).toSize(), QImage::Format_ARGB32);
  const int dots_per_metre = static_cast<int>(std::lround(dpi / 0.0254));
  image.setDotsPerMeterX(dots_per_metre);
  image.setDotsPerMeterY(dots_per_metre);
  image.fill(Qt::white);
  QPainter painter(&image);
  painter.setRenderHint(QPainter::Antialiasing);
  renderer.render(&painter);
  painter.end();
  // QImage::save writes in place; write beside and rename so a figure is never torn.
  const std::filesystem::path tmp = png.string() + ".tmp.png";
  if (!image.save(QString::fromStdString(tmp.string()), "PNG"))
    throw std::runtime_error("cannot write figure " + png.string());
  std::filesystem::rename(tmp, png);
}

void SvgToPdf(const std::string& svg, const std::filesystem::path& pdf) {
  EnsureGuiApplication();
  QSvgRenderer renderer(QByteArray::fromStdString(svg));
  if (!renderer.isValid()) throw std::runtime_error("cannot render figure " + pdf.string() + ": invalid SVG");
  const QSizeF points = FigureSizePt(renderer);
  const std::filesystem::path tmp = pdf.string() + ".tmp.pdf";
  {
    QPdfWriter writer(QString::fromStdString(tmp.string()));
    writer.setCreator(QStringLiteral("intentscope-cli"));
    writer.setPageLayout(QPageLayout(QPageSize(points, QPageSize::Point), QPageLayout::Portrait, QMarginsF()));
    QPainter painter;
    if (!painter.begin(&writer)) throw std::runtime_error("cannot write figure " + pdf.string());
    renderer.render(&painter, QRectF(QPointF(0, 0), QSizeF(writer.width(), writer.height())));
    painter.end();
  }
  std::error_code ec;
  if (std::filesystem::file_size(tmp, ec) == 0 || ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot write figure " + pdf.string());
  }
  std::filesystem::rename(tmp, pdf);
}

}  // namespace intentscope::figures
