#include "widgets/study/import_dialog.h"

#include <stdexcept>
#include <string>

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QStandardPaths>
#include <QVBoxLayout>

#include "engine/common/input_error.h"
#include "engine/importers/mapped_csv.h"
#include "engine/importers/option_text.h"

namespace intentscope::widgets {
namespace {

// The QSettings keys of the last choices (in ImportDialog::kSettingsGroup).
const QString kFormatKey = QStringLiteral("format");
const QString kSourceKey = QStringLiteral("source");
const QString kDeviceKey = QStringLiteral("device");
const QString kGazeKey = QStringLiteral("gaze");
const QString kClockDerivedKey = QStringLiteral("clockDerived");
const QString kClockOffsetKey = QStringLiteral("clockOffsetNs");
const QString kWorldKey = QStringLiteral("world");
const QString kObjectBoxesKey = QStringLiteral("objectBoxes");
const QString kDefaultBoxKey = QStringLiteral("defaultObjectBox");
const QString kPickableKey = QStringLiteral("pickable");
const QString kPlaceRegionsKey = QStringLiteral("placeRegions");

// Selects the item whose data is `value`; keeps the current one if none has it
// (a value saved by another version).
void selectData(QComboBox* box, const QVariant& value) {
  const int i = box->findData(value);
  if (i >= 0) box->setCurrentIndex(i);
}

}  // namespace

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
  m_overwrite = new QCheckBox(tr("Replace an existing study there"), this);
  m_overwrite->setObjectName("importOverwriteCheck");

  m_hot3d = new QGroupBox(tr("HOT3D options"), this);
  m_hot3d->setObjectName("importHot3dOptions");
  m_device = new QComboBox(m_hot3d);
  m_device->setObjectName("importDeviceBox");
  m_device->addItem(tr("DVT-S (default)"), static_cast<int>(importers::AriaSubtype::kDvtS));
  m_device->addItem(tr("DVT-L"), static_cast<int>(importers::AriaSubtype::kDvtL));
  m_gaze = new QComboBox(m_hot3d);
  m_gaze->setObjectName("importGazeBox");
  m_gaze->addItem(tr("Personalized when present, else general"), static_cast<int>(importers::GazeModel::kAuto));
  m_gaze->addItem(tr("Personalized"), static_cast<int>(importers::GazeModel::kPersonalized));
  m_gaze->addItem(tr("General"), static_cast<int>(importers::GazeModel::kGeneral));
  m_clockDerived = new QCheckBox(tr("Derive from the closed-loop trajectory"), m_hot3d);
  m_clockDerived->setObjectName("importClockDerivedCheck");
  m_clockDerived->setChecked(true);
  m_clockOffset = new QLineEdit(m_hot3d);
  m_clockOffset->setObjectName("importClockOffsetEdit");
  m_clockOffset->setPlaceholderText(tr("device time − time code, ns"));
  m_world = new QComboBox(m_hot3d);
  m_world->setObjectName("importWorldBox");
  m_world->addItem(tr("Aligned: z up, the wearer facing +y"), static_cast<int>(importers::WorldFrame::kAligned));
  m_world->addItem(tr("HOT3D's world unchanged"), static_cast<int>(importers::WorldFrame::kHot3d));
  // Three lines of text show; more scroll.
  const auto multiLine = [this](const char* name) {
    auto* edit = new QPlainTextEdit(m_hot3d);
    edit->setObjectName(name);
    edit->setTabChangesFocus(true);
    edit->setLineWrapMode(QPlainTextEdit::NoWrap);
    edit->setFixedHeight(edit->fontMetrics().lineSpacing() * 3 + 2 * edit->frameWidth() +
                         static_cast<int>(2 * edit->document()->documentMargin()));
    return edit;
  };
  m_objectBoxes = multiLine("importObjectBoxesEdit");
  m_objectBoxes->setPlaceholderText(tr("NAME=SX,SY,SZ (m), one object per line, e.g. coffee_pot=0.16,0.16,0.22"));
  m_objectBoxes->setToolTip(
      tr("Boxes of objects that have no mesh in the object library, in the object's frame, centred at its origin. "
         "Without one such an object is left out of the scene (the import summary says which)."));
  m_defaultBox = new QLineEdit(m_hot3d);
  m_defaultBox->setObjectName("importDefaultBoxEdit");
  m_defaultBox->setPlaceholderText(tr("SX,SY,SZ (m) for every other object without a mesh; empty: none"));
  m_pickable = new QLineEdit(m_hot3d);
  m_pickable->setObjectName("importPickableEdit");
  m_pickable->setPlaceholderText(tr("names, separated by commas; empty: every object that moves"));
  m_placeRegions = multiLine("importPlaceRegionsEdit");
  m_placeRegions->setPlaceholderText(tr("NAME=CX,CY,CZ,SX,SY,SZ (m, HOT3D world), one region per line"));
  m_placeRegions->setToolTip(
      tr("Axis-aligned boxes in HOT3D's world coordinates where objects are put down: the placeables. "
         "Without a region place intentions are not estimated."));
  auto* clockRow = new QHBoxLayout;
  clockRow->addWidget(m_clockDerived);
  clockRow->addWidget(m_clockOffset, 1);
  auto* hot3dForm = new QFormLayout(m_hot3d);
  hot3dForm->addRow(tr("Aria device:"), m_device);
  hot3dForm->addRow(tr("Eye gaze:"), m_gaze);
  hot3dForm->addRow(tr("Clock offset:"), clockRow);
  hot3dForm->addRow(tr("World frame:"), m_world);
  hot3dForm->addRow(tr("Object boxes:"), m_objectBoxes);
  hot3dForm->addRow(tr("Default object box:"), m_defaultBox);
  hot3dForm->addRow(tr("Pickable objects:"), m_pickable);
  hot3dForm->addRow(tr("Place regions:"), m_placeRegions);

