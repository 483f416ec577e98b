#include "engine/intent/products_avx2.h"

#if defined(INTENTSCOPE_INTENT_AVX2)

#include <immintrin.h>

namespace intentscope::intent::avx2 {
namespace {

using V = __m256d;

// Column j of m · c, with c's column j given by its four entries.
inline V Times(const V m[4], const double* c) {
  const V s01 = _mm256_fmadd_pd(m[1], _mm256_broadcast_sd(c + 1), _mm256_mul_pd(m[0], _mm256_broadcast_sd(c)));
  const V s23 = _mm256_fmadd_pd(m[3], _mm256_broadcast_sd(c + 3), _mm256_mul_pd(m[2], _mm256_broadcast_sd(c + 2)));
  return _mm256_add_pd(s01, s23);
}

}  // namespace

void PrefixStep(const double* p, const double* a, const double* b, double* out) {
  V cols[4];
  for (int k = 0; k < 4; ++k) cols[k] = _mm256_loadu_pd(p + 4 * k);
  for (int j = 0; j < 4; ++j)
    _mm256_storeu_pd(out + 4 * j, _mm256_mul_pd(Times(cols, a + 4 * j), _mm256_broadcast_sd(b + j)));
}

void SuffixStep(const double* a, const double* b, const double* n, double* out) {
  V cols[4];
  for (int k = 0; k < 4; ++k) cols[k] = _mm256_loadu_pd(a + 4 * k);
  const V bv = _mm256_loadu_pd(b);
  alignas(32) double scaled[16];  // diag(b) · n
  for (int j = 0; j < 4; ++j) _mm256_store_pd(scaled + 4 * j, _mm256_mul_pd(_mm256_loadu_pd(n + 4 * j), bv));
  for (int j = 0; j < 4; ++j) _mm256_storeu_pd(out + 4 * j, Times(cols, scaled + 4 * j));
}

}  // namespace intentscope::intent::avx2

#else  // not built for AVX2: never called (hmm::ActiveKernel() is never kAvx2Fma)

namespace intentscope::intent::avx2 {
void PrefixStep(const double*, const double*, const double*, double*) { __builtin_trap(); }
void SuffixStep(const double*, const double*, const double*, double*) { __builtin_trap(); }
}  // namespace intentscope::intent::avx2

#endif
