// Writing an imported study as one atomic step: study::SaveStudy stages the
// whole folder (with the import record and the derived label version) and
// swaps it in, or leaves nothing on a failure or cancel.

#include <atomic>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "engine/common/atomic_file.h"
#include "engine/common/input_error.h"
#include "engine/common/sha256.h"
#include "engine/common/utc_time.h"
#include "engine/common/version.h"
#include "engine/importers/import_result.h"
#include "engine/study/label_versions.h"
#include "engine/study/study_io.h"

namespace intentscope::importers {
namespace {

namespace fs = std::filesystem;

// Whether `path` is `dir` or lies inside it (both made absolute and normal,
// symlinks resolved as far as they exist).
bool IsWithin(const fs::path& path, const fs::path& dir) {
  const fs::path p = fs::weakly_canonical(fs::absolute(path));
  const fs::path d = fs::weakly_canonical(fs::absolute(dir));
  auto pi = p.begin();
  for (auto di = d.begin(); di != d.end(); ++di, ++pi) {
    if (di->empty()) continue;  // a trailing separator
    if (pi == p.end() || *pi != *di) return false;
  }
  return true;
}

std::string RecordJson(const ImportedStudy& imported, const fs::path& study_dir) {
  const ImportSummary& s = imported.summary;
  nlohmann::ordered_json j;
  j["format"] = "intentscope-import";
  j["schema_version"] = 1;
  j["importer"] = s.format;
  j["source"] = fs::absolute(s.source).string();
  j["created"] = UtcNowIso8601();
  j["engine_version"] = std::string(EngineVersion());
  j["options"] = imported.options_json.empty() ? nlohmann::ordered_json::object()
                                               : nlohmann::ordered_json::parse(imported.options_json);
  j["labels"] = {{"derived", s.labels_derived},
                 {"rule", s.labels_rule},
                 {"file", study::kLabelsFileName},
                 {"version", s.labels_derived ? "derived" : ""},
                 {"sha256", Sha256OfFile(study_dir / study::kLabelsFileName)}};
  j["place_intentions"] = s.place_intentions;
  j["notes"] = s.notes;
  j["summary"] = SummaryLines(s);
  return j.dump(2) + "\n";
}

}  // namespace

bool WriteImportedStudy(ImportedStudy& imported, const fs::path& out, const WriteOptions& options,
                        const std::atomic<bool>* cancel, const ImportProgress& progress) {
  fs::path target = fs::absolute(out).lexically_normal();
  if (target.filename().empty()) target = target.parent_path();  // "study/"
  for (const fs::path& source : imported.sources) {
    if (IsWithin(source, target))
      throw InputError(
          out.string(), 0, 0, "out",
          fmt::format("the study would be written over the source file {}; choose another folder", source.string()));
  }
  if (fs::exists(target)) {
    if (!fs::is_directory(target)) throw InputError(out.string(), 0, 0, "out", "exists and is not a folder");
    const bool empty = fs::is_empty(target);
    if (!options.overwrite && !empty)
      throw InputError(out.string(), 0, 0, "out", "exists; choose another folder or allow overwriting");
    if (!empty && !fs::exists(target / study::kManifestFileName))
      throw InputError(out.string(), 0, 0, "out",
                       fmt::format("exists and is not a study (no {}): not replaced", study::kManifestFileName));
  }
  fs::create_directories(target.parent_path());
  auto cancelled = [&] { return cancel != nullptr && cancel->load(); };
  if (cancelled()) return false;
  if (progress) progress(0, 2, "writing");
  // The label version and the import record go into SaveStudy's staging
  // folder, so the study appears with them or not at all; nothing of a study
  // it replaces is carried over (its labels and versions describe other data).
  study::SaveOptions save;
  save.carry_over = false;
  save.extra = [&](const fs::path& staging) {
    if (imported.summary.labels_derived) study::SaveLabelVersion(staging, "derived", imported.labels, "");
    WriteFileAtomically(staging / kImportRecordFileName, RecordJson(imported, staging));
    if (progress) progress(1, 2, "writing");
    return !cancelled();
  };
  if (!study::SaveStudy(imported.study, imported.labels, target, save)) return false;
  if (progress) progress(2, 2, "writing");
  imported.summary.study = target;
  return true;
}

}  // namespace intentscope::importers
