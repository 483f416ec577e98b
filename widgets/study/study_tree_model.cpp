#include "widgets/study/study_tree_model.h"

#include <algorithm>
#include <string_view>

#include <QLocale>

namespace intentscope::widgets {
namespace {
// 16 bits per level for participants and blocks, the rest for trials.
constexpr quintptr kLevelBits = 16;
constexpr quintptr kLevelMask = (quintptr{1} << kLevelBits) - 1;

bool isSeparator(char c) { return c == '-' || c == '_' || c == '.' || c == ' '; }
}  // namespace

StudyTreeModel::StudyTreeModel(QObject* parent) : QAbstractItemModel(parent) {}

void StudyTreeModel::setStudy(std::shared_ptr<const study::Study> study) {
  beginResetModel();
  m_study = std::move(study);
  m_labels.clear();
  if (m_study) {
    for (const study::Participant& participant : m_study->participants) {
      auto& blocks = m_labels.emplace_back();
      for (const study::Block& block : participant.blocks) blocks.push_back(shortTrialLabels(block));
    }
  }
  endResetModel();
}

std::vector<QString> StudyTreeModel::shortTrialLabels(const study::Block& block) {
  std::size_t common = std::string::npos;
  const std::string* first = nullptr;
  for (const study::Trial& trial : block.trials) {
    const std::string& id = trial.info.id;
    if (first == nullptr) {
      first = &id;
      common = id.size();
      continue;
    }
    const auto end = first->begin() + static_cast<std::ptrdiff_t>(std::min(common, id.size()));
    common = static_cast<std::size_t>(std::mismatch(first->begin(), end, id.begin()).first - first->begin());
  }
  // Cut back to just after the prefix's last separator, and never down to nothing.
  std::size_t cut = 0;
  if (first != nullptr)
    for (std::size_t i = 0; i < common; ++i)
      if (isSeparator((*first)[i])) cut = i + 1;
  std::vector<QString> labels;
  labels.reserve(block.trials.size());
  for (const study::Trial& trial : block.trials) {
    const std::string_view id = trial.info.id;
    labels.push_back(QString::fromUtf8(cut < id.size() ? id.substr(cut) : id));
  }
  return labels;
}

bool StudyTreeModel::isGroup(const QModelIndex& index) {
  return index.isValid() && unpack(index.internalId()).trial == 0;
}

quintptr StudyTreeModel::pack(Node node) {
  return node.participant | (node.block << kLevelBits) | (node.trial << (2 * kLevelBits));
}

StudyTreeModel::Node StudyTreeModel::unpack(quintptr id) {
  return {id & kLevelMask, (id >> kLevelBits) & kLevelMask, id >> (2 * kLevelBits)};
}

QString StudyTreeModel::blockTypeName(study::BlockType type) {
  switch (type) {
    case study::BlockType::kRight:
      return tr("right hand");
    case study::BlockType::kLeft:
      return tr("left hand");
    case study::BlockType::kHandoverRightToLeft:
      return tr("handover R→L");
    case study::BlockType::kHandoverLeftToRight:
      return tr("handover L→R");
  }
  return {};
}

const study::Trial* StudyTreeModel::trialAt(const QModelIndex& index) const {
  if (!m_study || !index.isValid()) return nullptr;
  const Node n = unpack(index.internalId());
  if (n.trial == 0) return nullptr;
  return &m_study->participants[n.participant - 1].blocks[n.block - 1].trials[n.trial - 1];
}

QModelIndex StudyTreeModel::indexOfTrial(const QString& id) const {
  if (!m_study) return {};
  const std::string wanted = id.toStdString();
  for (std::size_t p = 0; p < m_study->participants.size(); ++p) {
    const auto& blocks = m_study->participants[p].blocks;
    for (std::size_t b = 0; b < blocks.size(); ++b)
      for (std::size_t t = 0; t < blocks[b].trials.size(); ++t)
        if (blocks[b].trials[t].info.id == wanted)
          return createIndex(static_cast<int>(t), 0, pack({p + 1, b + 1, t + 1}));
  }
  return {};
}

QModelIndex StudyTreeModel::index(int row, int column, const QModelIndex& parent) const {
  if (!m_study || row < 0 || column < 0 || column >= kColumnCount || row >= rowCount(parent)) return {};
  const auto r = static_cast<quintptr>(row) + 1;
  if (!parent.isValid()) return createIndex(row, column, pack({r, 0, 0}));
  Node n = unpack(parent.internalId());
  if (n.block == 0)
    n.block = r;
  else
    n.trial = r;
  return createIndex(row, column, pack(n));
}

QModelIndex StudyTreeModel::parent(const QModelIndex& child) const {
  if (!child.isValid()) return {};
  const Node n = unpack(child.internalId());
  if (n.block == 0) return {};
  if (n.trial == 0) return createIndex(static_cast<int>(n.participant - 1), 0, pack({n.participant, 0, 0}));
  return createIndex(static_cast<int>(n.block - 1), 0, pack({n.participant, n.block, 0}));
}

int StudyTreeModel::rowCount(const QModelIndex& parent) const {
  if (!m_study) return 0;
  if (!parent.isValid()) return static_cast<int>(m_study->participants.size());
  if (parent.column() != 0) return 0;
  const Node n = unpack(parent.internalId());
  const study::Participant& p = m_study->participants[n.participant - 1];
  if (n.block == 0) return static_cast<int>(p.blocks.size());
  if (n.trial == 0) return static_cast<int>(p.blocks[n.block - 1].trials.size());
  return 0;
}

int StudyTreeModel::columnCount(const QModelIndex&) const { return kColumnCount; }

QVariant StudyTreeModel::data(const QModelIndex& index, int role) const {
  if (!m_study || !index.isValid()) return {};
  const Node n = unpack(index.internalId());
  const study::Participant& participant = m_study->participants[n.participant - 1];
  // Participants and blocks: their name and size, in the first column only
  // (StudyBrowser spans it over the row).
  if (n.block == 0) {
    if (index.column() != kName) return {};
    const QString id = QString::fromStdString(participant.id);
    if (role == Qt::DisplayRole)
      return tr("%1 — %n block(s)", nullptr, static_cast<int>(participant.blocks.size())).arg(id);
    if (role == Qt::ToolTipRole) return tr("Participant %1").arg(id);
    return {};
  }
  const study::Block& block = participant.blocks[n.block - 1];
  if (n.trial == 0) {
    if (index.column() != kName) return {};
    if (role == Qt::DisplayRole)
      return tr("%1 — %n trial(s)", nullptr, static_cast<int>(block.trials.size())).arg(blockTypeName(block.type));
    if (role == Qt::ToolTipRole)
      return tr("%1: block type %2")
          .arg(QString::fromStdString(participant.id), QString::fromUtf8(study::ToString(block.type).data()));
    return {};
  }
  const study::Trial& trial = block.trials[n.trial - 1];
  if (role == TrialIdRole) return QString::fromStdString(trial.info.id);
  if (role == Qt::ToolTipRole)
    return tr("%1: pick %2, place %3, cue %4")
        .arg(QString::fromStdString(trial.info.id), QString::fromStdString(trial.info.pick_target),
             QString::fromStdString(trial.info.place_target), QString::fromStdString(trial.info.cue_color));
  if (role == Qt::TextAlignmentRole && index.column() == kDuration)
    return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
  if (role != Qt::DisplayRole) return {};
  switch (index.column()) {
    case kName:
      return m_labels[n.participant - 1][n.block - 1][n.trial - 1];
    case kPickTarget:
      return QString::fromStdString(trial.info.pick_target);
    case kPlaceTarget:
      return QString::fromStdString(trial.info.place_target);
    case kDuration:
      return trial.time.empty() ? QString() : QLocale().toString(trial.time.back() - trial.time.front(), 'f', 2);
    default:
      return {};
  }
}

QVariant StudyTreeModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal) return {};
  if (role == Qt::DisplayRole) {
    switch (section) {
      case kName:
        return tr("Trial");
      case kPickTarget:
        return tr("Pick");
      case kPlaceTarget:
        return tr("Place");
      case kDuration:
        return tr("Duration [s]");
      default:
        return {};
    }
  }
  if (role == Qt::ToolTipRole) {
    switch (section) {
      case kName:
        return tr("Participant → block → trial (hover a trial for its full id)");
      case kPickTarget:
        return tr("The object the trial's cue asks to pick up");
      case kPlaceTarget:
        return tr("Where the cue asks to put it down");
      case kDuration:
        return tr("Length of the recording, in seconds");
      default:
        return {};
    }
  }
  if (role == Qt::TextAlignmentRole && section == kDuration)
    return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
  return {};
}

}  // namespace intentscope::widgets
