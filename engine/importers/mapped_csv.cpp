#include "engine/importers/mapped_csv.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "engine/common/input_error.h"
#include "engine/common/json_file.h"
#include "engine/common/read_file.h"
#include "engine/common/parallel_for.h"
#include "engine/importers/aligned_streams.h"
#include "engine/importers/source_table.h"
#include "engine/importers/units_axes.h"
#include "engine/scene/scene_json.h"
#include "engine/study/json_locate.h"
#include "engine/study/study_files.h"
#include "engine/study/study_io.h"

namespace intentscope::importers {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Cancelled {};

constexpr const char* kMappingFormat = "intentscope-mapping";
constexpr int kMappingSchema = 1;

// ---------------------------------------------------------------- mapping

// JSON fields with errors at their line and column in the mapping file.
class MappingReader {
 public:
  MappingReader(std::string file, std::string text) : file_(std::move(file)), text_(std::move(text)) {}

  [[noreturn]] void Fail(const std::string& path, const std::string& problem) const {
    const TextPosition at = study::LocateJsonPath(text_, path);
    throw InputError(file_, at.line, at.column, path, problem);
  }
  static std::string Join(const std::string& path, std::string_view key) {
    return path.empty() ? std::string(key) : fmt::format("{}.{}", path, key);
  }
  const json* Find(const json& obj, const std::string& path, std::string_view key) const {
    if (!obj.is_object()) Fail(path, "expected an object");
    const auto it = obj.find(std::string(key));
    return it == obj.end() ? nullptr : &*it;
  }
  const json& Field(const json& obj, const std::string& path, std::string_view key) const {
    const json* j = Find(obj, path, key);
    if (j == nullptr) Fail(Join(path, key), fmt::format("missing field '{}'", key));
    return *j;
  }
  std::string String(const json& j, const std::string& path) const {
    if (!j.is_string()) Fail(path, fmt::format("expected a string, got {}", QuoteJson(j)));
    return j.get<std::string>();
  }
  double Number(const json& j, const std::string& path) const {
    if (!j.is_number() || !std::isfinite(j.get<double>()))
      Fail(path, fmt::format("expected a finite number, got {}", QuoteJson(j)));
    return j.get<double>();
  }
  std::vector<std::string> Columns(const json& j, const std::string& path, std::size_t count) const {
    if (!j.is_array() || j.size() != count)
      Fail(path, fmt::format("expected an array of {} column names, got {}", count, QuoteJson(j)));
    std::vector<std::string> out;
    for (std::size_t i = 0; i < count; ++i) out.push_back(String(j[i], fmt::format("{}[{}]", path, i)));
    return out;
  }
  void OnlyKeys(const json& obj, const std::string& path, const std::vector<std::string_view>& allowed) const {
    for (const auto& [key, value] : obj.items()) {
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
        Fail(Join(path, key), fmt::format("unknown field '{}' (expected one of: {})", key, fmt::join(allowed, ", ")));
    }
  }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::string text_;
};

// A stream's units and frame, resolved from the mapping's defaults and the
// stream's own fields.
struct Units {
  double time_divisor = 1.0;
  double time_offset = 0.0;  // s
  double length_divisor = 1.0;
  double angle_factor = 1.0;
  std::string quaternion_order = "wxyz";
  std::string euler_order;
  AxisMap axes;
  // The mapping's transform, applied after the axis renaming (study frame).
  bool transformed = false;
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  double Time(double v) const { return v / time_divisor + time_offset; }
  Eigen::Vector3d LocalPosition(const Eigen::Vector3d& p) const { return axes.Vector(p / length_divisor); }
  Eigen::Vector3d Position(const Eigen::Vector3d& p) const {
    return transformed ? Eigen::Vector3d(rotation * LocalPosition(p) + translation) : LocalPosition(p);
  }
  Eigen::Vector3d Direction(const Eigen::Vector3d& d) const {
    return transformed ? Eigen::Vector3d(rotation * axes.Vector(d)) : axes.Vector(d);
  }
  Eigen::Quaterniond Orientation(const Eigen::Quaterniond& q) const {
    return transformed ? rotation * axes.Rotation(q) : axes.Rotation(q);
  }
};

const std::vector<std::string_view> kUnitKeys = {"time_unit",        "time_offset", "length_unit", "angle_unit",
                                                 "quaternion_order", "euler_order", "axes",        "transform"};

void ReadUnits(const MappingReader& r, const json& obj, const std::string& path, Units& u) {
  if (const json* j = r.Find(obj, path, "time_unit")) {
    const std::string name = r.String(*j, r.Join(path, "time_unit"));
    const auto d = TimeUnitDivisor(name);
    if (!d) r.Fail(r.Join(path, "time_unit"), fmt::format("unknown time unit '{}' (expected s, ms, us or ns)", name));
    u.time_divisor = *d;
  }
  if (const json* j = r.Find(obj, path, "time_offset")) u.time_offset = r.Number(*j, r.Join(path, "time_offset"));
  if (const json* j = r.Find(obj, path, "length_unit")) {
    const std::string name = r.String(*j, r.Join(path, "length_unit"));
    const auto d = LengthUnitDivisor(name);
    if (!d) r.Fail(r.Join(path, "length_unit"), fmt::format("unknown length unit '{}' (expected m, cm or mm)", name));
    u.length_divisor = *d;
  }
  if (const json* j = r.Find(obj, path, "angle_unit")) {
    const std::string name = r.String(*j, r.Join(path, "angle_unit"));
    const auto f = AngleUnitFactor(name);
    if (!f) r.Fail(r.Join(path, "angle_unit"), fmt::format("unknown angle unit '{}' (expected rad or deg)", name));
    u.angle_factor = *f;
  }
  if (const json* j = r.Find(obj, path, "quaternion_order")) {
    const std::string name = r.String(*j, r.Join(path, "quaternion_order"));
    if (name != "wxyz" && name != "xyzw")
      r.Fail(r.Join(path, "quaternion_order"),
             fmt::format("unknown quaternion order '{}' (expected wxyz or xyzw)", name));
    u.quaternion_order = name;
  }
  if (const json* j = r.Find(obj, path, "euler_order")) {
    const std::string name = r.String(*j, r.Join(path, "euler_order"));
    if (!IsEulerOrder(name))
      r.Fail(r.Join(path, "euler_order"),
             fmt::format("unknown Euler order '{}' (expected three of x, y, z, e.g. \"zxy\" — lower case: "
                         "extrinsic, upper case: intrinsic)",
                         name));
    u.euler_order = name;
  }
  if (const json* j = r.Find(obj, path, "axes")) {
    const std::string p = r.Join(path, "axes");
    std::optional<AxisMap> map;
    if (j->is_string()) {
      map = AxisMap::FromPreset(j->get<std::string>());
      if (!map)
        r.Fail(p, fmt::format("unknown axis convention '{}' (expected study, unity, ros, opengl, or an object "
                              "{{\"x\": \"+x\", \"y\": \"+z\", \"z\": \"+y\"}})",
                              j->get<std::string>()));
    } else if (j->is_object()) {
      r.OnlyKeys(*j, p, {"x", "y", "z"});
      std::array<std::string, 3> spec;
      for (int i = 0; i < 3; ++i) {
        const std::string key(1, static_cast<char>('x' + i));
        spec[i] = r.String(r.Field(*j, p, key), r.Join(p, key));
      }
      map = AxisMap::FromSpec(spec);
      if (!map) r.Fail(p, "the three study axes must name each source axis once, with a sign (\"+x\", \"-z\", …)");
    } else {
      r.Fail(p, "expected a convention name or an object {\"x\": …, \"y\": …, \"z\": …}");
    }
    u.axes = *map;
  }
  if (const json* j = r.Find(obj, path, "transform")) {
    const std::string p = r.Join(path, "transform");
    r.OnlyKeys(*j, p, {"rotation_wxyz", "translation"});
    u.transformed = true;
    if (const json* q = r.Find(*j, p, "rotation_wxyz")) {
      const std::string qp = r.Join(p, "rotation_wxyz");
      if (!q->is_array() || q->size() != 4) r.Fail(qp, "expected [w, x, y, z]");
      Eigen::Quaterniond rot(r.Number((*q)[0], qp), r.Number((*q)[1], qp), r.Number((*q)[2], qp),
                             r.Number((*q)[3], qp));
      if (std::abs(rot.norm() - 1.0) > 1e-6) r.Fail(qp, "expected a unit quaternion");
      u.rotation = rot.normalized();
    }
    if (const json* t = r.Find(*j, p, "translation")) {
      const std::string tp = r.Join(p, "translation");
      if (!t->is_array() || t->size() != 3) r.Fail(tp, "expected [x, y, z] in metres");
      for (int k = 0; k < 3; ++k) u.translation[k] = r.Number((*t)[static_cast<std::size_t>(k)], tp);
    }
  }
}

enum class StreamKind { kGaze, kHead, kHand, kTrigger, kObject };

struct StreamSpec {
  StreamKind kind = StreamKind::kHead;
  std::string name;  // in the summary: "gaze", "hand left", "object a3"
  std::string path;  // in the mapping: "streams.left_hand"
  Hand hand = Hand::kLeft;
  std::string object_id;
  std::string file;  // template
  std::string time;
  std::vector<std::string> position, quaternion, euler;
  std::vector<std::string> origin, direction, point;
  std::string valid, trigger, value;
  double threshold = 0.5;
  bool head_frame = false;
  Units units;

