#pragma once

// exp(a − b) over arrays with a ≤ b elementwise, written so that GCC vectorises
// it at the baseline SSE2 level (no libm call, no branch): the scaled
// forward–backward needs exp(log b_k(t) − max_j log b_j(t)) for every state
// and sample, and this is the hot part of it.
//
//   x = n·ln 2 + r, n = round(x / ln 2), |r| ≤ ln 2 / 2 (Cody–Waite, fdlibm's
//   split of ln 2, so n·ln2_hi is exact); e^r by its Taylor polynomial of
//   degree 13 (truncation < 5e-18); 2^n built in the exponent bits.
// Relative error ≤ 3e-16 (tested against std::exp). Arguments below −708
// (results < 2.2e-308), −inf and NaN give exactly 0: the caller only uses the
// values relative to 1 (the maximum), so a flushed subnormal is irrelevant.
// Preconditions: a ≤ b (x = a − b > 0 is not range-checked); the three
// arrays do not overlap. GCC if-converts the two selects only without
// -ftrapping-math, so engine/hmm compiles with -fno-trapping-math (no code
// here reads floating-point exception flags; results are unchanged).

#include <bit>
#include <cstddef>
#include <cstdint>

namespace intentscope::hmm {

inline void ExpOfDifference(const double* __restrict a, const double* __restrict b, double* __restrict out,
                            std::ptrdiff_t n) {
  constexpr double kLog2e = 1.4426950408889634073599;
  constexpr double kLn2Hi = 6.93147180369123816490e-01;
  constexpr double kLn2Lo = 1.90821492927058770002e-10;
  constexpr double kShifter = 0x1.8p52;  // t = x/ln2 + 1.5·2^52 rounds to an integer
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const double x0 = a[i] - b[i];
    const bool tiny = !(x0 > -708.0);
    const double x = tiny ? -708.0 : x0;
    const double t = x * kLog2e + kShifter;
    const double nd = t - kShifter;
    const double r = (x - nd * kLn2Hi) - nd * kLn2Lo;
    double p = 1.0 / 6227020800.0;  // 1/13!
    p = p * r + 1.0 / 479001600.0;
    p = p * r + 1.0 / 39916800.0;
    p = p * r + 1.0 / 3628800.0;
    p = p * r + 1.0 / 362880.0;
    p = p * r + 1.0 / 40320.0;
    p = p * r + 1.0 / 5040.0;
    p = p * r + 1.0 / 720.0;
    p = p * r + 1.0 / 120.0;
    p = p * r + 1.0 / 24.0;
    p = p * r + 1.0 / 6.0;
    p = p * r + 0.5;
    p = p * r + 1.0;
    p = p * r + 1.0;
    // The low bits of t hold n (two's complement relative to the shifter).
    const std::int64_t k = std::bit_cast<std::int64_t>(t) - std::bit_cast<std::int64_t>(kShifter);
    const double scale = std::bit_cast<double>(static_cast<std::uint64_t>(k + 1023) << 52);
    const double v = p * scale;
    out[i] = tiny ? 0.0 : v;
  }
}

}  // namespace intentscope::hmm
