#include "widgets/mainwindow/label_controller.h"

#include <cstdio>
#include <filesystem>

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLocale>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QUndoStack>

#include "engine/common/sha256.h"
#include "engine/study/study_io.h"
#include "widgets/labeling/label_document.h"
#include "widgets/labeling/label_store.h"
#include "widgets/replay/replay_session.h"

namespace intentscope::widgets {
namespace {

std::filesystem::path toPath(const QString& s) { return std::filesystem::path(s.toStdString()); }

}  // namespace

LabelController::LabelController(ReplaySession* session, QWidget* window, Options options)
    : QObject(window),
      m_session(session),
      m_window(window),
      m_options(options),
      m_store(new LabelStore(session->labelDocument(), this)) {
  m_store->setAutosaveInterval(options.autosaveMs);
  connect(m_store, &LabelStore::failed, this,
          [this](const QString& message) { emit errorOccurred(tr("Cannot save labels"), message); });
  connect(m_session->labelDocument(), &LabelDocument::modifiedChanged, this, &LabelController::updateActions);
}

void LabelController::populateFileMenu(QMenu* menu) {
  m_saveAction = menu->addAction(tr("&Save Labels"), this, [this] { save(); });
  m_saveAction->setObjectName("saveLabelsAction");
  m_saveAction->setShortcut(QKeySequence::Save);
  m_saveAsAction = menu->addAction(tr("Save Labels &As…"), this, &LabelController::chooseSaveFile);
  m_saveAsAction->setObjectName("saveLabelsAsAction");
  m_saveAsAction->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
  m_versionAction = menu->addAction(tr("Save Labels As &Version…"), this, &LabelController::chooseVersionName);
  m_versionAction->setObjectName("saveLabelsVersionAction");
  updateActions();
}

void LabelController::updateActions() {
  const bool open = !m_dir.isEmpty();
  if (m_saveAction != nullptr) m_saveAction->setEnabled(open);
  if (m_saveAsAction != nullptr) m_saveAsAction->setEnabled(open);
  if (m_versionAction != nullptr) m_versionAction->setEnabled(open);
}

QString LabelController::versionFile(const QString& name) const {
  if (name.isEmpty()) return QString::fromUtf8(study::kLabelsFileName);
  return QStringLiteral("%1/%2.csv").arg(QString::fromUtf8(study::kLabelVersionsDir), name);
}

QStringList LabelController::versions() const {
  QStringList names{QString()};
  if (m_dir.isEmpty()) return names;
  try {
    for (const study::LabelVersion& v : study::ListLabelVersions(toPath(m_dir)))
      names.append(QString::fromStdString(v.name));
  } catch (const std::exception& e) {
    // A broken manifest lists no versions; the error says which file.
    std::fprintf(stderr, "intentscope: %s\n", e.what());
  }
  return names;
}

void LabelController::studyOpened(const QString& dir, const QString& version) {
  m_dir = dir;
  m_version.clear();
  m_store->setStudy(dir, versionFile({}));
  if (!version.isEmpty() && versions().contains(version)) loadVersion(version);
  updateActions();
  emit versionsChanged(versions(), m_version);
  offerRecovery();
}

bool LabelController::loadVersion(const QString& name) {
  const auto study = m_session->study();
  try {
    study::Labels labels;
    if (name.isEmpty()) {
      const auto file = study::FileInsideStudy(toPath(m_dir), study::kLabelsFileName);
      labels = std::filesystem::exists(file) ? study::LoadLabels(file, *study) : study::DefaultLabels(*study);
    } else {
      labels = study::LoadLabelVersion(toPath(m_dir), name.toStdString(), *study);
    }
    m_session->labelDocument()->reset(study, std::move(labels));
  } catch (const std::exception& e) {
    emit errorOccurred(tr("Cannot open label version"), QString::fromUtf8(e.what()));
    return false;
  }
  m_version = name;
  m_store->setStudy(m_dir, versionFile(name));
  return true;
}

bool LabelController::useVersion(const QString& name) {
  if (m_dir.isEmpty() || name == m_version) return name == m_version;
  if (!confirmClose() || !loadVersion(name)) {
    emit versionsChanged(versions(), m_version);  // the dock shows the version still in use
    return false;
  }
  emit versionsChanged(versions(), m_version);
  emit statusMessage(tr("Editing the labels of %1").arg(name.isEmpty() ? versionFile({}) : name), 8000);
  offerRecovery();
  return true;
}

void LabelController::offerRecovery() {
  const auto found = m_store->recoverable();
  if (!found) return;
  Recovery choice = m_options.recovery;
  if (choice == Recovery::kAsk && !m_options.dialogs) choice = Recovery::kKeep;
  if (!found->error.isEmpty()) {
    emit errorOccurred(tr("Cannot restore autosaved labels"), found->error);
    return;  // kept: the researcher may rescue it by hand
  }
  if (choice == Recovery::kAsk) {
    QMessageBox box(QMessageBox::Question, tr("Restore autosaved labels?"),
                    tr("Labels of this study were autosaved at %1 but never saved — Intentscope may have "
                       "stopped unexpectedly. Restore them (you can still undo), or discard them?")
                        .arg(QLocale().toString(found->autosaved, QLocale::ShortFormat)),
                    QMessageBox::NoButton, m_window);
    box.setObjectName("recoverLabelsDialog");
    QPushButton* restore = box.addButton(tr("Restore"), QMessageBox::AcceptRole);
    box.addButton(tr("Discard"), QMessageBox::DestructiveRole);
    box.setDefaultButton(restore);
    box.exec();
    choice = box.clickedButton() == static_cast<QAbstractButton*>(restore) ? Recovery::kRestore : Recovery::kDiscard;
  }
  switch (choice) {
    case Recovery::kRestore:
      if (const auto error = m_store->restore())
        emit errorOccurred(tr("Cannot restore autosaved labels"), *error);
      else
        emit statusMessage(tr("Restored the autosaved labels (%1)").arg(found->sidecar), 8000);
      break;
    case Recovery::kDiscard:
      m_store->discardRecovery();
      break;
    case Recovery::kKeep:
    case Recovery::kAsk:
      std::fprintf(stderr, "intentscope: autosaved labels kept for the next interactive open: %s\n",
                   qPrintable(found->sidecar));
      break;
  }
}

bool LabelController::confirmClose() {
  if (!m_session->labelDocument()->isModified()) return true;
  if (!m_options.dialogs) return true;  // nothing to ask: scripted runs do not edit
  QMessageBox box(QMessageBox::Warning, tr("Unsaved labels"), tr("The labels have unsaved changes. Save them first?"),
                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, m_window);
  box.setObjectName("unsavedLabelsDialog");
  box.setDefaultButton(QMessageBox::Save);
  switch (box.exec()) {
    case QMessageBox::Save:
      return save();
    case QMessageBox::Discard:
      return true;
    default:
      return false;
  }
}

bool LabelController::save() {
  if (m_dir.isEmpty()) return false;
  if (!m_store->isWritable()) {
    emit statusMessage(tr("The study's folder is read-only: choose where to save the labels"), 8000);
    if (!m_options.dialogs) {
      emit errorOccurred(tr("Cannot save labels"),
                         tr("%1 is in a read-only folder; use File → Save Labels As…").arg(m_store->labelsFile()));
      return false;
    }
    chooseSaveFile();
    return !m_session->labelDocument()->isModified();
  }
  if (m_store->save()) return false;  // failed() reported it
  emit statusMessage(tr("Labels saved to %1").arg(m_store->labelsFile()), 8000);
  emit versionsChanged(versions(), m_version);
  return true;
}

bool LabelController::saveTo(const QString& file) {
  if (m_store->saveTo(file)) return false;
  emit statusMessage(tr("Labels saved to %1").arg(m_store->labelsFile()), 8000);
  return true;
}

void LabelController::chooseSaveFile() {
  const QString start = QFileInfo(m_store->labelsFile()).dir().isReadable() && m_store->isWritable()
                            ? m_store->labelsFile()
                            : QDir::home().filePath(QFileInfo(m_dir).fileName() + QStringLiteral("-labels.csv"));
  const QString file = QFileDialog::getSaveFileName(m_window, tr("Save labels as"), start, tr("Labels CSV (*.csv)"));
  if (!file.isEmpty()) saveTo(file);
}

bool LabelController::saveAsVersion(const QString& name) {
  if (m_dir.isEmpty()) return false;
  if (const auto problem = study::LabelVersionNameProblem(name.toStdString())) {
    emit errorOccurred(tr("Cannot save label version"),
                       tr("\"%1\" cannot name a version: %2").arg(name, QString::fromStdString(*problem)));
    return false;
  }
  try {
    const std::string basedOn = m_version.isEmpty() ? study::kLabelsFileName : m_version.toStdString();
    study::SaveLabelVersion(toPath(m_dir), name.toStdString(), m_session->labelDocument()->labels(), basedOn);
  } catch (const std::exception& e) {
    emit errorOccurred(tr("Cannot save label version"), QString::fromUtf8(e.what()));
    return false;
  }
  // The version is what is edited from now on; the labels are its saved state.
  m_version = name;
  m_store->setStudy(m_dir, versionFile(name));
  m_session->labelDocument()->markSaved();
  emit versionsChanged(versions(), m_version);
  emit statusMessage(tr("Labels saved as version %1 (%2)").arg(name, versionFile(name)), 8000);
  return true;
}

void LabelController::chooseVersionName() {
  bool ok = false;
  const QString name =
      QInputDialog::getText(m_window, tr("Save labels as version"), tr("Version name (letters, digits, - _ .):"),
                            QLineEdit::Normal, QString(), &ok);
  if (ok && !name.isEmpty()) saveAsVersion(name);
}

study::LabelsProvenance LabelController::provenance() const {
  study::LabelsProvenance p;
  const LabelDocument* document = m_session->labelDocument();
  const bool modified = document->isModified();
  p.unsaved = modified;
  const QString file = m_store->labelsFile();
  const bool onDisk = QFileInfo::exists(file);
  p.version = m_version.toStdString();
  if (m_version.isEmpty() && !onDisk && !modified) {
    p.version = "default";
    return p;
  }
  const QString relative = QDir(m_dir).relativeFilePath(file);
  p.file = (relative.startsWith(QStringLiteral("..")) ? file : relative).toStdString();
  p.sha256 = Sha256Hex(study::LabelsToCsv(document->labels()));
  return p;
}

}  // namespace intentscope::widgets
