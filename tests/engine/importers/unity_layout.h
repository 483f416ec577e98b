#pragma once

// A study written out as a Unity-style lab log (test helper for the mapped
// CSV importer): left-handed, y up, z forward; millimetres; head rotations
// as Unity eulerAngles in degrees (rotation order z, x, y); hand and object
// rotations as quaternions x, y, z, w; times in milliseconds. One folder per
// trial, four CSV files in it, plus scene.json and mapping.json beside them.
// Numbers are printed in the shortest form that reads back as the same
// double (fmt's "{}").

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "engine/scene/scene_json.h"
#include "engine/study/study.h"

namespace intentscope::testing {

// Study → Unity: the y and z axes swap (a reflection, so a quaternion's
// vector part is swapped and negated).
inline Eigen::Vector3d ToUnity(const Eigen::Vector3d& v) { return {v.x(), v.z(), v.y()}; }
inline Eigen::Quaterniond ToUnity(const Eigen::Quaterniond& q) { return {q.w(), -q.x(), -q.z(), -q.y()}; }

/// Unity eulerAngles (degrees; x, y, z) of a Unity rotation: R = Ry·Rx·Rz.
inline Eigen::Vector3d UnityEulerDegrees(const Eigen::Quaterniond& unity) {
  const Eigen::Vector3d yxz = unity.toRotationMatrix().eulerAngles(1, 0, 2);
  const double deg = 180.0 / 3.14159265358979323846;
  return Eigen::Vector3d(yxz[1], yxz[0], yxz[2]) * deg;
}

inline void WriteText(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

/// Writes the log and returns the mapping file's path.
inline std::filesystem::path WriteUnityLayout(const study::Study& study, const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  using nlohmann::ordered_json;
  fs::create_directories(dir);
  WriteText(dir / "scene.json", scene::SceneToJson(study.scene).dump(2));
  auto mm = [](double v) { return fmt::format("{}", v * 1000.0); };
  auto num = [](double v) { return fmt::format("{}", v); };
  ordered_json trials = ordered_json::array();
  for (const study::Participant& p : study.participants)
    for (const study::Block& b : p.blocks)
      for (const study::Trial& t : b.trials) {
        const fs::path folder = dir / "logs" / t.info.id;
        std::string eyes = "time_ms,valid,origin_x,origin_y,origin_z,dir_x,dir_y,dir_z\n";
        std::string head = "time_ms,pos_x,pos_y,pos_z,rot_x,rot_y,rot_z\n";
        std::string hands = "time_ms";
        for (const char* h : {"L", "R"})
          hands += fmt::format(
              ",{0}_tracked,{0}_trigger,{0}_pos_x,{0}_pos_y,{0}_pos_z,{0}_rot_x,{0}_rot_y,{0}_rot_z,{0}_rot_w", h);
        hands += "\n";
        std::string objects = "time_ms";
        for (const std::string& id : t.object_ids)
          objects += fmt::format(",{0}_pos_x,{0}_pos_y,{0}_pos_z,{0}_rot_x,{0}_rot_y,{0}_rot_z,{0}_rot_w", id);
        objects += "\n";
        for (std::size_t i = 0; i < t.FrameCount(); ++i) {
          const std::string time = mm(t.time[i]);
          const study::GazeSample& g = t.gaze[i];
          const Eigen::Vector3d o = ToUnity(g.origin), d = ToUnity(g.direction);
          eyes += fmt::format("{},{},{},{},{}", time, g.valid ? 1 : 0, mm(o.x()), mm(o.y()), mm(o.z()));
          eyes += g.valid ? fmt::format(",{},{},{}\n", num(d.x()), num(d.y()), num(d.z())) : std::string(",,,\n");
          const Eigen::Vector3d hp = ToUnity(t.head[i].position);
          const Eigen::Vector3d e = UnityEulerDegrees(ToUnity(t.head[i].orientation));
          head += fmt::format("{},{},{},{},{},{},{}\n", time, mm(hp.x()), mm(hp.y()), mm(hp.z()), num(e.x()),
                              num(e.y()), num(e.z()));
          hands += time;
          for (Hand h : kBothHands) {
            const study::HandSample& s = t.hand(h, i);
            const Eigen::Vector3d hand_p = ToUnity(s.pose.position);
            const Eigen::Quaterniond q = ToUnity(s.pose.orientation);
            hands += fmt::format(",{},{},{},{},{},{},{},{},{}", s.valid ? 1 : 0, s.trigger ? 1 : 0, mm(hand_p.x()),
                                 mm(hand_p.y()), mm(hand_p.z()), num(q.x()), num(q.y()), num(q.z()), num(q.w()));
          }
          hands += "\n";
          objects += time;
          for (std::size_t k = 0; k < t.object_ids.size(); ++k) {
            const scene::Pose& pose = t.ObjectPose(i, k);
            const Eigen::Vector3d object_p = ToUnity(pose.position);
            const Eigen::Quaterniond q = ToUnity(pose.orientation);
            objects += fmt::format(",{},{},{},{},{},{},{}", mm(object_p.x()), mm(object_p.y()), mm(object_p.z()),
                                   num(q.x()), num(q.y()), num(q.z()), num(q.w()));
          }
          objects += "\n";
        }
        WriteText(folder / "eyes.csv", eyes);
        WriteText(folder / "head.csv", head);
        WriteText(folder / "hands.csv", hands);
        WriteText(folder / "objects.csv", objects);
        trials.push_back({{"id", t.info.id},
                          {"participant", t.info.participant},
                          {"block", std::string(study::ToString(t.info.block))},
                          {"index", t.info.index},
                          {"pick_target", t.info.pick_target},
                          {"place_target", t.info.place_target},
                          {"cue_color", t.info.cue_color}});
      }

  auto hand = [](const char* h) {
    const std::string p(h);
    return ordered_json{{"file", "logs/{trial}/hands.csv"},
                        {"time", "time_ms"},
                        {"valid", p + "_tracked"},
                        {"trigger", p + "_trigger"},
                        {"position", {p + "_pos_x", p + "_pos_y", p + "_pos_z"}},
                        {"quaternion", {p + "_rot_x", p + "_rot_y", p + "_rot_z", p + "_rot_w"}}};
  };
  ordered_json objects = ordered_json::object();
  for (const std::string& id : study.participants.front().blocks.front().trials.front().object_ids)
    objects[id] = {{"file", "logs/{trial}/objects.csv"},
                   {"time", "time_ms"},
                   {"position", {id + "_pos_x", id + "_pos_y", id + "_pos_z"}},
                   {"quaternion", {id + "_rot_x", id + "_rot_y", id + "_rot_z", id + "_rot_w"}}};
  ordered_json mapping{{"format", "intentscope-mapping"},
                       {"schema_version", 1},
                       {"name", study.name},
                       {"scene", "scene.json"},
                       {"defaults",
                        {{"time_unit", "ms"},
                         {"length_unit", "mm"},
                         {"angle_unit", "deg"},
                         {"quaternion_order", "xyzw"},
                         {"axes", "unity"}}},
                       {"streams",
                        {{"gaze",
                          {{"file", "logs/{trial}/eyes.csv"},
                           {"time", "time_ms"},
                           {"valid", "valid"},
                           {"origin", {"origin_x", "origin_y", "origin_z"}},
                           {"direction", {"dir_x", "dir_y", "dir_z"}}}},
                         {"head",
                          {{"file", "logs/{trial}/head.csv"},
                           {"time", "time_ms"},
                           {"position", {"pos_x", "pos_y", "pos_z"}},
                           {"euler", {"rot_z", "rot_x", "rot_y"}},
                           {"euler_order", "zxy"}}},
                         {"left_hand", hand("L")},
                         {"right_hand", hand("R")},
                         {"objects", objects}}},
                       {"trials", trials}};
  const fs::path file = dir / "mapping.json";
  WriteText(file, mapping.dump(2));
  return file;
}

}  // namespace intentscope::testing
