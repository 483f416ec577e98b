#include "engine/study/study_io.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <exception>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "engine/common/input_error.h"
#include "engine/common/json_file.h"
#include "engine/common/parallel_for.h"
#include "engine/common/read_file.h"
#include "engine/common/xxhash64.h"
#include "engine/scene/scene_json.h"
#include "engine/study/csv_cells.h"
#include "engine/study/json_locate.h"
#include "engine/study/stream_alignment.h"
#include "engine/study/study_files.h"

namespace intentscope::study {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace detail;

// The manifest as read: its file name and text, for errors at a field's
// line and column (also those found while the streams are read).
struct Manifest {
  std::string file;
  std::string text;

  [[noreturn]] void Fail(const std::string& path, const std::string& problem) const {
    const TextPosition at = LocateJsonPath(text, path);
    throw InputError(file, at.line, at.column, path, problem);
  }
};

// Reads JSON fields, throwing InputError at the field's line and column.
class ManifestReader {
 public:
  explicit ManifestReader(const Manifest& manifest) : m_(manifest) {}

  [[noreturn]] void Fail(const std::string& path, const std::string& problem) const { m_.Fail(path, problem); }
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
  // A finite number within ±limit.
  double Number(const json& obj, const std::string& path, const char* key, double limit) const {
    const json& j = Field(obj, path, key);
    if (!j.is_number() || !(std::abs(j.get<double>()) <= limit))
      Fail(Join(path, key), fmt::format("expected a number from {:g} to {:g}, got {}", -limit, limit, QuoteJson(j)));
    return j.get<double>();
  }
  // An integer in [lo, hi]; never wraps.
  std::int64_t Integer(const json& obj, const std::string& path, const char* key, std::int64_t lo,
                       std::int64_t hi) const {
    const json& j = Field(obj, path, key);
    const std::optional<std::int64_t> v = JsonInteger(j);
    if (!v || *v < lo || *v > hi)
      Fail(Join(path, key), fmt::format("expected an integer from {} to {}, got {}", lo, hi, QuoteJson(j)));
    return *v;
  }
  const json& Array(const json& obj, const std::string& path, const char* key) const {
    const json& j = Field(obj, path, key);
    if (!j.is_array()) Fail(Join(path, key), "expected an array");
    return j;
  }
  static std::string Join(const std::string& path, const char* key) {
    return path.empty() ? std::string(key) : path + "." + key;
  }

