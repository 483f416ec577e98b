#pragma once

#include <QList>

class QAction;

namespace intentscope::widgets {

class SegmentTrack;

/// The segment track's edits as actions with their shortcuts (issue 19:
/// keyboard first). They are added to `track` (its context menu shows
/// them); the window puts them in its Labels menu and takes their shortcuts
/// window-wide, and Help → Keyboard Shortcuts lists them from there.
QList<QAction*> createSegmentActions(SegmentTrack* track);

}  // namespace intentscope::widgets
