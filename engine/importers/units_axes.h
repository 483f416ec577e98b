#pragma once

// Units and axis conventions of recordings made elsewhere, and their
// conversion into the study's frame (SPEC §1: metres, seconds, radians;
// x right, y away from the participant, z up, right-handed). Used by the
// mapped-CSV importer (docs/IMPORT.md, "Units" and "Axes"); kept apart so
// that the conventions can be tested on their own.

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Geometry>

namespace intentscope::importers {

/// Source units per study unit, as divisors: value_in_study = value / divisor
/// (a division, so that 1 mm written as 1000 × p reads back as p exactly
/// more often than a multiplication by 0.001 would). nullopt: unknown name.
std::optional<double> TimeUnitDivisor(std::string_view name);    ///< "s" 1, "ms" 1e3, "us"/"µs" 1e6, "ns" 1e9
std::optional<double> LengthUnitDivisor(std::string_view name);  ///< "m" 1, "cm" 100, "mm" 1000
std::optional<double> AngleUnitFactor(std::string_view name);    ///< radians per unit: "rad" 1, "deg" π/180

/// A source axis convention: study_vector = A · source_vector, A a signed
/// permutation (entries 0, ±1; det ±1 — −1 for a left-handed source).
/// Rotations are renamed the same way, for the world and for every object's
/// local axes alike: R_study = A · R_source · Aᵀ. For a quaternion that is
/// exact: w stays, the vector part becomes det(A) · A · v (an axial vector).
class AxisMap {
 public:
  AxisMap() = default;  ///< the identity ("study")
  /// "study" (identity), "unity" (left-handed, x right, y up, z forward),
  /// "ros" (REP 103: x forward, y left, z up), "opengl" (x right, y up, z
  /// towards the viewer). nullopt for other names.
  static std::optional<AxisMap> FromPreset(std::string_view name);
  /// `study_axes[i]` names the source axis that becomes study axis i, with a
  /// sign: "+x", "-z", "y" … nullopt unless the three are a signed permutation.
  static std::optional<AxisMap> FromSpec(const std::array<std::string, 3>& study_axes);

  const Eigen::Matrix3d& matrix() const { return a_; }
  double determinant() const { return det_; }
  Eigen::Vector3d Vector(const Eigen::Vector3d& v) const { return a_ * v; }
  Eigen::Quaterniond Rotation(const Eigen::Quaterniond& q) const;

 private:
  Eigen::Matrix3d a_ = Eigen::Matrix3d::Identity();
  double det_ = 1.0;
};

/// Whether `order` is an Euler sequence: three of x, y, z (each axis different
/// from the next), all lower case (extrinsic: rotations about the fixed source
/// axes) or all upper case (intrinsic: about the rotating axes) — scipy's
/// Rotation.from_euler convention. Unity's eulerAngles are "zxy"; ROS's
/// roll-pitch-yaw are "xyz".
bool IsEulerOrder(std::string_view order);

/// The rotation of Euler angles (rad) in `order`: angles[i] about axis
/// order[i]. Extrinsic "abc" = R_c(θ2)·R_b(θ1)·R_a(θ0); intrinsic "ABC" =
/// R_a(θ0)·R_b(θ1)·R_c(θ2). Precondition: IsEulerOrder(order).
Eigen::Quaterniond EulerToQuaternion(std::string_view order, const Eigen::Vector3d& angles);

}  // namespace intentscope::importers
