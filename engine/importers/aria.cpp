#include "engine/importers/aria.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace intentscope::importers::aria {

Eigen::Isometry3d DeviceFromCpf(AriaSubtype subtype) {
  const double deg = std::numbers::pi / 180.0;
  const double c = std::cos(37.5 * deg), s = std::sin(37.5 * deg);
  const double c3 = std::cos(3.0 * deg), s3 = std::sin(3.0 * deg);
  Eigen::Matrix3d r;
  r << -s3 * s, -c3, -s3 * c,  //
      c, 0.0, -s,              //
      c3 * s, -s3, c3 * c;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r;
  t.translation() = subtype == AriaSubtype::kDvtS ? Eigen::Vector3d(0.004953, -0.049148, -0.049185)
                                                  : Eigen::Vector3d(0.004993, -0.051460, -0.049950);
  return t;
}

Eigen::Matrix3d CpfFromHead() {
  Eigen::Matrix3d m;
  m << -1, 0, 0,  //
      0, 0, 1,    //
      0, 1, 0;
  return m;
}

Eigen::Vector3d CpfGazeDirection(double yaw_left, double yaw_right, double pitch) {
  return Eigen::Vector3d(0.5 * (std::tan(yaw_left) + std::tan(yaw_right)), std::tan(pitch), 1.0).normalized();
}

std::optional<ClockOffset> DeriveClockOffset(const std::vector<std::int64_t>& gt_ns,
                                             const std::vector<Eigen::Vector3d>& gt_positions,
                                             const std::vector<std::int64_t>& cl_us,
                                             const std::vector<Eigen::Vector3d>& cl_positions, double tolerance) {
  // Closed-loop samples sorted by x, so each pose looks at a narrow band.
  std::vector<std::size_t> by_x(cl_us.size());
  std::iota(by_x.begin(), by_x.end(), std::size_t{0});
  std::sort(by_x.begin(), by_x.end(),
            [&](std::size_t a, std::size_t b) { return cl_positions[a].x() < cl_positions[b].x(); });
  std::vector<std::int64_t> offsets;
  for (std::size_t g = 0; g < gt_ns.size(); ++g) {
    const Eigen::Vector3d& p = gt_positions[g];
    auto lo = std::lower_bound(by_x.begin(), by_x.end(), p.x() - tolerance,
                               [&](std::size_t i, double x) { return cl_positions[i].x() < x; });
    std::optional<std::int64_t> first;
    for (; lo != by_x.end() && cl_positions[*lo].x() <= p.x() + tolerance; ++lo) {
      if ((cl_positions[*lo] - p).cwiseAbs().maxCoeff() > tolerance) continue;
      if (!first || cl_us[*lo] < *first) first = cl_us[*lo];
    }
    if (first) offsets.push_back(*first * 1000 - gt_ns[g]);
  }
  if (offsets.size() < 2 || 2 * offsets.size() < gt_ns.size()) return std::nullopt;
  std::sort(offsets.begin(), offsets.end());
  const std::size_t m = offsets.size() / 2;
  ClockOffset out;
  // The median; for an even count the mean of the two middle ones, rounded.
  out.offset_ns = offsets.size() % 2 == 1 ? offsets[m] : offsets[m - 1] + (offsets[m] - offsets[m - 1]) / 2;
  out.matched = offsets.size();
  out.poses = gt_ns.size();
  out.spread = static_cast<double>(offsets.back() - offsets.front()) * 1e-9;
  return out;
}

}  // namespace intentscope::importers::aria
