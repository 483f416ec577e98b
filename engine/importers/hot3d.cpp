#include "engine/importers/hot3d.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "engine/common/input_error.h"
#include "engine/common/json_file.h"
#include "engine/common/read_file.h"
#include "engine/importers/aligned_streams.h"
#include "engine/importers/aria.h"
#include "engine/importers/mesh_bounds.h"
#include "engine/importers/source_table.h"
#include "engine/study/study_files.h"

namespace intentscope::importers {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Cancelled {};

// A pose stream in HOT3D's world and clock (ns).
struct RawPoses {
  std::string file;
  std::vector<std::int64_t> ns;
  std::vector<scene::Pose> pose;
  StreamSummary summary;
};

struct RawHand {
  std::vector<std::int64_t> ns;
  std::vector<std::uint8_t> valid;
  std::vector<scene::Pose> pose;
  StreamSummary summary;
};

struct RawGaze {
  std::vector<std::int64_t> device_ns;
  std::vector<std::size_t> lines;
  std::vector<std::uint8_t> valid;
  std::vector<Eigen::Vector3d> origin_cpf, direction_cpf;
  StreamSummary summary;
  std::size_t time_column = 0;
  std::string time_name;
};

void AddDrop(StreamSummary& s, const std::string& reason, std::size_t line) {
  for (DroppedRows& d : s.dropped)
    if (d.reason == reason) {
      ++d.rows;
      return;
    }
  s.dropped.push_back({reason, 1, line});
}

void Finish(StreamSummary& s) {
  s.used = s.rows;
  for (const DroppedRows& d : s.dropped) s.used -= d.rows;
}

std::int64_t Ns(double v) { return static_cast<std::int64_t>(std::llround(v)); }

Eigen::Quaterniond CheckedQuaternion(const Eigen::Quaterniond& q, double tolerance, const std::string& file,
                                     std::size_t line, std::size_t column, const std::string& field) {
  const double norm = q.norm();
  if (!std::isfinite(norm) || std::abs(norm - 1.0) > tolerance)
    throw InputError(file, line, column, field,
                     fmt::format("quaternion norm {:.6g} is not 1 within {:g}", norm, tolerance));
  return Eigen::Quaterniond(q.coeffs() / norm);
}

// headset_trajectory.csv / dynamic_objects.csv: object_uid, timestamp[ns],
// t_wo_x[m] … q_wo_z; rows grouped by uid in order of first appearance.
std::vector<std::pair<std::string, RawPoses>> ReadPoseCsv(const fs::path& path, const std::string& stream_prefix,
                                                          double tolerance) {
  SourceTable t(path.string());
  const std::string f = "the HOT3D pose file format";
  const std::size_t uid = t.Require("object_uid", f), ts = t.Require("timestamp[ns]", f);
  std::array<std::size_t, 7> c{};
  const char* names[7] = {"t_wo_x[m]", "t_wo_y[m]", "t_wo_z[m]", "q_wo_w", "q_wo_x", "q_wo_y", "q_wo_z"};
  for (int k = 0; k < 7; ++k) c[static_cast<std::size_t>(k)] = t.Require(names[k], f);
  t.Parse();
  std::vector<std::pair<std::string, RawPoses>> out;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const double uid_value = t.At(r, uid);
    if (!std::isfinite(uid_value))
      throw InputError(t.file(), t.Line(r), t.Column(uid), "object_uid", "empty object_uid (expected a number)");
    const std::string id = fmt::format("{}", Ns(uid_value));
    auto it = std::find_if(out.begin(), out.end(), [&](const auto& p) { return p.first == id; });
    if (it == out.end()) {
      out.emplace_back(id, RawPoses{});
      it = out.end() - 1;
      it->second.file = t.file();
      it->second.summary.stream = stream_prefix.empty() ? std::string("head") : stream_prefix + id;
      it->second.summary.file = t.file();
    }
    RawPoses& p = it->second;
    ++p.summary.rows;
    const double time = t.At(r, ts);
    if (!std::isfinite(time))
      throw InputError(t.file(), t.Line(r), t.Column(ts), "timestamp[ns]", "empty time cell (expected a number)");
    const std::int64_t ns = Ns(time);
    if (!p.ns.empty() && ns < p.ns.back())
      throw InputError(t.file(), t.Line(r), t.Column(ts), "timestamp[ns]",
                       fmt::format("time goes backwards for object {}: {} ns after {} ns", id, ns, p.ns.back()));
    if (!p.ns.empty() && ns == p.ns.back()) {
      AddDrop(p.summary, "duplicate time", t.Line(r));
      continue;
    }
    Eigen::Vector3d pos(t.At(r, c[0]), t.At(r, c[1]), t.At(r, c[2]));
    Eigen::Quaterniond q(t.At(r, c[3]), t.At(r, c[4]), t.At(r, c[5]), t.At(r, c[6]));
    if (!pos.allFinite() || !q.coeffs().allFinite()) {
      AddDrop(p.summary, "empty cells (no pose)", t.Line(r));
      continue;
    }
    p.ns.push_back(ns);
    p.pose.push_back({pos, CheckedQuaternion(q, tolerance, t.file(), t.Line(r), t.Column(c[3]), "q_wo_w")});
  }
  for (auto& [id, p] : out) {
    Finish(p.summary);
    if (p.ns.empty()) throw InputError(t.file(), 0, 0, "", fmt::format("no usable pose of object {}", id));
  }
  if (out.empty()) throw InputError(t.file(), 0, 0, "", "no rows");
  return out;
}

