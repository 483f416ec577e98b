#pragma once

#include <QWidget>

class QComboBox;
class QLabel;
class QTreeView;

namespace intentscope::widgets {

class StudyTreeModel;

/// The study browser dock's content: the participants → blocks → trials tree
/// (participants and blocks one spanned line each; trials with their short
/// label, targets and duration, all readable at the dock's default width), a
/// one-line summary of the study and the label version being edited.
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

 signals:
  void trialSelected(const QString& trialId);
  void labelVersionChosen(const QString& version);

 private:
  void refresh();

  StudyTreeModel* m_model;
  QTreeView* m_tree;
  QLabel* m_summary;
  QComboBox* m_versions;
};

}  // namespace intentscope::widgets