  bool IsPose() const { return kind == StreamKind::kHead || kind == StreamKind::kHand || kind == StreamKind::kObject; }
};

struct TrialSpec {
  study::TrialInfo info;
  std::string path;  // "trials[3]"
  bool has_index = false;
  std::optional<double> start, end, time_zero;
  std::map<std::string, std::string> vars;
};

struct Mapping {
  fs::path file;
  fs::path dir;
  std::string name;
  scene::Scene scene;
  std::vector<StreamSpec> streams;
  std::vector<TrialSpec> trials;
  std::optional<fs::path> labels;
  std::unique_ptr<MappingReader> reader;
};

void ReadRotation(const MappingReader& r, const json& s, StreamSpec& spec) {
  const json* q = r.Find(s, spec.path, "quaternion");
  const json* e = r.Find(s, spec.path, "euler");
  if ((q == nullptr) == (e == nullptr))
    r.Fail(spec.path, "expected exactly one of 'quaternion' (4 columns) and 'euler' (3 columns)");
  if (q != nullptr) spec.quaternion = r.Columns(*q, r.Join(spec.path, "quaternion"), 4);
  if (e != nullptr) {
    spec.euler = r.Columns(*e, r.Join(spec.path, "euler"), 3);
    if (spec.units.euler_order.empty())
      r.Fail(r.Join(spec.path, "euler_order"), "missing field 'euler_order' (the sequence of the 'euler' columns)");
  }
}

StreamSpec ReadStream(const MappingReader& r, const json& s, std::string path, StreamKind kind, const Units& defaults) {
  StreamSpec spec;
  spec.kind = kind;
  spec.path = std::move(path);
  spec.units = defaults;
  std::vector<std::string_view> allowed = {"file", "time"};
  allowed.insert(allowed.end(), kUnitKeys.begin(), kUnitKeys.end());
  switch (kind) {
    case StreamKind::kGaze:
      allowed.insert(allowed.end(), {"origin", "direction", "point", "valid", "frame"});
      break;
    case StreamKind::kHead:
    case StreamKind::kObject:
      allowed.insert(allowed.end(), {"position", "quaternion", "euler"});
      break;
    case StreamKind::kHand:
      allowed.insert(allowed.end(), {"position", "quaternion", "euler", "valid", "trigger", "trigger_threshold"});
      break;
    case StreamKind::kTrigger:
      allowed.insert(allowed.end(), {"value", "threshold"});
      break;
  }
  r.OnlyKeys(s, spec.path, allowed);
  ReadUnits(r, s, spec.path, spec.units);
  spec.file = r.String(r.Field(s, spec.path, "file"), r.Join(spec.path, "file"));
  spec.time = r.String(r.Field(s, spec.path, "time"), r.Join(spec.path, "time"));
  auto optional_column = [&](const char* key, std::string& out) {
    if (const json* j = r.Find(s, spec.path, key)) out = r.String(*j, r.Join(spec.path, key));
  };
  switch (kind) {
    case StreamKind::kGaze: {
      if (const json* j = r.Find(s, spec.path, "origin")) spec.origin = r.Columns(*j, r.Join(spec.path, "origin"), 3);
      const json* d = r.Find(s, spec.path, "direction");
      const json* p = r.Find(s, spec.path, "point");
      if ((d == nullptr) == (p == nullptr))
        r.Fail(spec.path, "expected exactly one of 'direction' and 'point' (3 columns each)");
      if (d != nullptr) spec.direction = r.Columns(*d, r.Join(spec.path, "direction"), 3);
      if (p != nullptr) spec.point = r.Columns(*p, r.Join(spec.path, "point"), 3);
      optional_column("valid", spec.valid);
      if (const json* f = r.Find(s, spec.path, "frame")) {
        const std::string frame = r.String(*f, r.Join(spec.path, "frame"));
        if (frame != "world" && frame != "head")
          r.Fail(r.Join(spec.path, "frame"), fmt::format("unknown gaze frame '{}' (expected world or head)", frame));
        spec.head_frame = frame == "head";
      }
      break;
    }
    case StreamKind::kHead:
    case StreamKind::kObject:
    case StreamKind::kHand:
      spec.position = r.Columns(r.Field(s, spec.path, "position"), r.Join(spec.path, "position"), 3);
      ReadRotation(r, s, spec);
      if (kind == StreamKind::kHand) {
        optional_column("valid", spec.valid);
        optional_column("trigger", spec.trigger);
        if (const json* t = r.Find(s, spec.path, "trigger_threshold"))
          spec.threshold = r.Number(*t, r.Join(spec.path, "trigger_threshold"));
      }
      break;
    case StreamKind::kTrigger:
      spec.value = r.String(r.Field(s, spec.path, "value"), r.Join(spec.path, "value"));
      if (const json* t = r.Find(s, spec.path, "threshold"))
        spec.threshold = r.Number(*t, r.Join(spec.path, "threshold"));
      break;
  }
  return spec;
}

Mapping ReadMapping(const fs::path& file) {
  Mapping m;
  m.file = file;
  m.dir = file.parent_path();
  std::string text;
  ReadRegularFile(file, text, kMaxJsonFileBytes);
  const json j = ParseJson(text, file.string());
  m.reader = std::make_unique<MappingReader>(file.string(), std::move(text));
  const MappingReader& r = *m.reader;
  if (!j.is_object()) r.Fail("", "expected a JSON object");
  r.OnlyKeys(j, "", {"format", "schema_version", "name", "scene", "defaults", "streams", "trials", "labels"});
  if (r.String(r.Field(j, "", "format"), "format") != kMappingFormat)
    r.Fail("format", fmt::format("expected \"{}\"", kMappingFormat));
  const json& schema = r.Field(j, "", "schema_version");
  if (!schema.is_number_integer() || schema.get<long long>() != kMappingSchema)
    r.Fail("schema_version",
           fmt::format("unknown schema version {} (this build reads {})", QuoteJson(schema), kMappingSchema));
  m.name = r.Find(j, "", "name") ? r.String(j["name"], "name") : file.stem().string();

  const std::string scene_rel = r.String(r.Field(j, "", "scene"), "scene");
  const fs::path scene_path = m.dir / scene_rel;
  if (!fs::exists(scene_path)) r.Fail("scene", fmt::format("no scene file '{}'", scene_path.string()));
  m.scene = scene::LoadScene(scene_path);

  Units defaults;
  if (const json* d = r.Find(j, "", "defaults")) {
    r.OnlyKeys(*d, "defaults", kUnitKeys);
    ReadUnits(r, *d, "defaults", defaults);
  }

  const json& streams = r.Field(j, "", "streams");
  r.OnlyKeys(streams, "streams",
             {"gaze", "head", "left_hand", "right_hand", "left_trigger", "right_trigger", "objects"});
  if (const json* s = r.Find(streams, "streams", "gaze")) {
    m.streams.push_back(ReadStream(r, *s, "streams.gaze", StreamKind::kGaze, defaults));
    m.streams.back().name = "gaze";
  }
  if (const json* s = r.Find(streams, "streams", "head")) {
    m.streams.push_back(ReadStream(r, *s, "streams.head", StreamKind::kHead, defaults));
    m.streams.back().name = "head";
  }
  for (Hand h : kBothHands) {
    const std::string key = fmt::format("{}_hand", ToString(h));
    if (const json* s = r.Find(streams, "streams", key)) {
      m.streams.push_back(ReadStream(r, *s, "streams." + key, StreamKind::kHand, defaults));
      m.streams.back().name = fmt::format("hand {}", ToString(h));
      m.streams.back().hand = h;
    }
  }
  for (Hand h : kBothHands) {
    const std::string key = fmt::format("{}_trigger", ToString(h));
    if (const json* s = r.Find(streams, "streams", key)) {
      m.streams.push_back(ReadStream(r, *s, "streams." + key, StreamKind::kTrigger, defaults));
      m.streams.back().name = fmt::format("trigger {}", ToString(h));
      m.streams.back().hand = h;
    }
  }
  if (const json* objects = r.Find(streams, "streams", "objects")) {
    if (!objects->is_object()) r.Fail("streams.objects", "expected an object {\"<scene object id>\": {stream}, …}");
    for (const auto& [id, s] : objects->items()) {
      const std::string path = "streams.objects." + id;
      const auto index = m.scene.IndexOf(id);
      if (!index) r.Fail(path, fmt::format("'{}' is not an object of the scene {}", id, scene_path.string()));
      if (m.scene.object(*index).kind == scene::ObjectKind::kHand)
        r.Fail(path, fmt::format("'{}' is a hand object: it follows the hand streams", id));
      m.streams.push_back(ReadStream(r, s, path, StreamKind::kObject, defaults));
      m.streams.back().name = "object " + id;
      m.streams.back().object_id = id;
    }
  }
  bool gaze = false;
  for (const StreamSpec& s : m.streams) gaze |= s.kind == StreamKind::kGaze;
  if (!gaze) r.Fail("streams.gaze", "missing field 'gaze' (every study has a gaze stream)");
  for (const StreamSpec& s : m.streams) {
    if (s.kind != StreamKind::kGaze) continue;
    const bool head = std::any_of(m.streams.begin(), m.streams.end(),
                                  [](const StreamSpec& o) { return o.kind == StreamKind::kHead; });
    if ((s.head_frame || s.origin.empty()) && !head)
      r.Fail(s.path, s.head_frame
                         ? "a gaze stream in the head frame needs a head stream"
                         : "a gaze stream without 'origin' needs a head stream (the origin is the head's position)");
  }

  if (const json* l = r.Find(j, "", "labels")) m.labels = m.dir / r.String(*l, "labels");

  const json& trials = r.Field(j, "", "trials");
  if (!trials.is_array() || trials.empty()) r.Fail("trials", "expected a non-empty array of trials");
  std::set<std::string> ids;
  for (std::size_t t = 0; t < trials.size(); ++t) {
    const std::string tp = fmt::format("trials[{}]", t);
    const json& tj = trials[t];
    r.OnlyKeys(tj, tp,
               {"id", "participant", "block", "index", "pick_target", "place_target", "cue_color", "start", "end",
                "time_zero", "vars"});
    TrialSpec spec;
    spec.path = tp;
    study::TrialInfo& info = spec.info;
    info.id = r.String(r.Field(tj, tp, "id"), tp + ".id");
    if (!study::detail::UsableAsFileName(info.id))
      r.Fail(tp + ".id",
             fmt::format("trial id '{}' cannot name a folder (no '/', '\\', ',', '\"', '.', '..')", info.id));
    if (!ids.insert(info.id).second) r.Fail(tp + ".id", fmt::format("trial id '{}' is not unique", info.id));
    info.participant = r.Find(tj, tp, "participant") ? r.String(tj["participant"], tp + ".participant") : "P01";
    if (info.participant.empty()) r.Fail(tp + ".participant", "empty participant id");
    if (r.Find(tj, tp, "block")) {
      const std::string b = r.String(tj["block"], tp + ".block");
      const auto type = study::ParseBlockType(b);
      if (!type)
        r.Fail(tp + ".block",
               fmt::format("unknown block type '{}' (expected right, left, handover_rl or handover_lr)", b));
      info.block = *type;
    }
    if (const json* i = r.Find(tj, tp, "index")) {
      if (!i->is_number_integer()) r.Fail(tp + ".index", "expected an integer");
      info.index = i->get<int>();
      spec.has_index = true;
    }
    auto target = [&](const char* key, scene::ObjectKind kind, std::string& out) {
      if (!r.Find(tj, tp, key)) return;
      out = r.String(tj[key], r.Join(tp, key));
      if (out.empty()) return;
      const auto index = m.scene.IndexOf(out);
      if (!index || m.scene.object(*index).kind != kind)
        r.Fail(r.Join(tp, key), fmt::format("'{}' is not a {} object of the scene", out, scene::ToString(kind)));
    };
    target("pick_target", scene::ObjectKind::kPickable, info.pick_target);
    target("place_target", scene::ObjectKind::kPlaceable, info.place_target);
    if (r.Find(tj, tp, "cue_color")) info.cue_color = r.String(tj["cue_color"], tp + ".cue_color");
    if (r.Find(tj, tp, "start")) spec.start = r.Number(tj["start"], tp + ".start");
    if (r.Find(tj, tp, "end")) spec.end = r.Number(tj["end"], tp + ".end");
    if (r.Find(tj, tp, "time_zero")) spec.time_zero = r.Number(tj["time_zero"], tp + ".time_zero");
    if (spec.start && spec.end && !(*spec.end > *spec.start)) r.Fail(tp + ".end", "expected end > start");
    if (const json* v = r.Find(tj, tp, "vars")) {
      if (!v->is_object()) r.Fail(tp + ".vars", "expected an object of strings or numbers");
      for (const auto& [key, value] : v->items()) {
        if (value.is_string())
          spec.vars[key] = value.get<std::string>();
        else if (value.is_number_integer())
          spec.vars[key] = std::to_string(value.get<long long>());
        else
          r.Fail(fmt::format("{}.vars.{}", tp, key), "expected a string or an integer");
      }
    }
    m.trials.push_back(std::move(spec));
  }
  return m;
}

// {trial}, {participant}, {block}, {index} and the trial's vars.
std::string Expand(const Mapping& m, const StreamSpec& s, const TrialSpec& t, int index) {
  std::string out;
  const std::string& in = s.file;
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (in[i] != '{') {
      out.push_back(in[i]);
      continue;
    }
    const std::size_t close = in.find('}', i);
    if (close == std::string::npos) m.reader->Fail(s.path + ".file", "unclosed '{' in the file name");
    const std::string key = in.substr(i + 1, close - i - 1);
    if (key == "trial")
      out += t.info.id;
    else if (key == "participant")
      out += t.info.participant;
    else if (key == "block")
      out += study::ToString(t.info.block);
    else if (key == "index")
      out += std::to_string(index);
    else if (const auto v = t.vars.find(key); v != t.vars.end())
      out += v->second;
    else
      m.reader->Fail(s.path + ".file",
                     fmt::format("unknown placeholder {{{}}} for {} (known: trial, participant, block, index and the "
                                 "trial's vars)",
                                 key, t.path));
    i = close;
  }
  return (m.dir / out).lexically_normal().string();
}

