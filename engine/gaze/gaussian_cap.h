#pragma once

// The gaze Gaussian restricted to its 3σ cap, as a density on the gaze's
// gnomonic tangent plane, and its exact mass over straight-edged regions
// (SPEC §4, docs/AOI.md "Integration").
//
// The gaze is an isotropic Gaussian on the sphere of directions around the
// gaze direction g:
//
//   p(ω) = exp(−θ(ω)² / (2σ²)) / Z,   Z = 2π ∫₀^π exp(−θ²/(2σ²)) sin θ dθ,
//
// θ the angle between ω and g. The tangent-plane point (x, y) stands for the
// direction (x, y, 1)/‖·‖ in the tangent frame (u, v, g), so θ = atan r with
// r = ‖(x, y)‖, and every straight 3D edge seen from the eye is a straight
// line. The cap θ ≤ 3σ is the disc r ≤ L = tan 3σ; its density per unit
// tangent-plane area is ρ(r) = p(atan r) (1 + r²)^(−3/2) (density × solid
// angle), zero beyond L.
//
// ρ is radial, so Green's theorem gives the mass of any region R as a
// boundary integral (R counter-clockwise):
//
//   mass(R) = ∮_∂R F(r) dφ,   F(r) = M(atan min(r, L)) / 2π,
//
// with M(θ) the Gaussian mass within angle θ (MassWithin). Along a straight
// segment a → b, dφ = (a × b) / r² ds, so SegmentMass(a, b) = (a × b) ∫₀¹
// K(‖a + s(b − a)‖²) ds with the smooth kernel K(q) = F(√q) / q, integrated
// with 3 Gauss–Legendre nodes per step of length ≤ 2L / steps; on
// the cap's rim F is constant, so an arc costs F(L) × its angle. The
// renderer sums these over the boundaries of each visible region.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace intentscope::gaze {

class GaussianCap {
 public:
  /// `sigma`: the Gaussian's standard deviation in rad, in (0, π/12];
  /// `steps` in [4, 512]: Gauss–Legendre steps per cap diameter 2L.
  /// Throws intentscope::InputError (fields "sigma", "quadrature_steps") otherwise.
  GaussianCap(double sigma, int steps);

  double sigma() const { return sigma_; }
  double cap_angle() const { return 3.0 * sigma_; }  ///< rad
  double half_width() const { return half_width_; }  ///< L = tan 3σ, tangent-plane units
  int steps() const { return steps_; }
  double cap_mass() const { return cap_mass_; }  ///< M(3σ) ≈ 0.9889 (σ = 1°)

  /// Gaussian mass within angle `theta` (rad) of the gaze, in [0, 1].
  double MassWithin(double theta) const;
  /// ρ at tangent-plane point (x, y): mass per unit area, 0 beyond the cap.
  double Density(double x, double y) const;

  /// ∮ F dφ along the straight segment a → b; both ends within the cap
  /// (‖·‖ ≤ L, up to rounding). Signed: counter-clockwise about the origin
  /// is positive.
  double SegmentMass(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  /// ∮ F dφ along the cap's rim from p to q (both on the rim), the short way.
  double ArcMass(const Eigen::Vector2d& p, const Eigen::Vector2d& q) const;
  /// Mass of a convex or simple polygon (counter-clockwise) clipped to the cap,
  /// vertices within the cap. For tests and clarity; the renderer sums edges.
  double PolygonMass(const std::vector<Eigen::Vector2d>& polygon) const;

 private:
  double Kernel(double q) const;  ///< K(q), q ∈ [0, L²]

  double sigma_;
  int steps_;
  double half_width_ = 0.0;
  double step_length_ = 0.0;
  double cap_mass_ = 0.0;
  double rim_f_ = 0.0;       ///< F(L)
  double inv_z_ = 0.0;       ///< 1 / Z
  double table_step_ = 0.0;  ///< M(θ) on a uniform grid over [0, min(π, 10σ)]
  std::vector<double> mass_table_;
  double kernel_step_ = 0.0;  ///< K on a uniform grid over q ∈ [0, L²], 4-point interpolation
  std::vector<double> kernel_;
};

}  // namespace intentscope::gaze
