#pragma once

#include <cstddef>

#include "engine/study/study.h"

namespace intentscope::widgets {

/// Index of the last frame of `trial` at or before `seconds` (binary search on
/// the frame timeline), clamped to [0, FrameCount() − 1]; 0 for an empty trial.
std::size_t frameAtTime(const study::Trial& trial, double seconds);

/// First and last frame times of `trial` (both 0 for an empty trial).
double trialStart(const study::Trial& trial);
double trialEnd(const study::Trial& trial);

}  // namespace intentscope::widgets
