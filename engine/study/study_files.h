#pragma once

// The files of a study directory as the loader and the saver share them
// (internal to engine/study; docs/FORMAT.md is the format): the manifest's
// format name, the four stream files and their canonical column order (with
// each column's plausible range), and two helpers.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "engine/scene/scene.h"
#include "engine/study/csv_cells.h"

namespace intentscope::study::detail {

inline constexpr const char* kFormatName = "intentscope-study";
inline constexpr const char* kStreamNames[] = {"gaze", "head", "hands", "objects"};
enum StreamId { kGaze = 0, kHead = 1, kHands = 2, kObjects = 3, kStreamCount = 4 };

inline constexpr const char* kPoseSuffixes[7] = {"x", "y", "z", "qw", "qx", "qy", "qz"};
inline constexpr const char* kGazeColumns[8] = {"t",        "valid",       "origin_x",    "origin_y",
                                                "origin_z", "direction_x", "direction_y", "direction_z"};
inline constexpr int kHandColumns = 9;  // valid, trigger, x, y, z, qw, qx, qy, qz

/// The canonical columns of each stream, which the aligners index. The
/// objects stream's depend on its header: t, then 7 columns per recorded
/// object, "<id>_x" … "<id>_qz", objects in order of first appearance
/// (their ids into `object_ids`); an unknown column throws InputError.
/// Limits: times kMaxAbsTime, positions and gaze origins
/// scene::kMaxAbsCoordinate, gaze directions and quaternions
/// kMaxAbsUnitComponent (study_io.h).
std::vector<ColumnSpec> GazeLayout();
std::vector<ColumnSpec> HeadLayout();
std::vector<ColumnSpec> HandsLayout();
std::vector<ColumnSpec> ObjectsLayout(const std::vector<std::string_view>& header, const scene::Scene& scene,
                                      const std::string& file, std::vector<std::string>& object_ids);

/// Whether `root / relative`, with every symlink and ".." resolved, lies
/// inside `root` (a canonical folder); a path that does not exist (yet) is
/// judged by where its existing folders lead, so a file to be written under
/// a symlinked folder is outside too. Nothing is read, so an error about a file
/// outside cannot quote what it holds.
bool InsideFolder(const std::filesystem::path& root, const std::filesystem::path& relative);

/// Whether a trial id can name its folder (and a labels CSV cell).
bool UsableAsFileName(const std::string& id);

}  // namespace intentscope::study::detail
