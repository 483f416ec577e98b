#pragma once

// Private to engine/hmm: what the three parts of GaussianHmm share —
// gaussian_hmm.cpp (parameters, scoring, decoding, sampling),
// hmm_recursions.cpp (HmmInternals: emissions, the scaled and log-space
// forward-backward passes, one sequence's E-step) and gaussian_hmm_fit.cpp
// (initialisation and Baum–Welch).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <fmt/format.h>

#include "engine/hmm/avx2_kernels.h"
#include "engine/hmm/gaussian_hmm.h"

namespace intentscope::hmm {
namespace internal {

using Eigen::Index;

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kLog2Pi = 1.8378770664093454835606594728112;  // log(2π)
// Emissions are computed in blocks of this many samples (scratch in L1).
inline constexpr Index kBlock = 128;
// The scaled recursion hands over to log space when a scale factor falls
// below this or β grows beyond its inverse (underflow/overflow ahead).
inline constexpr double kMinScale = 1e-250;
// When a scaled pass that did not underflow can still be wrong (issue 17;
// docs/HMM.md "Numerics" has the measurements). Sums and products of
// positive numbers keep every α̂ and β̂ component to a few ulps relative per
// step however small it is, unless it falls below the smallest normal
// double, 2.2e-308 ≈ e^-708: a state whose emission is e^-708 or more below
// the frame's best has scaled emission 0 (vector_exp.h flushes it), and a
// product can land among the subnormals. Each such loss is at most ≈ e^-708
// of the step's normalised mass. What decides is how far it can grow:
// - Every transmat entry ≥ kMinDenseTransition (a_min): each step feeds
//   every state from the whole mass with weight ≥ a_min, so a loss is at most
//   e^-708/(c_t·a_min) relative in α̂ and K·e^-708/a_min² in β̂ one step on,
//   and positive maps never enlarge relative differences (Birkhoff's
//   contraction): with c_t ≥ kMinScale, ≤ 4e-28 per loss, nothing for any T.
// - Otherwise (structural zeros, a left-to-right model, a tiny transition):
//   a lost path can come to dominate. α̂'s mass shrinks by c_t per step and
//   a lost part's by at most 1, so it grows at most by 1/Π c_r over the steps
//   after it, and reaches γ through β̂ ≤ 1/Π of the rest: in all ≤ e^-708·e^S
//   with the sequence's scale deficit S = −Σ_t log c_t = Σ_t max_t − log p(X).
//   S ≤ kMaxScaleDeficit bounds 2TK losses by T·1e-46; a sequence beyond it is
//   redone in log space. (No single c_t need be small: a frame at e^-720 for
//   the state the next frames need, then three frames at e^-400 each, lost
//   480 nats of the score and every posterior before.)
inline constexpr double kMinDenseTransition = 1e-30;
inline constexpr double kMaxScaleDeficit = 600.0;
// A covariance whose Cholesky pivot L_ii² is below this fraction of Σ_ii
// (i.e. feature i is a linear combination of the previous ones up to 1e-12)
// counts as singular.
inline constexpr double kMinPivotRatio = 1e-12;
// Chunks of sequences the E-step reduces in a fixed order (independent of
// the thread count, so results are too).
inline constexpr std::size_t kChunks = 64;

[[noreturn]] inline void Invalid(const std::string& message) { throw std::invalid_argument(message); }

// The setters' rules, also run by the JSON reader on each row and matrix so
// that its errors name the entry (std::invalid_argument naming `field`):
// entries in [0, 1] summing to 1 within 1e-8; a D × D finite, symmetric
// (np.allclose) and positive-definite covariance.
void CheckProbabilities(const Eigen::Ref<const Eigen::VectorXd>& p, const std::string& field);
void CheckCovariance(const Eigen::MatrixXd& c, int D, const std::string& field);

// hmmlearn's _hmmc logsumexp: −inf if the maximum is infinite.
inline double LogSumExp(const double* v, Index n) {
  double max = *std::max_element(v, v + n);
  if (std::isinf(max)) return max;
  double acc = 0.0;
  for (Index i = 0; i < n; ++i) acc += std::exp(v[i] - max);
  return std::log(acc) + max;
}

inline double LogAddExp(double a, double b) {
  if (a == -kInf) return b;
  if (b == -kInf) return a;
  return std::max(a, b) + std::log1p(std::exp(-std::abs(b - a)));
}

struct SeqView {
  const double* data;
  Index rows;
  Index ld;  // column stride
};

inline SeqView View(const SequenceRef& X) { return {X.data(), X.rows(), X.outerStride()}; }

inline void CheckData(const SequenceRef& X, int D, const char* what) {
  if (X.cols() != D) Invalid(fmt::format("{}: expected {} feature columns, got {}", what, D, X.cols()));
  if (!X.allFinite()) Invalid(fmt::format("{}: data has non-finite entries", what));
}

inline std::vector<SeqView> Split(const SequenceRef& X, std::span<const Index> lengths, int D, const char* what) {
  CheckData(X, D, what);
  std::vector<SeqView> out;
  out.reserve(lengths.size());
  Index start = 0;
  for (std::size_t i = 0; i < lengths.size(); ++i) {
    if (lengths[i] < 1) Invalid(fmt::format("{}: lengths[{}] = {} (must be >= 1)", what, i, lengths[i]));
    out.push_back({X.data() + start, lengths[i], X.outerStride()});
    start += lengths[i];
  }
  if (start != X.rows()) Invalid(fmt::format("{}: lengths sum to {} but X has {} rows", what, start, X.rows()));
  return out;
}

inline std::vector<SeqView> Split(std::span<const Eigen::MatrixXd> sequences, int D, const char* what) {
  std::vector<SeqView> out;
  out.reserve(sequences.size());
  for (std::size_t i = 0; i < sequences.size(); ++i) {
    const Eigen::MatrixXd& s = sequences[i];
    if (s.rows() < 1) Invalid(fmt::format("{}: sequence {} is empty", what, i));
    CheckData(s, D, what);
    out.push_back({s.data(), s.rows(), s.rows()});
  }
  return out;
}

// Scratch for one worker: everything sized for the longest sequence.
struct Scratch {
  Index cap = 0;
  int K = 0, D = 0;
  Eigen::MatrixXd log_b;        // cap × K: log emissions, state-major (column k = state k)
  Eigen::MatrixXd e;            // cap × K: exp(log_b − row max)
  Eigen::VectorXd max;          // cap
  Eigen::VectorXd scale;        // cap: c_t
  Eigen::MatrixXd alpha;        // K × cap: normalised forward variables, column t
  Eigen::MatrixXd gamma;        // cap × K
  Eigen::MatrixXd y;            // kBlock × D
  Eigen::MatrixXd z, w;         // cap × D
  Eigen::MatrixXd fwd, bwd;     // cap × K (log-space fallback)
  Eigen::VectorXd shift, norm;  // cap: the log-space fallback's β and γ normalisers
  Eigen::MatrixXd xi;           // K × K
  void Reserve(Index T, int k, int d) {
    if (T <= cap && k == K && d == D) return;
    cap = std::max(T, cap);
    K = k;
    D = d;
    log_b.resize(cap, K);
    e.resize(cap, K);
    max.resize(cap);
    scale.resize(cap);
    alpha.resize(K, cap);
    gamma.resize(cap, K);
    y.resize(kBlock, D);
    z.resize(cap, D);
    w.resize(cap, D);
    fwd.resize(cap, K);
    bwd.resize(cap, K);
    shift.resize(cap);
    norm.resize(cap);
    xi.resize(K, K);
  }
};

// Sufficient statistics of a chunk, moments centred on the current means c_k:
// s1(k) = Σ γ(x − c_k), s2[k] = Σ γ (x − c_k)(x − c_k)ᵀ (lower triangle valid).
struct Accum {
  double log_likelihood = 0.0;
  int n_sequences = 0;
  int skipped = 0;
  Eigen::VectorXd start, post;
  Eigen::MatrixXd trans, s1;
  std::vector<Eigen::MatrixXd> s2;
  Accum(int K, int D)
      : start(Eigen::VectorXd::Zero(K)),
        post(Eigen::VectorXd::Zero(K)),
        trans(Eigen::MatrixXd::Zero(K, K)),
        s1(Eigen::MatrixXd::Zero(K, D)),
        s2(K, Eigen::MatrixXd::Zero(D, D)) {}
  void Add(const Accum& o) {
    log_likelihood += o.log_likelihood;
    n_sequences += o.n_sequences;
    skipped += o.skipped;
    start += o.start;
    post += o.post;
    trans += o.trans;
    s1 += o.s1;
    for (std::size_t k = 0; k < s2.size(); ++k) s2[k] += o.s2[k];
  }
};

// Cholesky of a symmetric matrix; false unless numerically positive definite.
inline bool Factor(const Eigen::MatrixXd& cov, Eigen::MatrixXd& L) {
  Eigen::LLT<Eigen::MatrixXd> llt(cov);
  if (llt.info() != Eigen::Success) return false;
  L = llt.matrixL();
  for (Index i = 0; i < cov.rows(); ++i) {
    const double p = L(i, i);
    if (!(p > 0.0) || !std::isfinite(p) || p * p < kMinPivotRatio * cov(i, i)) return false;
  }
  return true;
}

}  // namespace internal

// Access to the model's cache for the recursions (hmm_recursions.cpp).
struct HmmInternals {
  using Index = Eigen::Index;
  using SeqView = internal::SeqView;
  using Scratch = internal::Scratch;
  using Accum = internal::Accum;

