#include "engine/gaze/gaze_ray_pattern.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "engine/common/input_error.h"

namespace intentscope::gaze {

namespace {

constexpr int kTableSteps = 16384;

}  // namespace

GaussianRayPattern::GaussianRayPattern(double sigma, int spokes, int rings) : sigma_(sigma) {
  if (!(sigma > 0.0) || !(sigma <= std::numbers::pi / 6.0)) {
    throw InputError("<aoi options>", 0, 0, "sigma",
                     fmt::format("expected a gaze σ in (0, π/6] rad, got {}", sigma));
  }
  if (spokes < 8) {
    throw InputError("<aoi options>", 0, 0, "spokes",
                     fmt::format("expected at least 8 spokes, got {}", spokes));
  }
  if (rings < 4) {
    throw InputError("<aoi options>", 0, 0, "rings",
                     fmt::format("expected at least 4 rings, got {}", rings));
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
  for (double& m : mass_table_) m /= total;
  cap_mass_ = MassWithin(cap_angle());

  const auto s = static_cast<std::size_t>(spokes);
  const auto r = static_cast<std::size_t>(rings);
  const double width = cap_angle() / static_cast<double>(r);
  for (std::size_t j = 0; j < s; ++j) {
    const double phi = (static_cast<double>(j) + 0.5) * 2.0 * std::numbers::pi / static_cast<double>(s);
    cos_phi_.push_back(std::cos(phi));
    sin_phi_.push_back(std::sin(phi));
  }
  for (std::size_t k = 0; k < r; ++k) {
    const double theta = (static_cast<double>(k) + 0.5) * width;
    ring_theta_.push_back(theta);
    cell_mass_.push_back((MassWithin((static_cast<double>(k) + 1.0) * width) -
                          MassWithin(static_cast<double>(k) * width)) /
                         static_cast<double>(s));
    for (std::size_t j = 0; j < s; ++j) {
      x_.push_back(static_cast<float>(std::sin(theta) * cos_phi_[j]));
      y_.push_back(static_cast<float>(std::sin(theta) * sin_phi_[j]));
      z_.push_back(static_cast<float>(std::cos(theta)));
    }
  }
}

double GaussianRayPattern::MassWithin(double theta) const {
  if (!(theta > 0.0)) return 0.0;
  const double u = theta / table_step_;
  if (u >= kTableSteps) return 1.0;
  const auto k = static_cast<std::size_t>(u);
  const double frac = u - static_cast<double>(k);
  return mass_table_[k] + frac * (mass_table_[k + 1] - mass_table_[k]);
}

std::size_t GaussianRayPattern::FirstRayAtOrBeyond(double theta) const {
  // Ring k is reached when θ_k ≥ theta.
  const auto k = static_cast<std::size_t>(
      std::lower_bound(ring_theta_.begin(), ring_theta_.end(), theta) - ring_theta_.begin());
  return k * spokes();
}

}  // namespace intentscope::gaze
