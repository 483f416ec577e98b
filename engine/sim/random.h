#pragma once

// Portable random draws for the simulator. std::uniform_real_distribution and
// std::normal_distribution are implementation-defined (libstdc++ and libc++
// give different numbers for the same engine state), so the simulator draws
// only raw 64-bit words from std::mt19937_64 (whose output the standard fixes)
// and turns them into uniforms and normals here. With this, a seed gives the
// same study on every standard library; only the last ulp of std::log/std::cos
// may differ between math libraries.

#include <cmath>
#include <cstdint>
#include <random>

namespace intentscope::sim {

/// SplitMix64 finalizer (Steele, Lea & Flood 2014): a bijective 64-bit mix,
/// used to derive independent stream seeds from (seed, participant, block,
/// trial) so that no trial's random numbers depend on any other trial's.
constexpr std::uint64_t Mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// Seed of a sub-stream: Mix64 folded over the path of indices.
constexpr std::uint64_t StreamSeed(std::uint64_t seed, std::uint64_t a, std::uint64_t b = 0, std::uint64_t c = 0,
                                   std::uint64_t d = 0) {
  std::uint64_t h = Mix64(seed);
  h = Mix64(h ^ (a + 0x1000));
  h = Mix64(h ^ (b + 0x2000));
  h = Mix64(h ^ (c + 0x3000));
  return Mix64(h ^ (d + 0x4000));
}

/// A seeded generator with portable draws. Not thread-safe; one per trial.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1), 53 random bits.
  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  /// Uniform integer in [0, n), n > 0 (from 53 bits; bias < n / 2^53).
  std::uint64_t Index(std::uint64_t n) {
    const auto i = static_cast<std::uint64_t>(Uniform() * static_cast<double>(n));
    return i < n ? i : n - 1;
  }
  bool Bernoulli(double p) { return Uniform() < p; }
  /// Standard normal by Box–Muller; the pair's second value is kept for the
  /// next call (deterministic for a given call sequence).
  double Normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - Uniform();  // (0, 1]
    const double u2 = Uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    spare_ = radius * std::sin(6.283185307179586 * u2);
    has_spare_ = true;
    return radius * std::cos(6.283185307179586 * u2);
  }
  double Normal(double mean, double sd) { return mean + sd * Normal(); }
  /// Normal truncated to [lo, hi] by clamping a draw (draws are rarely clamped
  /// with the bounds used here, >= 2.5 sd).
  double ClampedNormal(double mean, double sd, double lo, double hi) {
    const double x = Normal(mean, sd);
    return x < lo ? lo : (x > hi ? hi : x);
  }
  /// Log-normal with median `median` and log-sd `log_sd`.
  double LogNormal(double median, double log_sd) { return median * std::exp(log_sd * Normal()); }
  /// Gamma(shape k, scale theta) for integer k: sum of k exponentials.
  double GammaInt(int k, double theta) {
    double s = 0.0;
    for (int i = 0; i < k; ++i) s += -std::log(1.0 - Uniform());
    return s * theta;
  }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

/// In-place Fisher–Yates shuffle with portable indices.
template <typename Vector>
void Shuffle(Vector& v, Rng& rng) {
  for (std::size_t i = v.size(); i > 1; --i) {
    const std::size_t j = static_cast<std::size_t>(rng.Index(i));
    std::swap(v[i - 1], v[j]);
  }
}

}  // namespace intentscope::sim
