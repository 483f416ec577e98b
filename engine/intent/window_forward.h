#pragma once

// Log-likelihood of a short window of frames under an HMM, for every frame of
// a trial (batch) or for the newest frame (streaming) — SPEC §8.
//
// Each frame's emissions are stored once, scaled: b̃_t(k) = exp(log b_t(k) − m_t)
// with m_t = max_k log b_t(k). A window [s, t] then costs only the scaled
// forward recursion (no exp per window):
//   α_s = π ∘ b̃_s,  α_u = (α_{u−1}ᵀ A) ∘ b̃_u,  each step normalized by c_u = Σ α_u,
//   log P(x_s..x_t) = Σ_u m_u + log Π_u c_u.
// This equals hmmlearn's log-space forward `score` to rounding (≈1e-12
// relative), and the window restarts from π as hmmlearn's score of the
// window alone would. When the scaled recursion underflows (every path's
// weight below e^−745 relative to the frame's best state, e.g. a window whose
// first frame only an improbable start state explains) the window is redone
// in log space, so a possible window gets its finite score. Frames whose
// emissions are all −inf, or windows the transition structure cannot
// produce, score −inf (never NaN).
//
// Batch and streaming callers share ForwardWindow so that a streaming
// predictor's output equals the batch classifier's bit for bit.

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

namespace intentscope::intent {

inline constexpr int kMaxStates = 8;

/// A frame's scaled emissions: K values in [0, 1] (max 1) and the shift m_t.
struct ScaledEmission {
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxStates, 1> b;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxStates, 1> log_b;  ///< unscaled, for the log-space fallback
  double shift = -std::numeric_limits<double>::infinity();
};

/// Fills out.b and out.shift from out.log_b (already set, K ≤ kMaxStates values).
inline void ScaleLogEmissionInPlace(ScaledEmission& out) {
  const Eigen::Index k_states = out.log_b.size();
  out.shift = out.log_b.maxCoeff();
  out.b.resize(k_states);
  if (!std::isfinite(out.shift)) {
    out.b.setZero();
    return;
  }
  // std::exp, not Eigen's vectorized exp: that one clamps −inf to ≈ 5e−309
  // instead of 0, and a structural zero must stay exactly zero.
  for (Eigen::Index k = 0; k < k_states; ++k) out.b[k] = std::exp(out.log_b[k] - out.shift);
}

/// Fills `out` from one frame's log emissions (K ≤ kMaxStates values).
inline void ScaleEmission(const Eigen::Ref<const Eigen::VectorXd>& log_b, ScaledEmission& out) {
  out.log_b = log_b;
  ScaleLogEmissionInPlace(out);
}

/// The log-space forward recursion over the same window (the fallback).
template <typename EmissionAt>
double ForwardWindowLogSpace(const Eigen::Ref<const Eigen::VectorXd>& pi,
                             const Eigen::Ref<const Eigen::MatrixXd>& transmat, int n, EmissionAt&& emission) {
  constexpr double kNegInf = -std::numeric_limits<double>::infinity();
  const int k_states = static_cast<int>(pi.size());
  auto log_sum_exp = [&](const double* v) {
    double m = kNegInf;
    for (int k = 0; k < k_states; ++k) m = std::max(m, v[k]);
    if (m == kNegInf) return kNegInf;
    double s = 0;
    for (int k = 0; k < k_states; ++k) s += std::exp(v[k] - m);
    return m + std::log(s);
  };
  double alpha[kMaxStates], next[kMaxStates], terms[kMaxStates];
  for (int k = 0; k < k_states; ++k) alpha[k] = std::log(pi[k]) + emission(0).log_b[k];
  for (int u = 1; u < n; ++u) {
    const ScaledEmission& e = emission(u);
    for (int j = 0; j < k_states; ++j) {
      for (int i = 0; i < k_states; ++i) terms[i] = alpha[i] + std::log(transmat(i, j));
      next[j] = log_sum_exp(terms) + e.log_b[j];
    }
    for (int k = 0; k < k_states; ++k) alpha[k] = next[k];
  }
  return log_sum_exp(alpha);
}

namespace detail {

// The scaled recursion for K states; K > 0 fixes the count at compile time
// (the classifier's 4) so the K × K step unrolls into registers; K = 0 reads
// it from pi. Same operations in the same order either way.
template <int K, typename EmissionAt>
double ForwardWindowScaled(const Eigen::Ref<const Eigen::VectorXd>& pi,
                           const Eigen::Ref<const Eigen::MatrixXd>& transmat, int n, EmissionAt&& emission) {
  constexpr double kNegInf = -std::numeric_limits<double>::infinity();
  const int k_states = K > 0 ? K : static_cast<int>(pi.size());
  double a[kMaxStates][kMaxStates];
  for (int i = 0; i < k_states; ++i)
    for (int j = 0; j < k_states; ++j) a[i][j] = transmat(i, j);
  double alpha[kMaxStates];
  double next[kMaxStates];
  const ScaledEmission& first = emission(0);
  if (!std::isfinite(first.shift)) return kNegInf;
  double c = 0;
  for (int k = 0; k < k_states; ++k) c += (alpha[k] = pi[k] * first.b[k]);
  if (!(c > 0)) return ForwardWindowLogSpace(pi, transmat, n, emission);
  // Σ log c_u as the log of running products, flushed before they could
  // underflow: one log per ~hundred frames instead of one per frame.
  double log_likelihood = first.shift;
  double scale_product = c;
  for (int u = 1; u < n; ++u) {
    const ScaledEmission& e = emission(u);
    if (!std::isfinite(e.shift)) return kNegInf;
    const double inv = 1.0 / c;
    double sum = 0;
    for (int j = 0; j < k_states; ++j) {
      double acc = 0;
      for (int i = 0; i < k_states; ++i) acc += alpha[i] * a[i][j];
      sum += (next[j] = acc * inv * e.b[j]);
    }
    c = sum;
    if (!(c > 0)) return ForwardWindowLogSpace(pi, transmat, n, emission);
    for (int k = 0; k < k_states; ++k) alpha[k] = next[k];
    log_likelihood += e.shift;
    if (scale_product < 1e-150 || c < 1e-150) {  // the product of two such could underflow
      log_likelihood += std::log(scale_product);
      scale_product = 1.0;
    }
    scale_product *= c;
  }
  return log_likelihood + std::log(scale_product);
}

}  // namespace detail

/// log P(window) for the frames emission(0..n−1) (oldest first), given the
/// start distribution `pi` (K) and `transmat` (K×K, row = from-state:
/// transmat(i, j) = P(j at t+1 | i at t)). `emission(u)` returns a
/// `const ScaledEmission&`. No allocation.
template <typename EmissionAt>
double ForwardWindow(const Eigen::Ref<const Eigen::VectorXd>& pi, const Eigen::Ref<const Eigen::MatrixXd>& transmat,
                     int n, EmissionAt&& emission) {
  if (pi.size() == 4) return detail::ForwardWindowScaled<4>(pi, transmat, n, emission);
  return detail::ForwardWindowScaled<0>(pi, transmat, n, emission);
}

}  // namespace intentscope::intent
