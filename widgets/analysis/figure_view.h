#pragma once

#include <optional>
#include <string>

#include <QHash>
#include <QPixmap>
#include <QRectF>
#include <QStringList>
#include <QWidget>

#include "engine/eval/chart.h"
#include "widgets/export/figure_export.h"

class QSvgRenderer;

namespace intentscope::widgets {

/// One of the report's figures (engine/eval/svg_figure.h — the one figure
/// implementation, so the window shows what a report contains), drawn at the
/// largest size that fits with its aspect ratio kept. The figure's marks
/// carry ids; setHitIds() names those a pointer may hit, and elementAt()
/// says which one is under a point (hover and clicks of the views above it).
///
/// The figure is rendered once per size and figure into a pixmap: QtSvg
/// draws every element on each render (≈ 7–8 ms of CPU for the demo study's
/// 12 × 13 confusion matrix), which a hover must not pay (docs/PERFORMANCE.md).
/// A hover repaints the old and the new mark's outline only, over that pixmap.
class FigureView : public QWidget {
  Q_OBJECT

 public:
  explicit FigureView(QWidget* parent = nullptr);

  /// Shows `chart` at its default size — the report's SVG, byte for byte.
  void setChart(const eval::NamedChart& chart);
  const eval::NamedChart& chart() const { return m_chart; }
  const std::string& svg() const { return m_svg; }
  QString name() const { return m_name; }
  /// The marks a pointer may hit, e.g. "cell-0-3" (their bounds are measured once).
  void setHitIds(const QStringList& ids);
  /// The hit id under `pos` (widget pixels), or an empty string.
  QString elementAt(QPointF pos) const;
  /// Where mark `id` is drawn, in widget pixels (empty if unknown).
  QRectF elementRect(const QString& id) const;
  /// Writes the figure as the file's suffix says (.svg, .png, .pdf), laid
  /// out at `options`' size; by default at the report's size, so .svg is the
  /// report's bytes and .png/.pdf what `intentscope-cli evaluate` writes.
  /// Returns the error, or nothing on success.
  std::optional<QString> exportTo(const QString& file, std::optional<ExportOptions> options = {}) const;
  /// What File → Export Figure… lists for this figure.
  FigureSource source() const;
  /// The Export Figure dialog for this figure; the context menu's "Export Figure…".
  void chooseExport();

 signals:
  void hovered(const QString& id, QPoint globalPos);
  void clicked(const QString& id);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  QSize sizeHint() const override;

 private:
  QRectF target() const;  ///< where the figure is drawn
  /// What a repaint of mark `id`'s outline covers (empty for none).
  QRect outlineRect(const QString& id) const;

  QSvgRenderer* m_renderer;
  eval::NamedChart m_chart;
  std::string m_svg;
  QString m_name;
  QHash<QString, QRectF> m_hits;  ///< in the figure's viewBox coordinates
  QString m_hovered;
  /// The figure as drawn at target(), covering target().toAlignedRect(); null
  /// until painted at the current size and figure.
  QPixmap m_rendered;
};

}  // namespace intentscope::widgets
