#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <QObject>
#include <QString>

#include "engine/study/labels.h"
#include "engine/study/study.h"

class QUndoStack;

namespace intentscope::widgets {

/// The labels of the open study while they are being edited (issue 19): the
/// whole label set, the one QUndoStack every edit goes through, and whether
/// it differs from what was last saved (the stack's clean state).
///
/// An edit replaces the segments of one trial; it is applied only if the
/// result keeps every rule of study::CheckLabels (engine/study/label_rules.h)
/// for that trial, so a refused edit changes nothing. Commands keep the
/// label set before and after, so undo restores it exactly (segment order
/// included: a saved file is byte-identical after undo all).
class LabelDocument : public QObject {
  Q_OBJECT

 public:
  explicit LabelDocument(QObject* parent = nullptr);
  ~LabelDocument() override;

  /// Starts editing `labels` of `study`: a new history, unmodified.
  void reset(std::shared_ptr<const study::Study> study, study::Labels labels);
  const study::Labels& labels() const { return m_labels; }
  std::shared_ptr<const study::Study> study() const { return m_study; }
  /// The segments of one trial, in label-set order.
  std::vector<study::Segment> trialSegments(const QString& trialId) const;

  /// Replaces the segments of `trialId` with `segments` as one undoable
  /// command called `text`. Returns the broken rule ("segment 2 (right
  /// pick a3): no overlap — …") and changes nothing if the result breaks one.
  std::optional<QString> edit(const QString& trialId, std::vector<study::Segment> segments, const QString& text);
  /// Replaces the whole label set as one undoable command (a restored
  /// autosave, another version); unchecked: the loader checked it.
  void replaceAll(study::Labels labels, const QString& text);

  QUndoStack* undoStack() const { return m_undo; }
  bool isModified() const;
  /// The labels now on screen are the saved ones (the stack's clean index).
  void markSaved();

 signals:
  /// The labels changed (an edit, undo or redo): of `trialId`, or of every
  /// trial when it is empty.
  void changed(const QString& trialId);
  void modifiedChanged(bool modified);

 private:
  friend class ReplaceLabelsCommand;
  void apply(const study::Labels& labels, const QString& trialId);

  std::shared_ptr<const study::Study> m_study;
  study::Labels m_labels;
  QUndoStack* m_undo;
};

}  // namespace intentscope::widgets
