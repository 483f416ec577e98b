#pragma once

// GaussianHmm's hot loops for AVX2 + FMA (avx2_kernels.cpp, the only file
// compiled with -mavx2 -mfma). Internal to engine/hmm; call only when
// ActiveKernel() (kernel_dispatch.h) is kAvx2Fma. This header is part of that
// translation unit too, so it holds plain data and declarations only: an
// inline function defined here would be compiled with AVX there, and the
// linker could hand that copy to generic callers.

#include <cstddef>

namespace intentscope::hmm::avx2 {

/// The model's cached emission constants (GaussianHmm::unit_chol_ etc.).
struct EmissionParams {
  int K = 0, D = 0;
  const double* unit_chol = nullptr;  // D × (K·D) col-major: L_k(i, j) / L_k(i, i) in column kD + j
  const double* inv_diag = nullptr;   // D × K: 1 / L_k(i, i)
  const double* means = nullptr;      // K × D column-major
  const double* log_norm = nullptr;   // K: −½(D log 2π + log det Σ_k)
};

/// Largest D the kernels take (the emission kernel keeps y in registers).
inline constexpr int kMaxFeatures = 8;

/// out[t + k·ldo] = log N(x_t | μ_k, Σ_k) for t < T, x (T × D, column
/// stride ld). 1 ≤ D ≤ kMaxFeatures.
void Emissions(const EmissionParams& p, const double* x, std::ptrdiff_t ld, std::ptrdiff_t T, double* out,
               std::ptrdiff_t ldo);

/// vector_exp.h's ExpOfDifference (same reduction and polynomial, same
/// preconditions and flushes), four lanes at a time with FMA; the polynomial
/// by Estrin's scheme, ≤ 5e-16 relative error.
void ExpOfDifference(const double* a, const double* b, double* out, std::ptrdiff_t n);

/// ForwardScaled for K = 4, states in the lanes (same results to rounding):
/// e is the scaled emissions (T × 4, column stride ld), max their shifts,
/// transmat_t Aᵀ column-major (row i of A at transmat_t + 4i). Writes α̂_t
/// to alpha_out + 4t and c_t to scale[t] (either may be null); returns
/// log p(x), or NaN if some c_t < min_scale.
double Forward4(const double* startprob, const double* transmat_t, const double* e, std::ptrdiff_t ld,
                const double* max, std::ptrdiff_t T, double min_scale, double* alpha_out, double* scale);

/// Emissions (LogDensities of the window lanes), ScaleEmissions and Forward4
/// of one sequence in one pass, for K = 4 (the window lanes below; x T × D,
/// column stride ld): writes the scaled emissions e (T × 4, column stride
/// lde) and their shifts max, α̂ and c_t as Forward4 does — the same values
/// as the three steps apart, since each is the same arithmetic. Returns log
/// p(x), or NaN when the separate steps must decide (a sample whose
/// densities are all 0 or not finite, or c_t < min_scale).
double EmitForward4(const double* lanes, int D, const double* x, std::ptrdiff_t ld, std::ptrdiff_t T, double min_scale,
                    double* e, std::ptrdiff_t lde, double* max, double* alpha_out, double* scale);

/// The scaled backward pass for K = 4 after Forward4: γ (T × 4, column
/// stride ldg) and, if xi is not null, xi (4 × 4 column-major) +=
/// Σ_t α̂_t(i) ũ_{t+1}(j) (the caller multiplies by A). transmat is A
/// column-major. False if β reaches max_beta or a γ row cannot be
/// normalised (the caller redoes the sequence in log space).
bool Backward4(const double* transmat, const double* alpha, const double* e, std::ptrdiff_t ld, const double* scale,
               std::ptrdiff_t T, double max_beta, double* gamma, std::ptrdiff_t ldg, double* xi);

/// The window lanes: constants for K ≤ 4, states across the four lanes of a
/// register (state k in lane k), as GaussianHmm::RefreshCache packs them:
///   [0, 4) startprob; [4, 20) A, row i at 4 + 4i; [20, 24) log_norm; then
///   for each feature i: μ_i, 1/L_ii, and L_ij/L_ii for j < i, four each.
/// Lanes k ≥ K are an impossible state: startprob, A, μ and L_ij 0, 1/L_ii 1,
/// log_norm −inf. 24 + 4(2D + D(D − 1)/2) doubles in all.

/// One sample's scaled emissions for K ≤ 4 (the window lanes above, x the D
/// features contiguous): log_b[k] = log N(x | μ_k, Σ_k) (−inf where the
/// quadratic form overflows or the lane is padding), *shift = max_k log_b[k]
/// and b[k] = exp(log_b[k] − *shift) (all 0 when *shift is −inf). Writes four
/// values to log_b and b. x must be finite.
void ScaledEmission4(const double* lanes, int D, const double* x, double* log_b, double* b, double* shift);

/// The E-step's centred moments of one sequence (full covariances): for
/// every state k, with z_t = x_t − c_k, s1(k, ·) += Σ_t γ_tk z_t and the
/// lower triangle (i ≥ j) of s2[k] += Σ_t γ_tk z_t z_tᵀ. x is T × D (column
/// stride ld), gamma T × K (column stride ldg), means and s1 K × D
/// column-major, s2[k] D × D column-major; 1 ≤ D ≤ kMaxFeatures. Four samples
/// per register, each lane's partial sums added at the end (in a fixed
/// order): the same sums as the generic GEMM to rounding.
void CentredMoments(const double* x, std::ptrdiff_t ld, std::ptrdiff_t T, int D, int K, const double* gamma,
                    std::ptrdiff_t ldg, const double* means, double* s1, double* const* s2);

/// k-means assignment to k = 4 centres: for points p < n of X (n × D, column
/// j at X + j·ld), labels[p] = the nearest centre (the lowest index on ties)
/// and, when dist is not null, dist[p] its squared distance; true if some
/// label differs from what labels[p] held before. C is 4 × D column-major
/// (C(c, j) at C[c + 4j]). Four points per register; each point's sum runs
/// over j in order, as the generic loop's does, with FMA; two blocks of
/// four points go together so that their chains of D dependent FMAs overlap.
/// Labels are bytes and the distances optional (only an emptied cluster
/// needs them): 2 bytes of traffic per point and restart instead of 24.
bool NearestOf4(const double* X, std::ptrdiff_t ld, std::ptrdiff_t n, int D, const double* C, unsigned char* labels,
                double* dist);

/// Most k-means restarts ClusterSums4Runs takes at once.
inline constexpr int kMaxRuns = 16;

/// k-means centre sums for k = 4 of several restarts (runs ≤ kMaxRuns) in
/// one pass over XT (D × n, point p at XT + p·D, 1 ≤ D ≤ kMaxFeatures):
/// sums[r][j + D·c] = Σ x_p[j] over the points with labels[r][p] = c (in
/// [0, 4)), counts[r][c] their number. Each run's additions run in point
/// order, as the generic loop's do (bit-identical).
void ClusterSums4Runs(const double* XT, std::ptrdiff_t n, int D, int runs, const unsigned char* const* labels,
                      double* const* sums, double* const* counts);

/// Most candidates SquaredDistances takes at once.
inline constexpr int kMaxCandidates = 4;

/// k-means++ seeding distances to m ≤ kMaxCandidates points c[q] (D
/// coordinates each) in one pass over X (as in NearestOf4; the pass is
/// bound by memory, so the candidates share it): out[q][p] = |x_p − c[q]|²,
/// or min(cap[p], that) when cap is not null.
void SquaredDistances(const double* X, std::ptrdiff_t ld, std::ptrdiff_t n, int D, const double* const* c, int m,
                      const double* cap, double* const* out);

}  // namespace intentscope::hmm::avx2
