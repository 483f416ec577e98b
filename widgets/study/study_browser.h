#pragma once

#include <optional>

#include <QString>
#include <QWidget>

#include "engine/importers/import_result.h"

class QComboBox;
class QLabel;
class QPlainTextEdit;
class QToolButton;
class QTreeView;

namespace intentscope::widgets {

class StudyTreeModel;

/// The study browser dock's content: the participants → blocks → trials tree
/// (participants and blocks one spanned line each; trials with their short
/// label, targets and duration, all readable at the dock's default width), a
/// one-line summary of the study and the label version being edited.
/// For an imported study (its import.json, importers::ReadImportRecord) it
/// also says where the study came from and whether its labels are derived
/// from the data, and shows the import's summary (per stream what was used
/// and dropped, per object its role, the derived grasps, the notes) in a
/// section that is unfolded whenever such a study opens — right after
/// File → Import Recording… that is the import's report (docs/GUI.md).
/// Selecting a trial emits trialSelected, choosing a version labelVersionChosen.
class StudyBrowser : public QWidget {
  Q_OBJECT

 public:
  StudyBrowser(StudyTreeModel* model, QWidget* parent = nullptr);

  QTreeView* tree() const { return m_tree; }
  /// Selects (and scrolls to) the trial with `id`; false if there is none.
  bool selectTrial(const QString& id);
  /// The label versions to choose from ("" = the study's labels.csv) and the active one.
  void setLabelVersions(const QStringList& versions, const QString& active);
  QComboBox* versionBox() const { return m_versions; }
  /// The folder of the study the model now shows (MainWindow::studyOpened):
  /// reads its import record, if any, and unfolds its summary.
  void setStudyDirectory(const QString& dir);
  /// The import section: what it says about the study and the summary lines.
  QLabel* importInfo() const { return m_importInfo; }
  QPlainTextEdit* importSummary() const { return m_importSummary; }
  QToolButton* importSummaryToggle() const { return m_importToggle; }

 signals:
  void trialSelected(const QString& trialId);
  void labelVersionChosen(const QString& version);

 private:
  void refresh();
  void refreshImport();

  StudyTreeModel* m_model;
  QTreeView* m_tree;
  QLabel* m_summary;
  QComboBox* m_versions;
  QLabel* m_importInfo;
  QToolButton* m_importToggle;
  QPlainTextEdit* m_importSummary;
  QString m_directory;
  /// The import record of m_recordStudy (the study shown when it was read):
  /// a study the model shows later has none until setStudyDirectory.
  std::optional<importers::ImportRecord> m_record;
  QString m_recordError;  ///< import.json exists but does not parse: the engine's message
  const study::Study* m_recordStudy = nullptr;
};

}  // namespace intentscope::widgets
