#include "engine/study/study_io.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <exception>
#include <set>
#include <string>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "engine/common/atomic_file.h"
#include "engine/common/input_error.h"
#include "engine/common/parallel_for.h"
#include "engine/scene/scene_json.h"
#include "engine/study/csv_cells.h"
#include "engine/study/json_locate.h"

namespace intentscope::study {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;

constexpr const char* kFormatName = "intentscope-study";
constexpr const char* kStreamNames[] = {"gaze", "head", "hands", "objects"};
enum StreamId { kGaze = 0, kHead = 1, kHands = 2, kObjects = 3, kStreamCount = 4 };

// ---------------------------------------------------------------------------
// Reading files

void ReadWholeFile(const fs::path& path, std::string& out) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    throw InputError(path.string(), 0, 0, "",
                     fmt::format("cannot open file: {}",
                                 std::error_code(errno, std::generic_category()).message()));
  }
  // One read into a buffer of the file's size (reused across files).
  out.clear();
  if (std::fseek(f, 0, SEEK_END) == 0) {
    const long size = std::ftell(f);
    std::fseek(f, 0, SEEK_SET);
    if (size > 0) {
      out.resize(static_cast<std::size_t>(size));
      out.resize(std::fread(out.data(), 1, out.size(), f));
    }
  }
  char chunk[1 << 12];  // whatever the size did not cover (a growing or special file)
  for (std::size_t n; (n = std::fread(chunk, 1, sizeof chunk, f)) > 0;) out.append(chunk, n);
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed) throw InputError(path.string(), 0, 0, "", "read error");
}

// ---------------------------------------------------------------------------
// Stream layouts: the canonical column order of each stream, which the
// aligners index, and the mapping from the file's header onto it.

constexpr const char* kPoseSuffixes[7] = {"x", "y", "z", "qw", "qx", "qy", "qz"};
constexpr const char* kGazeColumns[8] = {"t",           "valid",       "origin_x",    "origin_y",
                                         "origin_z",    "direction_x", "direction_y", "direction_z"};
constexpr int kHandColumns = 9;  // valid, trigger, x, y, z, qw, qx, qy, qz

std::vector<ColumnSpec> GazeLayout() {
  std::vector<ColumnSpec> c;
  for (int i = 0; i < 8; ++i) {
    const CellKind kind = i == 0 ? CellKind::kTime
                          : i == 1 ? CellKind::kBool
                          : i >= 5 ? CellKind::kGazeDirection
                                   : CellKind::kNumber;
    c.push_back({kGazeColumns[i], kind});
  }
  return c;
}

std::vector<ColumnSpec> HeadLayout() {
  std::vector<ColumnSpec> c{{"t", CellKind::kTime}};
  for (const char* s : kPoseSuffixes) c.push_back({s, CellKind::kNumber});
  return c;
}

std::vector<ColumnSpec> HandsLayout() {
  std::vector<ColumnSpec> c{{"t", CellKind::kTime}};
  for (Hand h : kBothHands) {
    const std::string p = std::string(ToString(h)) + "_";
    c.push_back({p + "valid", CellKind::kBool});
    c.push_back({p + "trigger", CellKind::kBool});
    for (const char* s : kPoseSuffixes) c.push_back({p + s, CellKind::kNumber});
  }
  return c;
}

// The objects stream's layout depends on its header: t, then 7 columns per
// recorded object, "<id>_x" … "<id>_qz", objects in order of first appearance.
std::vector<ColumnSpec> ObjectsLayout(const std::vector<std::string_view>& header,
                                      const scene::Scene& scene, const std::string& file,
                                      std::vector<std::string>& object_ids) {
  object_ids.clear();
  for (std::size_t col = 0; col < header.size(); ++col) {
    const std::string_view name = header[col];
    if (name == "t") continue;
    const std::size_t us = name.rfind('_');
    bool known_suffix = false;
    if (us != std::string_view::npos)
      for (const char* s : kPoseSuffixes) known_suffix |= name.substr(us + 1) == s;
    if (!known_suffix || !scene.IndexOf(name.substr(0, us))) {
      throw InputError(file, 1, col + 1, std::string(name),
                       fmt::format("unknown column '{}' (expected t and <scene object id>_x, _y, "
                                   "_z, _qw, _qx, _qy, _qz)",
                                   name));
    }
    const std::string id(name.substr(0, us));
    if (std::find(object_ids.begin(), object_ids.end(), id) == object_ids.end())
      object_ids.push_back(id);
  }
  std::vector<ColumnSpec> c{{"t", CellKind::kTime}};
  for (const std::string& id : object_ids)
    for (const char* s : kPoseSuffixes) c.push_back({id + "_" + s, CellKind::kNumber});
  return c;
}

