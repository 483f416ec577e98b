// Compiled with -mavx2 -mfma (CMakeLists.txt). Everything here but the entry
// points has internal linkage, and nothing from the standard library or
// Eigen is included: an out-of-line copy of a shared inline function built
// with AVX could otherwise be picked by the linker for generic code. No
// namespace-scope object needs a constructor, so no AVX code runs at startup.
//
// Two layouts. Emissions (any K, used by EM, Score, Decode): a sequence is
// column-major, so four consecutive samples of one feature are contiguous and
// a register holds feature i of four samples; constants are broadcast.
// EmitForward4 and ScaledEmission4 (K ≤ 4): a register holds the four states
// of one sample, so each constant is a plain memory operand, the max over
// states and the exp take one register per sample, and the result is already
// the forward recursion's vector; no transposition, no masked tail.

#include "engine/hmm/avx2_kernels.h"

#if defined(INTENTSCOPE_HMM_AVX2)

#include <immintrin.h>

#include <type_traits>

namespace intentscope::hmm::avx2 {
namespace {

using V = __m256d;
using Index = std::ptrdiff_t;

inline V Set(double v) { return _mm256_set1_pd(v); }
inline V Bcast(const double* p) { return _mm256_broadcast_sd(p); }

// Lanes [0, n) of four, for maskload/maskstore.
inline __m256i LaneMask(Index n) { return _mm256_cmpgt_epi64(_mm256_set1_epi64x(n), _mm256_setr_epi64x(0, 1, 2, 3)); }

template <bool kTail>
inline V Load(const double* p, __m256i mask) {
  if constexpr (kTail) {
    return _mm256_maskload_pd(p, mask);  // masked lanes read nothing (may be past the end)
  } else {
    return _mm256_loadu_pd(p);
  }
}

// log N(x_t | μ_k, Σ_k) for the four samples starting at x. The generic
// kernel divides by L_ii after the substitution, y_i = (x_i − μ_i −
// Σ_{j<i} L_ij y_j) / L_ii; here the division is moved onto the terms,
// y_i = (x_i − μ_i)/L_ii − Σ_{j<i} (L_ij/L_ii) y_j, so that the chain from
// y_{i−1} to y_i is one FMA instead of an FMA and a multiply (these kernels
// are bound by latency as much as by throughput). x − μ is still formed
// first, so features with a large offset lose no more digits than before.
template <int D, bool kTail>
inline V LogDensity(const EmissionParams& p, int k, const double* x, Index ld, __m256i mask) {
  const double* U = p.unit_chol + static_cast<Index>(k) * D * D;
  const double* inv = p.inv_diag + static_cast<Index>(k) * D;
  V y[D];
  V sum = _mm256_setzero_pd();
#pragma GCC unroll 8
  for (int i = 0; i < D; ++i) {
    const V d = _mm256_sub_pd(Load<kTail>(x + i * ld, mask), Bcast(p.means + k + i * p.K));
    V v = _mm256_mul_pd(d, Bcast(inv + i));
#pragma GCC unroll 8
    for (int j = 0; j < i; ++j) v = _mm256_fnmadd_pd(Bcast(U + i + j * D), y[j], v);
    y[i] = v;
    sum = _mm256_fmadd_pd(v, v, sum);
  }
  return _mm256_fnmadd_pd(Set(0.5), sum, Bcast(p.log_norm + k));
}

template <int D>
void EmissionsD(const EmissionParams& p, const double* x, Index ld, Index T, double* out, Index ldo) {
  const __m256i all = _mm256_set1_epi64x(-1);
  for (int k = 0; k < p.K; ++k) {
    double* o = out + k * ldo;
    Index t = 0;
    for (; t + 4 <= T; t += 4) _mm256_storeu_pd(o + t, LogDensity<D, false>(p, k, x + t, ld, all));
    if (t < T) {
      const __m256i mask = LaneMask(T - t);
      _mm256_maskstore_pd(o + t, mask, LogDensity<D, true>(p, k, x + t, ld, mask));
    }
  }
}

// exp(x) for x ≤ 0: vector_exp.h's algorithm lane for lane (x ≤ −708, −inf
// and NaN give 0), with FMA.
inline V ExpNonPositive(V x0) {
  const V ok = _mm256_cmp_pd(x0, Set(-708.0), _CMP_GT_OQ);
  const V x = _mm256_blendv_pd(Set(-708.0), x0, ok);
  const V shifter = Set(0x1.8p52);
  const V t = _mm256_fmadd_pd(x, Set(1.4426950408889634073599), shifter);
  const V n = _mm256_sub_pd(t, shifter);
  V r = _mm256_fnmadd_pd(n, Set(6.93147180369123816490e-01), x);
  r = _mm256_fnmadd_pd(n, Set(1.90821492927058770002e-10), r);
  // Σ r^i / i! for i ≤ 13 by Estrin's scheme: the generic polynomial with a
  // dependency chain of 4 FMAs instead of 13 (5 % faster window scores; the
  // extra roundings leave ≤ 5e-16 relative error instead of 3e-16).
  const V r2 = _mm256_mul_pd(r, r), r4 = _mm256_mul_pd(r2, r2), r8 = _mm256_mul_pd(r4, r4);
  const V q0 = _mm256_fmadd_pd(r, Set(1.0), Set(1.0));
  const V q1 = _mm256_fmadd_pd(r, Set(1.0 / 6.0), Set(0.5));
  const V q2 = _mm256_fmadd_pd(r, Set(1.0 / 120.0), Set(1.0 / 24.0));
  const V q3 = _mm256_fmadd_pd(r, Set(1.0 / 5040.0), Set(1.0 / 720.0));
  const V q4 = _mm256_fmadd_pd(r, Set(1.0 / 362880.0), Set(1.0 / 40320.0));
  const V q5 = _mm256_fmadd_pd(r, Set(1.0 / 39916800.0), Set(1.0 / 3628800.0));
  const V q6 = _mm256_fmadd_pd(r, Set(1.0 / 6227020800.0), Set(1.0 / 479001600.0));
  const V s0 = _mm256_fmadd_pd(q1, r2, q0), s1 = _mm256_fmadd_pd(q3, r2, q2);
  const V s2 = _mm256_fmadd_pd(q5, r2, q4);
  const V u0 = _mm256_fmadd_pd(s1, r4, s0), u1 = _mm256_fmadd_pd(q6, r4, s2);
  const V q = _mm256_fmadd_pd(u1, r8, u0);
  const __m256i k = _mm256_sub_epi64(_mm256_castpd_si256(t), _mm256_castpd_si256(shifter));
  const __m256i biased = _mm256_add_epi64(k, _mm256_set1_epi64x(1023));
  const V scale = _mm256_castsi256_pd(_mm256_slli_epi64(biased, 52));
  return _mm256_and_pd(_mm256_mul_pd(q, scale), ok);
}

inline double HorizontalSum(V v) {
  __m128d s = _mm_add_pd(_mm256_castpd256_pd128(v), _mm256_extractf128_pd(v, 1));
  return _mm_cvtsd_f64(_mm_add_sd(s, _mm_unpackhi_pd(s, s)));
}

// The max of the four lanes, in every lane.
inline V LaneMax(V v) {
  const V m = _mm256_max_pd(v, _mm256_permute_pd(v, 0x5));
  return _mm256_max_pd(m, _mm256_permute2f128_pd(m, m, 0x01));
}

// f(std::integral_constant<int, D>{}) for the run-time D ≤ kMaxFeatures:
// the kernels keep a sample's D features in registers.
template <typename F>
decltype(auto) WithFeatures(int D, F&& f) {
  switch (D) {
    case 1:
      return f(std::integral_constant<int, 1>{});
    case 2:
      return f(std::integral_constant<int, 2>{});
    case 3:
      return f(std::integral_constant<int, 3>{});
    case 4:
      return f(std::integral_constant<int, 4>{});
    case 5:
      return f(std::integral_constant<int, 5>{});
    case 6:
      return f(std::integral_constant<int, 6>{});
    case 7:
      return f(std::integral_constant<int, 7>{});
    case 8:
      return f(std::integral_constant<int, 8>{});
    default:
      __builtin_trap();  // callers check D ≤ kMaxFeatures
  }
}

// Σ_t log c_t of a scaled forward recursion with few logs: multiply while
// the product stays normal.
struct LogScales {
  double log_lik = 0.0, product = 1.0;
  void Add(double c) {
    if (c < 1e-100) {
      log_lik += __builtin_log(c);
    } else {
      product *= c;
      if (product < 1e-200) {
        log_lik += __builtin_log(product);
        product = 1.0;
      }
    }
  }
  double Total() const { return log_lik + __builtin_log(product); }
};

// Offset of feature i's constants in the window lanes (avx2_kernels.h).
constexpr Index RowOffset(int i) { return 24 + 4 * (2 * i + i * (i - 1) / 2); }

// The K ≤ 4 log densities of sample x (features at stride ld), state k in
// lane k: the formula of LogDensity above with the states across the lanes,
// so every constant is a full-register memory operand instead of a broadcast.
// `bad` gets every lane set if |L⁻¹(x − μ)|² is not finite in some lane:
// a non-finite x (NaN and ±inf propagate into every lane's sum) or an
// overflow, i.e. all emissions −inf. With it the caller need not check the
// data before calling.
template <int D>
inline V LogDensities(const double* lanes, const double* x, Index ld, V& bad) {
  // Hide the pointer's value, or GCC hoists the 44 loop-invariant loads out
  // of the sample loop and, with 16 registers, spills them: every use would
  // become a reload plus an operation instead of one operation with a
  // memory operand.
  __asm__("" : "+r"(lanes));
  V y[D];
  V sum = _mm256_setzero_pd();
#pragma GCC unroll 8
  for (int i = 0; i < D; ++i) {
    const double* c = lanes + RowOffset(i);
    const V d = _mm256_sub_pd(Bcast(x + i * ld), _mm256_loadu_pd(c));
    V v = _mm256_mul_pd(d, _mm256_loadu_pd(c + 4));
#pragma GCC unroll 8
    for (int j = 0; j < i; ++j) v = _mm256_fnmadd_pd(_mm256_loadu_pd(c + 8 + 4 * j), y[j], v);
    y[i] = v;
    sum = _mm256_fmadd_pd(v, v, sum);
  }
  bad = _mm256_or_pd(bad, _mm256_cmp_pd(sum, Set(__builtin_inf()), _CMP_NLT_UQ));
  return _mm256_fnmadd_pd(Set(0.5), sum, _mm256_loadu_pd(lanes + 20));
}

}  // namespace

void Emissions(const EmissionParams& p, const double* x, Index ld, Index T, double* out, Index ldo) {
  WithFeatures(p.D, [&](auto d) { EmissionsD<decltype(d)::value>(p, x, ld, T, out, ldo); });
}

namespace {

// Column t of a K = 4, column-major T × 4 array with column stride ld, as a register.
inline V Row4(const double* e, Index ld, Index t) {
  return _mm256_setr_pd(e[t], e[ld + t], e[2 * ld + t], e[3 * ld + t]);
}

inline V Lane(V v, int i) {
  switch (i) {
    case 0:
      return _mm256_permute4x64_pd(v, 0x00);
    case 1:
      return _mm256_permute4x64_pd(v, 0x55);
    case 2:
      return _mm256_permute4x64_pd(v, 0xAA);
    default:
      return _mm256_permute4x64_pd(v, 0xFF);
  }
}

// Σ_i rows[i] · v_i: a tree, so only two FMAs sit on a recursion's chain.
inline V Combine(const V rows[4], V v) {
  const V s01 = _mm256_fmadd_pd(rows[1], Lane(v, 1), _mm256_mul_pd(rows[0], Lane(v, 0)));
  const V s23 = _mm256_fmadd_pd(rows[3], Lane(v, 3), _mm256_mul_pd(rows[2], Lane(v, 2)));
  return _mm256_add_pd(s01, s23);
}

// The scaled forward recursion of Forward4 and EmitForward4 from α̂_0's
// unnormalised cur: next(t, e) sets e to sample t's scaled emissions
// (false: the caller's separate steps decide). The emissions of t + 1 come
// first: they do not depend on the recursion, so they fill its latency.
template <typename Next>
double ScaledForward4(const V rows[4], V cur, const double* max, Index T, double min_scale, double* alpha_out,
                      double* scale, Next&& next) {
  LogScales scales;
  double max_sum = 0.0;
  for (Index t = 0;; ++t) {
    V e_next = _mm256_setzero_pd();
    if (t + 1 < T && !next(t + 1, e_next)) return __builtin_nan("");
    const double c = HorizontalSum(cur);
    if (!(c >= min_scale)) return __builtin_nan("");
    const double inv = 1.0 / c;
    if (scale) scale[t] = c;
    if (alpha_out) _mm256_storeu_pd(alpha_out + 4 * t, _mm256_mul_pd(cur, Set(inv)));
    max_sum += max[t];
    scales.Add(c);
    if (t + 1 == T) break;
    // αA first, the 1/c_t folded into the emission factor beside it.
    cur = _mm256_mul_pd(Combine(rows, cur), _mm256_mul_pd(e_next, Set(inv)));
  }
  return scales.Total() + max_sum;
}

}  // namespace

double Forward4(const double* startprob, const double* transmat_t, const double* e, Index ld, const double* max,
                Index T, double min_scale, double* alpha_out, double* scale) {
  V rows[4];  // row i of A, lanes j
  for (int i = 0; i < 4; ++i) rows[i] = _mm256_loadu_pd(transmat_t + 4 * i);
  const V cur = _mm256_mul_pd(_mm256_loadu_pd(startprob), Row4(e, ld, 0));
  return ScaledForward4(rows, cur, max, T, min_scale, alpha_out, scale, [&](Index t, V& out) {
    out = Row4(e, ld, t);
    return true;
  });
}

namespace {

template <int D>
double EmitForward4D(const double* lanes, const double* x, Index ld, Index T, double min_scale, double* e, Index lde,
                     double* max, double* alpha_out, double* scale) {
  V rows[4];  // row i of A, lanes j
  for (int i = 0; i < 4; ++i) rows[i] = _mm256_loadu_pd(lanes + 4 + 4 * i);
  V bad = _mm256_setzero_pd();
  // Sample t's scaled emissions (stored, as Emissions + ScaleEmissions store
  // them), or false when every state's density is 0.
  const auto emit = [&](Index t, V& out) {
    const V lb = LogDensities<D>(lanes, x + t, ld, bad);
    const V mx = LaneMax(lb);
    out = ExpNonPositive(_mm256_sub_pd(lb, mx));
    alignas(32) double v[4];
    _mm256_store_pd(v, out);
    for (int k = 0; k < 4; ++k) e[k * lde + t] = v[k];
    max[t] = _mm256_cvtsd_f64(mx);
    return max[t] > -__builtin_inf();
  };
  // Three samples ahead of the recursion: one sample's emissions (a chain
  // of ≈ 65 cycles through the substitution and the exp) no longer sit on
  // the step that consumes them, so the recursion's own chain (≈ 30 cycles)
  // sets the pace instead of their latency. ring[s & 3] holds sample s.
  constexpr Index kAhead = 3;
  V ring[4];
  for (Index s = 0; s <= kAhead && s < T; ++s)
    if (!emit(s, ring[s])) return __builtin_nan("");
  const double ll = ScaledForward4(rows, _mm256_mul_pd(_mm256_loadu_pd(lanes), ring[0]), max, T, min_scale, alpha_out,
                                   scale, [&](Index t, V& out) {
                                     out = ring[t & 3];
                                     return t + kAhead >= T || emit(t + kAhead, ring[(t + kAhead) & 3]);
                                   });
  return _mm256_movemask_pd(bad) != 0 ? __builtin_nan("") : ll;
}

}  // namespace

double EmitForward4(const double* lanes, int D, const double* x, Index ld, Index T, double min_scale, double* e,
                    Index lde, double* max, double* alpha_out, double* scale) {
  return WithFeatures(D, [&](auto d) {
    return EmitForward4D<decltype(d)::value>(lanes, x, ld, T, min_scale, e, lde, max, alpha_out, scale);
  });
}

bool Backward4(const double* transmat, const double* alpha, const double* e, Index ld, const double* scale, Index T,
               double max_beta, double* gamma, Index ldg, double* xi) {
  V cols[4];  // column j of A, lanes i
  for (int j = 0; j < 4; ++j) cols[j] = _mm256_loadu_pd(transmat + 4 * j);
  V m[4];  // column j of Σ_t α_t u_{t+1}ᵀ, lanes i
  for (int j = 0; j < 4; ++j) m[j] = xi ? _mm256_loadu_pd(xi + 4 * j) : _mm256_setzero_pd();
  V beta = Set(1.0);
  const auto store_gamma = [&](Index t) {
    const V ab = _mm256_mul_pd(_mm256_loadu_pd(alpha + 4 * t), beta);
    const double sum = HorizontalSum(ab);
    const double inv = 1.0 / sum;
    alignas(32) double g[4];
    _mm256_store_pd(g, _mm256_mul_pd(ab, Set(inv)));
    for (int k = 0; k < 4; ++k) gamma[k * ldg + t] = g[k];
    return sum > 0.0 && __builtin_isfinite(inv);
  };
  if (!store_gamma(T - 1)) return false;
  for (Index t = T - 2; t >= 0; --t) {
    const V u = _mm256_mul_pd(_mm256_mul_pd(Row4(e, ld, t + 1), beta), Set(1.0 / scale[t + 1]));
    if (xi) {
      const V a = _mm256_loadu_pd(alpha + 4 * t);
      for (int j = 0; j < 4; ++j) m[j] = _mm256_fmadd_pd(a, Lane(u, j), m[j]);
    }
    beta = Combine(cols, u);
    if (!(_mm256_cvtsd_f64(LaneMax(_mm256_max_pd(beta, _mm256_setzero_pd()))) < max_beta)) return false;
    if (!store_gamma(t)) return false;
  }
  if (xi)
    for (int j = 0; j < 4; ++j) _mm256_storeu_pd(xi + 4 * j, m[j]);
  return true;
}

void ExpOfDifference(const double* a, const double* b, double* out, Index n) {
  Index i = 0;
  for (; i + 4 <= n; i += 4) {
    const V d = _mm256_sub_pd(_mm256_loadu_pd(a + i), _mm256_loadu_pd(b + i));
    _mm256_storeu_pd(out + i, ExpNonPositive(d));
  }
  if (i < n) {
    const __m256i mask = LaneMask(n - i);
    const V d = _mm256_sub_pd(_mm256_maskload_pd(a + i, mask), _mm256_maskload_pd(b + i, mask));
    _mm256_maskstore_pd(out + i, mask, ExpNonPositive(d));
  }
}

namespace {

template <int D>
void ScaledEmission4D(const double* lanes, const double* x, double* log_b, double* b, double* shift) {
  V bad = _mm256_setzero_pd();
  const V lb = LogDensities<D>(lanes, x, 1, bad);
  const V mx = LaneMax(lb);
  // An overflowing |L⁻¹(x − μ)|² is a zero density (−inf), as in the generic
  // kernel; every state −inf leaves max −inf and b = exp(NaN) = 0.
  const V neg_inf = Set(-__builtin_inf());
  const V safe = _mm256_blendv_pd(lb, neg_inf, _mm256_cmp_pd(lb, lb, _CMP_UNORD_Q));
  _mm256_storeu_pd(log_b, safe);
  _mm256_storeu_pd(b, ExpNonPositive(_mm256_sub_pd(safe, mx)));
  *shift = _mm256_cvtsd_f64(mx);
}

}  // namespace

void ScaledEmission4(const double* lanes, int D, const double* x, double* log_b, double* b, double* shift) {
  WithFeatures(D, [&](auto d) { ScaledEmission4D<decltype(d)::value>(lanes, x, log_b, b, shift); });
}

namespace {

// Squared distances of the 4·B points from p to the four centres C (acc[b][c]
// for the points p + 4b …). B = 2 interleaves two blocks' chains of D
// dependent FMAs, which alone left the FMA units waiting on latency, and
// shares each broadcast centre coordinate between them.
template <int B, bool kTail>
inline void CentreDistances4(const double* X, Index ld, Index p, int D, const double* C, __m256i mask, V (&acc)[B][4]) {
#pragma GCC unroll 2
  for (int b = 0; b < B; ++b)
#pragma GCC unroll 4
    for (int c = 0; c < 4; ++c) acc[b][c] = _mm256_setzero_pd();
  for (int j = 0; j < D; ++j) {
    V x[B];
#pragma GCC unroll 2
    for (int b = 0; b < B; ++b) x[b] = Load<kTail>(X + j * ld + p + 4 * b, mask);
    const double* cj = C + 4 * j;
#pragma GCC unroll 4
    for (int c = 0; c < 4; ++c) {
      const V centre = Bcast(cj + c);
#pragma GCC unroll 2
      for (int b = 0; b < B; ++b) {
        const V d = _mm256_sub_pd(centre, x[b]);
        acc[b][c] = _mm256_fmadd_pd(d, d, acc[b][c]);
      }
    }
  }
}

// The nearest of the four centres for points p … p + 3 from their squared
// distances acc[c]: stores the labels (bytes) and, if dist is not null, the
// distances; true if a label changed.
template <bool kTail>
inline bool AssignNearest4(const V (&acc)[4], Index p, unsigned char* labels, double* dist, __m256i mask) {
  // Strictly smaller replaces: the lowest index wins ties.
  V best = acc[0], index = _mm256_setzero_pd();
  for (int c = 1; c < 4; ++c) {
    const V less = _mm256_cmp_pd(acc[c], best, _CMP_LT_OQ);
    best = _mm256_blendv_pd(best, acc[c], less);
    index = _mm256_blendv_pd(index, Set(static_cast<double>(c)), less);
  }
  // The four labels as bytes: 32-bit lanes packed to 16, then to 8 bits.
  const __m128i k32 = _mm256_cvttpd_epi32(index);
  const __m128i k8 = _mm_packus_epi16(_mm_packus_epi32(k32, k32), _mm_setzero_si128());
  if constexpr (!kTail) {
    const int fresh = _mm_cvtsi128_si32(k8);
    const int old = _mm_cvtsi128_si32(_mm_loadu_si32(labels + p));
    _mm_storeu_si32(labels + p, k8);
    if (dist) _mm256_storeu_pd(dist + p, best);
    return fresh != old;
  } else {
    alignas(32) double d[4];
    _mm256_store_pd(d, best);
    const unsigned fresh = static_cast<unsigned>(_mm_cvtsi128_si32(k8));
    const int lanes = _mm256_movemask_pd(_mm256_castsi256_pd(mask));
    bool changed = false;
    for (int l = 0; l < 4; ++l) {
      if (!(lanes & (1 << l))) continue;
      const auto k = static_cast<unsigned char>(fresh >> (8 * l));
      changed |= labels[p + l] != k;
      labels[p + l] = k;
      if (dist) dist[p + l] = d[l];
    }
    return changed;
  }
}

// Distances of the 4·B points from p to the M candidates (B = 2 interleaves
// two blocks' FMA chains, as in CentreDistances4).
template <int M, int B, bool kTail>
inline void SquaredDistancesBlock(const double* X, Index ld, Index p, int D, const double* const* c, const double* cap,
                                  double* const* out, __m256i mask) {
  V acc[B][M];
#pragma GCC unroll 2
  for (int b = 0; b < B; ++b)
#pragma GCC unroll 4
    for (int q = 0; q < M; ++q) acc[b][q] = _mm256_setzero_pd();
  for (int j = 0; j < D; ++j) {
    V x[B];
#pragma GCC unroll 2
    for (int b = 0; b < B; ++b) x[b] = Load<kTail>(X + j * ld + p + 4 * b, mask);
#pragma GCC unroll 4
    for (int q = 0; q < M; ++q) {
      const V centre = Bcast(c[q] + j);
#pragma GCC unroll 2
      for (int b = 0; b < B; ++b) {
        const V diff = _mm256_sub_pd(x[b], centre);
        acc[b][q] = _mm256_fmadd_pd(diff, diff, acc[b][q]);
      }
    }
  }
#pragma GCC unroll 2
  for (int b = 0; b < B; ++b) {
    const Index at = p + 4 * b;
    const V bound = cap ? Load<kTail>(cap + at, mask) : V{};
#pragma GCC unroll 4
    for (int q = 0; q < M; ++q) {
      const V d = cap ? _mm256_min_pd(acc[b][q], bound) : acc[b][q];
      if constexpr (kTail) {
        _mm256_maskstore_pd(out[q] + at, mask, d);
      } else {
        _mm256_storeu_pd(out[q] + at, d);
      }
    }
  }
}

template <int M>
void SquaredDistancesM(const double* X, Index ld, Index n, int D, const double* const* c, const double* cap,
                       double* const* out) {
  const __m256i all = _mm256_set1_epi64x(-1);
  Index p = 0;
  for (; p + 8 <= n; p += 8) SquaredDistancesBlock<M, 2, false>(X, ld, p, D, c, cap, out, all);
  for (; p + 4 <= n; p += 4) SquaredDistancesBlock<M, 1, false>(X, ld, p, D, c, cap, out, all);
  if (p < n) SquaredDistancesBlock<M, 1, true>(X, ld, p, D, c, cap, out, LaneMask(n - p));
}

// CentredMoments in chunks of kMomentChunk samples: first z = x − c_k of the
// chunk into a buffer (with the first moments), then the lower triangle of
// Σ γ z zᵀ tile by tile, two rows × four columns, whose eight accumulators
// stay in registers over the chunk. Formed in one pass, the 36 accumulators
// (D = 8) lived on the stack and every FMA waited on a store. Each
// accumulator still receives the same products in the same order.
constexpr Index kMomentChunk = 128;

template <int D>
struct MomentChunk {
  alignas(32) double z[D][kMomentChunk];
  alignas(32) double g[kMomentChunk];
};

constexpr int Tri(int i) { return i * (i + 1) / 2; }

template <int D, int I0, int J0>
inline void MomentTile(const MomentChunk<D>& c, int blocks, V* second) {
  constexpr int kRows = I0 + 1 < D ? 2 : 1;
  const auto used = [](int r, int col) { return J0 + col <= I0 + r; };  // lower triangle (j < D follows)
  V a[2][4];
#pragma GCC unroll 2
  for (int r = 0; r < kRows; ++r)
#pragma GCC unroll 4
    for (int col = 0; col < 4; ++col)
      if (used(r, col)) a[r][col] = second[Tri(I0 + r) + J0 + col];
  for (int b = 0; b < blocks; ++b) {
    const V g = _mm256_load_pd(c.g + 4 * b);
    V gz[2];
#pragma GCC unroll 2
    for (int r = 0; r < kRows; ++r) gz[r] = _mm256_mul_pd(g, _mm256_load_pd(c.z[I0 + r] + 4 * b));
#pragma GCC unroll 4
    for (int col = 0; col < 4; ++col) {
      if (!used(kRows - 1, col)) continue;
      const V zj = _mm256_load_pd(c.z[J0 + col] + 4 * b);
#pragma GCC unroll 2
      for (int r = 0; r < kRows; ++r)
        if (used(r, col)) a[r][col] = _mm256_fmadd_pd(gz[r], zj, a[r][col]);
    }
  }
#pragma GCC unroll 2
  for (int r = 0; r < kRows; ++r)
#pragma GCC unroll 4
    for (int col = 0; col < 4; ++col)
      if (used(r, col)) second[Tri(I0 + r) + J0 + col] = a[r][col];
  if constexpr (J0 + 4 <= I0 + kRows - 1) {
    MomentTile<D, I0, J0 + 4>(c, blocks, second);  // the row pair's next four columns
  } else if constexpr (I0 + 2 < D) {
    MomentTile<D, I0 + 2, 0>(c, blocks, second);
  }
}

template <int D>
void CentredMomentsD(const double* x, Index ld, Index T, int K, const double* gamma, Index ldg, const double* means,
                     double* s1, double* const* s2) {
  const __m256i all = _mm256_set1_epi64x(-1);
  MomentChunk<D> chunk;
  for (int k = 0; k < K; ++k) {
    V first[D];
    V second[Tri(D)];  // lower triangle, row i at Tri(i)
    V centre[D];
    for (int i = 0; i < D; ++i) {
      first[i] = _mm256_setzero_pd();
      centre[i] = Set(means[k + i * K]);
    }
    for (int i = 0; i < Tri(D); ++i) second[i] = _mm256_setzero_pd();
    const double* g_k = gamma + k * ldg;
    for (Index t0 = 0; t0 < T; t0 += kMomentChunk) {
      const Index len = T - t0 < kMomentChunk ? T - t0 : kMomentChunk;
      const int blocks = static_cast<int>((len + 3) / 4);
      for (int b = 0; b < blocks; ++b) {
        const Index t = t0 + 4 * b;
        // Masked loads only in the tail: they cost several plain loads on
        // some CPUs (AMD Zen) even with every lane set.
        const bool full = t + 4 <= T;
        const __m256i mask = full ? all : LaneMask(T - t);
        const auto load = [&](const double* p) { return full ? _mm256_loadu_pd(p) : _mm256_maskload_pd(p, mask); };
        const V g = load(g_k + t);  // 0 past T: those lanes add nothing
        _mm256_store_pd(chunk.g + 4 * b, g);
#pragma GCC unroll 8
        for (int i = 0; i < D; ++i) {
          const V z = _mm256_sub_pd(load(x + i * ld + t), centre[i]);
          _mm256_store_pd(chunk.z[i] + 4 * b, z);
          first[i] = _mm256_add_pd(first[i], _mm256_mul_pd(g, z));
        }
      }
      MomentTile<D, 0, 0>(chunk, blocks, second);
    }
    const auto lanes_sum = [](V v) {
      alignas(32) double l[4];
      _mm256_store_pd(l, v);
      return (l[0] + l[1]) + (l[2] + l[3]);
    };
    for (int i = 0; i < D; ++i) {
      s1[k + i * K] += lanes_sum(first[i]);
      for (int j = 0; j <= i; ++j) s2[k][i + j * D] += lanes_sum(second[Tri(i) + j]);
    }
  }
}

}  // namespace

void CentredMoments(const double* x, std::ptrdiff_t ld, std::ptrdiff_t T, int D, int K, const double* gamma,
                    std::ptrdiff_t ldg, const double* means, double* s1, double* const* s2) {
  switch (D) {
    case 1:
      return CentredMomentsD<1>(x, ld, T, K, gamma, ldg, means, s1, s2);
    case 2:
      return CentredMomentsD<2>(x, ld, T, K, gamma, ldg, means, s1, s2);
    case 3:
      return CentredMomentsD<3>(x, ld, T, K, gamma, ldg, means, s1, s2);
    case 4:
      return CentredMomentsD<4>(x, ld, T, K, gamma, ldg, means, s1, s2);
    case 5:
      return CentredMomentsD<5>(x, ld, T, K, gamma, ldg, means, s1, s2);
    case 6:
      return CentredMomentsD<6>(x, ld, T, K, gamma, ldg, means, s1, s2);
    case 7:
      return CentredMomentsD<7>(x, ld, T, K, gamma, ldg, means, s1, s2);
    default:
      return CentredMomentsD<8>(x, ld, T, K, gamma, ldg, means, s1, s2);
  }
}

bool NearestOf4(const double* X, std::ptrdiff_t ld, std::ptrdiff_t n, int D, const double* C, unsigned char* labels,
                double* dist) {
  const __m256i all = _mm256_set1_epi64x(-1);
  Index p = 0;
  bool changed = false;
  for (; p + 8 <= n; p += 8) {
    V acc[2][4];
    CentreDistances4<2, false>(X, ld, p, D, C, all, acc);
    changed |= AssignNearest4<false>(acc[0], p, labels, dist, all);
    changed |= AssignNearest4<false>(acc[1], p + 4, labels, dist, all);
  }
  for (; p < n; p += 4) {
    const bool tail = p + 4 > n;
    const __m256i mask = tail ? LaneMask(n - p) : all;
    V acc[1][4];
    if (tail) {
      CentreDistances4<1, true>(X, ld, p, D, C, mask, acc);
      changed |= AssignNearest4<true>(acc[0], p, labels, dist, mask);
    } else {
      CentreDistances4<1, false>(X, ld, p, D, C, mask, acc);
      changed |= AssignNearest4<false>(acc[0], p, labels, dist, mask);
    }
  }
  return changed;
}

void ClusterSums4Runs(const double* XT, std::ptrdiff_t n, int D, int runs, const unsigned char* const* labels,
                      double* const* sums, double* const* counts) {
  // Each run's sums in memory, 8 doubles per cluster: the runs' chains of
  // additions are independent, so interleaving them per point hides the
  // add latency one run alone is bound by. Lanes past D add zeros.
  const __m256i mask_a = LaneMask(D < 4 ? D : 4), mask_b = LaneMask(D > 4 ? D - 4 : 0);
  const V keep_a = _mm256_castsi256_pd(mask_a), keep_b = _mm256_castsi256_pd(mask_b);
  const Index tail = (8 + D - 1) / D;
  const Index safe = n > tail ? n - tail : 0;
  alignas(32) double acc[kMaxRuns][4][8] = {};
  Index count[kMaxRuns][4] = {};
  for (Index p = 0; p < n; ++p) {
    const double* x = XT + p * D;
    V xa, xb;
    if (p < safe) [[likely]] {
      xa = _mm256_and_pd(_mm256_loadu_pd(x), keep_a);
      xb = _mm256_and_pd(_mm256_loadu_pd(x + 4), keep_b);
    } else {
      xa = _mm256_maskload_pd(x, mask_a);
      xb = _mm256_maskload_pd(x + 4, mask_b);
    }
    for (int r = 0; r < runs; ++r) {
      const int c = labels[r][p] & 3;
      double* a = acc[r][c];
      _mm256_store_pd(a, _mm256_add_pd(_mm256_load_pd(a), xa));
      _mm256_store_pd(a + 4, _mm256_add_pd(_mm256_load_pd(a + 4), xb));
      ++count[r][c];
    }
  }
  for (int r = 0; r < runs; ++r)
    for (int c = 0; c < 4; ++c) {
      for (int j = 0; j < D; ++j) sums[r][j + D * c] = acc[r][c][j];
      counts[r][c] = static_cast<double>(count[r][c]);
    }
}

void SquaredDistances(const double* X, std::ptrdiff_t ld, std::ptrdiff_t n, int D, const double* const* c, int m,
                      const double* cap, double* const* out) {
  switch (m) {
    case 1:
      return SquaredDistancesM<1>(X, ld, n, D, c, cap, out);
    case 2:
      return SquaredDistancesM<2>(X, ld, n, D, c, cap, out);
    case 3:
      return SquaredDistancesM<3>(X, ld, n, D, c, cap, out);
    default:
      return SquaredDistancesM<4>(X, ld, n, D, c, cap, out);
  }
}

}  // namespace intentscope::hmm::avx2

