// Label versions (docs/FORMAT.md, "Label versions"): labels/<name>.csv and
// labels/manifest.json.

#include "engine/study/label_versions.h"

#include <algorithm>
#include <stdexcept>
#include <system_error>
#include <unordered_set>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "engine/common/atomic_file.h"
#include "engine/common/input_error.h"
#include "engine/common/json_file.h"
#include "engine/common/read_file.h"
#include "engine/common/sha256.h"
#include "engine/common/utc_time.h"
#include "engine/study/json_locate.h"
#include "engine/study/label_rules.h"
#include "engine/study/study_files.h"
#include "engine/study/study_io.h"

namespace intentscope::study {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr std::size_t kMaxNameLength = 64;

std::string RelativeFile(std::string_view name) { return fmt::format("{}/{}.csv", kLabelVersionsDir, name); }

// Inside the study folder (FileInsideStudy), so that a symlinked labels/ or
// manifest is refused before it is read or written.
fs::path ManifestPath(const fs::path& studyDir) {
  return FileInsideStudy(studyDir, fs::path(kLabelVersionsDir) / kLabelVersionsManifestFileName);
}

// The manifest's fields, each error at the field's line and column.
class ManifestReader {
 public:
  ManifestReader(std::string file, const std::string& text) : file_(std::move(file)), text_(text) {}
  [[noreturn]] void Fail(const std::string& path, const std::string& problem) const {
    const TextPosition at = LocateJsonPath(text_, path);
    throw InputError(file_, at.line, at.column, path, problem);
  }
  const json& Field(const json& obj, const std::string& path, const char* key) const {
    if (!obj.is_object()) Fail(path, "expected an object");
    const auto it = obj.find(key);
    if (it == obj.end()) Fail(Join(path, key), fmt::format("missing field '{}'", key));
    return *it;
  }
  std::string String(const json& obj, const std::string& path, const char* key) const {
    const json& j = Field(obj, path, key);
    if (!j.is_string()) Fail(Join(path, key), fmt::format("expected a string, got {}", QuoteJson(j)));
    return j.get<std::string>();
  }
  static std::string Join(const std::string& path, const char* key) { return path.empty() ? key : path + "." + key; }

 private:
  std::string file_;
  const std::string& text_;
};

bool IsSha256Hex(const std::string& s) {
  return s.size() == 64 &&
         std::all_of(s.begin(), s.end(), [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

// The manifest's entries; empty if there is no manifest.
std::vector<LabelVersion> ReadManifest(const fs::path& studyDir) {
  const fs::path path = ManifestPath(studyDir);
  if (!fs::exists(path)) return {};
  const std::string file = path.string();
  std::string text;
  ReadRegularFile(path, text, kMaxJsonFileBytes);
  const json j = ParseJson(text, file);
  const ManifestReader r(file, text);
  if (!j.is_object()) r.Fail("", "expected a JSON object");
  const json& schema = r.Field(j, "", "schema");
  if (JsonInteger(schema) != kLabelVersionsSchema)
    r.Fail("schema", fmt::format("unknown schema {} (this build reads {})", QuoteJson(schema), kLabelVersionsSchema));
  const json& versions = r.Field(j, "", "versions");
  if (!versions.is_array()) r.Fail("versions", "expected an array");
  std::vector<LabelVersion> out;
  std::unordered_set<std::string> names;
  for (std::size_t i = 0; i < versions.size(); ++i) {
    const std::string at = fmt::format("versions[{}]", i);
    LabelVersion v;
    v.name = r.String(versions[i], at, "name");
    if (const auto problem = LabelVersionNameProblem(v.name)) r.Fail(at + ".name", *problem);
    if (!names.insert(v.name).second) r.Fail(at + ".name", fmt::format("version '{}' is listed twice", v.name));
    v.file = r.String(versions[i], at, "file");
    if (v.file != RelativeFile(v.name))
      r.Fail(at + ".file", fmt::format("expected \"{}\", got \"{}\"", RelativeFile(v.name), Excerpt(v.file)));
    v.created = r.String(versions[i], at, "created");
    v.based_on = r.String(versions[i], at, "based_on");
    const json& segments = r.Field(versions[i], at, "segments");
    const std::optional<std::int64_t> count = JsonInteger(segments);
    if (!count || *count < 0)
      r.Fail(at + ".segments", fmt::format("expected a count ≥ 0, got {}", QuoteJson(segments)));
    v.segments = static_cast<std::size_t>(*count);
    v.sha256 = r.String(versions[i], at, "sha256");
    if (!IsSha256Hex(v.sha256)) r.Fail(at + ".sha256", "expected 64 lower-case hex digits");
    out.push_back(std::move(v));
  }
  return out;
}

void WriteManifest(const fs::path& studyDir, const std::vector<LabelVersion>& versions) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const LabelVersion& v : versions) {
    if (!v.listed) continue;
    list.push_back({{"name", v.name},
                    {"file", v.file},
                    {"created", v.created},
                    {"based_on", v.based_on},
                    {"segments", v.segments.value_or(0)},
                    {"sha256", v.sha256}});
  }
  const nlohmann::ordered_json j = {{"schema", kLabelVersionsSchema}, {"versions", std::move(list)}};
  WriteFileAtomically(ManifestPath(studyDir), j.dump(2) + "\n");
}

// A path relative to the study if it lies inside it, else absolute.
std::string StudyRelative(const fs::path& studyDir, const fs::path& file) {
  const fs::path full = fs::weakly_canonical(file);
  const fs::path rel = full.lexically_relative(fs::weakly_canonical(studyDir));
  if (rel.empty() || *rel.begin() == "..") return full.string();
  return rel.generic_string();
}

}  // namespace

std::optional<std::string> LabelVersionNameProblem(std::string_view name) {
  if (name.empty()) return "a label version needs a name";
  if (name.size() > kMaxNameLength)
    return fmt::format("label version name '{}' is longer than {} characters", Excerpt(name), kMaxNameLength);
  const auto bad = std::find_if_not(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_' ||
           c == '.';
  });
  if (bad != name.end())
    return fmt::format("label version name '{}' has '{}' (allowed: letters, digits, '-', '_', '.')", Excerpt(name),
                       *bad);
  if (name.front() == '.') return fmt::format("label version name '{}' starts with '.'", Excerpt(name));
  if (name == "manifest" || name == "default")
    return fmt::format("'{}' is reserved, not a label version name", Excerpt(name));
  return std::nullopt;
}

