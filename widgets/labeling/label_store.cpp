#include "widgets/labeling/label_store.h"

#include <cmath>
#include <exception>
#include <filesystem>

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>
#include <QTemporaryFile>

#include "engine/study/study_io.h"
#include "widgets/labeling/label_document.h"

namespace intentscope::widgets {
namespace {

std::filesystem::path toPath(const QString& file) { return QFile::encodeName(file).toStdString(); }

QString native(const QString& file) { return QDir::toNativeSeparators(file); }

/// The folder a save into `dir` would write to, or the nearest existing
/// folder above it (save() creates `labels/` for a first version).
QString nearestExistingFolder(QString dir) {
  while (!QFileInfo(dir).exists()) {
    const QString up = QFileInfo(dir).absolutePath();
    if (up == dir) break;
    dir = up;
  }
  return dir;
}

bool acceptsFiles(const QString& dir) {
  const QFileInfo info(dir);
  if (!info.isDir()) return false;
  QTemporaryFile probe(QDir(dir).filePath(".intentscope-probe-XXXXXX"));
  return probe.open();  // removed again by its destructor
}

/// Equal to the printed precision (study_io.h: 6 decimals), as LoadLabels compares times.
bool sameLabels(const study::Labels& a, const study::Labels& b) {
  constexpr double kTolerance = 1e-6;
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const study::Segment& x = a[i];
    const study::Segment& y = b[i];
    if (x.trial != y.trial || x.hand != y.hand || x.phase != y.phase || x.target != y.target ||
        std::abs(x.start - y.start) > kTolerance || std::abs(x.end - y.end) > kTolerance)
      return false;
  }
  return true;
}

}  // namespace

LabelStore::LabelStore(LabelDocument* document, QObject* parent) : QObject(parent), m_document(document) {
  connect(m_document, &LabelDocument::changed, this, [this] { m_changedSinceAutosave = true; });
  connect(&m_timer, &QTimer::timeout, this, [this] { autosaveNow(); });
}

LabelStore::~LabelStore() {
  if (m_ownsSidecar) removeSidecars();
}

void LabelStore::setStudy(const QString& studyDir, const QString& labelsFile) {
  if (m_ownsSidecar) removeSidecars();
  m_studyDir = studyDir.isEmpty() ? QString() : QFileInfo(studyDir).absoluteFilePath();
  m_labelsFile.clear();
  if (!m_studyDir.isEmpty()) {
    const QString file = labelsFile.isEmpty() ? QString::fromUtf8(study::kLabelsFileName) : labelsFile;
    m_labelsFile = QDir::cleanPath(QDir(m_studyDir).absoluteFilePath(file));
  }
  m_changedSinceAutosave = false;
  m_ownsSidecar = false;
  m_autosaveFailing = false;
  m_recoveryPending = false;
  for (const QString& sidecar : sidecarCandidates()) m_recoveryPending |= QFileInfo::exists(sidecar);
  setAutosaveInterval(m_autosaveMs);
}

bool LabelStore::isWritable() const {
  if (m_labelsFile.isEmpty()) return false;
  return acceptsFiles(nearestExistingFolder(QFileInfo(m_labelsFile).absolutePath()));
}

std::optional<QString> LabelStore::save() { return saveTo(m_labelsFile); }

std::optional<QString> LabelStore::saveTo(const QString& file) {
  if (m_labelsFile.isEmpty() || file.isEmpty()) {
    const QString message = m_labelsFile.isEmpty() ? tr("No study is open, so there are no labels to save.")
                                                   : tr("No file was given to save the labels to.");
    emit failed(message);
    return message;
  }
  const QString target = QDir::cleanPath(QDir(m_studyDir).absoluteFilePath(file));
  if (auto reason = write(target)) {
    const QString message = tr("Cannot save the labels to %1: %2").arg(native(target), *reason);
    emit failed(message);
    return message;
  }
  removeSidecars();  // of the file edited so far, now saved elsewhere or here
  m_labelsFile = target;
  removeSidecars();  // a stale one of the new file would offer old labels on the next open
  m_document->markSaved();
  m_changedSinceAutosave = false;
  m_ownsSidecar = false;
  m_recoveryPending = false;
  emit saved(target);
  return std::nullopt;
}

void LabelStore::setAutosaveInterval(int ms) {
  m_autosaveMs = ms;
  if (ms <= 0 || m_labelsFile.isEmpty()) {
    m_timer.stop();
    return;
  }
  m_timer.start(ms);
}

int LabelStore::autosaveInterval() const { return m_autosaveMs; }

QString LabelStore::autosavePath() const {
  const QStringList candidates = sidecarCandidates();
  if (candidates.isEmpty()) return {};
  return acceptsFiles(QFileInfo(m_labelsFile).absolutePath()) ? candidates[0] : candidates[1];
}