// ---------------------------------------------------------------------------
// Alignment onto the frame timeline (study_io.h). All raw tables are
// row-major in canonical column order with column 0 = time.

struct Bracket {
  std::size_t j0 = 0;  // the sample held by booleans
  std::size_t j1 = 0;
  double alpha = 0.0;  // value = (1 - alpha)·v[j0] + alpha·v[j1]
};

// Walks the frame times and the (strictly increasing) sample times together.
// A sample within kSnap of a frame time is taken as that frame's sample, so
// that streams already on the frame timeline (printed to 1 µs) load exactly.
class Bracketer {
 public:
  static constexpr double kSnap = 1e-6;  // s

  Bracketer(const double* table, std::size_t rows, std::size_t stride)
      : table_(table), rows_(rows), stride_(stride) {}

  Bracket At(double t) {
    while (j_ + 1 < rows_ && Time(j_ + 1) <= t + kSnap) ++j_;
    const double tj = Time(j_);
    if (t < tj - kSnap) return {0, 0, 0.0};                      // before the first sample
    if (tj >= t - kSnap || j_ + 1 == rows_) return {j_, j_, 0.0};  // exact, or after the last
    return {j_, j_ + 1, (t - tj) / (Time(j_ + 1) - tj)};
  }

 private:
  double Time(std::size_t j) const { return table_[j * stride_]; }
  const double* table_;
  std::size_t rows_, stride_;
  std::size_t j_ = 0;
};

Eigen::Vector3d Vec3(const double* p) { return {p[0], p[1], p[2]}; }
Eigen::Quaterniond Quat(const double* p) { return Eigen::Quaterniond(p[0], p[1], p[2], p[3]); }

// `r0`, `r1` point at x, y, z, qw, qx, qy, qz (unit quaternions).
Pose InterpolatePose(const double* r0, const double* r1, double alpha) {
  Pose pose;
  if (alpha == 0.0) {
    pose.position = Vec3(r0);
    pose.orientation = Quat(r0 + 3);
    return pose;
  }
  pose.position = (1.0 - alpha) * Vec3(r0) + alpha * Vec3(r1);
  const Eigen::Quaterniond q0 = Quat(r0 + 3), q1 = Quat(r1 + 3);
  pose.orientation = q0.coeffs() == q1.coeffs() ? q0 : q0.slerp(alpha, q1);  // shortest arc
  return pose;
}

// Normalizes the quaternion at canonical column `col` of every row; a
// zero-length quaternion is an error at its qw cell.
void NormalizeQuaternions(std::vector<double>& v, std::size_t rows, std::size_t stride,
                          std::size_t col, const CsvTable& table) {
  for (std::size_t r = 0; r < rows; ++r) {
    double* q = &v[r * stride + col];
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!(n > 1e-9)) {
      throw InputError(table.file, r + 2, table.FileColumn(col), table.Name(col),
                       "zero-length quaternion (expected a unit quaternion qw, qx, qy, qz)");
    }
    for (int k = 0; k < 4; ++k) q[k] /= n;
  }
}

