#include "widgets/study/import_dialog.h"

#include <stdexcept>

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QStandardPaths>
#include <QVBoxLayout>

#include "engine/importers/hot3d.h"
#include "engine/importers/mapped_csv.h"

namespace intentscope::widgets {

ImportDialog::ImportDialog(QWidget* parent) : QDialog(parent) {
  setObjectName("importDialog");
  setWindowTitle(tr("Import Recording"));
  m_format = new QComboBox(this);
  m_format->setObjectName("importFormatBox");
  m_format->addItem(tr("HOT3D / Project Aria recording (folder)"), static_cast<int>(Format::kHot3d));
  m_format->addItem(tr("CSV logs through a mapping file (JSON)"), static_cast<int>(Format::kMapped));
  m_source = new QLineEdit(this);
  m_source->setObjectName("importSourceEdit");
  m_output = new QLineEdit(this);
  m_output->setObjectName("importOutputEdit");
  m_device = new QComboBox(this);
  m_device->setObjectName("importDeviceBox");
  m_device->addItem(tr("DVT-S (default)"), static_cast<int>(importers::AriaSubtype::kDvtS));
  m_device->addItem(tr("DVT-L"), static_cast<int>(importers::AriaSubtype::kDvtL));
  m_overwrite = new QCheckBox(tr("Replace an existing study there"), this);
  const auto row = [this](QLineEdit* edit, void (ImportDialog::*choose)()) {
    auto* box = new QHBoxLayout;
    box->addWidget(edit, 1);
    auto* browse = new QPushButton(tr("Browse…"), this);
    connect(browse, &QPushButton::clicked, this, choose);
    box->addWidget(browse);
    return box;
  };
  auto* form = new QFormLayout;
  form->addRow(tr("Format:"), m_format);
  form->addRow(tr("Source:"), row(m_source, &ImportDialog::chooseSource));
  form->addRow(tr("Study folder to write:"), row(m_output, &ImportDialog::chooseOutput));
  form->addRow(tr("Aria device (HOT3D):"), m_device);
  form->addRow(QString(), m_overwrite);
  connect(m_format, &QComboBox::currentIndexChanged, this,
          [this] { m_device->setEnabled(format() == Format::kHot3d); });
  connect(m_source, &QLineEdit::editingFinished, this, &ImportDialog::suggestOutput);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Import"));
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(buttons);
  resize(640, sizeHint().height());
}

ImportDialog::Format ImportDialog::format() const { return static_cast<Format>(m_format->currentData().toInt()); }
QString ImportDialog::source() const { return m_source->text().trimmed(); }
QString ImportDialog::output() const { return m_output->text().trimmed(); }
bool ImportDialog::overwrite() const { return m_overwrite->isChecked(); }
void ImportDialog::setSource(const QString& source) {
  m_source->setText(source);
  suggestOutput();
}
void ImportDialog::setOutput(const QString& output) { m_output->setText(output); }

void ImportDialog::chooseSource() {
  const QString chosen = format() == Format::kHot3d
                             ? QFileDialog::getExistingDirectory(this, tr("HOT3D recording folder"), source())
                             : QFileDialog::getOpenFileName(this, tr("Mapping file"), source(), tr("Mapping (*.json)"));
  if (!chosen.isEmpty()) setSource(chosen);
}

void ImportDialog::chooseOutput() {
  const QString chosen = QFileDialog::getSaveFileName(this, tr("Study folder to write"), output());
  if (!chosen.isEmpty()) m_output->setText(chosen);
}

void ImportDialog::suggestOutput() {
  // Choice: imported studies go to the data folder by default, never beside
  // (or into) the source, which may be read-only or shared.
  if (!output().isEmpty() || source().isEmpty()) return;
  const QString name = QFileInfo(source()).completeBaseName();
  m_output->setText(QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
                        .filePath(QStringLiteral("imports/%1").arg(name)));
}

StudyLoader::Prepare ImportDialog::importer() const {
  const std::filesystem::path src = source().toStdString(), out = output().toStdString();
  importers::WriteOptions write;
  write.overwrite = overwrite();
  if (format() == Format::kHot3d) {
    importers::Hot3dOptions options;
    options.device = static_cast<importers::AriaSubtype>(m_device->currentData().toInt());
    return [src, out, write, options](const StudyLoader::ProgressReport& progress, const std::atomic<bool>* cancel) {
      std::filesystem::create_directories(out.parent_path());
      if (importers::ImportHot3d(src, out, options, write, progress, cancel).cancelled)
        throw std::runtime_error("import cancelled");
      return out;
    };
  }
  return [src, out, write](const StudyLoader::ProgressReport& progress, const std::atomic<bool>* cancel) {
    std::filesystem::create_directories(out.parent_path());
    if (importers::ImportMappedCsv(src, out, {}, write, progress, cancel).cancelled)
      throw std::runtime_error("import cancelled");
    return out;
  };
}

}  // namespace intentscope::widgets
