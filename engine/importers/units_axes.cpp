#include "engine/importers/units_axes.h"

#include <cmath>
#include <numbers>

namespace intentscope::importers {

std::optional<double> TimeUnitDivisor(std::string_view name) {
  if (name == "s") return 1.0;
  if (name == "ms") return 1e3;
  if (name == "us" || name == "\xC2\xB5s") return 1e6;
  if (name == "ns") return 1e9;
  return std::nullopt;
}

std::optional<double> LengthUnitDivisor(std::string_view name) {
  if (name == "m") return 1.0;
  if (name == "cm") return 100.0;
  if (name == "mm") return 1000.0;
  return std::nullopt;
}

std::optional<double> AngleUnitFactor(std::string_view name) {
  if (name == "rad") return 1.0;
  if (name == "deg") return std::numbers::pi / 180.0;
  return std::nullopt;
}

std::optional<AxisMap> AxisMap::FromPreset(std::string_view name) {
  if (name == "study") return AxisMap();
  if (name == "unity") return FromSpec({"+x", "+z", "+y"});
  if (name == "ros") return FromSpec({"-y", "+x", "+z"});
  if (name == "opengl") return FromSpec({"+x", "-z", "+y"});
  return std::nullopt;
}

std::optional<AxisMap> AxisMap::FromSpec(const std::array<std::string, 3>& study_axes) {
  AxisMap map;
  map.a_.setZero();
  std::array<bool, 3> used{};
  for (int i = 0; i < 3; ++i) {
    std::string_view s = study_axes[i];
    double sign = 1.0;
    if (!s.empty() && (s.front() == '+' || s.front() == '-')) {
      sign = s.front() == '-' ? -1.0 : 1.0;
      s.remove_prefix(1);
    }
    if (s.size() != 1 || s[0] < 'x' || s[0] > 'z') return std::nullopt;
    const int axis = s[0] - 'x';
    if (used[axis]) return std::nullopt;
    used[axis] = true;
    map.a_(i, axis) = sign;
  }
  map.det_ = map.a_.determinant() > 0 ? 1.0 : -1.0;
  return map;
}

Eigen::Quaterniond AxisMap::Rotation(const Eigen::Quaterniond& q) const {
  const Eigen::Vector3d v = det_ * (a_ * q.vec());
  return Eigen::Quaterniond(q.w(), v.x(), v.y(), v.z());
}

bool IsEulerOrder(std::string_view order) {
  if (order.size() != 3) return false;
  const bool lower = order[0] >= 'x' && order[0] <= 'z';
  for (int i = 0; i < 3; ++i) {
    const char c = order[i];
    if (lower ? (c < 'x' || c > 'z') : (c < 'X' || c > 'Z')) return false;
    if (i > 0 && c == order[i - 1]) return false;
  }
  return true;
}

Eigen::Quaterniond EulerToQuaternion(std::string_view order, const Eigen::Vector3d& angles) {
  const bool extrinsic = order[0] >= 'x';
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  for (int i = 0; i < 3; ++i) {
    const int axis = order[i] - (extrinsic ? 'x' : 'X');
    const Eigen::Quaterniond r(Eigen::AngleAxisd(angles[i], Eigen::Vector3d::Unit(axis)));
    q = extrinsic ? r * q : q * r;
  }
  return q;
}

}  // namespace intentscope::importers
