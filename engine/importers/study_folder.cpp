// Writing an imported study as one atomic step. study::SaveStudy writes file
// by file; until it makes the whole folder atomic itself, CommitFolder below
// does that here: everything goes into a hidden sibling folder, which is
// renamed into place at the end (or exchanged with the study it replaces),
// and removed on any failure or cancel.

#include <fcntl.h>
#include <stdio.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <system_error>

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

// Moves the finished folder `tmp` to `target`: a rename when `target` does
// not exist, else an atomic exchange (renameat2 RENAME_EXCHANGE) after which
// `tmp` holds the old study and is removed; where the file system cannot
// exchange, two renames (the old study is in a hidden sibling in between).
void CommitFolder(const fs::path& tmp, const fs::path& target) {
  if (!fs::exists(target)) {
    fs::rename(tmp, target);
    return;
  }
  if (::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) {
    fs::remove_all(tmp);
    return;
  }
  if (errno != EINVAL && errno != ENOSYS)
    throw std::runtime_error(fmt::format("cannot replace {}: {}", target.string(), std::strerror(errno)));
  const fs::path old = tmp.string() + ".old";
  fs::rename(target, old);
  fs::rename(tmp, target);
  fs::remove_all(old);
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

std::atomic<unsigned> folder_counter{0};

}  // namespace

bool WriteImportedStudy(ImportedStudy& imported, const fs::path& out, const WriteOptions& options,
                        const std::atomic<bool>* cancel, const ImportProgress& progress) {
  fs::path target = fs::absolute(out).lexically_normal();
  if (target.filename().empty()) target = target.parent_path();  // "study/"
  for (const fs::path& source : imported.sources) {
    if (IsWithin(source, target))
      throw InputError(out.string(), 0, 0, "out",
                       fmt::format("the study would be written over the source file {}; choose another folder",
                                   source.string()));
  }
  if (fs::exists(target)) {
    if (!fs::is_directory(target))
      throw InputError(out.string(), 0, 0, "out", "exists and is not a folder");
    const bool empty = fs::is_empty(target);
    if (!options.overwrite && !empty)
      throw InputError(out.string(), 0, 0, "out", "exists; choose another folder or allow overwriting");
    if (!empty && !fs::exists(target / study::kManifestFileName))
      throw InputError(out.string(), 0, 0, "out",
                       fmt::format("exists and is not a study (no {}): not replaced", study::kManifestFileName));
  }
  const fs::path parent = target.parent_path();
  fs::create_directories(parent);
  const fs::path tmp = parent / fmt::format(".{}.importing-{}-{}", target.filename().string(), ::getpid(),
                                            folder_counter.fetch_add(1));
  auto cancelled = [&] { return cancel != nullptr && cancel->load(); };
  try {
    if (cancelled()) return false;
    if (progress) progress(0, 2, "writing");
    study::SaveStudy(imported.study, imported.labels, tmp);
    if (imported.summary.labels_derived) study::SaveLabelVersion(tmp, "derived", imported.labels, "");
    WriteFileAtomically(tmp / kImportRecordFileName, RecordJson(imported, tmp));
    if (progress) progress(1, 2, "writing");
    if (cancelled()) {
      fs::remove_all(tmp);
      return false;
    }
    CommitFolder(tmp, target);
    if (progress) progress(2, 2, "writing");
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(tmp, ignored);
    throw;
  }
  imported.summary.study = target;
  return true;
}

}  // namespace intentscope::importers