// ---------------------------------------------------------------- one trial

struct Slots {
  std::size_t time = 0;
  std::array<std::size_t, 3> position{}, origin{}, direction{}, point{};
  std::array<std::size_t, 4> rotation{};
  std::optional<std::size_t> valid, trigger, value;
};

// A converted stream at its own rate (trial times not yet shifted).
struct Converted {
  const StreamSpec* spec = nullptr;
  SourceTable* table = nullptr;
  Slots slots;
  std::vector<std::size_t> rows;  // source rows kept, in time order
  std::vector<double> t;          // their times, s (stream clock)
  detail::GazeSamples gaze;
  detail::PoseSamples pose;
  detail::HandSamples hand;
  detail::FlagSamples flags;
  StreamSummary summary;

  void Drop(const std::string& reason, std::size_t line) {
    for (DroppedRows& d : summary.dropped) {
      if (d.reason == reason) {
        ++d.rows;
        return;
      }
    }
    summary.dropped.push_back({reason, 1, line});
  }
};

Eigen::Vector3d Vec(const SourceTable& t, std::size_t row, const std::array<std::size_t, 3>& s) {
  return {t.At(row, s[0]), t.At(row, s[1]), t.At(row, s[2])};
}
bool Finite(const Eigen::Vector3d& v) { return v.allFinite(); }