void AlignGaze(CsvTable& table, Trial& trial) {
  constexpr std::size_t kStride = 8;
  std::vector<double>& v = table.values;
  // Directions: unit length for valid samples; an invalid sample's direction
  // (empty, NaN or zero) is replaced by the previous one so that every held
  // value is a finite unit vector.
  Eigen::Vector3d last = Eigen::Vector3d::UnitY();
  for (std::size_t r = 0; r < table.rows; ++r) {
    double* d = &v[r * kStride + 5];
    const bool valid = v[r * kStride + 1] != 0.0;
    const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (n > 1e-9 && std::isfinite(n)) {
      for (int k = 0; k < 3; ++k) d[k] /= n;
      last = Vec3(d);
    } else if (valid) {
      throw InputError(table.file, r + 2, table.FileColumn(5), "direction_x",
                       "zero-length gaze direction in a valid sample");
    } else {
      for (int k = 0; k < 3; ++k) d[k] = last[k];
    }
  }
  Bracketer bracketer(v.data(), table.rows, kStride);
  for (std::size_t i = 0; i < trial.FrameCount(); ++i) {
    const Bracket b = bracketer.At(trial.time[i]);
    const double* r0 = &v[b.j0 * kStride];
    const double* r1 = &v[b.j1 * kStride];
    GazeSample& g = trial.gaze.emplace_back();
    g.valid = r0[1] != 0.0;
    g.origin = (1.0 - b.alpha) * Vec3(r0 + 2) + b.alpha * Vec3(r1 + 2);
    g.direction = Vec3(r0 + 5);
    if (b.alpha != 0.0 && g.valid && r1[1] != 0.0) {
      const Eigen::Vector3d d = (1.0 - b.alpha) * Vec3(r0 + 5) + b.alpha * Vec3(r1 + 5);
      const double n = d.norm();
      if (n > 1e-9) g.direction = d / n;
    }
  }
}

void AlignHead(CsvTable& table, Trial& trial) {
  constexpr std::size_t kStride = 8;
  NormalizeQuaternions(table.values, table.rows, kStride, 4, table);
  Bracketer bracketer(table.values.data(), table.rows, kStride);
  for (std::size_t i = 0; i < trial.FrameCount(); ++i) {
    const Bracket b = bracketer.At(trial.time[i]);
    trial.head.push_back(InterpolatePose(&table.values[b.j0 * kStride + 1],
                                    &table.values[b.j1 * kStride + 1], b.alpha));
  }
}

void AlignHands(CsvTable& table, Trial& trial) {
  constexpr std::size_t kStride = 1 + 2 * kHandColumns;
  for (int h = 0; h < 2; ++h)
    NormalizeQuaternions(table.values, table.rows, kStride, 1 + h * kHandColumns + 5, table);
  Bracketer bracketer(table.values.data(), table.rows, kStride);
  for (std::size_t i = 0; i < trial.FrameCount(); ++i) {
    const Bracket b = bracketer.At(trial.time[i]);
    for (int h = 0; h < 2; ++h) {
      const double* r0 = &table.values[b.j0 * kStride + 1 + h * kHandColumns];
      const double* r1 = &table.values[b.j1 * kStride + 1 + h * kHandColumns];
      HandSample& s = trial.hands[h].emplace_back();
      s.valid = r0[0] != 0.0;
      s.trigger = r0[1] != 0.0;
      s.pose = InterpolatePose(r0 + 2, r1 + 2, b.alpha);
    }
  }
}

void AlignObjects(CsvTable& table, Trial& trial) {
  const std::size_t objects = trial.object_ids.size();
  const std::size_t stride = 1 + 7 * objects;
  for (std::size_t k = 0; k < objects; ++k)
    NormalizeQuaternions(table.values, table.rows, stride, 1 + 7 * k + 3, table);
  trial.object_poses.reserve(trial.FrameCount() * objects);
  Bracketer bracketer(table.values.data(), table.rows, stride);
  for (std::size_t i = 0; i < trial.FrameCount(); ++i) {
    const Bracket b = bracketer.At(trial.time[i]);
    for (std::size_t k = 0; k < objects; ++k) {
      trial.object_poses.push_back(InterpolatePose(&table.values[b.j0 * stride + 1 + 7 * k],
                                                   &table.values[b.j1 * stride + 1 + 7 * k], b.alpha));
    }
  }
}

// ---------------------------------------------------------------------------
// Manifest

