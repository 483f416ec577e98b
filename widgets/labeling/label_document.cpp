#include "widgets/labeling/label_document.h"

#include <algorithm>

#include <QUndoCommand>
#include <QUndoStack>

#include "engine/study/label_rules.h"

namespace intentscope::widgets {

/// One edit: the label set before and after (a few hundred kB at most for a
/// large study; exact undo is worth more than the memory).
class ReplaceLabelsCommand : public QUndoCommand {
 public:
  ReplaceLabelsCommand(LabelDocument* doc, study::Labels before, study::Labels after, QString trialId,
                       const QString& text)
      : QUndoCommand(text),
        m_doc(doc),
        m_before(std::move(before)),
        m_after(std::move(after)),
        m_trial(std::move(trialId)) {}
  void undo() override { m_doc->apply(m_before, m_trial); }
  void redo() override { m_doc->apply(m_after, m_trial); }

 private:
  LabelDocument* m_doc;
  study::Labels m_before, m_after;
  QString m_trial;
};

namespace {
QString describe(const study::LabelViolation& v, const std::vector<study::Segment>& segments) {
  const study::Segment& s = segments.at(v.index);
  return LabelDocument::tr("%1 %2 %3: %4 — %5")
      .arg(QString::fromUtf8(ToString(s.hand).data()), QString::fromUtf8(study::ToString(s.phase).data()),
           QString::fromStdString(s.target), QString::fromUtf8(study::ToString(v.rule).data()),
           QString::fromStdString(v.detail));
}
}  // namespace

LabelDocument::LabelDocument(QObject* parent) : QObject(parent), m_undo(new QUndoStack(this)) {
  connect(m_undo, &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
}

LabelDocument::~LabelDocument() {
  m_undo->disconnect(this);  // the stack's commands must not call back during destruction
}

void LabelDocument::reset(std::shared_ptr<const study::Study> study, study::Labels labels) {
  const bool wasModified = isModified();
  m_undo->clear();
  m_study = std::move(study);
  m_labels = std::move(labels);
  emit changed({});
  if (wasModified) emit modifiedChanged(false);
}

std::vector<study::Segment> LabelDocument::trialSegments(const QString& trialId) const {
  const std::string id = trialId.toStdString();
  std::vector<study::Segment> out;
  std::copy_if(m_labels.begin(), m_labels.end(), std::back_inserter(out),
               [&](const study::Segment& s) { return s.trial == id; });
  return out;
}

std::optional<QString> LabelDocument::edit(const QString& trialId, std::vector<study::Segment> segments,
                                           const QString& text) {
  if (!m_study) return tr("no study is open");
  const std::string id = trialId.toStdString();
  for (study::Segment& s : segments) s.trial = id;
  const auto violations = study::CheckLabels(*m_study, segments);
  if (!violations.empty()) return describe(violations.front(), segments);

  // The trial's segments go where its first one was (or at the end), sorted
  // by start then hand, so the file stays grouped by trial and in time order.
  std::sort(segments.begin(), segments.end(), [](const study::Segment& a, const study::Segment& b) {
    return a.start != b.start ? a.start < b.start : a.hand < b.hand;
  });
  study::Labels after;
  after.reserve(m_labels.size() + segments.size());
  bool placed = false;
  for (const study::Segment& s : m_labels) {
    if (s.trial != id) {
      after.push_back(s);
    } else if (!placed) {
      after.insert(after.end(), segments.begin(), segments.end());
      placed = true;
    }
  }
  if (!placed) after.insert(after.end(), segments.begin(), segments.end());
  m_undo->push(new ReplaceLabelsCommand(this, m_labels, std::move(after), trialId, text));
  return std::nullopt;
}

void LabelDocument::replaceAll(study::Labels labels, const QString& text) {
  m_undo->push(new ReplaceLabelsCommand(this, m_labels, std::move(labels), {}, text));
}

bool LabelDocument::isModified() const { return !m_undo->isClean(); }

void LabelDocument::markSaved() { m_undo->setClean(); }

void LabelDocument::apply(const study::Labels& labels, const QString& trialId) {
  m_labels = labels;
  emit changed(trialId);
}

}  // namespace intentscope::widgets