class TrialReader {
 public:
  TrialReader(const Mapping& m, const TrialSpec& spec, int index, const MappedCsvOptions& options)
      : m_(m), spec_(spec), index_(index), options_(options) {}

  void Run(study::Trial& trial, std::vector<StreamSummary>& summaries, std::vector<fs::path>& sources,
           std::size_t& bytes) {
    OpenTables();
    for (auto& [path, table] : tables_) {
      table->Parse();
      sources.push_back(path);
      bytes += table->bytes();
    }
    for (Converted& c : streams_) ConvertTimes(c);
    Span();
    // Gaze last: in the head frame, or without an origin, it needs the head.
    for (Converted& c : streams_)
      if (c.spec->kind != StreamKind::kGaze) ConvertValues(c);
    for (Converted& c : streams_)
      if (c.spec->kind == StreamKind::kGaze) ConvertValues(c);
    CheckGazeTimes();
    Build(trial);
    for (Converted& c : streams_) summaries.push_back(std::move(c.summary));
  }

 private:
  void OpenTables() {
    for (const StreamSpec& s : m_.streams) {
      const std::string path = Expand(m_, s, spec_, index_);
      auto& table = tables_[path];
      if (!table) table = std::make_unique<SourceTable>(path);
      Converted& c = streams_.emplace_back();
      c.spec = &s;
      c.table = table.get();
      c.summary.trial = spec_.info.id;
      c.summary.stream = s.name;
      c.summary.file = path;
      SourceTable& t = *table;
      auto need = [&](const std::string& column, const std::string& field) {
        return t.Require(column, "the mapping's " + field);
      };
      auto need3 = [&](const std::vector<std::string>& cols, const char* key, std::array<std::size_t, 3>& out) {
        for (std::size_t k = 0; k < 3; ++k) out[k] = need(cols[k], fmt::format("{}.{}[{}]", s.path, key, k));
      };
      c.slots.time = need(s.time, s.path + ".time");
      if (!s.position.empty()) need3(s.position, "position", c.slots.position);
      if (!s.origin.empty()) need3(s.origin, "origin", c.slots.origin);
      if (!s.direction.empty()) need3(s.direction, "direction", c.slots.direction);
      if (!s.point.empty()) need3(s.point, "point", c.slots.point);
      if (!s.quaternion.empty()) {
        // Slots in w, x, y, z order whatever the file's order.
        const bool xyzw = s.units.quaternion_order == "xyzw";
        for (std::size_t k = 0; k < 4; ++k) {
          const std::size_t component = xyzw ? (k + 1) % 4 : k;
          c.slots.rotation[component] = need(s.quaternion[k], fmt::format("{}.quaternion[{}]", s.path, k));
        }
      }
      if (!s.euler.empty())
        for (std::size_t k = 0; k < 3; ++k)
          c.slots.rotation[k] = need(s.euler[k], fmt::format("{}.euler[{}]", s.path, k));
      if (!s.valid.empty()) c.slots.valid = need(s.valid, s.path + ".valid");
      if (!s.trigger.empty()) c.slots.trigger = need(s.trigger, s.path + ".trigger");
      if (!s.value.empty()) c.slots.value = need(s.value, s.path + ".value");
    }
  }