// Reads JSON fields, throwing InputError at the field's line and column.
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
    if (!j.is_string()) Fail(Join(path, key), fmt::format("expected a string, got {}", j.dump()));
    return j.get<std::string>();
  }
  double Number(const json& obj, const std::string& path, const char* key) const {
    const json& j = Field(obj, path, key);
    if (!j.is_number() || !std::isfinite(j.get<double>()))
      Fail(Join(path, key), fmt::format("expected a finite number, got {}", j.dump()));
    return j.get<double>();
  }
  long long Integer(const json& obj, const std::string& path, const char* key) const {
    const json& j = Field(obj, path, key);
    if (!j.is_number_integer())
      Fail(Join(path, key), fmt::format("expected an integer, got {}", j.dump()));
    return j.get<long long>();
  }
  const json& Array(const json& obj, const std::string& path, const char* key) const {
    const json& j = Field(obj, path, key);
    if (!j.is_array()) Fail(Join(path, key), "expected an array");
    return j;
  }
  static std::string Join(const std::string& path, const char* key) {
    return path.empty() ? std::string(key) : path + "." + key;
  }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  const std::string& text_;
};

struct TrialPlan {
  Trial* trial = nullptr;
  fs::path streams[kStreamCount];
};

// Parses the manifest into `study` (trial infos and timelines; streams empty)
// and the list of stream files to read.
std::vector<TrialPlan> ReadManifest(const fs::path& dir, Study& study) {
  const fs::path manifest_path = dir / kManifestFileName;
  const std::string file = manifest_path.string();
  std::string text;
  ReadWholeFile(manifest_path, text);
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    const TextPosition at = PositionOfOffset(text, e.byte == 0 ? 0 : e.byte - 1);
    throw InputError(file, at.line, at.column, "", fmt::format("invalid JSON: {}", e.what()));
  }
  const ManifestReader r(file, text);
  if (!j.is_object()) r.Fail("", "expected a JSON object");
  if (r.String(j, "", "format") != kFormatName)
    r.Fail("format", fmt::format("expected \"{}\"", kFormatName));
  const json& schema = r.Field(j, "", "schema_version");
  if (!schema.is_number_integer() || schema.get<long long>() != kStudySchemaVersion) {
    r.Fail("schema_version", fmt::format("unknown schema version {} (this build reads {})",
                                         schema.dump(), kStudySchemaVersion));
  }
  study.name = r.String(j, "", "name");
  study.frame_rate = r.Number(j, "", "frame_rate");
  if (!(study.frame_rate > 0.0)) r.Fail("frame_rate", "expected a positive frame rate (Hz)");
  try {
    study.scene = scene::SceneFromJson(r.Field(j, "", "scene"), file);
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
      r.Fail(pp + ".id", fmt::format("participant id '{}' is empty or not unique", participant.id));
    const json& blocks = r.Array(participants[p], pp, "blocks");
    participant.blocks.resize(blocks.size());
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      const std::string bp = fmt::format("{}.blocks[{}]", pp, b);
      Block& block = participant.blocks[b];
      const std::string type = r.String(blocks[b], bp, "type");
      const auto parsed = ParseBlockType(type);
      if (!parsed) {
        r.Fail(bp + ".type", fmt::format("unknown block type '{}' (expected right, left, "
                                         "handover_rl or handover_lr)", type));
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
          r.Fail(tp + ".id", fmt::format("trial id '{}' is empty or not unique", info.id));
        info.participant = participant.id;
        info.block = block.type;
        info.index = static_cast<int>(t);
        if (tj.contains("index")) info.index = static_cast<int>(r.Integer(tj, tp, "index"));
        info.pick_target = r.String(tj, tp, "pick_target");
        const auto pick = sc.IndexOf(info.pick_target);
        if (!pick || sc.object(*pick).kind != scene::ObjectKind::kPickable)
          r.Fail(tp + ".pick_target",
                 fmt::format("'{}' is not a pickable object of the scene", info.pick_target));
        info.place_target = r.String(tj, tp, "place_target");
        const auto place = sc.IndexOf(info.place_target);
        if (!place || sc.object(*place).kind != scene::ObjectKind::kPlaceable)
          r.Fail(tp + ".place_target",
                 fmt::format("'{}' is not a placeable object of the scene", info.place_target));
        info.cue_color = tj.contains("cue_color") ? r.String(tj, tp, "cue_color") : std::string();
        const double start = r.Number(tj, tp, "start_time");
        const long long frames = r.Integer(tj, tp, "frames");
        if (frames < 1 || frames > 100'000'000)
          r.Fail(tp + ".frames", fmt::format("expected a frame count ≥ 1, got {}", frames));
        trial.time.resize(static_cast<std::size_t>(frames));
        for (std::size_t i = 0; i < trial.time.size(); ++i)
          trial.time[i] = start + static_cast<double>(i) / study.frame_rate;

        TrialPlan plan;
        plan.trial = &trial;
        const json& streams = r.Field(tj, tp, "streams");
        for (int s = 0; s < kStreamCount; ++s) {
          const std::string rel = r.String(streams, tp + ".streams", kStreamNames[s]);
          const fs::path rel_path(rel);
          if (rel.empty() || rel_path.is_absolute())
            r.Fail(fmt::format("{}.streams.{}", tp, kStreamNames[s]),
                   "expected a path relative to the study directory");
          plan.streams[s] = dir / rel_path;
        }
        plans.push_back(plan);
      }
    }
  }
  return plans;
}