#else  // not built for AVX2: kernel_dispatch.cpp never selects these

namespace intentscope::hmm::avx2 {
void Emissions(const EmissionParams&, const double*, std::ptrdiff_t, std::ptrdiff_t, double*, std::ptrdiff_t) {
  __builtin_trap();
}
void ExpOfDifference(const double*, const double*, double*, std::ptrdiff_t) { __builtin_trap(); }
double Forward4(const double*, const double*, const double*, std::ptrdiff_t, const double*, std::ptrdiff_t, double,
                double*, double*) {
  __builtin_trap();
}
bool Backward4(const double*, const double*, const double*, std::ptrdiff_t, const double*, std::ptrdiff_t, double,
               double*, std::ptrdiff_t, double*) {
  __builtin_trap();
}
double EmitForward4(const double*, int, const double*, std::ptrdiff_t, std::ptrdiff_t, double, double*, std::ptrdiff_t,
                    double*, double*, double*) {
  __builtin_trap();
}
bool NearestOf4(const double*, std::ptrdiff_t, std::ptrdiff_t, int, const double*, unsigned char*, double*) {
  __builtin_trap();
}
void ClusterSums4Runs(const double*, std::ptrdiff_t, int, int, const unsigned char* const*, double* const*,
                      double* const*) {
  __builtin_trap();
}
void CentredMoments(const double*, std::ptrdiff_t, std::ptrdiff_t, int, int, const double*, std::ptrdiff_t,
                    const double*, double*, double* const*) {
  __builtin_trap();
}
void SquaredDistances(const double*, std::ptrdiff_t, std::ptrdiff_t, int, const double* const*, int, const double*,
                      double* const*) {
  __builtin_trap();
}
void ScaledEmission4(const double*, int, const double*, double*, double*, double*) { __builtin_trap(); }
}  // namespace intentscope::hmm::avx2

#endif
