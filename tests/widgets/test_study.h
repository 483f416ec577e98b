#pragma once

// A small study for the GUI tests, built in closed form (no simulator): one
// participant, a right-hand and a left-hand block with two trials each, 2 s
// at 120 Hz. In every trial the acting hand moves in a straight line from its
// rest pose to 7 cm above the pick target (reached at 1.0 s), presses the
// trigger, carries the cylinder in a straight line to above the place target
// (2.0 s) and releases it on the last frame. The eye sits at (0, −0.25,
// 0.45) m and fixates the pick target's centre until 1.0 s, then the place
// target's; the gaze is invalid (a blink) during [0.50, 0.65) s.

#include <filesystem>
#include <string>

#include "engine/study/study_io.h"

namespace intentscope::testing {

inline constexpr double kTestTrialSeconds = 2.0;
inline constexpr double kTestFrameRate = 120.0;
/// Trial ids: "P01-right-00", "P01-right-01", "P01-left-00", "P01-left-01".
inline constexpr const char* kFirstTestTrial = "P01-right-00";

/// Builds the study described above over resources/scenes/pick-place-12.json.
study::LoadedStudy MakeTestStudy();
/// Saves MakeTestStudy() into a fresh directory under the system temp dir
/// (named after `name`) and returns it.
std::filesystem::path SaveTestStudy(const std::string& name);

}  // namespace intentscope::testing