// Per-worker buffers, reused from trial to trial.
struct Scratch {
  std::string text;
  CsvTable table;
};

void LoadTrialStreams(const TrialPlan& plan, const scene::Scene& sc, Scratch& s) {
  static const std::vector<ColumnSpec> gaze_layout = GazeLayout();
  static const std::vector<ColumnSpec> head_layout = HeadLayout();
  static const std::vector<ColumnSpec> hands_layout = HandsLayout();
  Trial& trial = *plan.trial;
  const std::size_t n = trial.FrameCount();

  ReadWholeFile(plan.streams[kGaze], s.text);
  ParseCsv(plan.streams[kGaze].string(), s.text, gaze_layout, /*validity_column=*/1, s.table);
  trial.gaze.reserve(n);
  AlignGaze(s.table, trial);

  ReadWholeFile(plan.streams[kHead], s.text);
  ParseCsv(plan.streams[kHead].string(), s.text, head_layout, -1, s.table);
  trial.head.reserve(n);
  AlignHead(s.table, trial);

  ReadWholeFile(plan.streams[kHands], s.text);
  ParseCsv(plan.streams[kHands].string(), s.text, hands_layout, -1, s.table);
  for (auto& h : trial.hands) h.reserve(n);
  AlignHands(s.table, trial);

  const std::string objects_file = plan.streams[kObjects].string();
  ReadWholeFile(plan.streams[kObjects], s.text);
  const CsvHeader header = ReadCsvHeader(objects_file, s.text);
  const std::vector<ColumnSpec> layout = ObjectsLayout(header.names, sc, objects_file, trial.object_ids);
  ParseCsv(objects_file, s.text, layout, -1, s.table);
  AlignObjects(s.table, trial);
}

// ---------------------------------------------------------------------------
// Writing

// Formats the rows of one stream file; remembers whether any value was not
// finite (a study holding one would not load back, so SaveStudy refuses it).
class RowWriter {
 public:
  explicit RowWriter(std::string& out) : out_(out) { out_.clear(); }
  std::string& out() { return out_; }
  void Number(double v) {
    out_.push_back(',');
    if (!std::isfinite(v)) {
      finite_ = false;
      v = 0.0;
    }
    AppendDecimal(out_, v);
  }
  void Time(double t) {
    if (!std::isfinite(t)) finite_ = false;
    AppendDecimal(out_, std::isfinite(t) ? t : 0.0);
  }
  void Flag(bool b) { out_ += b ? ",1" : ",0"; }
  void Empty() { out_.push_back(','); }
  void Pose(const scene::Pose& p) {
    for (int k = 0; k < 3; ++k) Number(p.position[k]);
    const auto& q = p.orientation;
    Number(q.w());
    Number(q.x());
    Number(q.y());
    Number(q.z());
  }
  void EndRow() { out_.push_back('\n'); }
  void Write(const Trial& trial, const fs::path& path) const {
    if (!finite_) {
      throw std::invalid_argument(fmt::format(
          "SaveStudy: trial '{}' has a non-finite value for {}", trial.info.id, path.string()));
    }
    WriteFileAtomically(path, out_);
  }

 private:
  std::string& out_;
  bool finite_ = true;
};

