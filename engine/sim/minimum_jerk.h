#pragma once

// Minimum-jerk hand paths through via points (Flash & Hogan 1985, J. Neurosci.
// 5(7):1688–1703). The path x(t) ∈ R³ minimizes ∫ |d³x/dt³|² dt subject to
// passing through p_0 … p_N at the given times t_0 < … < t_N, with zero
// velocity and acceleration at t_0 and t_N. The Euler–Lagrange equation
// x⁽⁶⁾ = 0 makes each segment a quintic; at an interior via point the path is
// continuous up to the 4th derivative (velocity there is free, which is what
// makes via-point reaches curved but smooth). With one segment this is the
// classic p_0 + (p_1 − p_0)(10u³ − 15u⁴ + 6u⁵), u = (t − t_0)/(t_1 − t_0).
//
// Units: metres and seconds (any consistent units work).

#include <array>
#include <span>

#include <Eigen/Core>

namespace intentscope::sim {

class MinimumJerkPath {
 public:
  static constexpr int kMaxPoints = 6;  ///< start, up to 4 via points, end

  /// A path that stays at the origin.
  MinimumJerkPath();

  /// `points[i]` is reached at `times[i]`. Requires 2 <= size <= kMaxPoints,
  /// equal sizes, strictly increasing finite times; throws
  /// std::invalid_argument otherwise (a simulator bug, not user input).
  MinimumJerkPath(std::span<const Eigen::Vector3d> points, std::span<const double> times);

  /// Position at time t; before t_0 it is p_0, after t_N it is p_N.
  Eigen::Vector3d Position(double t) const;
  /// Velocity (m/s) at time t; zero outside [t_0, t_N].
  Eigen::Vector3d Velocity(double t) const;

  double start_time() const { return times_[0]; }
  double end_time() const { return times_[segments_]; }

 private:
  int Segment(double t) const;

  int segments_ = 1;
  std::array<double, kMaxPoints> times_{};
  /// coefficients_[s].col(k): coefficient of u^k of segment s, u ∈ [0, 1].
  std::array<Eigen::Matrix<double, 3, 6>, kMaxPoints - 1> coefficients_{};
};

/// The scalar minimum-jerk profile s(u) = 10u³ − 15u⁴ + 6u⁵ clamped to
/// u ∈ [0, 1]; used for orientation blends (slerp parameter).
double MinimumJerkProfile(double u);

}  // namespace intentscope::sim
