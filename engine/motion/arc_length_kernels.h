#pragma once

// The arithmetic of ArcLengthTables and SampleByArcLength (hobby_spline.h)
// on raw arrays, for a vector of kLanes doubles (GCC/Clang vector extension):
// hobby_spline.cpp instantiates it with Lanes2 (SSE2), arc_length_avx2.cpp
// with Lanes4. Each lane gets exactly the scalar operations written, so both
// give the results of one-at-a-time scalar code, bit for bit. Nothing is
// included and everything has internal linkage: the AVX2 file must not emit
// an out-of-line copy of a shared inline function, which the linker could
// pick for generic code.
//
// Layouts: a segment is 12 doubles (p0, c0, c1, p1, each x y z), a table 33
// (kArcLengthChords + 1), points and tangents 3 per sample.

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace intentscope::motion::arc_length_kernels {
namespace {

constexpr int kChords = 32;

struct Lanes2 {
  static constexpr int kLanes = 2;
  using V = double __attribute__((vector_size(16)));
  // sqrtpd is the same correctly rounded sqrt as the scalar one.
  static V Sqrt(V x) {
#if defined(__SSE2__)
    return V(_mm_sqrt_pd(__m128d(x)));
#else
    return V{__builtin_sqrt(x[0]), __builtin_sqrt(x[1])};
#endif
  }
};
#if defined(__AVX2__)
struct Lanes4 {
  static constexpr int kLanes = 4;
  using V = double __attribute__((vector_size(32)));
  static V Sqrt(V x) { return V(_mm256_sqrt_pd(__m256d(x))); }
};
#endif

// tables[33 i ..] for segments[12 i ..], i < n. kLanes segments side by side,
// one per lane (a short last batch repeats its last segment), so that their
// dependency chains (forward differences, running sum) and square roots
// overlap.
template <typename L>
void Tables(const double* segments, long n, double* tables) {
  using V = typename L::V;
  constexpr double h = 1.0 / kChords;
  for (long first = 0; first < n; first += L::kLanes) {
    const long count = n - first < L::kLanes ? n - first : L::kLanes;
    // The chords' vectors by forward differences of the cubic in power form,
    // B(u) = a u³ + b u² + c u + p0: three vector additions per chord instead
    // of a Bernstein evaluation (rounding drift over 32 steps ≈ 1e−15 m).
    V d1[3], d2[3], d3[3];
    for (int l = 0; l < L::kLanes; ++l) {
      const double* s = segments + 12 * (first + (l < count ? l : count - 1));
      for (int k = 0; k < 3; ++k) {
        const double p0 = s[k], c0 = s[3 + k], c1 = s[6 + k], p1 = s[9 + k];
        const double c = 3.0 * (c0 - p0);
        const double b = 3.0 * (c1 - 2.0 * c0 + p0);
        const double a = p1 - 3.0 * c1 + 3.0 * c0 - p0;
        d1[k][l] = a * (h * h * h) + b * (h * h) + c * h;  // B(h) − B(0)
        d2[k][l] = a * (6.0 * h * h * h) + b * (2.0 * h * h);
        d3[k][l] = a * (6.0 * h * h * h);
      }
    }
    // Squared chord lengths, then their roots, so the roots leave the
    // forward-difference chain; then the running sums in order.
    V chord[kChords];
    for (int i = 0; i < kChords; ++i) {
      chord[i] = d1[0] * d1[0] + d1[1] * d1[1] + d1[2] * d1[2];
      for (int k = 0; k < 3; ++k) {
        d1[k] += d2[k];
        d2[k] += d3[k];
      }
    }
    for (V& c : chord) c = L::Sqrt(c);
    V sum{};
    for (long l = 0; l < count; ++l) tables[(kChords + 1) * (first + l)] = 0.0;
    for (int i = 0; i < kChords; ++i) {
      sum += chord[i];
      for (long l = 0; l < count; ++l) tables[(kChords + 1) * (first + l) + i + 1] = sum[l];
    }
  }
}

// kSamples points at equal arc length and their unit tangents; returns the
// length. kLanes samples at a time, each getting the operations of the
// scalar parameter search, CubicBezier::Evaluate, Derivative and Eigen's
// norm(): their dependency chains (division, square root, division)
// overlap. Branches are selects, with divisors never 0.
template <typename L, int kSamples>
double Sample(const double* segment, const double* cumulative, double* points, double* tangents) {
  using V = typename L::V;
  constexpr int kGroups = (kSamples + L::kLanes - 1) / L::kLanes;
  const double* p0 = segment;
  const double* c0 = segment + 3;
  const double* c1 = segment + 6;
  const double* p1 = segment + 9;
  const double length = cumulative[kChords];
  const V zero{};  // zero + x: x in every lane
  // Per sample the chord holding its arc length `target`: the last i ≤ 31
  // with cumulative[i] < target (or 0). The table is non-decreasing, so a
  // branchless binary search finds it; a linear walk's exits were
  // unpredictable branches. The last sample (and the padding) is u = 1.
  constexpr int kPadded = kGroups * L::kLanes;
  double target[kPadded], start[kPadded], end[kPadded], chord_index[kPadded], interior[kPadded];
  for (int j = 0; j < kPadded; ++j) {
    target[j] = length * static_cast<double>(j + 1) / kSamples;
    int chord = 0;
    for (int step = kChords / 2; step > 0; step /= 2) chord += cumulative[chord + step] < target[j] ? step : 0;
    start[j] = cumulative[chord];
    end[j] = cumulative[chord + 1];
    chord_index[j] = chord;
    interior[j] = j + 1 < kSamples && length > 0.0 ? 1.0 : 0.0;
  }
  for (int g = 0; g < kGroups; ++g) {
    V tg, lo, hi, c, in;
    for (int l = 0; l < L::kLanes; ++l) {
      const int j = g * L::kLanes + l;
      tg[l] = target[j];
      lo[l] = start[j];
      hi[l] = end[j];
      c[l] = chord_index[j];
      in[l] = interior[j];
    }
    const V span = hi - lo;
    const auto positive = span > 0.0;
    const V fraction = positive ? (tg - lo) / (positive ? span : zero + 1.0) : zero;
    const V t = in > 0.5 ? (c + fraction) / double{kChords} : zero + 1.0;
    const V v = 1.0 - t;
    const V b0 = v * v * v, b1 = 3.0 * v * v * t, b2 = 3.0 * v * t * t, b3 = t * t * t;
    const V e0 = 3.0 * v * v, e1 = 6.0 * v * t, e2 = 3.0 * t * t;
    V point[3], tangent[3];
    for (int k = 0; k < 3; ++k) {
      point[k] = t == 1.0 ? zero + p1[k] : b0 * p0[k] + b1 * c0[k] + b2 * c1[k] + b3 * p1[k];
      tangent[k] = e0 * (c0[k] - p0[k]) + e1 * (c1[k] - c0[k]) + e2 * (p1[k] - c1[k]);
    }
    // At an end whose control point coincides with it the derivative vanishes;
    // the second-order direction is then towards the other control point.
    const auto vanishes = tangent[0] * tangent[0] + tangent[1] * tangent[1] + tangent[2] * tangent[2] < 1e-24;
    for (int k = 0; k < 3; ++k) {
      const V fallback = t > 0.5 ? zero + (p1[k] - c0[k]) : zero + (c1[k] - p0[k]);
      tangent[k] = vanishes ? fallback : tangent[k];
    }
    const V norm = L::Sqrt(tangent[0] * tangent[0] + tangent[1] * tangent[1] + tangent[2] * tangent[2]);
    const auto nonzero = norm > 1e-12;
    const V divisor = nonzero ? norm : zero + 1.0;
    for (int k = 0; k < 3; ++k) tangent[k] = nonzero ? tangent[k] / divisor : zero;
    for (int l = 0; l < L::kLanes && g * L::kLanes + l < kSamples; ++l) {
      for (int k = 0; k < 3; ++k) {
        points[3 * (g * L::kLanes + l) + k] = point[k][l];
        tangents[3 * (g * L::kLanes + l) + k] = tangent[k][l];
      }
    }
  }
  return length;
}

}  // namespace
}  // namespace intentscope::motion::arc_length_kernels