std::array<RawHand, 2> ReadHands(const fs::path& path, double tolerance) {
  std::string all;
  ReadRegularFile(path, all, kMaxTableFileBytes);
  std::array<RawHand, 2> hands;
  for (Hand h : kBothHands) {
    hands[Index(h)].summary.stream = fmt::format("hand {}", ToString(h));
    hands[Index(h)].summary.file = path.string();
  }
  std::size_t line = 0;
  for (std::size_t pos = 0; pos < all.size();) {
    const std::size_t eol = std::min(all.find('\n', pos), all.size());
    const std::string_view text(all.data() + pos, eol - pos);
    pos = eol + 1;
    ++line;
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    json j;
    try {
      j = ParseJson(text, path.string());
    } catch (const InputError& e) {  // the line's own line 1 is the file's `line`
      throw InputError(path.string(), line, e.column(), e.field(), e.problem());
    }
    auto fail = [&](const std::string& field, const std::string& problem) -> void {
      throw InputError(path.string(), line, 0, field, problem);
    };
    if (!j.is_object() || !j.contains("timestamp_ns") || !j["timestamp_ns"].is_number())
      fail("timestamp_ns", "missing or non-numeric timestamp_ns");
    const std::int64_t ns = j["timestamp_ns"].get<std::int64_t>();
    const json& poses = j.contains("hand_poses") ? j["hand_poses"] : json::object();
    if (!poses.is_object()) fail("hand_poses", "expected an object");
    for (Hand h : kBothHands) {
      RawHand& hand = hands[Index(h)];
      ++hand.summary.rows;
      if (!hand.ns.empty() && ns < hand.ns.back())
        fail("timestamp_ns", fmt::format("time goes backwards: {} ns after {} ns", ns, hand.ns.back()));
      if (!hand.ns.empty() && ns == hand.ns.back()) {
        AddDrop(hand.summary, "duplicate time", line);
        continue;
      }
      const std::string key = h == Hand::kLeft ? "0" : "1";  // HOT3D: LEFT_HAND_INDEX = 0
      scene::Pose pose;
      bool valid = false;
      if (poses.contains(key)) {
        const std::string field = "hand_poses." + key + ".wrist_xform";
        const json& x = poses[key].contains("wrist_xform") ? poses[key]["wrist_xform"] : json();
        if (!x.is_object() || !x.contains("t_xyz") || !x.contains("q_wxyz") || !x["t_xyz"].is_array() ||
            x["t_xyz"].size() != 3 || !x["q_wxyz"].is_array() || x["q_wxyz"].size() != 4)
          fail(field, "expected {\"t_xyz\": [x, y, z], \"q_wxyz\": [w, x, y, z]}");
        for (int k = 0; k < 3; ++k) pose.position[k] = x["t_xyz"][static_cast<std::size_t>(k)].get<double>();
        const auto& q = x["q_wxyz"];
        pose.orientation = CheckedQuaternion(
            Eigen::Quaterniond(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(), q[3].get<double>()),
            tolerance, path.string(), line, 0, field + ".q_wxyz");
        valid = pose.position.allFinite();
      }
      hand.ns.push_back(ns);
      hand.valid.push_back(valid);
      hand.pose.push_back(pose);
      if (!valid) ++hand.summary.invalid;
    }
  }
  for (RawHand& hand : hands) {
    Finish(hand.summary);
    // Invalid samples keep the last valid pose (the first before any).
    const auto first = std::find(hand.valid.begin(), hand.valid.end(), std::uint8_t{1});
    if (first == hand.valid.end()) continue;
    scene::Pose last = hand.pose[static_cast<std::size_t>(first - hand.valid.begin())];
    for (std::size_t k = 0; k < hand.pose.size(); ++k) {
      if (hand.valid[k])
        last = hand.pose[k];
      else
        hand.pose[k] = last;
    }
  }
  if (hands[0].ns.empty()) throw InputError(path.string(), 0, 0, "", "no hand poses");
  return hands;
}