  // Times: converted, checked for order; duplicates and rows outside the
  // trial's given span dropped.
  void ConvertTimes(Converted& c) {
    const SourceTable& t = *c.table;
    c.summary.rows = t.rows();
    double previous = -std::numeric_limits<double>::infinity();
    std::size_t previous_line = 0;
    for (std::size_t row = 0; row < t.rows(); ++row) {
      const double raw = t.At(row, c.slots.time);
      if (!std::isfinite(raw))
        throw InputError(t.file(), t.Line(row), t.Column(c.slots.time), t.Name(c.slots.time),
                         "empty or non-finite time cell (expected a number)");
      const double time = c.spec->units.Time(raw);
      if (time < previous) {
        throw InputError(t.file(), t.Line(row), t.Column(c.slots.time), t.Name(c.slots.time),
                         fmt::format("time goes backwards: {} s after {} s at line {} (times must not decrease)", time,
                                     previous, previous_line));
      }
      if (time == previous) {
        c.Drop("duplicate time", t.Line(row));
        continue;
      }
      previous = time;
      previous_line = t.Line(row);
      if ((spec_.start && time < *spec_.start) || (spec_.end && time > *spec_.end)) {
        c.Drop("outside the trial's span", t.Line(row));
        continue;
      }
      c.rows.push_back(row);
      c.t.push_back(time);
    }
  }

  // The trial's span: given, else what every pose stream covers.
  void Span() {
    double start = -std::numeric_limits<double>::infinity(), end = std::numeric_limits<double>::infinity();
    bool any_pose = false;
    for (const Converted& c : streams_) {
      if (!c.spec->IsPose()) continue;
      if (c.t.empty()) NoRows(c);
      any_pose = true;
      start = std::max(start, c.t.front());
      end = std::min(end, c.t.back());
    }
    if (!any_pose) {
      for (const Converted& c : streams_) {
        if (c.spec->kind != StreamKind::kGaze) continue;
        if (c.t.empty()) NoRows(c);
        start = c.t.front();
        end = c.t.back();
      }
    }
    start_ = spec_.start.value_or(start);
    end_ = spec_.end.value_or(end);
    if (end_ < start_) {
      std::vector<std::string> ranges;
      for (const Converted& c : streams_)
        if (c.spec->IsPose()) ranges.push_back(fmt::format("{} {}–{} s", c.spec->name, c.t.front(), c.t.back()));
      m_.reader->Fail(spec_.path, fmt::format("the pose streams of trial '{}' do not overlap in time ({}); check "
                                              "their time_unit and time_offset, or give start and end",
                                              spec_.info.id, fmt::join(ranges, ", ")));
    }
    time_zero_ = spec_.time_zero.value_or(start_);
  }