 private:
  const Manifest& m_;
};

// What the manifest records of a stream file written by SaveStudy.
struct StreamCheck {
  std::uint64_t bytes = 0;
  std::string xxh64;
};

struct TrialPlan {
  Trial* trial = nullptr;
  std::string path;  // the trial's JSON path in the manifest
  double start = 0.0;
  std::size_t frames = 0;
  fs::path streams[kStreamCount];
  std::string relative[kStreamCount];  // as the manifest writes them
  std::optional<StreamCheck> checks[kStreamCount];
};

std::optional<StreamCheck> ReadStreamCheck(const ManifestReader& r, const json& checks, const std::string& path,
                                           const char* stream) {
  if (!checks.contains(stream)) return std::nullopt;
  const std::string at = ManifestReader::Join(path, stream);
  StreamCheck c;
  c.bytes = static_cast<std::uint64_t>(
      r.Integer(r.Field(checks, path, stream), at, "bytes", 0, static_cast<std::int64_t>(kMaxTableFileBytes)));
  c.xxh64 = r.String(r.Field(checks, path, stream), at, "xxh64");
  if (c.xxh64.size() != 16 || c.xxh64.find_first_not_of("0123456789abcdef") != std::string::npos)
    r.Fail(at + ".xxh64", "expected 16 lower-case hex digits");
  return c;
}

// Parses the manifest into `study` (trial infos; no frames or streams yet)
// and the list of stream files to read.
std::vector<TrialPlan> ReadManifest(const fs::path& dir, const Manifest& manifest, Study& study) {
  const json j = ParseJson(manifest.text, manifest.file);
  const ManifestReader r(manifest);
  if (!j.is_object()) r.Fail("", "expected a JSON object");
  if (r.String(j, "", "format") != kFormatName) r.Fail("format", fmt::format("expected \"{}\"", kFormatName));
  const json& schema = r.Field(j, "", "schema_version");
  if (JsonInteger(schema) != kStudySchemaVersion) {
    r.Fail("schema_version",
           fmt::format("unknown schema version {} (this build reads {})", QuoteJson(schema), kStudySchemaVersion));
  }
  study.name = r.String(j, "", "name");
  study.frame_rate = r.Number(j, "", "frame_rate", kMaxFrameRate);
  if (!(study.frame_rate > 0.0)) r.Fail("frame_rate", "expected a positive frame rate (Hz)");
  try {
    study.scene = scene::SceneFromJson(r.Field(j, "", "scene"), manifest.file);
  } catch (const InputError& e) {
    r.Fail(e.field().empty() ? "scene" : "scene." + e.field(), e.problem());
  }
  const scene::Scene& sc = study.scene;

  std::vector<TrialPlan> plans;
  std::unordered_set<std::string> participant_ids, trial_ids;
  const json& participants = r.Array(j, "", "participants");
  study.participants.resize(participants.size());
  for (std::size_t p = 0; p < participants.size(); ++p) {
    const std::string pp = fmt::format("participants[{}]", p);
    Participant& participant = study.participants[p];
    participant.id = r.String(participants[p], pp, "id");
    if (participant.id.empty() || !participant_ids.insert(participant.id).second)
      r.Fail(pp + ".id", fmt::format("participant id '{}' is empty or not unique", Excerpt(participant.id)));
    const json& blocks = r.Array(participants[p], pp, "blocks");
    participant.blocks.resize(blocks.size());
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      const std::string bp = fmt::format("{}.blocks[{}]", pp, b);
      Block& block = participant.blocks[b];
      const std::string type = r.String(blocks[b], bp, "type");
      const auto parsed = ParseBlockType(type);
      if (!parsed) {
        r.Fail(bp + ".type", fmt::format("unknown block type '{}' (expected right, left, "
                                         "handover_rl or handover_lr)",
                                         Excerpt(type)));
      }
      block.type = *parsed;
      const json& trials = r.Array(blocks[b], bp, "trials");
      block.trials.resize(trials.size());
      for (std::size_t t = 0; t < trials.size(); ++t) {
        const std::string tp = fmt::format("{}.trials[{}]", bp, t);
        const json& tj = trials[t];
        Trial& trial = block.trials[t];
        TrialInfo& info = trial.info;
        info.id = r.String(tj, tp, "id");
        if (info.id.empty() || !trial_ids.insert(info.id).second)
          r.Fail(tp + ".id", fmt::format("trial id '{}' is empty or not unique", Excerpt(info.id)));
        info.participant = participant.id;
        info.block = block.type;
        info.index = static_cast<int>(t);
        if (tj.contains("index")) info.index = static_cast<int>(r.Integer(tj, tp, "index", INT_MIN, INT_MAX));
        info.pick_target = r.String(tj, tp, "pick_target");
        const auto pick = sc.IndexOf(info.pick_target);
        // "" = none: an imported recording in which nothing was picked (docs/IMPORT.md).
        if (!info.pick_target.empty() && (!pick || sc.object(*pick).kind != scene::ObjectKind::kPickable))
          r.Fail(tp + ".pick_target",
                 fmt::format("'{}' is not a pickable object of the scene", Excerpt(info.pick_target)));
        info.place_target = r.String(tj, tp, "place_target");
        const auto place = sc.IndexOf(info.place_target);
        // "" = none: a scene without placeables, or nothing placed.
        if (!info.place_target.empty() && (!place || sc.object(*place).kind != scene::ObjectKind::kPlaceable))
          r.Fail(tp + ".place_target",
                 fmt::format("'{}' is not a placeable object of the scene", Excerpt(info.place_target)));
        info.cue_color = tj.contains("cue_color") ? r.String(tj, tp, "cue_color") : std::string();

        TrialPlan plan;
        plan.trial = &trial;
        plan.path = tp;
        plan.start = r.Number(tj, tp, "start_time", kMaxAbsTime);
        plan.frames = static_cast<std::size_t>(r.Integer(tj, tp, "frames", 1, kMaxTrialFrames));
        if (!(std::abs(plan.start + static_cast<double>(plan.frames - 1) / study.frame_rate) <= kMaxAbsTime))
          r.Fail(tp + ".frames", fmt::format("the last frame's time is beyond {:g} s", kMaxAbsTime));
        const json& streams = r.Field(tj, tp, "streams");
        const json* checks = tj.contains("stream_checks") ? &r.Field(tj, tp, "stream_checks") : nullptr;
        for (int s = 0; s < kStreamCount; ++s) {
          const std::string rel = r.String(streams, tp + ".streams", kStreamNames[s]);
          const fs::path rel_path(rel);
          if (rel.empty() || rel_path.is_absolute())
            r.Fail(fmt::format("{}.streams.{}", tp, kStreamNames[s]),
                   "expected a path relative to the study directory");
          plan.streams[s] = dir / rel_path;
          plan.relative[s] = rel;
          if (checks) plan.checks[s] = ReadStreamCheck(r, *checks, tp + ".stream_checks", kStreamNames[s]);
        }
        plans.push_back(std::move(plan));
      }
    }
  }
  return plans;
}

// Per-worker buffers, reused from trial to trial.
struct Scratch {
  std::string text[kStreamCount];
  CsvTable table[kStreamCount];
  std::vector<ColumnSpec> objects_layout;
};

// What every trial's load needs of the study.
struct LoadContext {
  const Manifest& manifest;
  fs::path root;  // the study folder, canonical
  const scene::Scene& scene;
  double frame_rate;
};

