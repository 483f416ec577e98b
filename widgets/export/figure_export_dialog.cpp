#include "widgets/export/figure_export_dialog.h"

#include <cmath>

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>

namespace intentscope::widgets {
namespace {

constexpr double kOneColumnMm = 88.9;    // IEEE 3.5 in
constexpr double kTwoColumnsMm = 181.9;  // IEEE 7.16 in
const QString kGroup = QStringLiteral("figureExport");

}  // namespace

FigureExportDialog::FigureExportDialog(QList<FigureSource> sources, int current, QWidget* parent)
    : QDialog(parent), m_sources(std::move(sources)) {
  setWindowTitle(tr("Export Figure"));
  m_source = new QComboBox(this);
  m_source->setObjectName("exportSource");
  for (const FigureSource& s : m_sources) m_source->addItem(s.title);
  m_file = new QLineEdit(this);
  m_file->setObjectName("exportFile");
  m_file->setMinimumWidth(320);
  auto* browse = new QPushButton(tr("Browse…"), this);
  auto* fileRow = new QHBoxLayout;
  fileRow->addWidget(m_file, 1);
  fileRow->addWidget(browse);
  m_format = new QComboBox(this);
  m_format->setObjectName("exportFormat");
  m_width = new QDoubleSpinBox(this);
  m_width->setObjectName("exportWidth");
  m_width->setRange(20, 500);
  m_width->setDecimals(1);
  m_width->setSuffix(tr(" mm"));
  m_height = new QDoubleSpinBox(this);
  m_height->setObjectName("exportHeight");
  m_height->setRange(0, 500);
  m_height->setDecimals(1);
  m_height->setSuffix(tr(" mm"));
  m_height->setSpecialValueText(tr("as the figure needs"));
  auto* one = new QPushButton(tr("One column"), this);
  auto* two = new QPushButton(tr("Two columns"), this);
  one->setToolTip(tr("IEEE one column: 88.9 mm (3.5 in)"));
  two->setToolTip(tr("IEEE two columns: 181.9 mm (7.16 in)"));
  auto* widthRow = new QHBoxLayout;
  widthRow->addWidget(m_width, 1);
  widthRow->addWidget(one);
  widthRow->addWidget(two);
  m_dpi = new QSpinBox(this);
  m_dpi->setObjectName("exportDpi");
  m_dpi->setRange(72, 1200);
  m_dpi->setSuffix(tr(" dpi"));
  m_pixels = new QLabel(this);
  m_csv = new QCheckBox(tr("Also write the data it draws as CSV (same name, .csv)"), this);
  m_csv->setObjectName("exportCsv");
  auto* form = new QFormLayout;
  if (m_sources.size() > 1)
    form->addRow(tr("&Figure:"), m_source);
  else
    m_source->hide();
  form->addRow(tr("&File:"), fileRow);
  form->addRow(tr("F&ormat:"), m_format);
  form->addRow(tr("&Width:"), widthRow);
  form->addRow(tr("&Height:"), m_height);
  form->addRow(tr("&Resolution:"), m_dpi);
  form->addRow(QString(), m_pixels);
  form->addRow(QString(), m_csv);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Export"));
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(buttons);

  QSettings settings;
  settings.beginGroup(kGroup);
  m_dpi->setValue(settings.value("dpi", 300).toInt());
  m_csv->setChecked(settings.value("csv", false).toBool());
  const QString format = settings.value("format", "pdf").toString();
  settings.endGroup();

  connect(browse, &QPushButton::clicked, this, &FigureExportDialog::browse);
  connect(one, &QPushButton::clicked, this, [this] { m_width->setValue(kOneColumnMm); });
  connect(two, &QPushButton::clicked, this, [this] { m_width->setValue(kTwoColumnsMm); });
  connect(m_source, &QComboBox::currentIndexChanged, this, &FigureExportDialog::sourceChanged);
  connect(m_format, &QComboBox::currentIndexChanged, this, &FigureExportDialog::formatChanged);
  for (auto* spin : {m_width, m_height})
    connect(spin, &QDoubleSpinBox::valueChanged, this, &FigureExportDialog::formatChanged);
  connect(m_dpi, &QSpinBox::valueChanged, this, &FigureExportDialog::formatChanged);
  connect(buttons, &QDialogButtonBox::accepted, this, &FigureExportDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &FigureExportDialog::reject);

  m_source->setCurrentIndex(std::clamp(current, 0, static_cast<int>(m_sources.size()) - 1));
  sourceChanged();
  const int f = m_format->findData(format);
  if (f >= 0) m_format->setCurrentIndex(f);
  formatChanged();
}

int FigureExportDialog::currentSource() const { return m_source->currentIndex(); }
void FigureExportDialog::setCurrentSource(int index) { m_source->setCurrentIndex(index); }
QString FigureExportDialog::file() const { return m_file->text(); }
void FigureExportDialog::setFile(const QString& file) {
  m_file->setText(file);
  const int f = m_format->findData(QFileInfo(file).suffix().toLower());
  if (f >= 0) m_format->setCurrentIndex(f);
}

ExportOptions FigureExportDialog::options() const {
  ExportOptions o;
  o.widthMm = m_width->value();
  o.heightMm = m_height->value();
  o.dpi = m_dpi->value();
  o.csv = m_csv->isEnabled() && m_csv->isChecked();
  return o;
}

void FigureExportDialog::setOptions(const ExportOptions& o) {
  m_width->setValue(o.widthMm);
  m_height->setValue(o.heightMm);
  m_dpi->setValue(static_cast<int>(std::lround(o.dpi)));
  m_csv->setChecked(o.csv);
}

QString FigureExportDialog::suffix() const { return m_format->currentData().toString(); }

void FigureExportDialog::sourceChanged() {
  if (m_source->currentIndex() < 0) return;
  const FigureSource& s = m_sources[m_source->currentIndex()];
  const QString keep = suffix();
  m_format->blockSignals(true);
  m_format->clear();
  m_format->addItem(tr("PNG image"), "png");
  if (s.vector) {
    m_format->addItem(tr("SVG (vector)"), "svg");
    m_format->addItem(tr("PDF (vector, for LaTeX)"), "pdf");
  }
  m_format->setCurrentIndex(std::max(0, m_format->findData(keep)));
  m_format->blockSignals(false);
  m_csv->setEnabled(static_cast<bool>(s.csv));
  QSettings settings;
  settings.beginGroup(kGroup);
  const QSizeF size = settings.value("size/" + s.stem, s.defaultMm).toSizeF();
  const QString dir =
      settings.value("dir", QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation)).toString();
  settings.endGroup();
  m_width->setValue(size.width());
  m_height->setValue(size.height());
  m_file->setText(QDir(dir).filePath(s.stem + "." + suffix()));
  formatChanged();
}