  [[noreturn]] void NoRows(const Converted& c) const {
    throw InputError(
        c.table->file(), 0, 0, c.spec->name,
        fmt::format("no usable rows for the {} of trial '{}' ({} read)", c.spec->name, spec_.info.id, c.summary.rows));
  }

  // A rotation cell group → unit quaternion (w, x, y, z) in the source
  // convention; nullopt for a missing value. Throws for a non-unit quaternion.
  std::optional<Eigen::Quaterniond> Rotation(const Converted& c, std::size_t row) const {
    const SourceTable& t = *c.table;
    const StreamSpec& s = *c.spec;
    if (!s.euler.empty()) {
      Eigen::Vector3d a(t.At(row, c.slots.rotation[0]), t.At(row, c.slots.rotation[1]), t.At(row, c.slots.rotation[2]));
      if (!a.allFinite()) return std::nullopt;
      return EulerToQuaternion(s.units.euler_order, a * s.units.angle_factor);
    }
    const Eigen::Quaterniond q(t.At(row, c.slots.rotation[0]), t.At(row, c.slots.rotation[1]),
                               t.At(row, c.slots.rotation[2]), t.At(row, c.slots.rotation[3]));
    if (!q.coeffs().allFinite()) return std::nullopt;
    const double norm = q.norm();
    if (std::abs(norm - 1.0) > options_.quaternion_tolerance) {
      const std::size_t first = s.units.quaternion_order == "xyzw" ? c.slots.rotation[1] : c.slots.rotation[0];
      throw InputError(t.file(), t.Line(row), t.Column(first), t.Name(first),
                       fmt::format("quaternion ({}) has norm {:.6g}, not 1 within {:g} (check quaternion_order, "
                                   "or whether these columns are Euler angles)",
                                   fmt::join(s.quaternion, ", "), norm, options_.quaternion_tolerance));
    }
    return Eigen::Quaterniond(q.coeffs() / norm);
  }

  // nullopt for a missing value (then the rotation is not looked at).
  std::optional<scene::Pose> PoseOf(const Converted& c, std::size_t row) const {
    const Eigen::Vector3d p = Vec(*c.table, row, c.slots.position);
    if (!p.allFinite()) return std::nullopt;
    const auto q = Rotation(c, row);
    if (!q) return std::nullopt;
    scene::Pose pose;
    pose.position = c.spec->units.Position(p);
    pose.orientation = c.spec->units.Orientation(*q);
    return pose;
  }

  void ConvertValues(Converted& c) {
    const SourceTable& t = *c.table;
    const StreamSpec& s = *c.spec;
    const std::size_t n = c.rows.size();
    auto flag = [&](std::size_t row, const std::optional<std::size_t>& slot, double threshold, bool fallback) {
      if (!slot) return fallback;
      const double v = t.At(row, *slot);
      return std::isfinite(v) ? v > threshold : fallback;
    };
    switch (s.kind) {
      case StreamKind::kHead:
      case StreamKind::kObject:
        for (std::size_t k = 0; k < n; ++k) {
          const auto pose = PoseOf(c, c.rows[k]);
          if (!pose) {
            c.Drop("empty cells", t.Line(c.rows[k]));
            continue;
          }
          c.pose.t.push_back(c.t[k]);
          c.pose.pose.push_back(*pose);
        }
        if (c.pose.t.empty()) NoRows(c);
        break;
      case StreamKind::kHand: {
        bool trigger = false;
        for (std::size_t k = 0; k < n; ++k) {
          const std::size_t row = c.rows[k];
          bool valid = true;
          if (c.slots.valid) {
            const double v = t.At(row, *c.slots.valid);
            valid = std::isfinite(v) && v != 0.0;
          }
          const auto pose = valid ? PoseOf(c, row) : std::nullopt;
          trigger = flag(row, c.slots.trigger, s.threshold, trigger);
          c.hand.t.push_back(c.t[k]);
          c.hand.valid.push_back(pose.has_value());
          c.hand.trigger.push_back(trigger);
          c.hand.pose.push_back(pose.value_or(scene::Pose{}));
          if (!pose) ++c.summary.invalid;
        }
        FillInvalidPoses(c.hand);
        break;
      }
      case StreamKind::kTrigger:
        for (std::size_t k = 0; k < n; ++k) {
          const double v = t.At(c.rows[k], *c.slots.value);
          if (!std::isfinite(v)) {
            c.Drop("empty cells", t.Line(c.rows[k]));
            continue;
          }
          c.flags.t.push_back(c.t[k]);
          c.flags.value.push_back(v > s.threshold);
        }
        break;
      case StreamKind::kGaze:
        ConvertGaze(c);
        break;
    }
    c.summary.used = c.summary.rows;
    for (const DroppedRows& d : c.summary.dropped) c.summary.used -= d.rows;
  }

  // An invalid hand sample keeps the last valid pose (the first valid one
  // before any), as the study format asks.
  static void FillInvalidPoses(detail::HandSamples& h) {
    const auto first = std::find(h.valid.begin(), h.valid.end(), std::uint8_t{1});
    if (first == h.valid.end()) return;
    scene::Pose last = h.pose[static_cast<std::size_t>(first - h.valid.begin())];
    for (std::size_t k = 0; k < h.t.size(); ++k) {
      if (h.valid[k])
        last = h.pose[k];
      else
        h.pose[k] = last;
    }
  }