  m_error = new QLabel(this);
  m_error->setObjectName("importErrorLabel");
  m_error->setWordWrap(true);
  m_error->setTextInteractionFlags(Qt::TextSelectableByMouse);
  m_error->setStyleSheet(QStringLiteral("color: #c62828;"));
  m_error->hide();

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
  form->addRow(QString(), m_overwrite);
  connect(m_format, &QComboBox::currentIndexChanged, this, &ImportDialog::updateEnabled);
  connect(m_clockDerived, &QCheckBox::toggled, this, &ImportDialog::updateEnabled);
  connect(m_source, &QLineEdit::editingFinished, this, &ImportDialog::suggestOutput);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Import"));
  connect(buttons, &QDialogButtonBox::accepted, this, &ImportDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(m_hot3d);
  layout->addWidget(m_error);
  layout->addWidget(buttons);
  restoreChoices();
  updateEnabled();
  resize(680, sizeHint().height());
}

ImportDialog::Format ImportDialog::format() const { return static_cast<Format>(m_format->currentData().toInt()); }
QString ImportDialog::source() const { return m_source->text().trimmed(); }
QString ImportDialog::output() const { return m_output->text().trimmed(); }
bool ImportDialog::overwrite() const { return m_overwrite->isChecked(); }
QString ImportDialog::errorText() const { return m_error->text(); }
void ImportDialog::setSource(const QString& source) {
  m_source->setText(source);
  suggestOutput();
}
void ImportDialog::setOutput(const QString& output) { m_output->setText(output); }

void ImportDialog::updateEnabled() {
  m_hot3d->setEnabled(format() == Format::kHot3d);
  m_clockOffset->setEnabled(!m_clockDerived->isChecked());
}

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
  // (or into) the source, which may be read-only or shared. A folder the
  // researcher typed stays; one suggested for an earlier source follows the new one.
  if ((!output().isEmpty() && output() != m_suggestedOutput) || source().isEmpty()) return;
  const QString name = QFileInfo(source()).completeBaseName();
  m_suggestedOutput = QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
                          .filePath(QStringLiteral("imports/%1").arg(name));
  m_output->setText(m_suggestedOutput);
}

importers::Hot3dOptions ImportDialog::readHot3dOptions(QWidget** culprit) const {
  const auto blame = [culprit](QWidget* w) {
    if (culprit != nullptr) *culprit = w;
  };
  importers::Hot3dOptions options;
  options.device = static_cast<importers::AriaSubtype>(m_device->currentData().toInt());
  options.gaze = static_cast<importers::GazeModel>(m_gaze->currentData().toInt());
  options.world = static_cast<importers::WorldFrame>(m_world->currentData().toInt());
  if (!m_clockDerived->isChecked()) {
    blame(m_clockOffset);
    options.clock_offset_ns =
        importers::ParseClockOffset(m_clockOffset->text().trimmed().toStdString(), tr("Clock offset").toStdString());
  }
  // One value per line as the CLI takes one per flag; the field names the line.
  const auto eachLine = [](const QPlainTextEdit* edit, const auto& use) {
    const QStringList lines = edit->toPlainText().split(QLatin1Char('\n'));
    for (int i = 0; i < lines.size(); ++i) {
      const QString line = lines[i].trimmed();
      if (!line.isEmpty()) use(line.toStdString(), i + 1);
    }
  };
  blame(m_objectBoxes);
  eachLine(m_objectBoxes, [&](const std::string& line, int n) {
    auto [name, size] = importers::ParseObjectBox(line, tr("Object boxes, line %1").arg(n).toStdString());
    options.object_boxes[name] = size;
  });
  if (const QString box = m_defaultBox->text().trimmed(); !box.isEmpty()) {
    blame(m_defaultBox);
    options.default_object_box = importers::ParseBoxSize(box.toStdString(), tr("Default object box").toStdString());
  }
  for (const QString& name :
       m_pickable->text().split(QRegularExpression(QStringLiteral("[,\\s]+")), Qt::SkipEmptyParts))
    options.pickable.push_back(name.toStdString());
  blame(m_placeRegions);
  eachLine(m_placeRegions, [&](const std::string& line, int n) {
    options.place_regions.push_back(
        importers::ParsePlaceRegion(line, tr("Place regions, line %1").arg(n).toStdString()));
  });
  try {
    importers::CheckHot3dOptions(options);
  } catch (const InputError& e) {
    blame(e.field() == "object_boxes"         ? static_cast<QWidget*>(m_objectBoxes)
          : e.field() == "default_object_box" ? static_cast<QWidget*>(m_defaultBox)
          : e.field() == "place_regions"      ? static_cast<QWidget*>(m_placeRegions)
                                              : nullptr);
    throw;
  }
  return options;
}