// Reads, aligns and checks one trial's streams. Nothing of the trial's size
// is allocated before its streams have been read, so that the manifest's
// frame count is checked against the data actually there first.
void LoadTrialStreams(const TrialPlan& plan, const LoadContext& c, Scratch& s) {
  static const std::vector<ColumnSpec> gaze_layout = GazeLayout();
  static const std::vector<ColumnSpec> head_layout = HeadLayout();
  static const std::vector<ColumnSpec> hands_layout = HandsLayout();
  Trial& trial = *plan.trial;
  for (int k = 0; k < kStreamCount; ++k) {
    const fs::path& path = plan.streams[k];
    const std::string file = path.string();
    if (!InsideFolder(c.root, plan.relative[k])) {
      c.manifest.Fail(fmt::format("{}.streams.{}", plan.path, kStreamNames[k]),
                      fmt::format("'{}' lies outside the study folder {} (following symlinks); a study may only "
                                  "name files inside its folder",
                                  Excerpt(plan.relative[k]), c.root.string()));
    }
    ReadRegularFile(path, s.text[k], kMaxTableFileBytes);
    const std::vector<ColumnSpec>* layout = k == kGaze ? &gaze_layout : k == kHead ? &head_layout : &hands_layout;
    if (k == kObjects) {
      s.objects_layout = ObjectsLayout(ReadCsvHeader(file, s.text[k]).names, c.scene, file, trial.object_ids);
      layout = &s.objects_layout;
    }
    ParseCsv(file, s.text[k], *layout, k == kGaze ? /*valid=*/1 : -1, s.table[k]);
  }
  std::size_t rows = 0;
  for (const CsvTable& t : s.table) rows = std::max(rows, t.rows);
  if (plan.frames > kMaxFramesPerSample * rows) {
    c.manifest.Fail(plan.path + ".frames",
                    fmt::format("{} frames, but the trial's longest stream has {} rows: a trial may have at most "
                                "{} frames per row of its longest stream (docs/FORMAT.md, \"Limits\")",
                                plan.frames, rows, kMaxFramesPerSample));
  }

  const std::size_t n = plan.frames;
  trial.time.resize(n);
  for (std::size_t i = 0; i < n; ++i) trial.time[i] = plan.start + static_cast<double>(i) / c.frame_rate;
  trial.gaze.reserve(n);
  AlignGaze(s.table[kGaze], trial);
  trial.head.reserve(n);
  AlignHead(s.table[kHead], trial);
  for (auto& h : trial.hands) h.reserve(n);
  AlignHands(s.table[kHands], trial);
  AlignObjects(s.table[kObjects], trial);

  // Last, so that a file with an error in it is reported at that error: the
  // check only says that a file that reads well is not the one saved.
  for (int k = 0; k < kStreamCount; ++k) {
    if (!plan.checks[k]) continue;  // a study from before the checks, or written by another tool
    const StreamCheck& want = *plan.checks[k];
    const std::string& text = s.text[k];
    const std::string got = XxHash64Hex(text);
    if (text.size() != want.bytes || got != want.xxh64) {
      throw InputError(plan.streams[k].string(), 0, 0, "",
                       fmt::format("this file is not the one the manifest recorded ({} bytes, xxh64 {}; found {} "
                                   "bytes, xxh64 {}): it was edited, or comes from another save of the study. "
                                   "If the edit is intended, delete the trial's \"stream_checks\" from {}",
                                   want.bytes, want.xxh64, text.size(), got, c.manifest.file));
    }
  }
}

}  // namespace

LoadedStudy LoadStudy(const fs::path& dir, const LoadOptions& options) {
  LoadedStudy loaded;
  Manifest manifest{(dir / kManifestFileName).string(), {}};
  ReadRegularFile(dir / kManifestFileName, manifest.text, kMaxJsonFileBytes);
  const std::vector<TrialPlan> plans = ReadManifest(dir, manifest, loaded.study);
  const LoadContext context{manifest, fs::canonical(dir), loaded.study.scene, loaded.study.frame_rate};
  const unsigned threads = options.threads == 0 ? DefaultThreadCount() : options.threads;
  std::vector<Scratch> scratch(threads);
  // Errors are kept per trial and the first trial's is rethrown, so that the
  // message does not depend on thread timing: items are handed out in order,
  // so every trial before the first failing one has been processed.
  std::vector<std::exception_ptr> errors(plans.size());
  try {
    ParallelFor(plans.size(), threads, [&](std::size_t i, unsigned worker) {
      try {
        LoadTrialStreams(plans[i], context, scratch[worker]);
      } catch (...) {
        errors[i] = std::current_exception();
        throw;
      }
    });
  } catch (...) {
    for (const std::exception_ptr& e : errors)
      if (e) std::rethrow_exception(e);
    throw;
  }
  const fs::path labels_path = dir / kLabelsFileName;
  if (options.read_labels && fs::exists(labels_path)) {
    loaded.labels = LoadLabels(FileInsideStudy(dir, kLabelsFileName), loaded.study);
  } else {
    loaded.labels = DefaultLabels(loaded.study);
  }
  return loaded;
}

}  // namespace intentscope::study
