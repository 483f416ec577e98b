#pragma once

// The fixed grid of gaze rays the AOI renderer casts (SPEC §4, docs/AOI.md
// "Ray pattern").
//
// The gaze is an isotropic Gaussian on the sphere of directions around the
// gaze direction g:
//
//   p(ω) = exp(−θ(ω)² / (2σ²)) / Z,   Z = 2π ∫₀^π exp(−θ²/(2σ²)) sin θ dθ,
//
// with θ the angle between ω and g (p integrates to 1 over the sphere). Rays
// are laid out on a square grid in the gaze's gnomonic tangent plane: the
// point (x, y) stands for the direction (x, y, 1)/‖·‖ in the tangent frame
// (u, v, g), so θ = atan(‖(x, y)‖), and every straight 3D edge projects to a
// straight line — which is what lets the renderer split mixed cells along
// straight boundaries. The grid covers [−L, L]² with L = tan 3σ in G × G
// cells of side h = 2L/G; rays go through the (G+1)² cell corners.
//
// Each cell carries its Gaussian mass restricted to the cap θ ≤ 3σ,
//
//   m(cell) = ∫_{cell ∩ cap} p(θ) J dx dy,   J = dΩ/(dx dy) = (1 + x² + y²)^(−3/2),
//
// i.e. density × solid angle, integrated at construction on 16 × 16 points
// per cell. The cell masses sum to cap_mass() ≈ M(3σ) ≈ 0.9889.
//
// Rays are stored row-major by corner (ray r·(G+1) + c is corner (r, c)), so
// the rays inside an object's projected bounding rectangle are a few
// contiguous runs.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace intentscope::gaze {

class GaussianRayPattern {
 public:
  /// `sigma`: the Gaussian's standard deviation in rad, in (0, π/12];
  /// `cells` (G) in [4, 512]. Throws intentscope::InputError otherwise.
  GaussianRayPattern(double sigma, int cells);

  double sigma() const { return sigma_; }
  double cap_angle() const { return 3.0 * sigma_; }  ///< rad
  int cells() const { return cells_; }               ///< G
  double cell_size() const { return cell_size_; }    ///< h, tangent-plane units
  std::size_t size() const { return x_.size(); }     ///< (G+1)² rays

  /// Tangent-frame unit direction of ray i, SoA, float for the vector loop.
  const std::vector<float>& x() const { return x_; }
  const std::vector<float>& y() const { return y_; }
  const std::vector<float>& z() const { return z_; }
  const std::vector<double>& theta() const { return theta_; }  ///< θ of ray i, rad
  /// Ray index of grid corner (row, col), rows along y, both in [0, G].
  std::int32_t Slot(int row, int col) const { return row * (cells_ + 1) + col; }
  /// Tangent-plane coordinate of grid line k (column k in x, row k in y).
  double GridLine(int k) const { return -half_width_ + k * cell_size_; }
  double half_width() const { return half_width_; }  ///< L = tan 3σ
  /// Tangent-plane point of grid corner (row, col).
  Eigen::Vector2d Corner(int row, int col) const;
  /// Mass of cell (row, col), both in [0, G): corners (row..row+1, col..col+1).
  double CellMass(int row, int col) const { return cell_mass_[row * cells_ + col]; }
  double cap_mass() const { return cap_mass_; }  ///< Σ cell masses
  /// Mass per unit tangent-plane area at (x, y): p(θ) J (zero beyond the cap).
  double Density(double x, double y) const;
  /// Gaussian mass within angle `theta` (rad) of the gaze, in [0, 1].
  double MassWithin(double theta) const;

 private:
  double sigma_;
  int cells_;
  double half_width_ = 0.0;
  double cell_size_ = 0.0;
  double inv_z_ = 0.0;
  double cap_mass_ = 0.0;
  double table_step_ = 0.0;  // M(θ) on a uniform grid over [0, min(π, 10σ)]
  std::vector<double> mass_table_;
  std::vector<double> cell_mass_;
  std::vector<double> theta_;
  std::vector<float> x_, y_, z_;
};

}  // namespace intentscope::gaze