RawGaze ReadGaze(const fs::path& path) {
  SourceTable t(path.string());
  const std::string f = "the MPS eye gaze format";
  RawGaze g;
  g.summary.stream = "gaze";
  g.summary.file = t.file();
  const std::size_t ts = t.Require("tracking_timestamp_us", f);
  const std::size_t yl = t.Require("left_yaw_rads_cpf", f), yr = t.Require("right_yaw_rads_cpf", f),
                    pitch = t.Require("pitch_rads_cpf", f);
  std::array<std::size_t, 6> eyes{};
  const char* eye_names[6] = {"tx_left_eye_cpf",  "ty_left_eye_cpf",  "tz_left_eye_cpf",
                              "tx_right_eye_cpf", "ty_right_eye_cpf", "tz_right_eye_cpf"};
  for (int k = 0; k < 6; ++k) eyes[static_cast<std::size_t>(k)] = t.Require(eye_names[k], f);
  t.Parse();
  g.time_column = t.Column(ts);
  g.time_name = "tracking_timestamp_us";
  for (std::size_t r = 0; r < t.rows(); ++r) {
    ++g.summary.rows;
    const double us = t.At(r, ts);
    if (!std::isfinite(us))
      throw InputError(t.file(), t.Line(r), t.Column(ts), g.time_name, "empty time cell (expected a number)");
    const std::int64_t ns = Ns(us) * 1000;
    if (!g.device_ns.empty() && ns < g.device_ns.back())
      throw InputError(t.file(), t.Line(r), t.Column(ts), g.time_name,
                       fmt::format("time goes backwards: {} µs after {} µs", ns / 1000, g.device_ns.back() / 1000));
    if (!g.device_ns.empty() && ns == g.device_ns.back()) {
      AddDrop(g.summary, "duplicate time", t.Line(r));
      continue;
    }
    const double a = t.At(r, yl), b = t.At(r, yr), p = t.At(r, pitch);
    Eigen::Vector3d left(t.At(r, eyes[0]), t.At(r, eyes[1]), t.At(r, eyes[2]));
    Eigen::Vector3d right(t.At(r, eyes[3]), t.At(r, eyes[4]), t.At(r, eyes[5]));
    const Eigen::Vector3d origin =
        left.allFinite() && right.allFinite() ? Eigen::Vector3d(0.5 * (left + right)) : Eigen::Vector3d::Zero();
    const Eigen::Vector3d d = aria::CpfGazeDirection(a, b, p);
    const bool valid = d.allFinite();
    g.device_ns.push_back(ns);
    g.lines.push_back(t.Line(r));
    g.valid.push_back(valid);
    g.origin_cpf.push_back(origin);
    g.direction_cpf.push_back(valid ? d : Eigen::Vector3d::UnitZ());
    if (!valid) ++g.summary.invalid;
  }
  Finish(g.summary);
  if (g.device_ns.empty()) throw InputError(t.file(), 0, 0, "", "no gaze samples");
  return g;
}

aria::ClockOffset DeriveOffset(const fs::path& closed_loop, const RawPoses& headset, double tolerance) {
  SourceTable t(closed_loop.string());
  const std::string f = "the MPS closed-loop trajectory format";
  const std::size_t ts = t.Require("tracking_timestamp_us", f), x = t.Require("tx_world_device", f),
                    y = t.Require("ty_world_device", f), z = t.Require("tz_world_device", f);
  t.Parse();
  std::vector<std::int64_t> us;
  std::vector<Eigen::Vector3d> positions;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const Eigen::Vector3d p(t.At(r, x), t.At(r, y), t.At(r, z));
    if (!std::isfinite(t.At(r, ts)) || !p.allFinite()) continue;
    us.push_back(Ns(t.At(r, ts)));
    positions.push_back(p);
  }
  std::vector<Eigen::Vector3d> gt;
  for (const scene::Pose& p : headset.pose) gt.push_back(p.position);
  const auto offset = aria::DeriveClockOffset(headset.ns, gt, us, positions, tolerance);
  if (!offset) {
    throw InputError(t.file(), 0, 0, "clock_offset_ns",
                     fmt::format("cannot derive the clock offset: fewer than half of the {} headset poses occur in "
                                 "the closed-loop trajectory (within {} m). This works where the closed-loop file "
                                 "holds the ground-truth poses (the HOT3D test excerpt); otherwise give the offset "
                                 "(device_time_ns − timecode_ns)",
                                 headset.ns.size(), tolerance));
  }
  return *offset;
}

std::string SceneId(std::string name) {
  for (char& ch : name)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.')) ch = '_';
  return name.empty() ? std::string("object") : name;
}

struct SourceObject {
  std::string uid, name, id;
  RawPoses* raw = nullptr;
  std::optional<Eigen::Vector3d> size;               // box, m
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // box centre in the object frame
  std::string box;                                   // "mesh <file>", "option", "none"
  std::vector<scene::Pose> frames;                   // centre poses on the frame timeline, study frame
  double moved = 0.0;
  bool pickable = false;
};

std::string_view SubtypeName(AriaSubtype s) { return s == AriaSubtype::kDvtS ? "DVT-S" : "DVT-L"; }

}  // namespace

