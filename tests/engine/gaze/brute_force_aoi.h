#pragma once

// SPEC §4 taken literally, as an oracle for the AOI renderer: an n × n grid
// of rays over the cap's square on the gaze's gnomonic tangent plane, one
// ray at a seeded random point of each cell, weighted by the density there
// times the cell's area (density × solid angle); a ray's weight goes to the
// first bounding box it hits (slab test). Its error is sampling error,
// ~1e-4 at n = 800 for the paper's scene.

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "engine/gaze/gaussian_cap.h"
#include "engine/scene/scene.h"

namespace intentscope::gaze::testing {

/// Mass per scene object (index j + 1; index 0: nothing hit) for objects at
/// `poses` (scene order).
inline std::vector<double> BruteForceMasses(const scene::Scene& scene, const std::vector<scene::Pose>& poses,
                                            const GaussianCap& cap, const Eigen::Vector3d& eye,
                                            const Eigen::Vector3d& gaze, int n, std::uint64_t seed) {
  const Eigen::Vector3d g = gaze.normalized();
  Eigen::Vector3d u = g.cross(Eigen::Vector3d::UnitZ());
  if (u.norm() < 1e-6) u = g.cross(Eigen::Vector3d::UnitX());
  u.normalize();
  const Eigen::Vector3d v = g.cross(u);
  std::vector<Eigen::Matrix3d> rotation;
  for (const scene::Pose& p : poses) rotation.push_back(p.orientation.toRotationMatrix());
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(0.0, 1.0);
  const double l = cap.half_width(), h = 2.0 * l / n;
  std::vector<double> mass(scene.size() + 1, 0.0);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x = -l + (i + jitter(rng)) * h, y = -l + (j + jitter(rng)) * h;
      const double weight = cap.Density(x, y) * h * h;
      if (weight == 0.0) continue;
      const Eigen::Vector3d d = x * u + y * v + g;
      double best = std::numeric_limits<double>::infinity();
      int owner = -1;
      for (std::size_t k = 0; k < scene.size(); ++k) {
        const Eigen::Vector3d o = rotation[k].transpose() * (eye - poses[k].position);
        const Eigen::Vector3d dl = rotation[k].transpose() * d;
        const Eigen::Vector3d half = scene.object(k).shape.HalfExtents();
        double near = -std::numeric_limits<double>::infinity();
        double far = std::numeric_limits<double>::infinity();
        for (int a = 0; a < 3; ++a) {
          double t0 = (-half[a] - o[a]) / dl[a], t1 = (half[a] - o[a]) / dl[a];
          if (t0 > t1) std::swap(t0, t1);
          near = std::max(near, t0);
          far = std::min(far, t1);
        }
        if (near <= far && near > 0.0 && near < best) {
          best = near;
          owner = static_cast<int>(k);
        }
      }
      mass[static_cast<std::size_t>(owner + 1)] += weight;
    }
  }
  return mass;
}

}  // namespace intentscope::gaze::testing