  void ConvertGaze(Converted& c) {
    const SourceTable& t = *c.table;
    const StreamSpec& s = *c.spec;
    const Units& u = s.units;
    const Converted* head = nullptr;
    for (const Converted& o : streams_)
      if (o.spec->kind == StreamKind::kHead) head = &o;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t k = 0; k < c.rows.size(); ++k) {
      const std::size_t row = c.rows[k];
      bool valid = true;
      if (c.slots.valid) {
        const double v = t.At(row, *c.slots.valid);
        valid = std::isfinite(v) && v != 0.0;
      }
      const Eigen::Vector3d raw_origin = s.origin.empty() ? Eigen::Vector3d::Zero() : Vec(t, row, c.slots.origin);
      Eigen::Vector3d origin, direction;
      if (s.head_frame) {
        // Head-local coordinates in the source's axes: renamed like the
        // head's own local axes, then carried by the head pose.
        const scene::Pose h = detail::PoseAt(head->pose, c.t[k]);
        origin = h.position + h.orientation * u.LocalPosition(raw_origin);
        if (!s.point.empty()) {
          direction = h.position + h.orientation * u.LocalPosition(Vec(t, row, c.slots.point)) - origin;
        } else {
          direction = h.orientation * u.axes.Vector(Vec(t, row, c.slots.direction));
        }
      } else {
        origin = s.origin.empty() ? detail::PoseAt(head->pose, c.t[k]).position : u.Position(raw_origin);
        direction = !s.point.empty() ? Eigen::Vector3d(u.Position(Vec(t, row, c.slots.point)) - origin)
                                     : u.Direction(Vec(t, row, c.slots.direction));
      }
      if (!Finite(origin)) origin.setConstant(nan);
      const double norm = direction.norm();
      valid = valid && Finite(origin) && std::isfinite(norm) && norm > 1e-12;
      c.gaze.t.push_back(c.t[k]);
      c.gaze.valid.push_back(valid);
      c.gaze.origin.push_back(origin);
      c.gaze.direction.push_back(valid ? Eigen::Vector3d(direction / norm) : Eigen::Vector3d::UnitY());
      if (!valid) ++c.summary.invalid;
    }
    // Origins must be finite everywhere: a missing one takes the last known
    // (the first known before any).
    auto& o = c.gaze.origin;
    const auto first = std::find_if(o.begin(), o.end(), [](const Eigen::Vector3d& v) { return Finite(v); });
    Eigen::Vector3d last = first == o.end() ? Eigen::Vector3d::Zero() : *first;
    for (Eigen::Vector3d& v : o) {
      if (Finite(v))
        last = v;
      else
        v = last;
    }
  }

  // Every gaze sample must fall within some pose stream's time range (with
  // the tolerance): else the clocks disagree.
  void CheckGazeTimes() const {
    std::vector<std::pair<double, double>> ranges;
    std::vector<std::string> described;
    for (const Converted& c : streams_) {
      if (!c.spec->IsPose() || c.t.empty()) continue;
      ranges.emplace_back(c.t.front(), c.t.back());
      described.push_back(fmt::format("{} {}–{} s", c.spec->name, c.t.front(), c.t.back()));
    }
    if (ranges.empty()) return;
    const double tol = options_.gaze_time_tolerance;
    for (const Converted& c : streams_) {
      if (c.spec->kind != StreamKind::kGaze) continue;
      for (std::size_t k = 0; k < c.gaze.t.size(); ++k) {
        const double time = c.gaze.t[k];
        const bool inside = std::any_of(ranges.begin(), ranges.end(),
                                        [&](const auto& r) { return time >= r.first - tol && time <= r.second + tol; });
        if (inside) continue;
        const SourceTable& t = *c.table;
        throw InputError(t.file(), t.Line(c.rows[k]), t.Column(c.slots.time), t.Name(c.slots.time),
                         fmt::format("gaze sample at {} s is outside every pose stream's time range ({}; tolerance "
                                     "{} s): check the streams' time_unit and time_offset",
                                     time, fmt::join(described, ", "), tol));
      }
    }
  }

  void Build(study::Trial& trial) {
    trial.info = spec_.info;
    trial.time = detail::FrameTimes(start_ - time_zero_, end_ - time_zero_, options_.frame_rate);
    auto shift = [&](std::vector<double>& ts) {
      for (double& x : ts) x -= time_zero_;
    };
    const Converted* gaze = nullptr;
    const Converted* head = nullptr;
    for (Converted& c : streams_) {
      shift(c.gaze.t);
      shift(c.pose.t);
      shift(c.hand.t);
      shift(c.flags.t);
      if (c.spec->kind == StreamKind::kGaze) gaze = &c;
      if (c.spec->kind == StreamKind::kHead) head = &c;
    }
    detail::AlignGaze(gaze->gaze, trial);
    if (head != nullptr) {
      detail::AlignHead(head->pose, trial);
    } else {
      // No head stream: the head sits at the gaze origin, facing +y.
      detail::PoseSamples eyes;
      eyes.t = gaze->gaze.t;
      for (const Eigen::Vector3d& o : gaze->gaze.origin) eyes.pose.push_back({o, Eigen::Quaterniond::Identity()});
      detail::AlignHead(eyes, trial);
    }
    for (Hand h : kBothHands) {
      const Converted* hand = nullptr;
      const Converted* trigger = nullptr;
      for (const Converted& c : streams_) {
        if (c.spec->kind == StreamKind::kHand && c.spec->hand == h) hand = &c;
        if (c.spec->kind == StreamKind::kTrigger && c.spec->hand == h) trigger = &c;
      }
      detail::AlignHand(hand ? hand->hand : detail::HandSamples{}, h, trial);
      if (trigger) detail::ApplyTrigger(trigger->flags, h, trial);
    }
    std::vector<detail::PoseSamples> objects;
    trial.object_ids.clear();
    for (const Converted& c : streams_) {
      if (c.spec->kind != StreamKind::kObject) continue;
      trial.object_ids.push_back(c.spec->object_id);
      objects.push_back(c.pose);
    }
    detail::AlignObjects(objects, trial);
  }

  const Mapping& m_;
  const TrialSpec& spec_;
  int index_;
  const MappedCsvOptions& options_;
  std::map<std::string, std::unique_ptr<SourceTable>> tables_;
  std::vector<Converted> streams_;
  double start_ = 0.0, end_ = 0.0, time_zero_ = 0.0;
};

void CheckOptions(const MappedCsvOptions& o) {
  if (!(o.frame_rate >= 1.0 && o.frame_rate <= 10000.0))
    throw InputError("<options>", 0, 0, "frame_rate", fmt::format("expected 1–10000 Hz, got {}", o.frame_rate));
  if (!(o.quaternion_tolerance > 0.0 && o.quaternion_tolerance < 1.0))
    throw InputError("<options>", 0, 0, "quaternion_tolerance",
                     fmt::format("expected a value in (0, 1), got {}", o.quaternion_tolerance));
  if (!(o.gaze_time_tolerance >= 0.0) || !std::isfinite(o.gaze_time_tolerance))
    throw InputError("<options>", 0, 0, "gaze_time_tolerance",
                     fmt::format("expected a finite value ≥ 0 s, got {}", o.gaze_time_tolerance));
}

}  // namespace

