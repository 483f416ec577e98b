#pragma once

// The 4 × 4 products of window_products.h with AVX2 + FMA (products_avx2.cpp,
// the only file of engine/intent built with -mavx2 -mfma; a column of a
// product is one register). Call only when hmm::ActiveKernel() is kAvx2Fma.
// Plain data and declarations only (see engine/hmm/avx2_kernels.h for why).
// Matrices are 4 × 4 column-major (Eigen::Matrix4d's data()); they agree with
// Eigen's products to rounding.

namespace intentscope::intent::avx2 {

/// out = p · a · diag(b) (out may be p: p is read first).
void PrefixStep(const double* p, const double* a, const double* b, double* out);
/// out = a · diag(b) · n (out may be n).
void SuffixStep(const double* a, const double* b, const double* n, double* out);

}  // namespace intentscope::intent::avx2
