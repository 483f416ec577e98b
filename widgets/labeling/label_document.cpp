#include "widgets/labeling/label_document.h"

#include <algorithm>

#include <QLocale>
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
QString handName(Hand hand) { return hand == Hand::kLeft ? LabelDocument::tr("left") : LabelDocument::tr("right"); }
QString phaseName(study::Phase phase) {
  return phase == study::Phase::kPick ? LabelDocument::tr("pick") : LabelDocument::tr("place");
}
QString seconds(double s) { return QLocale().toString(s, 'f', 3); }

// The engine's rule names and details (label_rules.h) are English and stay
// so for the CLI; the window words them from the violation and the segments,
// in its own language.
QString ruleName(study::LabelRule rule) {
  switch (rule) {
    case study::LabelRule::kTrialExists:
      return LabelDocument::tr("trial exists");
    case study::LabelRule::kStartBeforeEnd:
      return LabelDocument::tr("start before end");
    case study::LabelRule::kInsideTrial:
      return LabelDocument::tr("inside trial");
    case study::LabelRule::kTargetExists:
      return LabelDocument::tr("target exists");
    case study::LabelRule::kTargetFitsPhase:
      return LabelDocument::tr("target fits phase");
    case study::LabelRule::kNoOverlap:
      return LabelDocument::tr("no overlap");
  }
  return QString::fromUtf8(study::ToString(rule).data());
}

QString ruleDetail(const study::Study& study, const study::LabelViolation& v,
                   const std::vector<study::Segment>& segments) {
  const study::Segment& s = segments.at(v.index);
  const QString target = QString::fromStdString(s.target);
  switch (v.rule) {
    case study::LabelRule::kTrialExists:
      return LabelDocument::tr("no trial \"%1\" in the study").arg(QString::fromStdString(s.trial));
    case study::LabelRule::kStartBeforeEnd:
      return LabelDocument::tr("end %1 s is not after start %2 s").arg(seconds(s.end), seconds(s.start));
    case study::LabelRule::kInsideTrial:
      if (const study::Trial* trial = study.FindTrial(s.trial); trial != nullptr && !trial->time.empty()) {
        if (s.start < trial->time.front())
          return LabelDocument::tr("start %1 s is before the trial's first frame at %2 s")
              .arg(seconds(s.start), seconds(trial->time.front()));
        return LabelDocument::tr("end %1 s is after the trial's last frame at %2 s")
            .arg(seconds(s.end), seconds(trial->time.back()));
      }
      break;
    case study::LabelRule::kTargetExists:
      return LabelDocument::tr("no object \"%1\" in the scene").arg(target);
    case study::LabelRule::kTargetFitsPhase:
      return s.phase == study::Phase::kPick
                 ? LabelDocument::tr("%1 cannot be picked by the %2 hand: a pickable object is needed")
                       .arg(target, handName(s.hand))
                 : LabelDocument::tr(
                       "%1 is no place for the %2 hand: a placeable object or the other hand's "
                       "gripper is needed")
                       .arg(target, handName(s.hand));
    case study::LabelRule::kNoOverlap:
      if (v.other < segments.size()) {
        const study::Segment& o = segments[v.other];
        return LabelDocument::tr("overlaps the %1 of %2 [%3 s, %4 s]")
            .arg(phaseName(o.phase), QString::fromStdString(o.target), seconds(o.start), seconds(o.end));
      }
      break;
  }
  return QString::fromStdString(v.detail);
}

QString describe(const study::Study& study, const study::LabelViolation& v,
                 const std::vector<study::Segment>& segments) {
  const study::Segment& s = segments.at(v.index);
  return LabelDocument::tr("%1 %2 %3: %4 — %5")
      .arg(handName(s.hand), phaseName(s.phase), QString::fromStdString(s.target), ruleName(v.rule),
           ruleDetail(study, v, segments));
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
  if (!violations.empty()) return describe(*m_study, violations.front(), segments);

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