void WriteTrial(const Trial& trial, const fs::path& trial_dir, std::string& buffer) {
  const std::size_t n = trial.FrameCount();
  const std::size_t objects = trial.object_ids.size();
  if (n == 0) throw std::invalid_argument(fmt::format("SaveStudy: trial '{}' has no frames", trial.info.id));
  if (trial.gaze.size() != n || trial.head.size() != n || trial.hands[0].size() != n ||
      trial.hands[1].size() != n || trial.object_poses.size() != n * objects) {
    throw std::invalid_argument(
        fmt::format("SaveStudy: trial '{}' has streams of different lengths", trial.info.id));
  }
  fs::create_directories(trial_dir);

  {
    RowWriter w(buffer);
    w.out() += "t";
    for (const char* c : kGazeColumns) if (std::string_view(c) != "t") (w.out() += ',') += c;
    w.EndRow();
    for (std::size_t i = 0; i < n; ++i) {
      const GazeSample& g = trial.gaze[i];
      w.Time(trial.time[i]);
      w.Flag(g.valid);
      for (int k = 0; k < 3; ++k) w.Number(g.origin[k]);
      for (int k = 0; k < 3; ++k) {
        if (g.valid) w.Number(g.direction[k]); else w.Empty();  // no information: empty cells
      }
      w.EndRow();
    }
    w.Write(trial, trial_dir / "gaze.csv");
  }
  {
    RowWriter w(buffer);
    w.out() += "t,x,y,z,qw,qx,qy,qz\n";
    for (std::size_t i = 0; i < n; ++i) {
      w.Time(trial.time[i]);
      w.Pose(trial.head[i]);
      w.EndRow();
    }
    w.Write(trial, trial_dir / "head.csv");
  }
  {
    RowWriter w(buffer);
    w.out() += "t";
    for (const ColumnSpec& c : HandsLayout()) if (c.name != "t") (w.out() += ',') += c.name;
    w.EndRow();
    for (std::size_t i = 0; i < n; ++i) {
      w.Time(trial.time[i]);
      for (Hand h : kBothHands) {
        const HandSample& s = trial.hand(h, i);
        w.Flag(s.valid);
        w.Flag(s.trigger);
        w.Pose(s.pose);
      }
      w.EndRow();
    }
    w.Write(trial, trial_dir / "hands.csv");
  }
  {
    RowWriter w(buffer);
    w.out() += "t";
    for (const std::string& id : trial.object_ids)
      for (const char* s : kPoseSuffixes) fmt::format_to(std::back_inserter(w.out()), ",{}_{}", id, s);
    w.EndRow();
    for (std::size_t i = 0; i < n; ++i) {
      w.Time(trial.time[i]);
      for (std::size_t k = 0; k < objects; ++k) w.Pose(trial.ObjectPose(i, k));
      w.EndRow();
    }
    w.Write(trial, trial_dir / "objects.csv");
  }
}

bool UsableAsFileName(const std::string& id) {
  return !id.empty() && id != "." && id != ".." && id.find_first_of("/\\\n\r\t,\"") == std::string::npos;
}

}  // namespace

// ---------------------------------------------------------------------------