void CheckHot3dOptions(const Hot3dOptions& o) {
  auto bad = [](const char* field, const std::string& problem) { throw InputError("<options>", 0, 0, field, problem); };
  if (!(o.frame_rate >= 1.0 && o.frame_rate <= 10000.0))
    bad("frame_rate", fmt::format("expected 1–10000 Hz, got {}", o.frame_rate));
  if (!(o.quaternion_tolerance > 0.0 && o.quaternion_tolerance < 1.0))
    bad("quaternion_tolerance", "expected a value in (0, 1)");
  if (!(o.clock_match_tolerance >= 0.0)) bad("clock_match_tolerance", "expected a value ≥ 0 m");
  if (!(o.gaze_time_tolerance >= 0.0) || !std::isfinite(o.gaze_time_tolerance))
    bad("gaze_time_tolerance", "expected a value ≥ 0 s");
  if (!(o.moved_distance >= 0.0)) bad("moved_distance", "expected a value ≥ 0 m");
  if (!(o.hand_box.array() > 0.0).all() || !o.hand_box.allFinite()) bad("hand_box", "expected three sizes > 0 m");
  for (const auto& [name, size] : o.object_boxes)
    if (!(size.array() > 0.0).all() || !size.allFinite())
      bad("object_boxes", fmt::format("box of '{}': expected three sizes > 0 m", name));
  if (o.default_object_box && !(o.default_object_box->array() > 0.0).all())
    bad("default_object_box", "expected three sizes > 0 m");
  for (const PlaceRegion& r : o.place_regions)
    if (r.id.empty() || !(r.size.array() > 0.0).all() || !r.size.allFinite() || !r.pose.position.allFinite())
      bad("place_regions", fmt::format("region '{}': expected a name, a finite centre and three sizes > 0 m", r.id));
}

