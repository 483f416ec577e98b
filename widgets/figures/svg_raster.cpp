#include "widgets/figures/svg_raster.h"

#include <cmath>
#include <cstdlib>
#include <memory>
#include <vector>
#include <stdexcept>

#include <QByteArray>
#include <QColor>
#include <QFont>
#include <QFontMetricsF>
#include <QGuiApplication>
#include <QImage>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QRegularExpression>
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

// QtSvg hands text to a PDF as outlines, so a figure's titles and labels
// could not be searched, selected or read by a screen reader. The engine's
// figures write text in one narrow form (svg_figure.cpp's Canvas::Text):
// `<text x y [transform="translate(x,y) rotate(a)"] font-size
// [text-anchor] [font-weight="bold"] [fill] [id]>escaped</text>` — those
// are lifted out and drawn with QPainter::drawText, which the PDF keeps as
// text in an embedded font.
struct TextRun {
  QPointF at;
  double rotate = 0;
  double size = 8;
  bool bold = false;
  QString anchor = QStringLiteral("start");
  QColor fill = Qt::black;
  QString text;
};

QString Attribute(const QString& attrs, const QString& name) {
  const QRegularExpression re(QStringLiteral("\\b%1=\"([^\"]*)\"").arg(name));
  const QRegularExpressionMatch m = re.match(attrs);
  return m.hasMatch() ? m.captured(1) : QString();
}

QString Unescape(QString text) {
  text.replace(QStringLiteral("&lt;"), QStringLiteral("<"));
  text.replace(QStringLiteral("&gt;"), QStringLiteral(">"));
  text.replace(QStringLiteral("&quot;"), QStringLiteral("\""));
  text.replace(QStringLiteral("&apos;"), QStringLiteral("'"));
  text.replace(QStringLiteral("&amp;"), QStringLiteral("&"));
  return text;
}

// Removes the text elements from `svg`, returning them.
std::vector<TextRun> LiftText(QString& svg) {
  static const QRegularExpression element(QStringLiteral("<text([^>]*)>([^<]*)</text>"));
  static const QRegularExpression transform(
      QStringLiteral("translate\\(([-0-9.e]+),([-0-9.e]+)\\)(?:\\s*rotate\\(([-0-9.e]+)\\))?"));
  std::vector<TextRun> runs;
  QString rest;
  qsizetype last = 0;
  for (auto it = element.globalMatch(svg); it.hasNext();) {
    const QRegularExpressionMatch m = it.next();
    rest += QStringView(svg).mid(last, m.capturedStart() - last);
    last = m.capturedEnd();
    const QString attrs = m.captured(1);
    TextRun run;
    run.at = QPointF(Attribute(attrs, "x").toDouble(), Attribute(attrs, "y").toDouble());
    if (const QRegularExpressionMatch t = transform.match(Attribute(attrs, "transform")); t.hasMatch()) {
      run.at += QPointF(t.captured(1).toDouble(), t.captured(2).toDouble());
      run.rotate = t.captured(3).toDouble();
    }
    if (const QString size = Attribute(attrs, "font-size"); !size.isEmpty()) run.size = size.toDouble();
    run.bold = Attribute(attrs, "font-weight") == QLatin1String("bold");
    if (const QString anchor = Attribute(attrs, "text-anchor"); !anchor.isEmpty()) run.anchor = anchor;
    if (const QString fill = Attribute(attrs, "fill"); !fill.isEmpty()) run.fill = QColor(fill);
    run.text = Unescape(m.captured(2));
    runs.push_back(run);
  }
  rest += QStringView(svg).mid(last);
  svg = rest;
  return runs;
}

// Draws `runs` in the figure's coordinates (1 unit = 1 pt) onto `painter`,
// whose device has `dpi` dots per inch and is `scale` device dots per unit.
void DrawText(QPainter& painter, const std::vector<TextRun>& runs, double dpi, double scale) {
  for (const TextRun& run : runs) {
    QFont font(QStringLiteral("DejaVu Sans"));
    // A point size is device dots × 72 / dpi before the painter's scale.
    font.setPointSizeF(run.size * 72.0 / dpi);
    font.setBold(run.bold);
    painter.save();
    painter.scale(scale, scale);
    painter.translate(run.at);
    painter.rotate(run.rotate);
    painter.setFont(font);
    painter.setPen(run.fill);
    const double width = QFontMetricsF(font, painter.device()).horizontalAdvance(run.text);
    const double dx = run.anchor == QLatin1String("middle") ? -width / 2
                      : run.anchor == QLatin1String("end")  ? -width
                                                            : 0;
    painter.drawText(QPointF(dx, 0), run.text);
    painter.restore();
  }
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
  QString shapes = QString::fromStdString(svg);
  const std::vector<TextRun> text = LiftText(shapes);
  QSvgRenderer renderer(shapes.toUtf8());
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
    DrawText(painter, text, writer.resolution(), writer.width() / points.width());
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