ImportedStudy ReadMappedCsv(const fs::path& mapping_file, const MappedCsvOptions& options,
                            const ImportProgress& progress, const std::atomic<bool>* cancel) {
  CheckOptions(options);
  ImportedStudy out;
  out.summary.format = "mapped";
  out.summary.source = fs::absolute(mapping_file);
  const Mapping m = ReadMapping(mapping_file);
  out.sources.push_back(fs::absolute(mapping_file));

  // Indices of each trial within its block, for the {index} placeholder and
  // TrialInfo::index: the position among the trials with the same
  // participant and block type, unless given.
  std::vector<int> position(m.trials.size());
  {
    std::map<std::pair<std::string, int>, int> counts;
    for (std::size_t t = 0; t < m.trials.size(); ++t) {
      const auto key = std::make_pair(m.trials[t].info.participant, static_cast<int>(m.trials[t].info.block));
      position[t] = m.trials[t].has_index ? m.trials[t].info.index : counts[key];
      ++counts[key];
    }
  }

  const std::size_t n = m.trials.size();
  std::vector<study::Trial> trials(n);
  std::vector<std::vector<StreamSummary>> summaries(n);
  std::vector<std::vector<fs::path>> sources(n);
  std::vector<std::size_t> bytes(n, 0);
  std::vector<std::exception_ptr> errors(n);
  std::mutex progress_mutex;
  std::size_t done = 0;
  if (progress) progress(0, n, "reading");
  try {
    ParallelFor(n, options.threads, [&](std::size_t i, unsigned) {
      if (cancel != nullptr && cancel->load()) throw Cancelled{};
      try {
        TrialReader(m, m.trials[i], position[i], options).Run(trials[i], summaries[i], sources[i], bytes[i]);
        trials[i].info.index = position[i];
      } catch (const Cancelled&) {
        throw;
      } catch (...) {
        errors[i] = std::current_exception();
        throw;
      }
      if (progress) {
        std::lock_guard lock(progress_mutex);
        progress(++done, n, "reading");
      }
    });
  } catch (const Cancelled&) {
    ImportedStudy cancelled;
    cancelled.summary.format = "mapped";
    cancelled.summary.source = out.summary.source;
    cancelled.summary.cancelled = true;
    return cancelled;
  } catch (...) {
    for (const std::exception_ptr& e : errors)
      if (e) std::rethrow_exception(e);
    throw;
  }
  if (cancel != nullptr && cancel->load()) {
    ImportedStudy cancelled;
    cancelled.summary.format = "mapped";
    cancelled.summary.source = out.summary.source;
    cancelled.summary.cancelled = true;
    return cancelled;
  }

  // Participants in order of first appearance, their blocks by type in order
  // of first appearance, trials in mapping order.
  study::Study& s = out.study;
  s.name = m.name;
  s.scene = m.scene;
  s.frame_rate = options.frame_rate;
  for (std::size_t i = 0; i < n; ++i) {
    study::Trial& trial = trials[i];
    auto p = std::find_if(s.participants.begin(), s.participants.end(),
                          [&](const study::Participant& x) { return x.id == trial.info.participant; });
    if (p == s.participants.end()) {
      s.participants.push_back({trial.info.participant, {}});
      p = s.participants.end() - 1;
    }
    auto b = std::find_if(p->blocks.begin(), p->blocks.end(),
                          [&](const study::Block& x) { return x.type == trial.info.block; });
    if (b == p->blocks.end()) {
      p->blocks.push_back({trial.info.block, {}});
      b = p->blocks.end() - 1;
    }
    out.summary.frames += trial.FrameCount();
    b->trials.push_back(std::move(trial));
    for (StreamSummary& ss : summaries[i]) out.summary.streams.push_back(std::move(ss));
    for (fs::path& f : sources[i])
      if (std::find(out.sources.begin(), out.sources.end(), f) == out.sources.end())
        out.sources.push_back(fs::absolute(f));
  }
  out.summary.trials = n;

  if (m.labels) {
    out.labels = study::LoadLabels(*m.labels, s);
    out.sources.push_back(fs::absolute(*m.labels));
  } else {
    // The default labels from the triggers, for the trials that name targets.
    for (study::Segment& seg : study::DefaultLabels(s))
      if (!seg.target.empty()) out.labels.push_back(std::move(seg));
  }
  out.summary.segments = out.labels.size();
  out.summary.place_intentions = !s.scene.placeables().empty();
  if (!out.summary.place_intentions)
    out.summary.notes.push_back("the scene has no placeables: place intentions are not estimated");
  out.summary.notes.push_back(fmt::format(
      "labels: {}", m.labels ? "from " + m.labels->string() : std::string("the default labels from the triggers")));
  std::size_t total_bytes = 0;
  for (std::size_t b : bytes) total_bytes += b;
  out.summary.notes.push_back(fmt::format("read {} files, {:.1f} MB; frame timeline {} Hz", out.sources.size(),
                                          static_cast<double>(total_bytes) / 1e6, options.frame_rate));

  nlohmann::ordered_json o{{"mapping", fs::absolute(mapping_file).string()},
                           {"frame_rate", options.frame_rate},
                           {"quaternion_tolerance", options.quaternion_tolerance},
                           {"gaze_time_tolerance", options.gaze_time_tolerance}};
  out.options_json = o.dump();
  return out;
}

ImportSummary ImportMappedCsv(const fs::path& mapping, const fs::path& out, const MappedCsvOptions& options,
                              const WriteOptions& write, const ImportProgress& progress,
                              const std::atomic<bool>* cancel) {
  ImportedStudy imported = ReadMappedCsv(mapping, options, progress, cancel);
  if (imported.summary.cancelled) return imported.summary;
  if (!WriteImportedStudy(imported, out, write, cancel, progress)) imported.summary.cancelled = true;
  return imported.summary;
}

}  // namespace intentscope::importers
