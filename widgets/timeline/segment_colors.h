#pragma once

#include <QColor>

#include "engine/study/labels.h"

namespace intentscope::widgets {

/// The colour of a labeled segment's phase: the timelines' bands and the
/// segment track draw pick and place segments alike.
inline QColor segmentColor(study::Phase phase) {
  return phase == study::Phase::kPick ? QColor(31, 119, 180) : QColor(255, 127, 14);
}

}  // namespace intentscope::widgets
