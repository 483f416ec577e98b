#pragma once

// What every importer returns and how an imported study is written
// (issue 21; docs/IMPORT.md). An importer reads a recording made elsewhere
// (mapped_csv.h, hot3d.h) into an ImportedStudy in memory — the study, its
// labels and a summary of what was used, dropped and derived — and
// WriteImportedStudy puts it on disk as a study directory (docs/FORMAT.md)
// atomically. Nothing is ever written into, or over, a source file.

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/common/hand.h"
#include "engine/study/labels.h"
#include "engine/study/study.h"

namespace intentscope::importers {

/// Progress: step `done` of `total` of `stage` ("reading", "aligning",
/// "deriving", "writing"). Called from the importing threads, never
/// concurrently (a mutex serializes the calls).
using ImportProgress = std::function<void(std::size_t done, std::size_t total, std::string_view stage)>;

/// Rows of one input stream that did not enter the study, for one reason.
struct DroppedRows {
  std::string reason;  ///< e.g. "duplicate time", "empty cells", "outside the trial's span"
  std::size_t rows = 0;
  std::size_t first_line = 0;  ///< 1-based line of the first such row in the file; 0 = not applicable
};

/// What became of one input stream of one trial.
struct StreamSummary {
  std::string trial;        ///< trial id
  std::string stream;       ///< "gaze", "head", "hand left", "trigger right", "object a3"
  std::string file;         ///< the source file, as opened
  std::size_t rows = 0;     ///< samples read
  std::size_t used = 0;     ///< samples that entered the study: rows − Σ dropped
  std::size_t invalid = 0;  ///< of `used`: kept but marked invalid (blink, tracking loss)
  std::vector<DroppedRows> dropped;
};

/// One object of the source recording: in the scene, or left out and why.
struct ObjectSummary {
  std::string id;      ///< scene id (HOT3D: the instance name)
  std::string role;    ///< "pickable", "placeable", "occluder" or "skipped"
  std::string box;     ///< where its box came from: "mesh <file>", "option", "region", "scene", "none"
  double moved = 0.0;  ///< m: largest displacement of its centre from its first pose
  std::string note;    ///< e.g. why it was skipped
};

/// A grasp derived from the data (grasp_derivation.h), in trial time.
struct GraspSummary {
  std::string trial;
  Hand hand = Hand::kLeft;
  std::string object;          ///< the object held
  double start = 0.0;          ///< s: grasp starts (the held state's first frame)
  double release = 0.0;        ///< s: the object's last moving frame (held until here)
  double hand_left = 0.0;      ///< s: the hand is farther than the release distance (or the trial ends)
  std::string place_target;    ///< the region it came to rest in; "" = none
  bool labeled_pick = false;   ///< a pick segment was saved for it
  bool labeled_place = false;  ///< a place segment was saved for it
  std::string note;            ///< why a segment was not saved
};

struct ImportSummary {
  std::string format;            ///< "hot3d" or "mapped"
  std::filesystem::path source;  ///< the recording folder or the mapping file
  std::filesystem::path study;   ///< the study written; empty until WriteImportedStudy
  std::size_t trials = 0;
  std::size_t frames = 0;        ///< over all trials
  std::size_t segments = 0;      ///< labels saved
  bool labels_derived = false;   ///< the labels come from a rule on the data, not from the recording
  std::string labels_rule;       ///< that rule with its thresholds, one line
  bool place_intentions = true;  ///< false: the scene has no placeables, place intentions are not estimated
  std::vector<StreamSummary> streams;
  std::vector<ObjectSummary> objects;
  std::vector<GraspSummary> grasps;
  std::vector<std::string> notes;  ///< study-level facts: clock offset, gaze model, world frame, …
  bool cancelled = false;          ///< stopped at the cancel flag: nothing was returned or written
};

/// The summary as text, one line per stream ("P1-00 gaze: 560 rows, 558 used
/// (12 invalid); dropped 2: duplicate time (first at line 14)"), then one per
/// object, grasp and note — what `intentscope-cli import` prints.
std::vector<std::string> SummaryLines(const ImportSummary& summary);

/// An import read into memory, not yet written.
struct ImportedStudy {
  study::Study study;
  study::Labels labels;
  ImportSummary summary;
  std::string options_json;                    ///< the options used, as JSON (kept in import.json)
  std::vector<std::filesystem::path> sources;  ///< every file read
};

struct WriteOptions {
  /// Replace an existing study at `out` (a folder holding study.json, or an
  /// empty folder); false: an existing `out` is refused.
  bool overwrite = false;
};

/// Writes `imported` as the study directory `out` in one atomic step
/// (study::SaveStudy, whose staging folder also receives `import.json`
/// (kImportRecordFileName) and, when the labels are derived, the same labels
/// as the label version "derived" (labels/derived.csv, so they survive a
/// relabeling)); an existing study is replaced whole, nothing of it carried
/// over. On an error or a cancel `out` is as before. Returns false when cancelled. Throws InputError
/// (file `out`, field "out") when `out` exists and may not be replaced, or
/// when it is, or holds, one of imported.sources; std::runtime_error on I/O.
bool WriteImportedStudy(ImportedStudy& imported, const std::filesystem::path& out, const WriteOptions& options = {},
                        const std::atomic<bool>* cancel = nullptr, const ImportProgress& progress = {});

/// `import.json` in an imported study: where it came from and what was derived.
inline constexpr const char* kImportRecordFileName = "import.json";

struct ImportRecord {
  std::string format;   ///< "hot3d" / "mapped"
  std::string source;   ///< absolute path of the source at import time
  std::string created;  ///< ISO 8601 UTC
  std::string engine_version;
  bool labels_derived = false;
  std::string labels_rule;
  std::string labels_sha256;  ///< of labels.csv as imported: it is still the derived set iff this matches
  bool place_intentions = true;
  std::vector<std::string> notes;
  std::vector<std::string> summary;  ///< SummaryLines of the import: per stream, object and grasp, then the notes
};

/// The study's import record, or nullopt if it has none (not imported).
/// Throws InputError (file, line, column, field) for one that does not parse.
std::optional<ImportRecord> ReadImportRecord(const std::filesystem::path& study_dir);

}  // namespace intentscope::importers