  static bool UseAvx2(const GaussianHmm& m);

  static avx2::EmissionParams Avx2Params(const GaussianHmm& m);

  // log N(x_t | k) for t in [t0, t0 + B) into out(t, k) (out column stride ldo).
  // Forward substitution y = L⁻¹(x − μ), vectorised across samples: every
  // inner loop runs over t with unit stride and no reduction, which GCC
  // vectorises at the baseline SSE2 level.
  static void EmissionsBlock(const GaussianHmm& m, const double* x, Index ld, Index B, double* y, double* out,
                             Index ldo);

  // The same for a compile-time D (full covariances): the substitution is
  // unrolled completely, so y_0..y_{D−1} live in registers and the loop over
  // samples carries no memory traffic but the D inputs and one output; GCC
  // vectorises that loop (two samples per SSE2 register).
  template <int D>
  static void EmissionsFixed(const GaussianHmm& m, const double* x, Index ld, Index B, double* out, Index ldo);

  static void Emissions(const GaussianHmm& m, const SeqView& s, double* y, double* out, Index ldo);

  // e(t, k) = exp(log_b(t, k) − max_k log_b(t, ·)). False if a row is all −inf.
  static bool ScaleEmissions(int K, Index T, const double* log_b, Index ld, double* e, double* max);

