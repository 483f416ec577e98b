#include "engine/gaze/gaussian_cap.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "engine/common/input_error.h"

namespace intentscope::gaze {

namespace {

constexpr int kTableSteps = 16384;
constexpr int kKernelSteps = 1024;
constexpr int kSimpsonPerKernelStep = 8;
// 3-point Gauss–Legendre on [0, 1].
constexpr double kNode = 0.3872983346207417;  // √(3/5) / 2
constexpr double kOuterWeight = 5.0 / 18.0;
constexpr double kInnerWeight = 8.0 / 18.0;

inline double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

GaussianCap::GaussianCap(double sigma, int steps) : sigma_(sigma), steps_(steps) {
  if (!(sigma > 0.0) || !(sigma <= std::numbers::pi / 12.0)) {
    throw InputError("<aoi options>", 0, 0, "sigma", fmt::format("expected a gaze σ in (0, π/12] rad, got {}", sigma));
  }
  if (steps < 4 || steps > 512) {
    throw InputError("<aoi options>", 0, 0, "quadrature_steps",
                     fmt::format("expected 4 to 512 quadrature steps per cap, got {}", steps));
  }
  auto f = [sigma](double t) { return std::exp(-t * t / (2.0 * sigma * sigma)) * std::sin(t); };
  auto simpson = [&f](double a, double b, int n) {
    const double h = (b - a) / n;
    double s = f(a) + f(b);
    for (int k = 1; k < n; ++k) s += (k % 2 ? 4.0 : 2.0) * f(a + k * h);
    return s * h / 3.0;
  };
  // G(θ) = ∫₀^θ exp(−t²/2σ²) sin t dt up to θ_max = min(π, 10σ) (the tail
  // beyond 10σ is below e^-50); Z = 2π G(θ_max).
  const double theta_max = std::min(std::numbers::pi, 10.0 * sigma);
  table_step_ = theta_max / kTableSteps;
  mass_table_.resize(kTableSteps + 1);
  mass_table_[0] = 0.0;
  for (int k = 0; k < kTableSteps; ++k) {
    mass_table_[k + 1] = mass_table_[k] + simpson(k * table_step_, (k + 1) * table_step_, 2);
  }
  const double total = mass_table_.back();
  inv_z_ = 1.0 / (2.0 * std::numbers::pi * total);
  for (double& m : mass_table_) m /= total;

  half_width_ = std::tan(cap_angle());
  step_length_ = 2.0 * half_width_ / steps_;
  // K(q) = F(√q)/q on a uniform grid in q, F from Simpson's rule between the
  // nodes' angles (exact to rounding for this smooth integrand).
  const double l2 = half_width_ * half_width_;
  kernel_step_ = l2 / kKernelSteps;
  kernel_.resize(kKernelSteps + 1);
  kernel_[0] = 0.5 * inv_z_;  // F ≈ ρ(0) r²/2 near the gaze
  double g = 0.0, theta = 0.0;
  for (int k = 1; k <= kKernelSteps; ++k) {
    const double next = k == kKernelSteps ? cap_angle() : std::atan(std::sqrt(k * kernel_step_));
    g += simpson(theta, next, kSimpsonPerKernelStep);
    theta = next;
    kernel_[k] = g / total / (2.0 * std::numbers::pi) / (k * kernel_step_);
  }
  cap_mass_ = g / total;
  rim_f_ = cap_mass_ / (2.0 * std::numbers::pi);
}

double GaussianCap::MassWithin(double theta) const {
  if (!(theta > 0.0)) return 0.0;
  const double u = theta / table_step_;
  if (u >= kTableSteps) return 1.0;
  const auto k = static_cast<std::size_t>(u);
  const double frac = u - static_cast<double>(k);
  return mass_table_[k] + frac * (mass_table_[k + 1] - mass_table_[k]);
}

double GaussianCap::Density(double x, double y) const {
  const double r2 = x * x + y * y;
  const double theta = std::atan(std::sqrt(r2));
  if (theta > cap_angle()) return 0.0;
  const double jacobian = 1.0 / ((1.0 + r2) * std::sqrt(1.0 + r2));
  return std::exp(-theta * theta / (2.0 * sigma_ * sigma_)) * inv_z_ * jacobian;
}

// Cubic (4-point Lagrange) interpolation: K is analytic in q, so the table
// error is ~(Δq/2σ²)⁴ ≈ 1e-13 relative.
double GaussianCap::Kernel(double q) const {
  const double u = std::clamp(q / kernel_step_, 0.0, static_cast<double>(kKernelSteps));
  const int k = std::clamp(static_cast<int>(u) - 1, 0, kKernelSteps - 3);
  const double t = u - k;  // in [0, 3]: position among nodes k .. k+3
  const double* c = kernel_.data() + k;
  const double t1 = t - 1.0, t2 = t - 2.0, t3 = t - 3.0;
  return (-c[0] * t1 * t2 * t3 + 3.0 * c[1] * t * t2 * t3 - 3.0 * c[2] * t * t1 * t3 + c[3] * t * t1 * t2) / 6.0;
}

double GaussianCap::SegmentMass(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  const double cross = Cross(a, b);
  if (cross == 0.0) return 0.0;  // on a line through the gaze: no angle swept
  const Eigen::Vector2d d = b - a;
  const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / step_length_)));
  const double inv_n = 1.0 / n;
  double sum = 0.0;
  for (int j = 0; j < n; ++j) {
    const double mid = (j + 0.5) * inv_n;
    const double off = kNode * inv_n;
    sum += kOuterWeight * (Kernel((a + (mid - off) * d).squaredNorm()) + Kernel((a + (mid + off) * d).squaredNorm())) +
           kInnerWeight * Kernel((a + mid * d).squaredNorm());
  }
  return cross * sum * inv_n;
}

double GaussianCap::ArcMass(const Eigen::Vector2d& p, const Eigen::Vector2d& q) const {
  return rim_f_ * std::atan2(Cross(p, q), p.dot(q));
}

double GaussianCap::PolygonMass(const std::vector<Eigen::Vector2d>& polygon) const {
  double m = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    m += SegmentMass(polygon[i], polygon[(i + 1) % polygon.size()]);
  }
  return m;
}

}  // namespace intentscope::gaze
