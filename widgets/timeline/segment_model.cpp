#include "widgets/timeline/segment_model.h"

namespace intentscope::widgets {

SegmentModel::SegmentModel(QObject* parent) : QAbstractListModel(parent) {}

void SegmentModel::setTrial(const study::Labels& labels, const QString& trialId) {
  beginResetModel();
  m_segments.clear();
  const std::string id = trialId.toStdString();
  for (const study::Segment& s : labels)
    if (s.trial == id) m_segments.push_back(s);
  endResetModel();
}

void SegmentModel::clear() {
  beginResetModel();
  m_segments.clear();
  endResetModel();
}

const study::Segment* SegmentModel::segmentAt(double seconds, Hand hand) const {
  for (const study::Segment& s : m_segments)
    if (s.hand == hand && seconds >= s.start && seconds <= s.end) return &s;
  return nullptr;
}

int SegmentModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(m_segments.size());
}

QVariant SegmentModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const study::Segment& s = segment(index.row());
  const QString phase = QString::fromUtf8(study::ToString(s.phase).data());
  const QString hand = QString::fromUtf8(ToString(s.hand).data());
  switch (role) {
    case Qt::DisplayRole: {
      const QString target = QString::fromStdString(s.target);
      const bool left = s.hand == Hand::kLeft;
      if (s.phase == study::Phase::kPick)
        return (left ? tr("pick %1 (left hand)") : tr("pick %1 (right hand)")).arg(target);
      return (left ? tr("place %1 (left hand)") : tr("place %1 (right hand)")).arg(target);
    }
    case StartRole:
      return s.start;
    case EndRole:
      return s.end;
    case PhaseRole:
      return phase;
    case HandRole:
      return hand;
    case TargetRole:
      return QString::fromStdString(s.target);
    default:
      return {};
  }
}

QHash<int, QByteArray> SegmentModel::roleNames() const {
  return {{Qt::DisplayRole, "display"}, {StartRole, "start"}, {EndRole, "end"},
          {PhaseRole, "phase"},         {HandRole, "hand"},   {TargetRole, "target"}};
}

}  // namespace intentscope::widgets
