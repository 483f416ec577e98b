#pragma once

#include <optional>

#include <QDateTime>
#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>

#include "engine/study/labels.h"

namespace intentscope::widgets {

class LabelDocument;

/// Where a LabelDocument's labels live on disk (issue 19, docs/LABELING.md
/// "Saving, autosave and recovery"): the labels file being edited, atomic
/// saves (study::SaveLabels; a recording is never written), a periodic
/// autosave to a sidecar file and recovery from it after a crash. It asks
/// nothing: MainWindow asks the user and calls these operations.
///
/// The sidecar of `<dir>/<name>` is `<dir>/.<name>.autosave` when `<dir>`
/// accepts files, otherwise `<AppDataLocation>/autosave/<hash>-<name>.autosave`
/// (hash: the first 16 hex digits of the SHA-256 of the labels file's
/// absolute path, symlinks resolved). Recovery looks in both places, since a folder's
/// permissions may change between the crash and the next open.
class LabelStore : public QObject {
  Q_OBJECT

 public:
  static constexpr int kDefaultAutosaveMs = 30000;

  /// A sidecar left by a session that did not save (it crashed).
  struct Recovery {
    QString sidecar;       ///< the autosave file
    QDateTime autosaved;   ///< its modification time
    study::Labels labels;  ///< its labels, checked by study::LoadLabels; empty if `error` is set
    QString error;         ///< why it cannot be restored (names the file); empty if it can
  };

  /// `document` must outlive the store; its study() is the one labels are checked against.
  explicit LabelStore(LabelDocument* document, QObject* parent = nullptr);
  /// Removes this session's sidecar: leaving without saving was the user's choice.
  ~LabelStore() override;

  /// Edits `labelsFile` (relative paths are inside `studyDir`; empty means
  /// `<studyDir>/labels.csv`) of the study in `studyDir`, whose labels the
  /// document already holds. The previous file's sidecar, if this session
  /// wrote it, is removed (its changes were saved or discarded). An empty
  /// `studyDir` closes: no file, no autosave.
  void setStudy(const QString& studyDir, const QString& labelsFile = {});
  QString studyDir() const { return m_studyDir; }
  QString labelsFile() const { return m_labelsFile; }

  /// Whether the labels file's folder accepts a save, found by creating and
  /// removing a file there (permission bits lie for root and for ACLs).
  /// False: offer saveTo() with a chosen path.
  bool isWritable() const;

  /// Writes the labels to labelsFile() atomically, marks the document saved
  /// and removes the sidecar. Returns the error (file and OS reason) and
  /// changes nothing on failure; emits saved() or failed().
  std::optional<QString> save();
  /// save() to `file` (resolved as in setStudy), which is then the labels
  /// file: for a study in a read-only folder.
  std::optional<QString> saveTo(const QString& file);

  /// Milliseconds between autosaves; <= 0 turns autosave off.
  void setAutosaveInterval(int ms);
  int autosaveInterval() const;
  /// Where the next autosave goes (see the class comment).
  QString autosavePath() const;
  /// What the timer runs: writes the sidecar if the labels changed since the
  /// last save or autosave; removes its own sidecar if undo made the document
  /// clean again. Writes nothing while a recovery is pending: a crashed
  /// session's sidecar is kept until restore(), discardRecovery() or save().
  std::optional<QString> autosaveNow();

  /// The sidecar setStudy() found (none once resolved): its labels, or why they
  /// cannot be read (never applied then). A sidecar whose labels equal the
  /// labels file's (to the printed 1 µs) is removed: nothing to recover.
  std::optional<Recovery> recoverable();
  /// Applies the sidecar's labels with LabelDocument::replaceAll (undoable;
  /// the document becomes modified). Returns the error and changes nothing
  /// if there is no readable sidecar. The sidecar stays until the next save.
  std::optional<QString> restore();
  /// Removes the sidecar (both places).
  void discardRecovery();

 signals:
  void saved(const QString& file);
  void autosaved(const QString& sidecar);
  /// A save or autosave failed (an autosave reports a failure once, until one succeeds).
  void failed(const QString& message);

 private:
  std::optional<QString> write(const QString& file);
  QStringList sidecarCandidates() const;
  void removeSidecars();

  LabelDocument* m_document;
  QString m_studyDir, m_labelsFile;
  QTimer m_timer;
  int m_autosaveMs = kDefaultAutosaveMs;
  bool m_changedSinceAutosave = false;
  bool m_ownsSidecar = false;      ///< this session wrote the sidecar
  bool m_recoveryPending = false;  ///< a sidecar from before setStudy() awaits a decision
  bool m_autosaveFailing = false;
};

}  // namespace intentscope::widgets