LoadedStudy LoadStudy(const fs::path& dir, const LoadOptions& options) {
  LoadedStudy loaded;
  const std::vector<TrialPlan> plans = ReadManifest(dir, loaded.study);
  const unsigned threads = options.threads == 0 ? DefaultThreadCount() : options.threads;
  std::vector<Scratch> scratch(threads);
  // Errors are kept per trial and the first trial's is rethrown, so that the
  // message does not depend on thread timing: items are handed out in order,
  // so every trial before the first failing one has been processed.
  std::vector<std::exception_ptr> errors(plans.size());
  try {
    ParallelFor(plans.size(), threads, [&](std::size_t i, unsigned worker) {
      try {
        LoadTrialStreams(plans[i], loaded.study.scene, scratch[worker]);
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
  loaded.labels = fs::exists(labels_path) ? LoadLabels(labels_path, loaded.study)
                                          : DefaultLabels(loaded.study);
  return loaded;
}

void SaveStudy(const Study& study, const Labels& labels, const fs::path& dir) {
  if (!(study.frame_rate > 0.0) || !std::isfinite(study.frame_rate))
    throw std::invalid_argument("SaveStudy: frame_rate must be positive");
  // The manifest, laid out for reading and diffing: one line per scene
  // object and per trial.
  auto str = [](const std::string& v) { return ordered_json(v).dump(); };
  std::vector<const Trial*> trials;
  std::string m = "{\n";
  m += fmt::format("  \"format\": \"{}\",\n", kFormatName);
  m += fmt::format("  \"schema_version\": {},\n", kStudySchemaVersion);
  m += fmt::format("  \"name\": {},\n", str(study.name));
  m += fmt::format("  \"frame_rate\": {},\n", ordered_json(study.frame_rate).dump());
  const ordered_json scene_json = ordered_json::parse(scene::SceneToJson(study.scene).dump());
  m += "  \"scene\": {";
  for (const auto& [key, value] : scene_json.items())
    if (key != "objects") m += fmt::format("\"{}\": {}, ", key, value.dump());
  m += "\"objects\": [";
  const ordered_json& scene_objects = scene_json.at("objects");
  for (std::size_t i = 0; i < scene_objects.size(); ++i)
    m += (i ? ",\n    " : "\n    ") + scene_objects[i].dump();
  m += "\n  ]},\n  \"participants\": [";
  for (std::size_t p = 0; p < study.participants.size(); ++p) {
    const Participant& part = study.participants[p];
    m += fmt::format("{}\n    {{\"id\": {}, \"blocks\": [", p ? "," : "", str(part.id));
    for (std::size_t bi = 0; bi < part.blocks.size(); ++bi) {
      const Block& block = part.blocks[bi];
      m += fmt::format("{}\n      {{\"type\": \"{}\", \"trials\": [", bi ? "," : "", ToString(block.type));
      for (std::size_t ti = 0; ti < block.trials.size(); ++ti) {
        const Trial& t = block.trials[ti];
        if (!UsableAsFileName(t.info.id))
          throw std::invalid_argument(
              fmt::format("SaveStudy: trial id '{}' cannot be used as a file name", t.info.id));
        const std::string base = "trials/" + t.info.id + "/";
        const ordered_json tj{{"id", t.info.id},
                              {"index", t.info.index},
                              {"pick_target", t.info.pick_target},
                              {"place_target", t.info.place_target},
                              {"cue_color", t.info.cue_color},
                              {"start_time", t.time.empty() ? 0.0 : t.time.front()},
                              {"frames", t.FrameCount()},
                              {"streams",
                               {{"gaze", base + "gaze.csv"},
                                {"head", base + "head.csv"},
                                {"hands", base + "hands.csv"},
                                {"objects", base + "objects.csv"}}}};
        m += (ti ? ",\n        " : "\n        ") + tj.dump();
        trials.push_back(&t);
      }
      m += "\n      ]}";
    }
    m += "\n    ]}";
  }
  m += "\n  ]\n}\n";

  fs::create_directories(dir / "trials");
  // Every file is fsynced (WriteFileAtomically): more writers than cores
  // overlap the waits on the disk.
  std::vector<std::string> buffers(std::max(DefaultThreadCount(), 8u));
  ParallelFor(trials.size(), static_cast<unsigned>(buffers.size()),
              [&](std::size_t i, unsigned worker) {
                WriteTrial(*trials[i], dir / "trials" / trials[i]->info.id, buffers[worker]);
              });
  SaveLabels(labels, dir / kLabelsFileName);
  // Last, so that a reader never sees a manifest whose streams are not yet written.
  WriteFileAtomically(dir / kManifestFileName, m);
}

Labels LoadLabels(const fs::path& path, const Study& study) {
  const std::string file = path.string();
  std::string text;
  ReadWholeFile(path, text);
  const CsvHeader csv_header = ReadCsvHeader(file, text);
  const std::vector<std::string_view>& header = csv_header.names;
  static constexpr const char* kColumns[6] = {"trial", "hand", "phase", "start", "end", "target"};
  std::size_t col_of[6];
  std::fill(std::begin(col_of), std::end(col_of), std::size_t(-1));
  for (std::size_t c = 0; c < header.size(); ++c) {
    const auto it = std::find(std::begin(kColumns), std::end(kColumns), header[c]);
    if (it == std::end(kColumns))
      throw InputError(file, 1, c + 1, std::string(header[c]),
                       fmt::format("unknown column '{}' (expected trial, hand, phase, start, end, "
                                   "target)", header[c]));
    std::size_t& slot = col_of[it - std::begin(kColumns)];
    if (slot != std::size_t(-1))
      throw InputError(file, 1, c + 1, std::string(header[c]),
                       fmt::format("duplicate column '{}'", header[c]));
    slot = c;
  }
  for (int k = 0; k < 6; ++k)
    if (col_of[k] == std::size_t(-1))
      throw InputError(file, 1, 0, kColumns[k], fmt::format("missing column '{}'", kColumns[k]));

  std::unordered_map<std::string_view, const Trial*> trials;
  for (const Participant& p : study.participants)
    for (const Block& b : p.blocks)
      for (const Trial& t : b.trials) trials.emplace(t.info.id, &t);

  Labels labels;
  CsvRows rows(file, text, csv_header.body, header.size());
  std::vector<std::string_view> cells;
  while (rows.Next(cells)) {
    const std::size_t line = rows.line();
    auto cell = [&](int k) { return TrimCell(cells[col_of[k]]); };
    auto fail = [&](int k, const std::string& problem) {
      throw InputError(file, line, col_of[k] + 1, kColumns[k], problem);
    };
    Segment s;
    s.trial = std::string(cell(0));
    const auto trial_it = trials.find(s.trial);
    if (trial_it == trials.end()) fail(0, fmt::format("no trial '{}' in the study", s.trial));
    const Trial& trial = *trial_it->second;
    const auto hand = ParseHand(cell(1));
    if (!hand) fail(1, fmt::format("unknown hand '{}' (expected left or right)", cell(1)));
    s.hand = *hand;
    const auto phase = ParsePhase(cell(2));
    if (!phase) fail(2, fmt::format("unknown phase '{}' (expected pick or place)", cell(2)));
    s.phase = *phase;
    for (int k : {3, 4}) {
      double v = 0.0;
      const CellParse parsed = ParseNumberCell(cell(k), v);
      if (parsed != CellParse::kOk) fail(k, DescribeCellProblem(parsed, cell(k)));
      (k == 3 ? s.start : s.end) = v;
    }
    s.target = std::string(cell(5));
    if (!IsValidTarget(study.scene, s.target, s.hand, s.phase))
      fail(5, fmt::format("unknown target '{}' (expected {})", s.target,
                          s.phase == Phase::kPick
                              ? "a pickable object of the scene"
                              : "a placeable object of the scene or the other hand's gripper"));
    constexpr double kTolerance = 1e-6;  // s: the printed precision
    if (s.start < trial.time.front() - kTolerance)
      fail(3, fmt::format("start {} is before the trial's first frame at {} s", s.start,
                          trial.time.front()));
    if (s.end > trial.time.back() + kTolerance)
      fail(4, fmt::format("end {} is after the trial's last frame at {} s", s.end,
                          trial.time.back()));
    if (!(s.start < s.end))
      fail(4, fmt::format("end {} is not after start {} (a segment needs start < end)", s.end,
                          s.start));
    labels.push_back(std::move(s));
  }
  return labels;
}

void SaveLabels(const Labels& labels, const fs::path& file) {
  std::string out = "trial,hand,phase,start,end,target\n";
  for (const Segment& s : labels) {
    if (!UsableAsFileName(s.trial) || s.target.find_first_of(",\"\n\r") != std::string::npos ||
        !std::isfinite(s.start) || !std::isfinite(s.end)) {
      throw std::invalid_argument(
          fmt::format("SaveLabels: segment of trial '{}' cannot be written as CSV", s.trial));
    }
    out += s.trial;
    (out += ',') += ToString(s.hand);
    (out += ',') += ToString(s.phase);
    out += ',';
    AppendDecimal(out, s.start);
    out += ',';
    AppendDecimal(out, s.end);
    (out += ',') += s.target;
    out += '\n';
  }
  WriteFileAtomically(file, out);
}

}  // namespace intentscope::study
