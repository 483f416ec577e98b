#pragma once

// Exporting a figure for a paper (issue 20 "Export"): any chart of the window
// — an analysis figure, the timelines, the 3D view's frame — to PNG (at a
// chosen dpi), SVG or PDF at a chosen size in millimetres, optionally with
// the data it draws as CSV beside it (same stem, .csv). Every file is written
// beside and renamed, so an export is never torn.

#include <functional>
#include <optional>
#include <string>

#include <QSizeF>
#include <QString>

class QWidget;

namespace intentscope::eval {
struct NamedChart;
}

namespace intentscope::widgets {

struct ExportOptions {
  double widthMm = 89;  ///< IEEE one column (3.5 in)
  double heightMm = 0;  ///< 0: as the figure's content needs (charts) or its on-screen aspect (widgets)
  double dpi = 300;     ///< PNG only
  bool csv = false;     ///< the data beside it, FILE's stem + ".csv"
};

/// Something the window can export. `write` renders at the options' size
/// into the file its suffix names (.png, .svg, .pdf) and returns the error;
/// `csv` gives the drawn data (empty function: none).
struct FigureSource {
  QString title;       ///< shown in File → Export Figure…'s list
  QString stem;        ///< default file name, e.g. "confusion_matrix"
  QSizeF defaultMm;    ///< height 0: follows the content
  bool vector = true;  ///< SVG and PDF possible (the 3D view: PNG only)
  std::function<std::optional<QString>(const QString& file, const ExportOptions& options)> write;
  std::function<std::string()> csv;
};

/// Writes `source` to `file` (and the CSV beside it when asked and the
/// source has data). Returns the error naming the file, or nothing.
std::optional<QString> ExportFigure(const FigureSource& source, const QString& file, const ExportOptions& options);

/// An engine chart, laid out again at the chosen size (type sizes kept).
FigureSource ChartSource(const eval::NamedChart& chart, const QString& title);

/// A widget as the screen shows it — its fonts, axis titles and legends —
/// laid out at the chosen size (1 mm = the screen's logical dpi / 25.4 px;
/// where the widget cannot shrink that far it is drawn at its minimum size
/// and scaled to fit).
FigureSource WidgetSource(QWidget* widget, const QString& title, const QString& stem,
                          std::function<std::string()> csv = {});

/// The path of the CSV beside `file`.
QString CsvPathFor(const QString& file);

}  // namespace intentscope::widgets
