#include "widgets/replay/hand_selection.h"

#include "widgets/timeline/segment_model.h"

namespace intentscope::widgets {

QString toString(HandSelection selection) {
  switch (selection) {
    case HandSelection::kLeft:
      return QStringLiteral("left");
    case HandSelection::kRight:
      return QStringLiteral("right");
    case HandSelection::kActing:
      break;
  }
  return QStringLiteral("acting");
}

std::optional<HandSelection> parseHandSelection(const QString& text) {
  for (HandSelection s : {HandSelection::kActing, HandSelection::kLeft, HandSelection::kRight})
    if (text == toString(s)) return s;
  return std::nullopt;
}

Hand shownHand(HandSelection selection, const study::Trial* trial, const SegmentModel& segments, double seconds) {
  if (selection == HandSelection::kLeft) return Hand::kLeft;
  if (selection == HandSelection::kRight) return Hand::kRight;
  if (trial == nullptr) return Hand::kRight;
  const study::Segment* latest = nullptr;
  for (int row = 0; row < segments.rowCount(); ++row) {
    const study::Segment& s = segments.segment(row);
    if (s.start <= seconds && seconds <= s.end && (latest == nullptr || s.start > latest->start)) latest = &s;
  }
  return latest != nullptr ? latest->hand : study::PickingHand(trial->info.block);
}

}  // namespace intentscope::widgets