ImportedStudy ReadHot3d(const fs::path& recording, const Hot3dOptions& options, const ImportProgress& progress,
                        const std::atomic<bool>* cancel) {
  CheckHot3dOptions(options);
  constexpr std::size_t kSteps = 8;
  std::size_t step = 0;
  auto next = [&](const char* stage) {
    if (cancel != nullptr && cancel->load()) throw Cancelled{};
    if (progress) progress(step++, kSteps, stage);
  };
  ImportedStudy out;
  ImportSummary& summary = out.summary;
  summary.format = "hot3d";
  summary.source = fs::absolute(recording);
  try {
    next("reading");
    if (!fs::is_directory(recording))
      throw InputError(recording.string(), 0, 0, "", "not a folder (expected a HOT3D recording folder)");
    // metadata.json: participant and recording name.
    std::string participant = "P", trial_id = recording.filename().string();
    if (trial_id.empty()) trial_id = recording.parent_path().filename().string();
    const fs::path metadata = recording / "metadata.json";
    if (fs::exists(metadata)) {
      const json m = ReadJsonFile(metadata);
      if (m.contains("participant_id") && m.at("participant_id").is_string()) participant = m.at("participant_id");
      if (m.contains("recording_name") && m.at("recording_name").is_string()) trial_id = m.at("recording_name");
      out.sources.push_back(metadata);
    }
    if (!study::detail::UsableAsFileName(trial_id)) trial_id = "recording";
    if (participant.empty()) participant = "P";

    const fs::path headset_file = recording / "headset_trajectory.csv";
    auto headset_list = ReadPoseCsv(headset_file, "", options.quaternion_tolerance);
    RawPoses headset = std::move(headset_list.front().second);
    headset.summary.stream = "head";
    out.sources.push_back(headset_file);
    next("reading");
    const fs::path objects_file = recording / "dynamic_objects.csv";
    auto raw_objects = ReadPoseCsv(objects_file, "object ", options.quaternion_tolerance);
    out.sources.push_back(objects_file);
    next("reading");
    const fs::path hands_file = recording / "umetrack_hand_pose_trajectory.jsonl";
    std::array<RawHand, 2> raw_hands = ReadHands(hands_file, options.quaternion_tolerance);
    out.sources.push_back(hands_file);
    next("reading");
    const fs::path personalized = recording / "mps" / "eye_gaze" / "personalized_eye_gaze.csv";
    const fs::path general = recording / "mps" / "eye_gaze" / "general_eye_gaze.csv";
    fs::path gaze_file;
    switch (options.gaze) {
      case GazeModel::kAuto:
        gaze_file = fs::exists(personalized) ? personalized : general;
        break;
      case GazeModel::kPersonalized:
        gaze_file = personalized;
        break;
      case GazeModel::kGeneral:
        gaze_file = general;
        break;
    }
    if (!fs::exists(gaze_file))
      throw InputError(
          gaze_file.string(), 0, 0, "gaze",
          "no MPS eye gaze file (expected mps/eye_gaze/personalized_eye_gaze.csv or general_eye_gaze.csv)");
    RawGaze raw_gaze = ReadGaze(gaze_file);
    out.sources.push_back(gaze_file);
    summary.notes.push_back(fmt::format("gaze: MPS {} eye gaze ({})",
                                        gaze_file == personalized ? "personalized" : "general",
                                        gaze_file.filename().string()));

    // The clocks: MPS device time → HOT3D's time code.
    std::int64_t offset_ns = 0;
    if (options.clock_offset_ns) {
      offset_ns = *options.clock_offset_ns;
      summary.notes.push_back(fmt::format("clock offset {} ns (device − time code), as given", offset_ns));
    } else {
      const fs::path closed_loop = recording / "mps" / "slam" / "closed_loop_trajectory.csv";
      if (!fs::exists(closed_loop))
        throw InputError(closed_loop.string(), 0, 0, "clock_offset_ns",
                         "no closed-loop trajectory to derive the clock offset from; give the offset");
      const aria::ClockOffset o = DeriveOffset(closed_loop, headset, options.clock_match_tolerance);
      offset_ns = o.offset_ns;
      out.sources.push_back(closed_loop);
      summary.notes.push_back(
          fmt::format("clock offset {} ns (device − time code), derived from {} of {} headset poses "
                      "found in the closed-loop trajectory (spread {:.2f} ms)",
                      offset_ns, o.matched, o.poses, o.spread * 1e3));
    }
    next("reading");

    // Objects: names and mesh boxes.
    fs::path library = options.object_library;
    if (library.empty()) {
      for (const fs::path& candidate :
           {recording / ".." / ".." / "object_library", recording / ".." / "object_library"})
        if (fs::is_directory(candidate)) {
          library = candidate.lexically_normal();
          break;
        }
    }
    std::map<std::string, std::string> names;
    if (!library.empty() && fs::exists(library / "instance.json")) {
      const json inst = ReadJsonFile(library / "instance.json");
      for (const auto& [uid, v] : inst.items())
        if (v.is_object() && v.contains("instance_name") && v.at("instance_name").is_string())
          names[uid] = v.at("instance_name");
      out.sources.push_back(library / "instance.json");
    }
    std::vector<SourceObject> objects;
    std::set<std::string> ids = {"hand_left", "hand_right"};
    for (auto& [uid, raw] : raw_objects) {
      SourceObject o;
      o.uid = uid;
      o.name = names.count(uid) ? names[uid] : uid;
      o.id = SceneId(o.name);
      if (!ids.insert(o.id).second) o.id = SceneId(o.name + "_" + uid);
      ids.insert(o.id);
      o.raw = &raw;
      raw.summary.stream = "object " + o.id;
      const fs::path mesh = library.empty() ? fs::path() : library / (uid + ".glb");
      if (!mesh.empty() && fs::exists(mesh)) {
        const MeshBounds b = ReadMeshBounds(mesh);
        o.size = b.Size();
        o.centre = b.Centre();
        o.box = "mesh " + mesh.filename().string();
        out.sources.push_back(mesh);
      } else if (const auto it = options.object_boxes.find(o.name); it != options.object_boxes.end()) {
        o.size = it->second;
        o.box = "option";
      } else if (options.default_object_box) {
        o.size = *options.default_object_box;
        o.box = "option";
      } else {
        o.box = "none";
      }
      objects.push_back(std::move(o));
    }
    auto known = [&](const std::string& name) {
      return std::any_of(objects.begin(), objects.end(), [&](const SourceObject& o) { return o.name == name; });
    };
    std::vector<std::string> all_names;
    for (const SourceObject& o : objects) all_names.push_back(o.name);
    for (const auto& [name, size] : options.object_boxes)
      if (!known(name))
        throw InputError(
            "<options>", 0, 0, "object_boxes",
            fmt::format("no object '{}' in the recording (its objects: {})", name, fmt::join(all_names, ", ")));
    for (const std::string& name : options.pickable)
      if (!known(name))
        throw InputError(
            "<options>", 0, 0, "pickable",
            fmt::format("no object '{}' in the recording (its objects: {})", name, fmt::join(all_names, ", ")));
    for (const PlaceRegion& r : options.place_regions)
      if (!ids.insert(SceneId(r.id)).second || SceneId(r.id) != r.id)
        throw InputError("<options>", 0, 0, "place_regions",
                         fmt::format("region name '{}' is taken by an object or another region, or is not a plain "
                                     "name (letters, digits, _ - .)",
                                     r.id));
    next("aligning");

    // The frame timeline: where every ground-truth stream has samples.
    std::int64_t t0 = headset.ns.front(), t1 = headset.ns.back();
    for (const RawHand& h : raw_hands) {
      t0 = std::max(t0, h.ns.front());
      t1 = std::min(t1, h.ns.back());
    }
    for (const auto& [uid, raw] : raw_objects) {
      t0 = std::max(t0, raw.ns.front());
      t1 = std::min(t1, raw.ns.back());
    }
    if (t1 < t0) throw InputError(recording.string(), 0, 0, "", "the ground-truth streams do not overlap in time");
    auto seconds = [&](std::int64_t ns) { return static_cast<double>(ns - t0) * 1e-9; };

    // HOT3D world → study frame.
    const Eigen::Isometry3d device_from_cpf = aria::DeviceFromCpf(options.device);
    const Eigen::Matrix3d cpf_from_head = aria::CpfFromHead();
    Eigen::Isometry3d study_from_world = Eigen::Isometry3d::Identity();
    if (options.world == WorldFrame::kAligned) {
      Eigen::Vector3d forward = Eigen::Vector3d::Zero(), eye = Eigen::Vector3d::Zero();
      for (const scene::Pose& p : headset.pose) {
        const Eigen::Isometry3d world_cpf = p.ToIsometry() * device_from_cpf;
        forward += world_cpf.linear() * Eigen::Vector3d::UnitZ();
        eye += world_cpf.translation();
      }
      eye /= static_cast<double>(headset.pose.size());
      const double yaw = std::numbers::pi / 2 - std::atan2(forward.y(), forward.x());
      double floor_z = std::numeric_limits<double>::infinity();
      for (const SourceObject& o : objects) {
        const scene::Pose& p = o.raw->pose.front();
        if (!o.size) {
          floor_z = std::min(floor_z, p.position.z());
          continue;
        }
        for (int corner = 0; corner < 8; ++corner) {
          Eigen::Vector3d local = o.centre;
          for (int k = 0; k < 3; ++k) local[k] += ((corner >> k) & 1 ? 0.5 : -0.5) * (*o.size)[k];
          floor_z = std::min(floor_z, (p.orientation * local + p.position).z());
        }
      }
      if (!std::isfinite(floor_z)) floor_z = 0.0;
      const Eigen::Vector3d origin(eye.x(), eye.y(), floor_z);
      study_from_world = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(-origin);
      summary.notes.push_back(fmt::format(
          "world: HOT3D's turned {:.1f}° about z (the wearer faces +y) and moved by ({:.3f}, {:.3f}, {:.3f}) m (the "
          "mean eye position above the origin, the lowest object bottom at z = 0)",
          yaw * 180.0 / std::numbers::pi, -origin.x(), -origin.y(), -origin.z()));
    } else {
      summary.notes.push_back("world: HOT3D's, unchanged (z up)");
    }
    const Eigen::Quaterniond world_rotation(study_from_world.linear());
    auto to_study = [&](const scene::Pose& p) {
      return scene::Pose{study_from_world * p.position, world_rotation * p.orientation};
    };
    summary.notes.push_back(fmt::format("CPF → device: CAD values of Aria {}", SubtypeName(options.device)));

    study::Study& s = out.study;
    s.name = "HOT3D " + trial_id;
    s.frame_rate = options.frame_rate;
    study::Trial trial;
    trial.info.id = trial_id;
    trial.info.participant = participant;
    trial.time = detail::FrameTimes(0.0, seconds(t1), options.frame_rate);
    const std::size_t n = trial.FrameCount();

    // Head: the CPF with the study's head axes.
    detail::PoseSamples head;
    for (std::size_t k = 0; k < headset.ns.size(); ++k) {
      const Eigen::Isometry3d world_cpf = headset.pose[k].ToIsometry() * device_from_cpf;
      scene::Pose p{world_cpf.translation(), Eigen::Quaterniond(world_cpf.linear() * cpf_from_head).normalized()};
      head.t.push_back(seconds(headset.ns[k]));
      head.pose.push_back(to_study(p));
    }
    detail::AlignHead(head, trial);

    // Gaze: CPF ray → world at the headset pose of its time.
    detail::PoseSamples device;  // T_world_device in HOT3D's world, trial time
    for (std::size_t k = 0; k < headset.ns.size(); ++k) {
      device.t.push_back(seconds(headset.ns[k]));
      device.pose.push_back(headset.pose[k]);
    }
    detail::GazeSamples gaze;
    const double head_first = device.t.front(), head_last = device.t.back();
    for (std::size_t k = 0; k < raw_gaze.device_ns.size(); ++k) {
      const double t = seconds(raw_gaze.device_ns[k] - offset_ns);
      if (t < head_first - options.gaze_time_tolerance || t > head_last + options.gaze_time_tolerance) {
        throw InputError(
            gaze_file.string(), raw_gaze.lines[k], raw_gaze.time_column, raw_gaze.time_name,
            fmt::format("gaze sample at {:.6f} s (time code) is outside the headset trajectory's time range "
                        "{:.6f}–{:.6f} s (tolerance {} s): check the clock offset",
                        static_cast<double>(t0) * 1e-9 + t, static_cast<double>(t0) * 1e-9 + head_first,
                        static_cast<double>(t0) * 1e-9 + head_last, options.gaze_time_tolerance));
      }
      const Eigen::Isometry3d world_cpf = detail::PoseAt(device, t).ToIsometry() * device_from_cpf;
      gaze.t.push_back(t);
      gaze.valid.push_back(raw_gaze.valid[k]);
      gaze.origin.push_back(study_from_world * (world_cpf * raw_gaze.origin_cpf[k]));
      gaze.direction.push_back(study_from_world.linear() * (world_cpf.linear() * raw_gaze.direction_cpf[k]));
    }
    detail::AlignGaze(gaze, trial);

    // Hands: the wrists.
    for (Hand h : kBothHands) {
      const RawHand& raw = raw_hands[Index(h)];
      detail::HandSamples hs;
      for (std::size_t k = 0; k < raw.ns.size(); ++k) {
        hs.t.push_back(seconds(raw.ns[k]));
        hs.valid.push_back(raw.valid[k]);
        hs.trigger.push_back(0);
        hs.pose.push_back(to_study(raw.pose[k]));
      }
      detail::AlignHand(hs, h, trial);
    }

    // Objects: box-centre poses on the frame timeline.
    {
      std::vector<detail::PoseSamples> tracks;
      study::Trial scratch;
      scratch.time = trial.time;
      for (SourceObject& o : objects) {
        detail::PoseSamples ps;
        for (std::size_t k = 0; k < o.raw->ns.size(); ++k) {
          const scene::Pose& p = o.raw->pose[k];
          ps.t.push_back(seconds(o.raw->ns[k]));
          ps.pose.push_back(to_study({p.position + p.orientation * o.centre, p.orientation}));
        }
        tracks.push_back(std::move(ps));
        scratch.object_ids.push_back(o.id);
      }
      detail::AlignObjects(tracks, scratch);
      for (std::size_t k = 0; k < objects.size(); ++k) {
        SourceObject& o = objects[k];
        o.frames.resize(n);
        for (std::size_t i = 0; i < n; ++i) o.frames[i] = scratch.ObjectPose(i, k);
        for (const scene::Pose& p : o.frames)
          o.moved = std::max(o.moved, (p.position - o.frames.front().position).norm());
        o.pickable = options.pickable.empty() ? o.moved > options.moved_distance
                                              : std::find(options.pickable.begin(), options.pickable.end(), o.name) !=
                                                    options.pickable.end();
      }
    }
    next("deriving");

    // The scene: pickables (the moved objects), occluders (the rest),
    // placeables (the regions), the grippers.
    std::vector<scene::SceneObject> scene_objects;
    for (const SourceObject& o : objects) {
      ObjectSummary os{o.id, "", o.box, o.moved, ""};
      if (!o.size) {
        os.role = "skipped";
        os.note = fmt::format("no mesh ({}.glb) and no box option: not in the scene, not an AOI{}", o.uid,
                              o.pickable ? "; it moved: give it a box to label its grasps" : "");
      } else {
        os.role = o.pickable ? "pickable" : "occluder";
        scene::SceneObject so;
        so.id = o.id;
        so.kind = o.pickable ? scene::ObjectKind::kPickable : scene::ObjectKind::kOccluder;
        so.shape = scene::Shape::Box(*o.size);
        so.pose = o.frames.front();
        so.color = o.pickable ? "#d62728" : "#9a9a9a";
        scene_objects.push_back(std::move(so));
      }
      summary.objects.push_back(std::move(os));
    }
    std::vector<PlaceRegion> regions;
    for (const PlaceRegion& r : options.place_regions) {
      PlaceRegion sr{r.id, to_study(r.pose), r.size};
      regions.push_back(sr);
      scene::SceneObject so;
      so.id = r.id;
      so.kind = scene::ObjectKind::kPlaceable;
      so.shape = scene::Shape::Box(r.size);
      so.pose = sr.pose;
      so.color = "#2ca02c";
      scene_objects.push_back(std::move(so));
      summary.objects.push_back({r.id, "placeable", "region", 0.0, ""});
    }
    for (Hand h : kBothHands) {
      scene::SceneObject so;
      so.id = h == Hand::kLeft ? "hand_left" : "hand_right";
      so.kind = scene::ObjectKind::kHand;
      so.hand = h;
      so.shape = scene::Shape::Box(options.hand_box);
      so.pose = trial.hand(h, 0).pose;
      so.color = "#505050";
      scene_objects.push_back(std::move(so));
    }
    s.scene = scene::Scene::Create(s.name, std::move(scene_objects), recording.string());

    // The movable objects' poses: the pickables in the scene.
    for (const SourceObject& o : objects)
      if (o.size && o.pickable) trial.object_ids.push_back(o.id);
    trial.object_poses.reserve(n * trial.object_ids.size());
    for (std::size_t i = 0; i < n; ++i)
      for (const SourceObject& o : objects)
        if (o.size && o.pickable) trial.object_poses.push_back(o.frames[i]);

    // Grasps, trigger and labels, derived.
    std::vector<TrackedObject> tracked;
    for (const SourceObject& o : objects) {
      TrackedObject t;
      t.id = o.id;
      t.poses = o.frames;
      if (o.size) t.half_extents = 0.5 * *o.size;
      // Only what moved is grasped: a static object near a hand is not held.
      t.labelable = o.size.has_value() && o.pickable;
      if (!o.pickable) t.poses.assign(n, o.frames.front());
      tracked.push_back(std::move(t));
    }
    const GraspDerivation derived = DeriveGrasps(trial, tracked, regions, options.grasp);
    for (Hand h : kBothHands)
      for (std::size_t i = 0; i < n; ++i) trial.hands[Index(h)][i].trigger = derived.held[Index(h)][i];
    for (const DerivedGrasp& g : derived.grasps) {
      GraspSummary gs;
      gs.trial = trial_id;
      gs.hand = g.hand;
      gs.object = tracked[g.object].id;
      gs.start = trial.time[g.start];
      gs.release = trial.time[g.release];
      gs.hand_left = trial.time[g.leaves];
      gs.place_target = g.place_target;
      gs.note = g.note;
      if (g.pick) {
        out.labels.push_back(
            {trial_id, g.hand, study::Phase::kPick, trial.time[g.pick->first], trial.time[g.pick->second], gs.object});
        gs.labeled_pick = true;
      }
      if (g.place) {
        out.labels.push_back({trial_id, g.hand, study::Phase::kPlace, trial.time[g.place->first],
                              trial.time[g.place->second], g.place_target});
        gs.labeled_place = true;
      }
      summary.grasps.push_back(std::move(gs));
    }
    for (const std::string& note : derived.notes) summary.notes.push_back(note);
    // The trial's block: the hand of its first grasp (the acting hand of
    // HandChoice::kActing); its targets: those of its first labelable grasp.
    if (!derived.grasps.empty())
      trial.info.block =
          derived.grasps.front().hand == Hand::kLeft ? study::BlockType::kLeft : study::BlockType::kRight;
    for (const DerivedGrasp& g : derived.grasps) {
      if (!tracked[g.object].labelable) continue;
      trial.info.pick_target = tracked[g.object].id;
      trial.info.place_target = g.place_target;
      break;
    }
    summary.labels_derived = true;
    summary.labels_rule = DescribeRule(options.grasp);
    summary.place_intentions = !regions.empty();
    if (regions.empty())
      summary.notes.push_back("no place regions: the scene has no placeables, place intentions are not estimated");

    // Summary of the streams.
    auto add = [&](StreamSummary ss) {
      ss.trial = trial_id;
      summary.streams.push_back(std::move(ss));
    };
    add(raw_gaze.summary);
    add(headset.summary);
    for (const RawHand& h : raw_hands) add(h.summary);
    for (const auto& [uid, raw] : raw_objects) add(raw.summary);

    const study::BlockType block = trial.info.block;
    s.participants.push_back({participant, {study::Block{block, {}}}});
    summary.frames = n;
    summary.trials = 1;
    s.participants.front().blocks.front().trials.push_back(std::move(trial));
    summary.segments = out.labels.size();
    next("deriving");
    if (progress) progress(kSteps, kSteps, "deriving");

    nlohmann::ordered_json o;
    o["recording"] = fs::absolute(recording).string();
    o["object_library"] = library.string();
    o["device"] = std::string(SubtypeName(options.device));
    o["gaze"] = gaze_file.filename().string();
    o["clock_offset_ns"] = offset_ns;
    o["clock_offset_derived"] = !options.clock_offset_ns.has_value();
    o["frame_rate"] = options.frame_rate;
    o["world"] = options.world == WorldFrame::kAligned ? "aligned" : "hot3d";
    o["moved_distance"] = options.moved_distance;
    o["pickable"] = options.pickable;
    nlohmann::ordered_json boxes = nlohmann::ordered_json::object();
    for (const auto& [name, size] : options.object_boxes) boxes[name] = {size.x(), size.y(), size.z()};
    o["object_boxes"] = boxes;
    if (options.default_object_box)
      o["default_object_box"] = {options.default_object_box->x(), options.default_object_box->y(),
                                 options.default_object_box->z()};
    nlohmann::ordered_json rs = nlohmann::ordered_json::array();
    for (const PlaceRegion& r : options.place_regions)
      rs.push_back({{"id", r.id},
                    {"centre", {r.pose.position.x(), r.pose.position.y(), r.pose.position.z()}},
                    {"size", {r.size.x(), r.size.y(), r.size.z()}}});
    o["place_regions"] = rs;
    o["hand_box"] = {options.hand_box.x(), options.hand_box.y(), options.hand_box.z()};
    const GraspRule& g = options.grasp;
    o["grasp"] = {{"speed_window", g.speed_window},          {"moving_speed", g.moving_speed},
                  {"rest_duration", g.rest_duration},        {"min_motion_duration", g.min_motion_duration},
                  {"grasp_distance", g.grasp_distance},      {"release_distance", g.release_distance},
                  {"max_pick_duration", g.max_pick_duration}};
    out.options_json = o.dump();
  } catch (const Cancelled&) {
    ImportedStudy cancelled;
    cancelled.summary.format = "hot3d";
    cancelled.summary.source = summary.source;
    cancelled.summary.cancelled = true;
    return cancelled;
  }
  for (fs::path& p : out.sources) p = fs::absolute(p);
  return out;
}

ImportSummary ImportHot3d(const fs::path& recording, const fs::path& out, const Hot3dOptions& options,
                          const WriteOptions& write, const ImportProgress& progress, const std::atomic<bool>* cancel) {
  ImportedStudy imported = ReadHot3d(recording, options, progress, cancel);
  if (imported.summary.cancelled) return imported.summary;
  if (!WriteImportedStudy(imported, out, write, cancel, progress)) imported.summary.cancelled = true;
  return imported.summary;
}

}  // namespace intentscope::importers