importers::Hot3dOptions ImportDialog::hot3dOptions() const { return readHot3dOptions(nullptr); }

void ImportDialog::accept() {
  QString problem;
  QWidget* culprit = nullptr;
  if (source().isEmpty()) {
    problem = tr("Choose the recording folder or the mapping file to import.");
    culprit = m_source;
  } else if (output().isEmpty()) {
    problem = tr("Choose the study folder to write.");
    culprit = m_output;
  } else if (format() == Format::kHot3d) {
    try {
      readHot3dOptions(&culprit);
    } catch (const std::exception& e) {
      problem = QString::fromUtf8(e.what());
    }
  }
  m_error->setText(problem);
  m_error->setVisible(!problem.isEmpty());
  if (!problem.isEmpty()) {
    if (culprit != nullptr) culprit->setFocus();
    return;
  }
  saveChoices();
  QDialog::accept();
}

void ImportDialog::restoreChoices() {
  QSettings settings;
  settings.beginGroup(kSettingsGroup);
  selectData(m_format, settings.value(kFormatKey, static_cast<int>(Format::kHot3d)));
  selectData(m_device, settings.value(kDeviceKey, static_cast<int>(importers::AriaSubtype::kDvtS)));
  selectData(m_gaze, settings.value(kGazeKey, static_cast<int>(importers::GazeModel::kAuto)));
  m_clockDerived->setChecked(settings.value(kClockDerivedKey, true).toBool());
  m_clockOffset->setText(settings.value(kClockOffsetKey).toString());
  selectData(m_world, settings.value(kWorldKey, static_cast<int>(importers::WorldFrame::kAligned)));
  m_objectBoxes->setPlainText(settings.value(kObjectBoxesKey).toString());
  m_defaultBox->setText(settings.value(kDefaultBoxKey).toString());
  m_pickable->setText(settings.value(kPickableKey).toString());
  m_placeRegions->setPlainText(settings.value(kPlaceRegionsKey).toString());
  const QString source = settings.value(kSourceKey).toString();
  settings.endGroup();
  if (!source.isEmpty()) setSource(source);
}

void ImportDialog::saveChoices() const {
  QSettings settings;
  settings.beginGroup(kSettingsGroup);
  settings.setValue(kFormatKey, m_format->currentData());
  settings.setValue(kSourceKey, source());
  settings.setValue(kDeviceKey, m_device->currentData());
  settings.setValue(kGazeKey, m_gaze->currentData());
  settings.setValue(kClockDerivedKey, m_clockDerived->isChecked());
  settings.setValue(kClockOffsetKey, m_clockOffset->text().trimmed());
  settings.setValue(kWorldKey, m_world->currentData());
  settings.setValue(kObjectBoxesKey, m_objectBoxes->toPlainText());
  settings.setValue(kDefaultBoxKey, m_defaultBox->text().trimmed());
  settings.setValue(kPickableKey, m_pickable->text().trimmed());
  settings.setValue(kPlaceRegionsKey, m_placeRegions->toPlainText());
  settings.endGroup();
}

StudyLoader::Prepare ImportDialog::importer() const {
  const std::filesystem::path src = source().toStdString(), out = output().toStdString();
  importers::WriteOptions write;
  write.overwrite = overwrite();
  if (format() == Format::kHot3d) {
    importers::Hot3dOptions options;
    try {
      options = hot3dOptions();
    } catch (const std::exception& e) {
      // Import refuses this; a caller that skipped it gets the same message as the import's error.
      return [message = std::string(e.what())](const StudyLoader::ProgressReport&,
                                               const std::atomic<bool>*) -> std::filesystem::path {
        throw std::invalid_argument(message);
      };
    }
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
