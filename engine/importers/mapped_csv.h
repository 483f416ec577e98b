#pragma once

// Any lab's CSV logs, through a JSON mapping file (issue 21; the mapping's
// format and two worked examples — a Unity-style and a ROS-style log — are in
// docs/IMPORT.md). The mapping says, per stream (gaze, head, each hand, each
// hand's trigger, each object), which file and columns hold it, the time
// column's unit and offset, the length unit (m, cm, mm), the angle unit (rad,
// deg), the quaternion order (wxyz, xyzw) or Euler order, and the axis
// convention (e.g. "unity": left-handed, y up; "ros": right-handed, z up);
// it lists the trials (their files through {placeholders}) and names a scene
// JSON (docs/FORMAT.md "Scene", in the study's frame) whose object ids the
// object streams and targets use.
//
// Per trial: each stream is converted to the study's units and frame at its
// own rate, then aligned onto the trial's frame timeline
// (t_i = i / frame_rate from the trial's start) exactly as study::LoadStudy
// aligns a study's streams (linear / slerp, booleans held, clamped at the
// ends). The trial's span is [start, end] from the mapping, else the time
// every pose stream (head, hands, objects) covers; its time 0 is `time_zero`
// (default: its start). Labels: the mapping's labels file, else the default
// labels from the triggers (study::DefaultLabels).

#include <atomic>
#include <filesystem>

#include "engine/importers/import_result.h"

namespace intentscope::importers {

struct MappedCsvOptions {
  double frame_rate = 120.0;  ///< Hz of the study's frame timeline, in [1, 10000]
  /// A quaternion whose norm differs from 1 by more than this is an error
  /// (beyond it a log is more likely wrong — a Euler triple read as a
  /// quaternion, a column missing — than rounded); within it, it is normalized.
  double quaternion_tolerance = 1e-3;
  /// s: a gaze sample more than this outside every pose stream's time range
  /// is an error (the clocks or time units of the streams do not match).
  double gaze_time_tolerance = 0.1;
  unsigned threads = 0;  ///< trials read in parallel; 0 = all cores
};

/// Reads the mapping and every file it names into memory. Throws
/// intentscope::InputError naming file, line, column and field: in the
/// mapping (its JSON path: "streams.gaze.length_unit") for a missing or
/// unknown field, an unknown unit, axis convention or Euler order, an
/// unknown placeholder, an object id the scene does not have; in a log for a
/// missing column, a non-numeric cell, a time cell that is empty or goes
/// backwards, a quaternion that is not unit within options.quaternion_tolerance,
/// a gaze sample outside every pose stream's time range, streams that do not
/// overlap in time. The first failing trial in mapping order is reported.
/// Returns with summary.cancelled (and nothing else) when `cancel` turns true.
ImportedStudy ReadMappedCsv(const std::filesystem::path& mapping, const MappedCsvOptions& options = {},
                            const ImportProgress& progress = {}, const std::atomic<bool>* cancel = nullptr);

/// ReadMappedCsv, then WriteImportedStudy(…, out, write). The summary names
/// the study written (summary.study); nothing is written when it fails or is
/// cancelled.
ImportSummary ImportMappedCsv(const std::filesystem::path& mapping, const std::filesystem::path& out,
                              const MappedCsvOptions& options = {}, const WriteOptions& write = {},
                              const ImportProgress& progress = {}, const std::atomic<bool>* cancel = nullptr);

}  // namespace intentscope::importers
