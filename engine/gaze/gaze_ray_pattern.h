#pragma once

// The fixed polar pattern of gaze rays the AOI renderer casts (SPEC §4,
// docs/AOI.md "Ray pattern").
//
// The gaze is an isotropic Gaussian on the sphere of directions around the
// gaze direction g:
//
//   p(ω) = exp(−θ(ω)² / (2σ²)) / Z,   Z = 2π ∫₀^π exp(−θ²/(2σ²)) sin θ dθ,
//
// with θ the angle between ω and g (p integrates to 1 over the sphere). The
// cap θ ≤ 3σ is cut into S equal azimuth wedges ("spokes", centred at
// φ_j = (j + ½)·2π/S) and R equal rings of width Δ = 3σ/R; one ray is cast at
// the centre of each cell (θ_k = (k + ½)Δ, φ_j). Cell (j, k) carries the
// Gaussian mass over it, ∫ p dΩ = (M((k+1)Δ) − M(kΔ)) / S — the density times
// the cell's solid angle, integrated exactly — where M(θ) is the mass within
// θ of g. The cell weights sum to M(3σ) ≈ 0.9889 (the mass beyond 3σ is not
// sampled).
//
// Directions are in the gaze's tangent frame: (x, y, z) = (sin θ cos φ,
// sin θ sin φ, cos θ), z along the gaze. Ray i = k·S + j (ring-major), so θ
// is non-decreasing in i and the rays that can reach an object seen at angle
// ≥ α off the gaze are a suffix of the pattern (FirstRayAtOrBeyond).

#include <cstddef>
#include <vector>

namespace intentscope::gaze {

class GaussianRayPattern {
 public:
  /// `sigma`: the Gaussian's standard deviation in rad, in (0, π/6];
  /// `spokes` ≥ 8, `rings` ≥ 4. Throws intentscope::InputError otherwise.
  GaussianRayPattern(double sigma, int spokes, int rings);

  double sigma() const { return sigma_; }
  std::size_t size() const { return x_.size(); }
  std::size_t spokes() const { return cos_phi_.size(); }
  std::size_t rings() const { return ring_theta_.size(); }
  /// Cap half-angle 3σ (rad) and ring width Δ (rad).
  double cap_angle() const { return 3.0 * sigma_; }
  double ring_width() const { return cap_angle() / static_cast<double>(rings()); }

  /// Tangent-frame unit direction of ray i, SoA (float, for the vector loop).
  const std::vector<float>& x() const { return x_; }
  const std::vector<float>& y() const { return y_; }
  const std::vector<float>& z() const { return z_; }
  /// θ_k of ring k and (cos φ_j, sin φ_j) of spoke j.
  const std::vector<double>& ring_theta() const { return ring_theta_; }
  const std::vector<double>& cos_phi() const { return cos_phi_; }
  const std::vector<double>& sin_phi() const { return sin_phi_; }
  /// Mass of one cell of ring k (same for every spoke).
  double cell_mass(std::size_t ring) const { return cell_mass_[ring]; }
  /// Σ cell masses = M(3σ), the Gaussian mass within the cap.
  double cap_mass() const { return cap_mass_; }
  /// Gaussian mass within angle `theta` (rad) of the gaze, in [0, 1].
  double MassWithin(double theta) const;
  /// Index of the first ray with θ ≥ theta (size() when none).
  std::size_t FirstRayAtOrBeyond(double theta) const;

 private:
  double sigma_;
  double cap_mass_ = 0.0;
  // M(θ) tabulated on a uniform grid in θ over [0, min(π, 10σ)] (Simpson per
  // interval, linear in between).
  double table_step_ = 0.0;
  std::vector<double> mass_table_;
  std::vector<double> ring_theta_, cell_mass_;
  std::vector<double> cos_phi_, sin_phi_;
  std::vector<float> x_, y_, z_;
};

}  // namespace intentscope::gaze
