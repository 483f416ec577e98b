#pragma once

// Hobby splines (Hobby 1986) with MetaPost's semantics, for open two-point
// paths — the "object trajectories" of Target Path Analysis (SPEC §5).
//
// A segment z0{d0}..tension a and b..{d1}z1 is the cubic Bézier
// B(u) = (1−u)³ z0 + 3(1−u)²u c0 + 3(1−u)u² c1 + u³ z1, u ∈ [0, 1], with
//
//   c0 = z0 + ρ · L · d̂0,   c1 = z1 − σ · L · d̂1,   L = |z1 − z0|,
//   ρ = f(θ, φ; a),  σ = f(φ, θ; b),
//   f = min(4, (2 + √2 (sθ − sφ/16)(sφ − sθ/16)(cθ − cφ))
//              / (a · (3 + 3/2 (√5 − 1) cθ + 3/2 (3 − √5) cφ)))
//
// (MetaPost's `velocity`), θ the turn from the chord to d0 and φ from d1 to the
// chord (counter-clockwise positive in 2D), sθ = sin θ, cθ = cos θ, etc. With
// `atleast` the velocities are further bounded by the triangle the tangents
// make with the chord, when there is one (sθ, sφ of one sign):
// ρ ≤ |sφ| / sin(θ + φ), σ ≤ |sθ| / sin(θ + φ), sin(θ + φ) enlarged by
// MetaPost's safety factor 1 + 2⁻¹². A free end (no d1) gets MetaPost's
// curl condition: φ = ff · θ with ff = min(4, ((3−α)α²γ + β³) / (α³γ + (3−β)β²)),
// α = 1/b (the curl end's tension), β = 1/a, γ the curl (default 1) — except
// that, like MetaPost 2.02 in double mode, when b < a the ratio comes out
// nearly 0 (a fixed-point constant left in its α > β branch; hobby_spline.cpp).
// Reproduces `mpost -numbersystem=double` to 1e-9 (tests/data/hobby/).
//
// 3D (SPEC §5): the chord and tangents need not be coplanar. cθ = d̂0·ĉ,
// cφ = d̂1·ĉ; p0, p1 the parts of d̂0, d̂1 perpendicular to the chord;
// sθ·sφ → −p0·p1 (positive: C-shaped, negative: S-shaped), sθ² → |p0|²,
// sφ² → |p1|², |sθ| → |p0|, |sφ| → |p1|. For coplanar input this is exactly
// the 2D result; unsigned angles from acos would turn every S into a C.
//
// Units are the caller's (metres in TPA); directions need not be unit length.
// Throws intentscope::InputError (file "<hobby spline>") when a point or
// direction is not finite, a direction is zero, a tension is below 3/4
// (MetaPost's "Improper tension") or not finite, or the curl is negative.
// z0 == z1 gives the degenerate segment c0 = c1 = z0. No allocation.

#include <array>
#include <span>

#include <Eigen/Core>

namespace intentscope::motion {

/// MetaPost's `tension a and b` (a at z0, b at z1), each optionally `atleast`.
struct HobbyTension {
  double start = 1.0;
  double end = 1.0;
  bool start_at_least = false;
  bool end_at_least = false;
};

/// A cubic Bézier segment in D dimensions (D = 2 or 3).
template <int D>
struct CubicBezier {
  using Vector = Eigen::Matrix<double, D, 1>;
  Vector p0, c0, c1, p1;

  Vector Evaluate(double u) const {
    const double v = 1.0 - u;
    return (v * v * v) * p0 + (3.0 * v * v * u) * c0 + (3.0 * v * u * u) * c1 + (u * u * u) * p1;
  }
  /// dB/du (not normalized).
  Vector Derivative(double u) const {
    const double v = 1.0 - u;
    return (3.0 * v * v) * (c0 - p0) + (6.0 * v * u) * (c1 - c0) + (3.0 * u * u) * (p1 - c1);
  }
};

using CubicBezier2d = CubicBezier<2>;
using CubicBezier3d = CubicBezier<3>;

/// Both end directions given: z0{d0}..{d1}z1.
CubicBezier2d HobbySegment(const Eigen::Vector2d& z0, const Eigen::Vector2d& d0, const Eigen::Vector2d& z1,
                           const Eigen::Vector2d& d1, const HobbyTension& tension = {});
CubicBezier3d HobbySegment(const Eigen::Vector3d& z0, const Eigen::Vector3d& d0, const Eigen::Vector3d& z1,
                           const Eigen::Vector3d& d1, const HobbyTension& tension = {});

/// Free end: z0{d0}..{curl γ}z1. In 3D the end direction lies in the plane of
/// the chord and d0 (a straight line when d0 is along the chord).
CubicBezier2d HobbySegmentFreeEnd(const Eigen::Vector2d& z0, const Eigen::Vector2d& d0, const Eigen::Vector2d& z1,
                                  double curl = 1.0, const HobbyTension& tension = {});
CubicBezier3d HobbySegmentFreeEnd(const Eigen::Vector3d& z0, const Eigen::Vector3d& d0, const Eigen::Vector3d& z1,
                                  double curl = 1.0, const HobbyTension& tension = {});

/// MetaPost's velocity function f above (the tension t > 0 already absolute).
double HobbyVelocity(double sin_theta, double cos_theta, double sin_phi, double cos_phi, double tension);

/// `kSamples` points at equal arc length along a Bézier segment, excluding
/// its start: out[j] ≈ the point at arc length (j+1)/kSamples · length, the
/// last exactly p1, with the unit tangent there (zero where the segment is
/// degenerate). Arc length by a fixed 32-chord polyline (a relative error
/// of ~1e-4 for TPA's gently curved segments), inverted linearly within a
/// chord. Returns the polyline length (the caller's unit). Defined for
/// kSamples = 8 (TPA's n) in hobby_spline.cpp.
template <int kSamples>
double SampleByArcLength(const CubicBezier3d& segment, std::array<Eigen::Vector3d, kSamples>& points,
                         std::array<Eigen::Vector3d, kSamples>& tangents);

/// The polyline behind SampleByArcLength: table[i] = its length from u = 0
/// to u = i/32 (table[0] = 0, table[32] the whole length; non-decreasing).
inline constexpr int kArcLengthChords = 32;
using ArcLengthTable = std::array<double, kArcLengthChords + 1>;

/// tables[i] = the table of segments[i] (equal sizes), bit for bit what one
/// segment alone gives; several segments are computed side by side, which
/// is faster than one at a time. No allocation.
void ArcLengthTables(std::span<const CubicBezier3d> segments, std::span<ArcLengthTable> tables);

/// SampleByArcLength with the segment's table already computed.
template <int kSamples>
double SampleByArcLength(const CubicBezier3d& segment, const ArcLengthTable& table,
                         std::array<Eigen::Vector3d, kSamples>& points,
                         std::array<Eigen::Vector3d, kSamples>& tangents);

template <>
double SampleByArcLength<8>(const CubicBezier3d& segment, std::array<Eigen::Vector3d, 8>& points,
                            std::array<Eigen::Vector3d, 8>& tangents);
template <>
double SampleByArcLength<8>(const CubicBezier3d& segment, const ArcLengthTable& table,
                            std::array<Eigen::Vector3d, 8>& points, std::array<Eigen::Vector3d, 8>& tangents);

}  // namespace intentscope::motion
