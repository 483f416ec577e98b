#pragma once

// Project Aria conventions the HOT3D importer needs (internal to
// engine/importers; ../shared/datasets/hot3d_sample/FORMAT.md §1–§2, §4).

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "engine/importers/hot3d.h"

namespace intentscope::importers::aria {

/// T_device_cpf: the central pupil frame in the device frame, from
/// projectaria_tools' CAD pose of camera-slam-left in CPF (inverted). The
/// rotation is the same for both subtypes: R = [[−s₃s, −c₃, −s₃c], [c, 0, −s],
/// [c₃s, −s₃, c₃c]] with c, s = cos, sin 37.5° and c₃, s₃ = cos, sin 3° (what
/// FORMAT.md's six-decimal matrix is); the translation differs by 2 mm.
Eigen::Isometry3d DeviceFromCpf(AriaSubtype subtype);

/// The study's head axes (x right, y forward, z up) in CPF (+x left, +y up,
/// +z forward): head_pose = T_world_cpf · CpfFromHead.
Eigen::Matrix3d CpfFromHead();

/// The cyclopean gaze direction in CPF (unit): from the CPF origin through
/// the vergence point of the two eyes' rays, normalize(((tan yaw_l + tan
/// yaw_r) / 2, tan pitch, 1)) — independent of the (unreliable) depth.
Eigen::Vector3d CpfGazeDirection(double yaw_left, double yaw_right, double pitch);

struct ClockOffset {
  std::int64_t offset_ns = 0;  ///< device_time_ns − timecode_ns
  std::size_t matched = 0;     ///< headset poses found in the closed-loop trajectory
  std::size_t poses = 0;       ///< headset poses in all
  double spread = 0.0;         ///< s, max − min of the matched poses' offsets
};

/// The clock offset from poses that occur in both trajectories (FORMAT.md §1):
/// for each ground-truth pose (`gt_ns`, `gt_positions`), the first
/// closed-loop sample (`cl_us`, `cl_positions`) at the same position (every
/// coordinate within `tolerance`, m) gives cl − gt; the median of these.
/// nullopt when fewer than half the poses (or fewer than 2) match.
std::optional<ClockOffset> DeriveClockOffset(const std::vector<std::int64_t>& gt_ns,
                                             const std::vector<Eigen::Vector3d>& gt_positions,
                                             const std::vector<std::int64_t>& cl_us,
                                             const std::vector<Eigen::Vector3d>& cl_positions, double tolerance);

}  // namespace intentscope::importers::aria
