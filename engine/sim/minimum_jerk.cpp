#include "engine/sim/minimum_jerk.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/LU>

namespace intentscope::sim {
namespace {

constexpr int kMaxUnknowns = 6 * (MinimumJerkPath::kMaxPoints - 1);
using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxUnknowns, kMaxUnknowns>;
using Rhs = Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxUnknowns, 3>;

// Row of the m-th time derivative of a normalized quintic at u, for a segment
// of duration h: d^m/dt^m Σ c_k u^k = h^-m Σ k!/(k-m)! c_k u^(k-m).
Eigen::Matrix<double, 1, 6> DerivativeRow(int m, double u, double h) {
  Eigen::Matrix<double, 1, 6> row = Eigen::Matrix<double, 1, 6>::Zero();
  for (int k = m; k < 6; ++k) {
    double falling = 1.0;
    for (int j = 0; j < m; ++j) falling *= k - j;
    row(k) = falling * std::pow(u, k - m) / std::pow(h, m);
  }
  return row;
}

}  // namespace

MinimumJerkPath::MinimumJerkPath() {
  times_[1] = 1.0;
  coefficients_[0].setZero();
}

MinimumJerkPath::MinimumJerkPath(std::span<const Eigen::Vector3d> points, std::span<const double> times) {
  if (points.size() != times.size() || points.size() < 2 || points.size() > static_cast<std::size_t>(kMaxPoints))
    throw std::invalid_argument("MinimumJerkPath: need 2..6 points with one time each");
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (!std::isfinite(times[i]) || !points[i].allFinite() || (i > 0 && !(times[i] > times[i - 1])))
      throw std::invalid_argument("MinimumJerkPath: times must be finite and strictly increasing");
    times_[i] = times[i];
  }
  segments_ = static_cast<int>(points.size()) - 1;
  const int n = 6 * segments_;
  Matrix a = Matrix::Zero(n, n);
  Rhs b = Rhs::Zero(n, 3);
  int row = 0;
  auto h = [&](int s) { return times_[s + 1] - times_[s]; };
  // Rest at both ends.
  for (int m = 0; m < 3; ++m, ++row) {
    a.block<1, 6>(row, 0) = DerivativeRow(m, 0.0, h(0));
    if (m == 0) b.row(row) = points[0].transpose();
  }
  for (int m = 0; m < 3; ++m, ++row) {
    a.block<1, 6>(row, 6 * (segments_ - 1)) = DerivativeRow(m, 1.0, h(segments_ - 1));
    if (m == 0) b.row(row) = points[segments_].transpose();
  }
  // Interior via points: both neighbours pass through it; derivatives 1..4 match.
  for (int j = 1; j < segments_; ++j) {
    a.block<1, 6>(row, 6 * (j - 1)) = DerivativeRow(0, 1.0, h(j - 1));
    b.row(row++) = points[j].transpose();
    a.block<1, 6>(row, 6 * j) = DerivativeRow(0, 0.0, h(j));
    b.row(row++) = points[j].transpose();
    for (int m = 1; m <= 4; ++m, ++row) {
      a.block<1, 6>(row, 6 * (j - 1)) = DerivativeRow(m, 1.0, h(j - 1));
      a.block<1, 6>(row, 6 * j) = -DerivativeRow(m, 0.0, h(j));
    }
  }
  const Rhs x = a.partialPivLu().solve(b);
  for (int s = 0; s < segments_; ++s) coefficients_[s] = x.block<6, 3>(6 * s, 0).transpose();
}

int MinimumJerkPath::Segment(double t) const {
  int s = 0;
  while (s < segments_ - 1 && t >= times_[s + 1]) ++s;
  return s;
}

Eigen::Vector3d MinimumJerkPath::Position(double t) const {
  t = std::clamp(t, times_[0], times_[segments_]);
  const int s = Segment(t);
  const double h = times_[s + 1] - times_[s];
  const double u = (t - times_[s]) / h;
  Eigen::Vector3d x = coefficients_[s].col(5);
  for (int k = 4; k >= 0; --k) x = x * u + coefficients_[s].col(k);
  return x;
}

Eigen::Vector3d MinimumJerkPath::Velocity(double t) const {
  if (t <= times_[0] || t >= times_[segments_]) return Eigen::Vector3d::Zero();
  const int s = Segment(t);
  const double h = times_[s + 1] - times_[s];
  const double u = (t - times_[s]) / h;
  Eigen::Vector3d v = 5.0 * coefficients_[s].col(5);
  for (int k = 4; k >= 1; --k) v = v * u + k * coefficients_[s].col(k);
  return v / h;
}

double MinimumJerkProfile(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
}

}  // namespace intentscope::sim
