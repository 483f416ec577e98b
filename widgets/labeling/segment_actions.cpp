#include "widgets/labeling/segment_actions.h"

#include <functional>

#include <QAction>

#include "widgets/labeling/segment_track.h"

namespace intentscope::widgets {

QList<QAction*> createSegmentActions(SegmentTrack* track) {
  QList<QAction*> actions;
  const auto add = [&](const QString& text, QList<QKeySequence> keys, const char* name,
                       std::function<void(SegmentTrack*)> slot) {
    auto* action = new QAction(text, track);
    action->setObjectName(name);
    action->setShortcuts(keys);
    action->setShortcutContext(Qt::WindowShortcut);
    QObject::connect(action, &QAction::triggered, track, [track, slot] { slot(track); });
    actions.append(action);
    return action;
  };
  const auto separator = [&] {
    auto* action = new QAction(track);
    action->setSeparator(true);
    actions.append(action);
  };
  add(SegmentTrack::tr("Next Segment"), {Qt::Key_Tab}, "nextSegmentAction", &SegmentTrack::selectNext);
  add(SegmentTrack::tr("Previous Segment"), {Qt::SHIFT | Qt::Key_Backtab, Qt::SHIFT | Qt::Key_Tab},
      "previousSegmentAction", &SegmentTrack::selectPrevious);
  separator();
  add(SegmentTrack::tr("Mark Start of New Segment"), {Qt::Key_I}, "markInAction", &SegmentTrack::markIn);
  add(SegmentTrack::tr("Mark End and Create Segment"), {Qt::Key_O}, "markOutAction", &SegmentTrack::markOut);
  add(SegmentTrack::tr("Move Start to Cursor"), {Qt::SHIFT | Qt::Key_I}, "startToCursorAction",
      &SegmentTrack::setStartToCursor);
  add(SegmentTrack::tr("Move End to Cursor"), {Qt::SHIFT | Qt::Key_O}, "endToCursorAction",
      &SegmentTrack::setEndToCursor);
  add(SegmentTrack::tr("Move Segment to Cursor"), {Qt::ALT | Qt::Key_I}, "segmentToCursorAction",
      &SegmentTrack::moveToCursor);
  add(SegmentTrack::tr("Move Segment One Frame Earlier"), {Qt::ALT | Qt::Key_Left}, "nudgeEarlierAction",
      [](SegmentTrack* t) { t->nudge(-1); });
  add(SegmentTrack::tr("Move Segment One Frame Later"), {Qt::ALT | Qt::Key_Right}, "nudgeLaterAction",
      [](SegmentTrack* t) { t->nudge(1); });
  add(SegmentTrack::tr("Move Segment 10 Frames Earlier"), {Qt::ALT | Qt::SHIFT | Qt::Key_Left}, "nudgeEarlier10Action",
      [](SegmentTrack* t) { t->nudge(-10); });
  add(SegmentTrack::tr("Move Segment 10 Frames Later"), {Qt::ALT | Qt::SHIFT | Qt::Key_Right}, "nudgeLater10Action",
      [](SegmentTrack* t) { t->nudge(10); });
  separator();
  add(SegmentTrack::tr("Change Target…"), {Qt::Key_T}, "changeTargetAction", &SegmentTrack::chooseTarget);
  add(SegmentTrack::tr("Switch Pick / Place"), {Qt::Key_P}, "togglePhaseAction", &SegmentTrack::togglePhase);
  add(SegmentTrack::tr("Move to Other Hand"), {Qt::Key_H}, "swapHandAction", &SegmentTrack::swapHand);
  add(SegmentTrack::tr("Split at Cursor"), {Qt::Key_S}, "splitAction", &SegmentTrack::splitAtCursor);
  add(SegmentTrack::tr("Merge with Neighbour"), {Qt::Key_M}, "mergeAction", &SegmentTrack::mergeSelected);
  add(SegmentTrack::tr("Delete Segment"), {Qt::Key_Delete, Qt::Key_Backspace}, "deleteSegmentAction",
      &SegmentTrack::deleteSelected);
  separator();
  add(SegmentTrack::tr("Cancel Drag or Mark"), {Qt::Key_Escape}, "cancelSegmentAction", &SegmentTrack::cancel);
  track->addActions(actions);
  return actions;
}

}  // namespace intentscope::widgets
