#pragma once

#include <QAbstractListModel>
#include <QString>

#include "engine/study/labels.h"

namespace intentscope::widgets {

/// The labeled segments (SPEC §2) of one trial, one row each, in label-file
/// order. The timelines draw them under their curves. Read-only for now; the
/// labeling issue makes it editable (setData through a QUndoStack) without
/// changing its readers, which only listen to the model's signals.
class SegmentModel : public QAbstractListModel {
  Q_OBJECT

 public:
  enum Role {
    StartRole = Qt::UserRole + 1,  ///< double, s
    EndRole,                       ///< double, s
    PhaseRole,                     ///< QString "pick" / "place"
    HandRole,                      ///< QString "left" / "right"
    TargetRole,                    ///< QString scene object id
  };

  explicit SegmentModel(QObject* parent = nullptr);

  /// Shows the segments of `trialId` among `labels` (copied).
  void setTrial(const study::Labels& labels, const QString& trialId);
  void clear();
  const study::Segment& segment(int row) const { return m_segments.at(static_cast<std::size_t>(row)); }
  /// The segment of `hand` containing `seconds`, if any (first in row order).
  const study::Segment* segmentAt(double seconds, Hand hand) const;

  int rowCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QHash<int, QByteArray> roleNames() const override;

 private:
  std::vector<study::Segment> m_segments;
};

}  // namespace intentscope::widgets
