#pragma once

#include <QObject>
#include <QString>
#include <QStringList>

#include "engine/study/label_versions.h"

class QAction;
class QMenu;
class QWidget;

namespace intentscope::widgets {

class LabelStore;
class ReplaySession;

/// The labels' files in the window (issue 19; docs/LABELING.md): File → Save
/// Labels, Save Labels As…, Save Labels As Version…, which label version is
/// being edited (the study dock chooses it), the questions about unsaved
/// changes and the recovery of an autosave a crashed session left. The
/// edits themselves go through the session's LabelDocument; the files
/// through LabelStore and the engine (study::SaveLabelVersion, LoadLabels).
class LabelController : public QObject {
  Q_OBJECT

 public:
  /// What to do with a found autosave when no dialog may ask.
  enum class Recovery { kAsk, kRestore, kDiscard, kKeep };
  struct Options {
    bool dialogs = true;                 ///< ask (and choose files) in dialogs; off: apply the policies below
    Recovery recovery = Recovery::kAsk;  ///< kAsk without dialogs = kKeep (reported on stderr)
    int autosaveMs = 30000;
  };

  LabelController(ReplaySession* session, QWidget* window, Options options);

  void populateFileMenu(QMenu* menu);
  LabelStore* store() const { return m_store; }

  /// The session has opened the study in `dir` (its labels.csv in the
  /// document); `version` is the one last edited there ("" = labels.csv).
  void studyOpened(const QString& dir, const QString& version);
  /// Before the labels go (another study or version, the window closes):
  /// with unsaved changes, asks Save / Discard / Cancel. False: stay.
  bool confirmClose();

  bool save();
  bool saveTo(const QString& file);
  bool saveAsVersion(const QString& name);
  /// Edits another version ("" = labels.csv), after confirmClose().
  bool useVersion(const QString& name);
  QString activeVersion() const { return m_version; }
  /// "" (labels.csv) first, then the study's versions by ListLabelVersions.
  QStringList versions() const;
  /// Which labels a model trained now learns from: the active version, its
  /// file, and the SHA-256 of the labels as edited (LabelsToCsv; the file's
  /// hash when they are saved; `unsaved` when they differ from the file).
  study::LabelsProvenance provenance() const;

 signals:
  void statusMessage(const QString& message, int timeoutMs);
  void errorOccurred(const QString& title, const QString& message);
  /// The versions or the active one changed (the study dock lists them).
  void versionsChanged(const QStringList& versions, const QString& active);

 private:
  void chooseSaveFile();
  void chooseVersionName();
  void offerRecovery();
  bool loadVersion(const QString& name);
  QString versionFile(const QString& name) const;
  void updateActions();

  ReplaySession* m_session;
  QWidget* m_window;
  Options m_options;
  LabelStore* m_store;
  QString m_dir;
  QString m_version;
  QAction* m_saveAction = nullptr;
  QAction* m_saveAsAction = nullptr;
  QAction* m_versionAction = nullptr;
};

}  // namespace intentscope::widgets
