#pragma once

// Named label versions beside a study (issue 19; docs/FORMAT.md "Label
// versions"): `labels/<name>.csv` in the labels CSV format, and
// `labels/manifest.json` saying when each was made, from what, and its
// SHA-256. Versions let a researcher keep several relabelings without
// overwriting `labels.csv`, and let a trained model say which one it learned
// from (LabelsProvenance, stored in intent::Provenance).

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/study/labels.h"
#include "engine/study/study.h"

namespace intentscope::study {

inline constexpr const char* kLabelVersionsDir = "labels";                      ///< inside the study directory
inline constexpr const char* kLabelVersionsManifestFileName = "manifest.json";  ///< inside kLabelVersionsDir
inline constexpr int kLabelVersionsSchema = 1;

struct LabelVersion {
  std::string name;
  std::string file;                     ///< relative to the study: "labels/<name>.csv"
  std::string created;                  ///< ISO 8601 UTC; "" = unknown (a CSV the manifest does not list)
  std::string based_on;                 ///< the version, or "labels.csv", it was derived from; "" = none or unknown
  std::optional<std::size_t> segments;  ///< unknown only for an unlisted CSV that does not parse
  std::string sha256;                   ///< of the CSV: the manifest's, or computed for an unlisted CSV
  bool listed = true;                   ///< false: a CSV in labels/ without a manifest entry (made by hand)
};

/// Why `name` cannot name a version, or nullopt if it can: non-empty, at most
/// 64 characters of letters, digits, '-', '_', '.', not starting with '.'
/// (so it stays one plain file name), and not "manifest" or "default"
/// (reserved: the manifest's file, and LabelsProvenance's derived labels).
std::optional<std::string> LabelVersionNameProblem(std::string_view name);

/// `studyDir`/labels/<name>.csv. Throws std::invalid_argument (with the
/// problem) for a name LabelVersionNameProblem refuses, and InputError when
/// the path leads out of the study folder (FileInsideStudy: a symlinked
/// labels/ or version file), before anything of it is read or written.
std::filesystem::path LabelVersionPath(const std::filesystem::path& studyDir, std::string_view name);

/// The manifest's versions in its order, then the unlisted CSVs of labels/
/// with a valid name, by name; empty if there is no labels/ folder. Throws
/// InputError (file, line, column, field) for a manifest that does not parse
/// or breaks the format: schema, fields, types, names, duplicates, `file`
/// other than "labels/<name>.csv".
std::vector<LabelVersion> ListLabelVersions(const std::filesystem::path& studyDir);

/// Writes `labels` to LabelVersionPath (SaveLabels, atomic), then the manifest
/// (atomic) with this version's entry — replacing an entry of the same name in
/// place. The CSV is written first, so a crash between the two leaves an
/// unlisted CSV, which ListLabelVersions still shows. Throws
/// std::invalid_argument for a bad name or unwritable labels, InputError for
/// a broken existing manifest (it is not overwritten), std::runtime_error on I/O.
LabelVersion SaveLabelVersion(const std::filesystem::path& studyDir, std::string_view name, const Labels& labels,
                              std::string_view basedOn);

/// LoadLabels of the version's CSV against `study`. Throws InputError naming
/// the file if there is no such version (with the versions there are).
Labels LoadLabelVersion(const std::filesystem::path& studyDir, std::string_view name, const Study& study);

/// Which labels a model was trained on (intent::Provenance::labels).
struct LabelsProvenance {
  /// "" = the study's labels.csv (or a file named in `file`); "default" = the
  /// default labels derived from the trigger (the study has no labels.csv);
  /// else the label version's name.
  std::string version;
  std::string file;    ///< relative to the study if inside it, else absolute; "" for "default"
  std::string sha256;  ///< of that file when the provenance was taken; "" for "default"
  /// The labels trained on were edited and not saved (the desktop tool):
  /// `sha256` is then of the labels as edited (LabelsToCsv), not of `file`.
  bool unsaved = false;
};

/// The provenance of version `version` of the study in `studyDir`, with the
/// SHA-256 of its file as it is now; `version` "" means the study's own
/// labels (labels.csv, or "default" without one). Throws InputError for an
/// unknown version, std::runtime_error if the file cannot be read.
LabelsProvenance LabelsProvenanceOf(const std::filesystem::path& studyDir, std::string_view version);

/// The provenance of an arbitrary labels file (`train --labels FILE`): the
/// version's name if `file` is a version's CSV of this study, else "".
LabelsProvenance LabelsProvenanceOfFile(const std::filesystem::path& studyDir, const std::filesystem::path& file);

}  // namespace intentscope::study