void FigureExportDialog::formatChanged() {
  const QString s = suffix();
  const QFileInfo info(m_file->text());
  if (!m_file->text().isEmpty() && info.suffix().toLower() != s)
    m_file->setText(info.dir().filePath(info.completeBaseName() + "." + s));
  m_dpi->setEnabled(s == "png");
  const QLocale locale;
  if (s == "png") {
    const double px = m_width->value() / 25.4 * m_dpi->value();
    m_pixels->setText(m_height->value() > 0
                          ? tr("%1 × %2 pixels")
                                .arg(locale.toString(std::lround(px)),
                                     locale.toString(std::lround(m_height->value() / 25.4 * m_dpi->value())))
                          : tr("%1 pixels wide").arg(locale.toString(std::lround(px))));
  } else {
    m_pixels->setText(tr("Vector graphics, text kept as text"));
  }
}

void FigureExportDialog::browse() {
  const QString filter = suffix() == "png"   ? tr("PNG image (*.png)")
                         : suffix() == "svg" ? tr("SVG image (*.svg)")
                                             : tr("PDF document (*.pdf)");
  const QString chosen = QFileDialog::getSaveFileName(this, tr("Export Figure"), m_file->text(), filter);
  if (!chosen.isEmpty()) setFile(chosen);
}

std::optional<QString> FigureExportDialog::exportNow() {
  if (m_source->currentIndex() < 0) return tr("No figure to export.");
  const FigureSource& s = m_sources[m_source->currentIndex()];
  QString path = m_file->text().trimmed();
  if (path.isEmpty()) return tr("Choose a file to export to.");
  if (QFileInfo(path).suffix().isEmpty()) path += "." + suffix();
  const ExportOptions o = options();
  if (auto error = ExportFigure(s, path, o)) return error;
  m_written = {path};
  if (o.csv && s.csv) m_written << CsvPathFor(path);
  QSettings settings;
  settings.beginGroup(kGroup);
  settings.setValue("dir", QFileInfo(path).absolutePath());
  settings.setValue("format", suffix());
  settings.setValue("dpi", m_dpi->value());
  settings.setValue("csv", m_csv->isChecked());
  settings.setValue("size/" + s.stem, QSizeF(o.widthMm, o.heightMm));
  settings.endGroup();
  return std::nullopt;
}

void FigureExportDialog::accept() {
  if (auto error = exportNow()) {
    QMessageBox::warning(this, tr("Export Figure"), *error);
    return;
  }
  QDialog::accept();
}

}  // namespace intentscope::widgets
