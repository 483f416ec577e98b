#pragma once

#include <memory>
#include <vector>

#include <QAbstractItemModel>
#include <QString>

#include "engine/study/study.h"

namespace intentscope::widgets {

/// Read-only tree over a Study: participants → blocks → trials (SPEC §2).
/// Columns: name, pick target, place target, duration. Participants and
/// blocks name themselves with their size in column 0 ("P01 — 4 blocks",
/// "right hand — 36 trials"; the view spans it over the row). A trial's name
/// is its short label (shortTrialLabel); its full id is in the tooltip and in
/// TrialIdRole of every column; participants and blocks have none.
class StudyTreeModel : public QAbstractItemModel {
  Q_OBJECT

 public:
  enum Column { kName, kPickTarget, kPlaceTarget, kDuration, kColumnCount };
  enum Role { TrialIdRole = Qt::UserRole + 1 };

  explicit StudyTreeModel(QObject* parent = nullptr);

  /// Replaces the study shown (resetting the model); keeps it alive.
  void setStudy(std::shared_ptr<const study::Study> study);
  const study::Study* study() const { return m_study.get(); }

  /// The trial at `index` (any column), or nullptr for participants and blocks.
  const study::Trial* trialAt(const QModelIndex& index) const;
  /// Index (column 0) of the trial with `id`; invalid if there is none.
  QModelIndex indexOfTrial(const QString& id) const;
  /// Whether `index` is a participant's or a block's row (its name spans the row).
  static bool isGroup(const QModelIndex& index);

  static QString blockTypeName(study::BlockType type);
  /// The trials' labels within `block`: each id without the prefix all of
  /// the block's ids share, cut back to the prefix's last separator (- _ . or
  /// space), e.g. "P01-right-07" → "07". Unique within the block because the
  /// ids are; a block whose ids share no such prefix keeps the full ids.
  static std::vector<QString> shortTrialLabels(const study::Block& block);

  QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
  QModelIndex parent(const QModelIndex& child) const override;
  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

 private:
  /// A node is identified by 1-based (participant, block, trial) indices packed
  /// into the index's internal id; trailing zeros mark the level.
  struct Node {
    quintptr participant = 0, block = 0, trial = 0;
  };
  static quintptr pack(Node node);
  static Node unpack(quintptr id);

  std::shared_ptr<const study::Study> m_study;
  /// m_labels[participant][block][trial]: shortTrialLabels, made once per study.
  std::vector<std::vector<std::vector<QString>>> m_labels;
};

}  // namespace intentscope::widgets
