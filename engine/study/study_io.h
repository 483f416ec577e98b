#pragma once

// The study's on-disk format (docs/FORMAT.md, "Study" and "Labels"): a JSON
// manifest `study.json` (schema version, name, embedded scene, frame rate,
// participants → blocks → trials with their metadata, frame timeline and the
// relative paths of their stream files), one CSV per stream per trial
// (gaze, head, hands, objects — each with its own `t` column, so trackers may
// run at different rates), and the labels in `labels.csv`.
//
// Alignment (SPEC §2). A trial's frame timeline is defined by the manifest:
// t_i = t0 + i / frame_rate for i in [0, frames). Each stream is resampled
// onto it: positions and directions linearly (directions renormalized),
// quaternions by slerp (shortest arc), booleans (trigger, validity) by
// holding the previous sample. A frame before a stream's first sample or
// after its last takes that first/last sample (clamping). An invalid gaze
// sample never contributes to an interpolated direction: a frame whose
// bracketing gaze samples are not both valid takes the previous sample's
// direction (hold; the origin is still interpolated), and is valid only if
// that sample is.
//
// Number formatting on save: every number with at most 6 decimals (1 µs,
// 1 µm, 1e-6 for unit vector and quaternion components), trailing zeros
// dropped; booleans 0/1; an invalid gaze sample's direction cells left empty.
// A save → load round trip reproduces a study to that printed precision
// (exactly, up to rounding, when the streams already sit on the frame
// timeline: a sample within 1 µs of a frame time is that frame's sample).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

#include "engine/study/labels.h"
#include "engine/study/study.h"

