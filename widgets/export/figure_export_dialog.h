#pragma once

#include <optional>

#include <QDialog>
#include <QList>

#include "widgets/export/figure_export.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace intentscope::widgets {

/// Export Figure… (a figure's context menu, File → Export Figure…): which
/// figure (when several), the file and its format, the size in mm (IEEE one
/// and two columns one click away), the PNG's dpi and whether to write the
/// data as CSV beside it. The last folder, format, dpi, CSV choice and each
/// figure's size persist in QSettings (group "figureExport").
class FigureExportDialog : public QDialog {
  Q_OBJECT

 public:
  FigureExportDialog(QList<FigureSource> sources, int current, QWidget* parent = nullptr);

  int currentSource() const;
  void setCurrentSource(int index);
  QString file() const;
  void setFile(const QString& file);
  ExportOptions options() const;
  void setOptions(const ExportOptions& options);
  /// Exports with the dialog's choices and remembers them; the error, or nothing.
  std::optional<QString> exportNow();
  /// What the last successful export wrote (the figure, and its CSV if any).
  QStringList written() const { return m_written; }

  void accept() override;

 private:
  void sourceChanged();
  void formatChanged();
  void browse();
  QString suffix() const;

  QList<FigureSource> m_sources;
  QComboBox* m_source;
  QLineEdit* m_file;
  QComboBox* m_format;
  QDoubleSpinBox* m_width;
  QDoubleSpinBox* m_height;
  QSpinBox* m_dpi;
  QCheckBox* m_csv;
  QLabel* m_pixels;
  QStringList m_written;
};

}  // namespace intentscope::widgets
