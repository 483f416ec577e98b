#pragma once

#include <optional>

#include <QString>

#include "engine/common/hand.h"
#include "engine/study/study.h"

namespace intentscope::widgets {

class SegmentModel;

/// Which hand's features, scores and motion overlay the replay shows.
enum class HandSelection {
  /// The hand carrying out the labeled segment under the time cursor (the
  /// one that started last when two overlap, so a boundary frame belongs to
  /// the segment it starts); outside every segment the block's picking hand.
  kActing,
  kLeft,
  kRight,
};

/// "acting", "left", "right" (the settings' and the command line's spelling).
QString toString(HandSelection selection);
std::optional<HandSelection> parseHandSelection(const QString& text);

/// The hand `selection` means at trial time `seconds` of `trial` (may be
/// null: the right hand) with the labeled segments of `segments`.
Hand shownHand(HandSelection selection, const study::Trial* trial, const SegmentModel& segments, double seconds);

}  // namespace intentscope::widgets
