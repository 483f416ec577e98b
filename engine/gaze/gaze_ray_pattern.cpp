#include "engine/gaze/gaze_ray_pattern.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "engine/common/input_error.h"

namespace intentscope::gaze {

namespace {

constexpr int kTableSteps = 16384;
constexpr int kCellSubsamples = 16;

}  // namespace

GaussianRayPattern::GaussianRayPattern(double sigma, int cells) : sigma_(sigma), cells_(cells) {
  if (!(sigma > 0.0) || !(sigma <= std::numbers::pi / 12.0)) {
    throw InputError("<aoi options>", 0, 0, "sigma",
                     fmt::format("expected a gaze σ in (0, π/12] rad, got {}", sigma));
  }
  if (cells < 4 || cells > 512) {
    throw InputError("<aoi options>", 0, 0, "grid_cells",
                     fmt::format("expected 4 to 512 grid cells per side, got {}", cells));
  }
  // G(θ) = ∫₀^θ exp(−t²/2σ²) sin t dt by Simpson's rule on each table
  // interval, up to θ_max = min(π, 10σ) (the tail beyond 10σ is below e^-50).
  const double theta_max = std::min(std::numbers::pi, 10.0 * sigma);
  table_step_ = theta_max / kTableSteps;
  auto f = [sigma](double t) { return std::exp(-t * t / (2.0 * sigma * sigma)) * std::sin(t); };
  mass_table_.resize(kTableSteps + 1);
  mass_table_[0] = 0.0;
  for (int k = 0; k < kTableSteps; ++k) {
    const double a = k * table_step_;
    const double b = a + table_step_;
    mass_table_[k + 1] = mass_table_[k] + table_step_ / 6.0 * (f(a) + 4.0 * f(0.5 * (a + b)) + f(b));
  }
  const double total = mass_table_.back();  // Z / 2π
  inv_z_ = 1.0 / (2.0 * std::numbers::pi * total);
  for (double& m : mass_table_) m /= total;

  half_width_ = std::tan(cap_angle());
  cell_size_ = 2.0 * half_width_ / cells_;
  const int corners_per_side = cells_ + 1;
  for (int r = 0; r < corners_per_side; ++r) {
    for (int c = 0; c < corners_per_side; ++c) {
      const Eigen::Vector2d p = Corner(r, c);
      const Eigen::Vector3d d = Eigen::Vector3d(p.x(), p.y(), 1.0).normalized();
      theta_.push_back(std::atan(p.norm()));
      x_.push_back(static_cast<float>(d.x()));
      y_.push_back(static_cast<float>(d.y()));
      z_.push_back(static_cast<float>(d.z()));
    }
  }

  cell_mass_.assign(static_cast<std::size_t>(cells_ * cells_), 0.0);
  const double sub = cell_size_ / kCellSubsamples;
  for (int r = 0; r < cells_; ++r) {
    for (int c = 0; c < cells_; ++c) {
      const Eigen::Vector2d p0 = Corner(r, c);
      double m = 0.0;
      for (int a = 0; a < kCellSubsamples; ++a) {
        for (int b = 0; b < kCellSubsamples; ++b) {
          m += Density(p0.x() + (b + 0.5) * sub, p0.y() + (a + 0.5) * sub);
        }
      }
      cell_mass_[r * cells_ + c] = m * sub * sub;
      cap_mass_ += m * sub * sub;
    }
  }
}

Eigen::Vector2d GaussianRayPattern::Corner(int row, int col) const {
  return {-half_width_ + col * cell_size_, -half_width_ + row * cell_size_};
}

double GaussianRayPattern::Density(double x, double y) const {
  const double r2 = x * x + y * y;
  const double theta = std::atan(std::sqrt(r2));
  if (theta > cap_angle()) return 0.0;
  const double jacobian = 1.0 / ((1.0 + r2) * std::sqrt(1.0 + r2));
  return std::exp(-theta * theta / (2.0 * sigma_ * sigma_)) * inv_z_ * jacobian;
}

double GaussianRayPattern::MassWithin(double theta) const {
  if (!(theta > 0.0)) return 0.0;
  const double u = theta / table_step_;
  if (u >= kTableSteps) return 1.0;
  const auto k = static_cast<std::size_t>(u);
  const double frac = u - static_cast<double>(k);
  return mass_table_[k] + frac * (mass_table_[k + 1] - mass_table_[k]);
}

}  // namespace intentscope::gaze