std::optional<QString> LabelStore::autosaveNow() {
  if (m_labelsFile.isEmpty() || m_recoveryPending) return std::nullopt;
  if (!m_document->isModified()) {
    // Undo went back to the saved labels: a crash now would lose nothing.
    if (m_ownsSidecar) removeSidecars();
    m_ownsSidecar = false;
    return std::nullopt;
  }
  if (!m_changedSinceAutosave) return std::nullopt;
  const QString sidecar = autosavePath();
  if (auto reason = write(sidecar)) {
    const QString message = tr("Cannot autosave the labels to %1: %2").arg(native(sidecar), *reason);
    if (!m_autosaveFailing) emit failed(message);
    m_autosaveFailing = true;
    return message;
  }
  // The folder's permissions may have changed since the last autosave.
  for (const QString& other : sidecarCandidates())
    if (other != sidecar) QFile::remove(other);
  m_changedSinceAutosave = false;
  m_ownsSidecar = true;
  m_autosaveFailing = false;
  emit autosaved(sidecar);
  return std::nullopt;
}

std::optional<LabelStore::Recovery> LabelStore::recoverable() {
  if (!m_recoveryPending) return std::nullopt;
  Recovery recovery;
  for (const QString& sidecar : sidecarCandidates())
    if (QFileInfo::exists(sidecar)) {
      recovery.sidecar = sidecar;
      break;
    }
  if (recovery.sidecar.isEmpty()) {  // removed by someone else since setStudy()
    m_recoveryPending = false;
    return std::nullopt;
  }
  recovery.autosaved = QFileInfo(recovery.sidecar).lastModified();
  const auto study = m_document->study();
  if (!study) {
    recovery.error = tr("The autosaved labels %1 cannot be checked: no study is open.").arg(native(recovery.sidecar));
    return recovery;
  }
  try {
    recovery.labels = study::LoadLabels(toPath(recovery.sidecar), *study);
  } catch (const std::exception& e) {
    recovery.error = tr("The autosaved labels %1 cannot be restored: %2")
                         .arg(native(recovery.sidecar), QString::fromLocal8Bit(e.what()));
    return recovery;
  }

  // What opening the study shows without a crash: the labels file, or the
  // default labels when it does not exist (study::LoadStudy). An unreadable
  // labels file counts as different, so the autosave is offered.
  std::optional<study::Labels> saved;
  if (QFileInfo::exists(m_labelsFile)) {
    try {
      saved = study::LoadLabels(toPath(m_labelsFile), *study);
    } catch (const std::exception&) {
    }
  } else {
    saved = study::DefaultLabels(*study);
  }
  if (saved && sameLabels(*saved, recovery.labels)) {
    discardRecovery();
    return std::nullopt;
  }
  return recovery;
}

std::optional<QString> LabelStore::restore() {
  const std::optional<Recovery> recovery = recoverable();
  if (!recovery) return tr("There are no autosaved labels to restore.");
  if (!recovery->error.isEmpty()) return recovery->error;
  m_document->replaceAll(recovery->labels, tr("Restore Autosaved Labels"));
  m_recoveryPending = false;
  m_ownsSidecar = true;  // it now holds what the document shows; save() removes it
  return std::nullopt;
}

void LabelStore::discardRecovery() {
  removeSidecars();
  m_recoveryPending = false;
  m_ownsSidecar = false;
}

std::optional<QString> LabelStore::write(const QString& file) {
  // The labels/ folder of a first version, the AppData folder of a first autosave.
  QDir().mkpath(QFileInfo(file).absolutePath());
  try {
    study::SaveLabels(m_document->labels(), toPath(file));
  } catch (const std::exception& e) {
    return QString::fromLocal8Bit(e.what());
  }
  return std::nullopt;
}

QStringList LabelStore::sidecarCandidates() const {
  if (m_labelsFile.isEmpty()) return {};
  const QFileInfo info(m_labelsFile);
  const QString name = info.fileName();
  const QString beside = QDir(info.absolutePath()).filePath(QStringLiteral(".%1.autosave").arg(name));
  // Keyed by the canonical folder, so a study opened through a symlink finds its sidecar.
  const QString folder = QFileInfo(info.absolutePath()).canonicalFilePath();
  const QString key = QDir(folder.isEmpty() ? info.absolutePath() : folder).filePath(name);
  const QString hash =
      QString::fromLatin1(QCryptographicHash::hash(key.toUtf8(), QCryptographicHash::Sha256).toHex().left(16));
  const QString elsewhere = QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
                                .filePath(QStringLiteral("autosave/%1-%2.autosave").arg(hash, name));
  return {beside, elsewhere};
}

void LabelStore::removeSidecars() {
  for (const QString& sidecar : sidecarCandidates()) QFile::remove(sidecar);
}

}  // namespace intentscope::widgets