fs::path LabelVersionPath(const fs::path& studyDir, std::string_view name) {
  if (const auto problem = LabelVersionNameProblem(name)) throw std::invalid_argument(*problem);
  return FileInsideStudy(studyDir, RelativeFile(name));
}

std::vector<LabelVersion> ListLabelVersions(const fs::path& studyDir) {
  std::vector<LabelVersion> versions = ReadManifest(studyDir);
  const fs::path dir = FileInsideStudy(studyDir, kLabelVersionsDir);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return versions;
  const fs::path root = fs::canonical(studyDir);
  std::vector<LabelVersion> unlisted;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const fs::path& p = e.path();
    if (p.extension() != ".csv" || !e.is_regular_file()) continue;
    const std::string name = p.stem().string();
    if (LabelVersionNameProblem(name)) continue;
    // A symlink that leads out of the folder is no version: not listed, never read.
    if (!detail::InsideFolder(root, RelativeFile(name))) continue;
    if (std::any_of(versions.begin(), versions.end(), [&](const LabelVersion& v) { return v.name == name; })) continue;
    LabelVersion v;
    v.name = name;
    v.file = RelativeFile(name);
    v.listed = false;
    v.sha256 = Sha256OfFile(p);
    try {
      v.segments = ReadLabelsUnchecked(p).labels.size();
    } catch (const InputError&) {
      // A hand-made file that does not parse is still listed; `labels check --version` says why.
    }
    unlisted.push_back(std::move(v));
  }
  std::sort(unlisted.begin(), unlisted.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  versions.insert(versions.end(), unlisted.begin(), unlisted.end());
  return versions;
}

LabelVersion SaveLabelVersion(const fs::path& studyDir, std::string_view name, const Labels& labels,
                              std::string_view basedOn) {
  const fs::path path = LabelVersionPath(studyDir, name);
  std::vector<LabelVersion> versions = ReadManifest(studyDir);  // refuses a broken manifest before writing
  fs::create_directories(path.parent_path());
  SaveLabels(labels, path);
  LabelVersion v;
  v.name = std::string(name);
  v.file = RelativeFile(name);
  v.created = UtcNowIso8601();
  v.based_on = std::string(basedOn);
  v.segments = labels.size();
  v.sha256 = Sha256OfFile(path);
  const auto it = std::find_if(versions.begin(), versions.end(), [&](const auto& e) { return e.name == name; });
  if (it != versions.end())
    *it = v;
  else
    versions.push_back(v);
  WriteManifest(studyDir, versions);
  return v;
}

Labels LoadLabelVersion(const fs::path& studyDir, std::string_view name, const Study& study) {
  const fs::path path = LabelVersionPath(studyDir, name);
  if (!fs::is_regular_file(path)) {
    std::vector<std::string> names;
    for (const LabelVersion& v : ListLabelVersions(studyDir)) names.push_back(v.name);
    throw InputError(path.string(), 0, 0, "",
                     fmt::format("no label version '{}' (versions: {})", name,
                                 names.empty() ? std::string("none") : fmt::format("{}", fmt::join(names, ", "))));
  }
  return LoadLabels(path, study);
}

LabelsProvenance LabelsProvenanceOf(const fs::path& studyDir, std::string_view version) {
  if (version.empty()) {
    const fs::path labels = FileInsideStudy(studyDir, kLabelsFileName);
    if (!fs::exists(labels)) return {"default", "", ""};
    return {"", kLabelsFileName, Sha256OfFile(labels)};
  }
  const fs::path path = LabelVersionPath(studyDir, version);
  if (!fs::is_regular_file(path))
    throw InputError(path.string(), 0, 0, "", fmt::format("no label version '{}'", version));
  return {std::string(version), RelativeFile(version), Sha256OfFile(path)};
}

LabelsProvenance LabelsProvenanceOfFile(const fs::path& studyDir, const fs::path& file) {
  LabelsProvenance p{"", StudyRelative(studyDir, file), Sha256OfFile(file)};
  const fs::path rel(p.file);
  if (rel.parent_path() == kLabelVersionsDir && rel.extension() == ".csv" &&
      !LabelVersionNameProblem(rel.stem().string()))
    p.version = rel.stem().string();
  return p;
}

}  // namespace intentscope::study
