#pragma once

// Implementation of SampleByArcLength (declared in hobby_spline.h).

#include <array>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <Eigen/Core>

namespace intentscope::motion {

template <int kSamples>
double SampleByArcLength(const CubicBezier3d& segment, std::array<Eigen::Vector3d, kSamples>& points,
                         std::array<Eigen::Vector3d, kSamples>& tangents) {
  constexpr int kChords = 32;
  std::array<double, kChords + 1> cumulative;
  cumulative[0] = 0.0;
  // The chords' vectors by forward differences of the cubic in power form,
  // B(u) = a u³ + b u² + c u + p0: three vector additions per chord instead of
  // a Bernstein evaluation (rounding drift over 32 steps ≈ 1e−15 m).
  constexpr double h = 1.0 / kChords;
  const Eigen::Vector3d c = 3.0 * (segment.c0 - segment.p0);
  const Eigen::Vector3d b = 3.0 * (segment.c1 - 2.0 * segment.c0 + segment.p0);
  const Eigen::Vector3d a = segment.p1 - 3.0 * segment.c1 + 3.0 * segment.c0 - segment.p0;
  Eigen::Vector3d d1 = a * (h * h * h) + b * (h * h) + c * h;  // B(h) − B(0)
  Eigen::Vector3d d2 = a * (6.0 * h * h * h) + b * (2.0 * h * h);
  const Eigen::Vector3d d3 = a * (6.0 * h * h * h);
  // Squared chord lengths first, then the square roots two at a time (SSE2's
  // sqrtpd is the same correctly rounded sqrt as the scalar one), so the
  // roots leave the forward-difference chain; then the running sum in order.
  alignas(16) std::array<double, kChords> chord_length;
  for (int i = 0; i < kChords; ++i) {
    chord_length[i] = d1.squaredNorm();
    d1 += d2;
    d2 += d3;
  }
#if defined(__SSE2__)
  for (int i = 0; i < kChords; i += 2)
    _mm_store_pd(chord_length.data() + i, _mm_sqrt_pd(_mm_load_pd(chord_length.data() + i)));
#else
  for (double& l : chord_length) l = std::sqrt(l);
#endif
  for (int i = 1; i <= kChords; ++i) cumulative[i] = cumulative[i - 1] + chord_length[i - 1];
  const double length = cumulative[kChords];
  int chord = 0;
  for (int j = 0; j < kSamples; ++j) {
    double u = 1.0;
    if (j + 1 < kSamples && length > 0.0) {
      const double target = length * static_cast<double>(j + 1) / kSamples;
      while (chord < kChords - 1 && cumulative[chord + 1] < target) ++chord;
      const double span = cumulative[chord + 1] - cumulative[chord];
      const double fraction = span > 0.0 ? (target - cumulative[chord]) / span : 0.0;
      u = (chord + fraction) / kChords;
    }
    points[j] = u == 1.0 ? segment.p1 : segment.Evaluate(u);
    Eigen::Vector3d tangent = segment.Derivative(u);
    // At an end whose control point coincides with it the derivative vanishes;
    // the second-order direction is then towards the other control point.
    if (tangent.squaredNorm() < 1e-24) tangent = u > 0.5 ? segment.p1 - segment.c0 : segment.c1 - segment.p0;
    const double norm = tangent.norm();
    tangents[j] = norm > 1e-12 ? Eigen::Vector3d(tangent / norm) : Eigen::Vector3d::Zero();
  }
  return length;
}

}  // namespace intentscope::motion