  // Scaled forward pass (Rabiner): α̂_t = α_t / Π_{s≤t} c_s with Σ_k α̂_t(k) = 1.
  // `cur` holds α̂_{t−1}A∘b̃_t, whose sum is c_t; the division by c_t is folded
  // into the next step's emission factor, so it runs beside the K × K
  // product instead of on the recursion's critical path. alpha_out (K × T,
  // column t = α̂_t) and scale (c_t) are optional. Returns log p(X), or NaN if
  // a scale factor underflowed (the caller falls back to log space).
  template <int KF>
  static double ForwardScaledK(const GaussianHmm& m, Index T, const double* e, Index ld, const double* max,
                               double* alpha_out, double* scale, double* tmp);

  static double ForwardScaled(const GaussianHmm& m, Index T, const double* e, Index ld, const double* max,
                              double* alpha_out, double* scale, double* tmp);

  // Whether a scaled forward pass's log p(X) = ll (with shifts max[0, T)) and
  // the posteriors from it can be trusted: not NaN (no underflow seen), and
  // the model dense or the scale deficit Σ max_t − ll ≤ kMaxScaleDeficit.
  static bool ScaledTrusted(const GaussianHmm& m, double ll, Index T, const double* max);

  // Log-space forward (hmmlearn's forward_log); fwd is T × K (column stride ldf).
  static double ForwardLog(const GaussianHmm& m, Index T, const double* log_b, Index ld, double* fwd, Index ldf);

  static void BackwardLog(const GaussianHmm& m, Index T, const double* log_b, Index ld, double* bwd, Index ldb);

  // The scaled recursion's fallback: hmmlearn's log-space forward, but
  // log α renormalised at every step (fwd(t, ·) = log α̂_t, logsumexp 0), log
  // p(X) = Σ_t of the normalisers. Unnormalised, log α_t runs to log p(X),
  // and on a long outlier sequence (log p ≈ −5e8) exp(log α + log β − log p)
  // keeps only ulp(5e8) ≈ 6e-8 of a posterior; here the terms stay within a
  // frame's emission range. Returns −inf if X is impossible.
  static double ForwardLogNormalised(const GaussianHmm& m, Index T, const double* log_b, Index ld, double* fwd,
                                     Index ldf);

  // Log p(X) of one sequence, scaled with log fallback.
  static double ScoreOne(const GaussianHmm& m, const SeqView& s, Scratch& w, Implementation impl);

  // Posteriors γ (T × K, column stride ldg) of one sequence, and ξ summed over t
  // into w.xi (if want_xi). Returns log p(X); −inf means "impossible": then γ
  // is uniform and ξ zero.
  static double Posteriors(const GaussianHmm& m, const SeqView& s, Scratch& w, Implementation impl, double* gamma,
                           Index ldg, bool want_xi);

  // Posteriors from the log emissions in w.log_b: hmmlearn's recursion as it
  // is (Implementation::kLog), or renormalised at every step (the scaled
  // recursion's fallback; ForwardLogNormalised, log β shifted to max 0 per
  // step, ξ_t normalised by the same terms as γ_t).
  static double PosteriorsHmmlearnLog(const GaussianHmm& m, Index T, Scratch& w, double* gamma, Index ldg,
                                      bool want_xi);
  static double PosteriorsLogNormalised(const GaussianHmm& m, Index T, Scratch& w, double* gamma, Index ldg,
                                        bool want_xi);

  // Scaled backward pass after ForwardScaled(alpha, scale): γ and Σ ξ. False
  // if β left the safe range (caller redoes the sequence in log space).
  // K fixed at compile time (KK > 0) unrolls the K-loops, as in ForwardScaledK.
  template <int KK>
  static bool BackwardScaledK(const GaussianHmm& m, Index T, Scratch& w, double* gamma, Index ldg, bool want_xi,
                              double* buf);

  static bool BackwardScaled(const GaussianHmm& m, Index T, Scratch& w, double* gamma, Index ldg, bool want_xi,
                             double* buf);

  // Adds one sequence to `acc` (moments centred on the current means).
  static void Accumulate(const GaussianHmm& m, const SeqView& s, Scratch& w, Implementation impl, Accum& acc);
};

}  // namespace intentscope::hmm