namespace intentscope::study {

/// Version of the manifest/stream/label layout written by SaveStudy; LoadStudy
/// accepts exactly the versions it knows (currently only this one).
inline constexpr int kStudySchemaVersion = 1;

/// Limits checked on load (docs/FORMAT.md, "Limits"); positions are checked
/// against scene::kMaxAbsCoordinate.
inline constexpr double kMaxAbsTime = 1e6;           ///< s: |t| of every sample, start_time and frame
inline constexpr double kMaxAbsUnitComponent = 1e3;  ///< a gaze direction's or quaternion's components
inline constexpr double kMaxFrameRate = 1e4;         ///< Hz
inline constexpr std::int64_t kMaxTrialFrames = 100'000'000;
/// A trial may have at most this many frames per row of its longest stream
/// (its frames are resampled from the streams; a frame count beyond this is
/// a wrong manifest, and must not allocate gigabytes for a tiny study).
inline constexpr std::size_t kMaxFramesPerSample = 16;

/// File names inside a study directory.
inline constexpr const char* kManifestFileName = "study.json";
inline constexpr const char* kLabelsFileName = "labels.csv";

/// `studyDir / relative`, checked to lie inside the study folder with every
/// symlink and ".." resolved (a file that does not exist passes: opening it
/// says so). Throws InputError naming the file, before anything of it is
/// read, when it lies outside, so that no error quotes a file elsewhere.
/// The labels, the label versions and their manifest are opened through
/// this; the manifest's streams go through the same InsideFolder test in
/// the loader, which reports a stream outside at its manifest field.
std::filesystem::path FileInsideStudy(const std::filesystem::path& studyDir, const std::filesystem::path& relative);

/// What LoadStudy returns: the recordings and their labels.
struct LoadedStudy {
  Study study;
  /// The study's labels file (validated against `study`), or
  /// DefaultLabels(study) if the directory has none.
  Labels labels;
};

struct LoadOptions {
  unsigned threads = 0;  ///< workers for the per-trial parse; 0 = all cores
  /// Read `labels.csv` (and refuse the study when it is invalid); false:
  /// the recordings only, with the default labels — for a tool that checks
  /// or replaces the labels file itself (`intentscope-cli labels check`).
  bool read_labels = true;
};

/// Reads the study in `dir` (its `study.json`, every stream CSV it names and,
/// if present, `labels.csv`). Streams are parsed in parallel over trials and
/// aligned onto each trial's frame timeline as described above.
///
/// Throws intentscope::InputError naming the file (`dir` joined with the
/// manifest's relative path), the 1-based line, the 1-based column (the CSV
/// cell number; the character column in JSON; 0 = not applicable) and the
/// field, for: a missing or
/// unparsable manifest, an unknown schema version, a missing stream file,
/// a stream path that resolves outside `dir` (symlinks followed; reported
/// at the manifest's field, without reading the file), anything but a
/// regular file, a file beyond the size limits (read_file.h), a stream file
/// whose size or XXH64 differs from the manifest's `stream_checks` (edited,
/// or from another save), more frames than kMaxFramesPerSample per row of
/// the trial's longest stream, missing / unknown / duplicate columns, rows
/// with fewer or more cells than the header, non-numeric cells, NaN/Inf
/// anywhere except in the direction cells of an invalid gaze sample (where
/// empty cells are allowed too), values beyond the limits above,
/// non-monotonic or duplicate time, zero-length directions or quaternions,
/// and invalid labels (see LoadLabels). Never returns a partial study.
LoadedStudy LoadStudy(const std::filesystem::path& dir, const LoadOptions& options = {});

/// Writes `study` and `labels` as the folder `dir`, whole or not at all: the
/// manifest (with every stream file's size and XXH64 in `stream_checks`),
/// `trials/<trial id>/{gaze,head,hands,objects}.csv` and `labels.csv` are
/// written into a sibling staging folder that then replaces `dir` in one
/// rename (DirectoryReplacement, atomic_file.h), so a kill leaves either
/// the old study or the new one. Other entries of an existing `dir` (a
/// `labels/` folder of versions, notes, …) are carried over as hard links;
/// its old `trials/` is replaced. Refuses (std::runtime_error) to replace a
/// folder that is not empty and holds no `study.json`. Trial ids must be
/// usable as file names (no '/', '\\', not "." or ".."); throws
/// std::invalid_argument otherwise, std::runtime_error on I/O failure.
void SaveStudy(const Study& study, const Labels& labels, const std::filesystem::path& dir);

/// How SaveStudy treats what else belongs to the new folder.
struct SaveOptions {
  /// Carry the other entries of the folder being replaced over (above); an
  /// importer that replaces a whole study does not.
  bool carry_over = true;
  /// Writes further files into the staging folder (its argument) before it
  /// is swapped in, so that they appear with the study, atomically; returns
  /// false to abandon the save (a cancel: nothing is written to `dir`).
  std::function<bool(const std::filesystem::path& staging)> extra;
};
/// SaveStudy with options; false when `options.extra` abandoned the save.
bool SaveStudy(const Study& study, const Labels& labels, const std::filesystem::path& dir, const SaveOptions& options);

/// Reads a labels CSV (columns trial,hand,phase,start,end,target) and checks
/// every segment against `study`: the trial exists, the hand and phase are
/// known, the target is a scene object (pickable for pick, placeable for
/// place), start < end, [start, end] lies within the trial's time range
/// (to 1 µs), and no two segments of one hand in one trial overlap by more
/// than 1 µs (CheckLabels' "no overlap": duplicates and contradicting
/// targets; reported on the later segment with the other's line). Throws
/// InputError naming file, line, column and field.
Labels LoadLabels(const std::filesystem::path& file, const Study& study);
/// LoadLabels of text already in memory; `source` names it in errors.
Labels LabelsFromCsv(std::string_view text, const std::string& source, const Study& study);

/// Writes labels as CSV (LabelsToCsv) with WriteFileAtomically; touches no recording.
void SaveLabels(const Labels& labels, const std::filesystem::path& file);
/// The bytes SaveLabels writes (so a hash of them is the saved file's hash).
/// Throws std::invalid_argument for a segment that cannot be written as CSV.
std::string LabelsToCsv(const Labels& labels);

}  // namespace intentscope::study
