#include "engine/hmm/gaussian_hmm.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <utility>

#include <Eigen/Cholesky>
#include <fmt/format.h>

#include "engine/common/parallel_for.h"
#include "engine/hmm/avx2_kernels.h"
#include "engine/hmm/kernel_dispatch.h"
#include "engine/hmm/kmeans.h"
#include "engine/hmm/vector_exp.h"

namespace intentscope::hmm {

using Eigen::Index;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kLog2Pi = 1.8378770664093454835606594728112;  // log(2π)
// Emissions are computed in blocks of this many samples (scratch in L1).
constexpr Index kBlock = 128;
// The scaled recursion hands over to log space when a scale factor falls
// below this or β grows beyond its inverse (underflow/overflow ahead).
constexpr double kMinScale = 1e-250;
// A covariance whose Cholesky pivot L_ii² is below this fraction of Σ_ii
// (i.e. feature i is a linear combination of the previous ones up to 1e-12)
// counts as singular.
constexpr double kMinPivotRatio = 1e-12;
// Chunks of sequences the E-step reduces in a fixed order (independent of
// the thread count, so results are too).
constexpr std::size_t kChunks = 64;

[[noreturn]] void Invalid(const std::string& message) { throw std::invalid_argument(message); }

// hmmlearn's _hmmc logsumexp: −inf if the maximum is infinite.
double LogSumExp(const double* v, Index n) {
  double max = *std::max_element(v, v + n);
  if (std::isinf(max)) return max;
  double acc = 0.0;
  for (Index i = 0; i < n; ++i) acc += std::exp(v[i] - max);
  return std::log(acc) + max;
}

double LogAddExp(double a, double b) {
  if (a == -kInf) return b;
  if (b == -kInf) return a;
  return std::max(a, b) + std::log1p(std::exp(-std::abs(b - a)));
}

struct SeqView {
  const double* data;
  Index rows;
  Index ld;  // column stride
};

SeqView View(const SequenceRef& X) { return {X.data(), X.rows(), X.outerStride()}; }

void CheckData(const SequenceRef& X, int D, const char* what) {
  if (X.cols() != D)
    Invalid(fmt::format("{}: expected {} feature columns, got {}", what, D, X.cols()));
  if (!X.allFinite()) Invalid(fmt::format("{}: data has non-finite entries", what));
}

std::vector<SeqView> Split(const SequenceRef& X, std::span<const Index> lengths, int D,
                           const char* what) {
  CheckData(X, D, what);
  std::vector<SeqView> out;
  out.reserve(lengths.size());
  Index start = 0;
  for (std::size_t i = 0; i < lengths.size(); ++i) {
    if (lengths[i] < 1)
      Invalid(fmt::format("{}: lengths[{}] = {} (must be >= 1)", what, i, lengths[i]));
    out.push_back({X.data() + start, lengths[i], X.outerStride()});
    start += lengths[i];
  }
  if (start != X.rows())
    Invalid(fmt::format("{}: lengths sum to {} but X has {} rows", what, start, X.rows()));
  return out;
}

std::vector<SeqView> Split(std::span<const Eigen::MatrixXd> sequences, int D, const char* what) {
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
  Eigen::MatrixXd log_b;   // cap × K: log emissions, state-major (column k = state k)
  Eigen::MatrixXd e;       // cap × K: exp(log_b − row max)
  Eigen::VectorXd max;     // cap
  Eigen::VectorXd scale;   // cap: c_t
  Eigen::MatrixXd alpha;   // K × cap: normalised forward variables, column t
  Eigen::MatrixXd gamma;   // cap × K
  Eigen::MatrixXd y;       // kBlock × D
  Eigen::MatrixXd z, w;    // cap × D
  Eigen::MatrixXd fwd, bwd;  // cap × K (log-space fallback)
  Eigen::MatrixXd xi;      // K × K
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

}  // namespace

// Access to the model's cache for the kernels below.
struct HmmInternals {
  static bool UseAvx2(const GaussianHmm& m) {
    return m.n_features_ <= avx2::kMaxFeatures && ActiveKernel() == Kernel::kAvx2Fma;
  }

  static avx2::EmissionParams Avx2Params(const GaussianHmm& m) {
    return {m.n_components_, m.n_features_, m.unit_chol_.data(), m.inv_diag_.data(),
            m.means_.data(), m.log_norm_.data()};
  }

  // log N(x_t | k) for t in [t0, t0 + B) into out(t, k) (out column stride ldo).
  // Forward substitution y = L⁻¹(x − μ), vectorised across samples: every
  // inner loop runs over t with unit stride and no reduction, which GCC
  // vectorises at the baseline SSE2 level.
  static void EmissionsBlock(const GaussianHmm& m, const double* x, Index ld, Index B, double* y,
                             double* out, Index ldo) {
    const int D = m.n_features_;
    const bool diag = m.type_ == CovarianceType::kDiag;
    for (int k = 0; k < m.n_components_; ++k) {
      const double* L = m.chol_.data() + static_cast<Index>(k) * D * D;  // col-major D × D
      const double* inv = m.inv_diag_.data() + static_cast<Index>(k) * D;
      double* acc = out + k * ldo;
      for (Index t = 0; t < B; ++t) acc[t] = 0.0;
      for (int i = 0; i < D; ++i) {
        double* __restrict yi = y + i * kBlock;
        const double* __restrict xi = x + i * ld;
        const double mu = m.means_(k, i);
        for (Index t = 0; t < B; ++t) yi[t] = xi[t] - mu;
        if (!diag) {
          int j = 0;
          for (; j + 1 < i; j += 2) {
            const double l0 = L[i + j * D], l1 = L[i + (j + 1) * D];
            const double* __restrict y0 = y + j * kBlock;
            const double* __restrict y1 = y + (j + 1) * kBlock;
            for (Index t = 0; t < B; ++t) yi[t] -= l0 * y0[t] + l1 * y1[t];
          }
          for (; j < i; ++j) {
            const double l0 = L[i + j * D];
            const double* __restrict y0 = y + j * kBlock;
            for (Index t = 0; t < B; ++t) yi[t] -= l0 * y0[t];
          }
        }
        const double s = inv[i];
        double* __restrict a = acc;
        for (Index t = 0; t < B; ++t) {
          const double v = yi[t] * s;
          yi[t] = v;
          a[t] += v * v;
        }
      }
      const double c = m.log_norm_[k];
      for (Index t = 0; t < B; ++t) acc[t] = c - 0.5 * acc[t];
    }
  }

  // The same for a compile-time D (full covariances): the substitution is
  // unrolled completely, so y_0..y_{D−1} live in registers and the loop over
  // samples carries no memory traffic but the D inputs and one output; GCC
  // vectorises that loop (two samples per SSE2 register).
  template <int D>
  static void EmissionsFixed(const GaussianHmm& m, const double* x, Index ld, Index B, double* out,
                             Index ldo) {
    for (int k = 0; k < m.n_components_; ++k) {
      const double* L = m.chol_.data() + static_cast<Index>(k) * D * D;
      double l[D][D], mu[D], inv[D];
      for (int i = 0; i < D; ++i) {
        mu[i] = m.means_(k, i);
        inv[i] = m.inv_diag_(i, k);
        for (int j = 0; j < D; ++j) l[i][j] = L[i + j * D];
      }
      const double c = m.log_norm_[k];
      double* __restrict acc = out + k * ldo;
      for (Index t = 0; t < B; ++t) {
        double y[D];
        double sum = 0.0;
#pragma GCC unroll 8
        for (int i = 0; i < D; ++i) {
          double v = x[i * ld + t] - mu[i];
#pragma GCC unroll 8
          for (int j = 0; j < i; ++j) v -= l[i][j] * y[j];
          y[i] = v * inv[i];
          sum += y[i] * y[i];
        }
        acc[t] = c - 0.5 * sum;
      }
    }
  }

  static void Emissions(const GaussianHmm& m, const SeqView& s, double* y, double* out, Index ldo) {
    const bool full = m.type_ == CovarianceType::kFull;
    // Not for diag: its zero L_ij times a y_j that overflowed to ±inf would
    // give NaN where the diag kernel gives −inf.
    if (full && UseAvx2(m)) return avx2::Emissions(Avx2Params(m), s.data, s.ld, s.rows, out, ldo);
    for (Index t0 = 0; t0 < s.rows; t0 += kBlock) {
      const Index B = std::min(kBlock, s.rows - t0);
      const double* x = s.data + t0;
      switch (full ? m.n_features_ : 0) {
        case 4: EmissionsFixed<4>(m, x, s.ld, B, out + t0, ldo); break;
        case 5: EmissionsFixed<5>(m, x, s.ld, B, out + t0, ldo); break;
        case 7: EmissionsFixed<7>(m, x, s.ld, B, out + t0, ldo); break;
        case 8: EmissionsFixed<8>(m, x, s.ld, B, out + t0, ldo); break;
        default: EmissionsBlock(m, x, s.ld, B, y, out + t0, ldo);
      }
    }
  }

  // e(t, k) = exp(log_b(t, k) − max_k log_b(t, ·)). False if a row is all −inf.
  static bool ScaleEmissions(int K, Index T, const double* log_b, Index ld, double* e,
                             double* max) {
    const bool avx2 = ActiveKernel() == Kernel::kAvx2Fma;
    for (Index t = 0; t < T; ++t) max[t] = log_b[t];
    for (int k = 1; k < K; ++k) {
      const double* lb = log_b + k * ld;
      for (Index t = 0; t < T; ++t) max[t] = std::max(max[t], lb[t]);
    }
    bool finite = true;
    for (Index t = 0; t < T; ++t) finite &= (max[t] > -kInf);
    if (!finite) return false;
    for (int k = 0; k < K; ++k) {
      if (avx2) {
        avx2::ExpOfDifference(log_b + k * ld, max, e + k * ld, T);
      } else {
        ExpOfDifference(log_b + k * ld, max, e + k * ld, T);
      }
    }
    return true;
  }

  // Scaled forward pass (Rabiner): α̂_t = α_t / Π_{s≤t} c_s with Σ_k α̂_t(k) = 1.
  // `cur` holds α̂_{t−1}A∘b̃_t, whose sum is c_t; the division by c_t is folded
  // into the next step's emission factor, so it runs beside the K × K
  // product instead of on the recursion's critical path. alpha_out (K × T,
  // column t = α̂_t) and scale (c_t) are optional. Returns log p(X), or NaN if
  // a scale factor underflowed (the caller falls back to log space).
  template <int KF>
  static double ForwardScaledK(const GaussianHmm& m, Index T, const double* e, Index ld,
                               const double* max, double* alpha_out, double* scale,
                               double* tmp) {
    const int K = KF > 0 ? KF : m.n_components_;
    const double* A = m.transmat_.data();  // col-major: A(i, j) = A[i + j K]
    double* cur = tmp;
    double* next = tmp + K;
    for (int k = 0; k < K; ++k) cur[k] = m.startprob_[k] * e[k * ld];
    double log_lik = 0.0, product = 1.0, max_sum = 0.0;
    for (Index t = 0;; ++t) {
      double c = 0.0;
      for (int k = 0; k < K; ++k) c += cur[k];
      if (!(c >= kMinScale)) return std::numeric_limits<double>::quiet_NaN();
      const double inv = 1.0 / c;
      if (scale) scale[t] = c;
      if (alpha_out)
        for (int k = 0; k < K; ++k) alpha_out[t * K + k] = cur[k] * inv;
      max_sum += max[t];
      // Σ log c_t with few logs: multiply while the product stays normal.
      if (c < 1e-100) {
        log_lik += std::log(c);
      } else {
        product *= c;
        if (product < 1e-200) {
          log_lik += std::log(product);
          product = 1.0;
        }
      }
      if (t + 1 == T) break;
      for (int j = 0; j < K; ++j) {
        const double* Aj = A + j * K;
        double s = 0.0;
        for (int i = 0; i < K; ++i) s += cur[i] * Aj[i];
        next[j] = s * (e[j * ld + t + 1] * inv);
      }
      std::swap(cur, next);
    }
    return log_lik + std::log(product) + max_sum;
  }

  static double ForwardScaled(const GaussianHmm& m, Index T, const double* e, Index ld,
                              const double* max, double* alpha_out, double* scale,
                              double* tmp) {
    if (m.n_components_ == 4 && ActiveKernel() == Kernel::kAvx2Fma)
      return avx2::Forward4(m.startprob_.data(), m.transmat_t_.data(), e, ld, max, T, kMinScale, alpha_out, scale);
    switch (m.n_components_) {
      case 2: return ForwardScaledK<2>(m, T, e, ld, max, alpha_out, scale, tmp);
      case 3: return ForwardScaledK<3>(m, T, e, ld, max, alpha_out, scale, tmp);
      case 4: return ForwardScaledK<4>(m, T, e, ld, max, alpha_out, scale, tmp);
      case 5: return ForwardScaledK<5>(m, T, e, ld, max, alpha_out, scale, tmp);
      case 6: return ForwardScaledK<6>(m, T, e, ld, max, alpha_out, scale, tmp);
      default: return ForwardScaledK<0>(m, T, e, ld, max, alpha_out, scale, tmp);
    }
  }

  // Log-space forward (hmmlearn's forward_log); fwd is T × K (column stride ldf).
  static double ForwardLog(const GaussianHmm& m, Index T, const double* log_b, Index ld,
                           double* fwd, Index ldf) {
    const int K = m.n_components_;
    std::vector<double> buf(K);
    double* b = buf.data();
    for (int k = 0; k < K; ++k) fwd[k * ldf] = m.log_startprob_[k] + log_b[k * ld];
    for (Index t = 1; t < T; ++t) {
      for (int j = 0; j < K; ++j) {
        for (int i = 0; i < K; ++i) b[i] = fwd[i * ldf + t - 1] + m.log_transmat_(i, j);
        fwd[j * ldf + t] = LogSumExp(b, K) + log_b[j * ld + t];
      }
    }
    for (int k = 0; k < K; ++k) b[k] = fwd[k * ldf + T - 1];
    return LogSumExp(b, K);
  }

  static void BackwardLog(const GaussianHmm& m, Index T, const double* log_b, Index ld,
                          double* bwd, Index ldb) {
    const int K = m.n_components_;
    std::vector<double> b(K);
    for (int k = 0; k < K; ++k) bwd[k * ldb + T - 1] = 0.0;
    for (Index t = T - 2; t >= 0; --t) {
      for (int i = 0; i < K; ++i) {
        for (int j = 0; j < K; ++j)
          b[j] = m.log_transmat_(i, j) + log_b[j * ld + t + 1] + bwd[j * ldb + t + 1];
        bwd[i * ldb + t] = LogSumExp(b.data(), K);
      }
    }
  }

  // Log p(X) of one sequence, scaled with log fallback.
  static double ScoreOne(const GaussianHmm& m, const SeqView& s, Scratch& w, Implementation impl) {
    const int K = m.n_components_;
    w.Reserve(s.rows, K, m.n_features_);
    Emissions(m, s, w.y.data(), w.log_b.data(), w.cap);
    if (impl == Implementation::kScaling &&
        ScaleEmissions(K, s.rows, w.log_b.data(), w.cap, w.e.data(), w.max.data())) {
      const double ll = ForwardScaled(m, s.rows, w.e.data(), w.cap, w.max.data(), nullptr,
                                      nullptr, w.xi.data());
      if (!std::isnan(ll)) return ll;
    }
    return ForwardLog(m, s.rows, w.log_b.data(), w.cap, w.fwd.data(), w.cap);
  }

  // Posteriors γ (T × K, column stride ldg) of one sequence, and ξ summed over t
  // into w.xi (if want_xi). Returns log p(X); −inf means "impossible": then γ
  // is uniform and ξ zero.
  static double Posteriors(const GaussianHmm& m, const SeqView& s, Scratch& w,
                           Implementation impl, double* gamma, Index ldg, bool want_xi) {
    const int K = m.n_components_;
    const Index T = s.rows;
    w.Reserve(T, K, m.n_features_);
    if (want_xi) w.xi.setZero();
    // K = 4 on AVX2: emissions, scaling and the forward pass in one sweep
    // (the same values as the steps below); anything unusual redoes them.
    if (impl == Implementation::kScaling && K == 4 && m.type_ == CovarianceType::kFull && m.window_lanes_.size() > 0 &&
        ActiveKernel() == Kernel::kAvx2Fma) {
      const double ll = avx2::EmitForward4(m.window_lanes_.data(), m.n_features_, s.data, s.ld, T, kMinScale,
                                           w.e.data(), w.cap, w.max.data(), w.alpha.data(), w.scale.data());
      if (!std::isnan(ll) && BackwardScaled(m, T, w, gamma, ldg, want_xi, nullptr)) return ll;
      if (want_xi) w.xi.setZero();
    }
    Emissions(m, s, w.y.data(), w.log_b.data(), w.cap);
    if (impl == Implementation::kScaling &&
        ScaleEmissions(K, T, w.log_b.data(), w.cap, w.e.data(), w.max.data())) {
      double tmp[128];
      std::vector<double> heap;
      double* buf = tmp;
      if (4 * K > 128) {
        heap.resize(4 * static_cast<std::size_t>(K));
        buf = heap.data();
      }
      const double ll = ForwardScaled(m, T, w.e.data(), w.cap, w.max.data(), w.alpha.data(),
                                      w.scale.data(), buf);
      if (!std::isnan(ll) && BackwardScaled(m, T, w, gamma, ldg, want_xi, buf)) return ll;
      if (want_xi) w.xi.setZero();
    }
    // Log space, exactly as hmmlearn's _hmmc.
    const double ll = ForwardLog(m, T, w.log_b.data(), w.cap, w.fwd.data(), w.cap);
    if (ll == -kInf) {
      for (int k = 0; k < K; ++k)
        for (Index t = 0; t < T; ++t) gamma[k * ldg + t] = 1.0 / K;
      return ll;
    }
    BackwardLog(m, T, w.log_b.data(), w.cap, w.bwd.data(), w.cap);
    std::vector<double> row(K);
    for (Index t = 0; t < T; ++t) {
      for (int k = 0; k < K; ++k) row[k] = w.fwd(t, k) + w.bwd(t, k);
      const double lse = LogSumExp(row.data(), K);
      for (int k = 0; k < K; ++k)
        gamma[k * ldg + t] = lse == -kInf ? 1.0 / K : std::exp(row[k] - lse);
    }
    if (want_xi && T > 1) {
      Eigen::MatrixXd log_xi = Eigen::MatrixXd::Constant(K, K, -kInf);
      for (Index t = 0; t + 1 < T; ++t)
        for (int i = 0; i < K; ++i)
          for (int j = 0; j < K; ++j)
            log_xi(i, j) = LogAddExp(log_xi(i, j), w.fwd(t, i) + m.log_transmat_(i, j) +
                                                      w.log_b(t + 1, j) + w.bwd(t + 1, j) - ll);
      w.xi = log_xi.array().exp().matrix();
    }
    return ll;
  }

  // Scaled backward pass after ForwardScaled(alpha, scale): γ and Σ ξ. False
  // if β left the safe range (caller redoes the sequence in log space).
  // K fixed at compile time (KK > 0) unrolls the K-loops, as in ForwardScaledK.
  template <int KK>
  static bool BackwardScaledK(const GaussianHmm& m, Index T, Scratch& w, double* gamma, Index ldg,
                              bool want_xi, double* buf) {
    const int K = KK > 0 ? KK : m.n_components_;
    const double* At = m.transmat_t_.data();  // col i of Aᵀ = row i of A
    double* beta = buf;
    double* next = buf + K;
    double* u = buf + 2 * K;
    const double* alpha = w.alpha.data();
    const double* e = w.e.data();
    const Index ld = w.cap;
    double* M = w.xi.data();  // Σ_t α_t(i) u_{t+1}(j), col-major K × K
    for (int k = 0; k < K; ++k) beta[k] = 1.0;
    auto store_gamma = [&](Index t) {
      double sum = 0.0;
      for (int k = 0; k < K; ++k) sum += alpha[t * K + k] * beta[k];
      const double inv = 1.0 / sum;
      for (int k = 0; k < K; ++k) gamma[k * ldg + t] = alpha[t * K + k] * beta[k] * inv;
      return sum > 0.0 && std::isfinite(inv);
    };
    if (!store_gamma(T - 1)) return false;
    for (Index t = T - 2; t >= 0; --t) {
      const double inv_c = 1.0 / w.scale[t + 1];
      double big = 0.0;
      for (int j = 0; j < K; ++j) u[j] = e[j * ld + t + 1] * beta[j] * inv_c;
      if (want_xi) {
        const double* a = alpha + t * K;
        for (int j = 0; j < K; ++j)
          for (int i = 0; i < K; ++i) M[i + j * K] += a[i] * u[j];
      }
      for (int i = 0; i < K; ++i) {
        const double* Ai = At + i * K;
        double s = 0.0;
        for (int j = 0; j < K; ++j) s += Ai[j] * u[j];
        next[i] = s;
        big = std::max(big, s);
      }
      if (!(big < 1.0 / kMinScale)) return false;
      std::swap(beta, next);
      if (!store_gamma(t)) return false;
    }
    if (want_xi) w.xi = (w.xi.array() * m.transmat_.array()).matrix();
    return true;
  }

  static bool BackwardScaled(const GaussianHmm& m, Index T, Scratch& w, double* gamma, Index ldg,
                             bool want_xi, double* buf) {
    if (m.n_components_ == 4 && ActiveKernel() == Kernel::kAvx2Fma) {
      if (!avx2::Backward4(m.transmat_.data(), w.alpha.data(), w.e.data(), w.cap, w.scale.data(), T, 1.0 / kMinScale,
                           gamma, ldg, want_xi ? w.xi.data() : nullptr))
        return false;
      if (want_xi) w.xi = (w.xi.array() * m.transmat_.array()).matrix();
      return true;
    }
    switch (m.n_components_) {
      case 2: return BackwardScaledK<2>(m, T, w, gamma, ldg, want_xi, buf);
      case 3: return BackwardScaledK<3>(m, T, w, gamma, ldg, want_xi, buf);
      case 4: return BackwardScaledK<4>(m, T, w, gamma, ldg, want_xi, buf);
      default: return BackwardScaledK<0>(m, T, w, gamma, ldg, want_xi, buf);
    }
  }

  // Adds one sequence to `acc` (moments centred on the current means).
  static void Accumulate(const GaussianHmm& m, const SeqView& s, Scratch& w, Implementation impl,
                         Accum& acc) {
    const int K = m.n_components_;
    const int D = m.n_features_;
    const Index T = s.rows;
    const double ll = Posteriors(m, s, w, impl, w.gamma.data(), w.cap, T > 1);
    if (ll == -kInf) {
      ++acc.skipped;
      acc.log_likelihood += ll;
      return;
    }
    acc.log_likelihood += ll;
    ++acc.n_sequences;
    const Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>> X(s.data, T, D,
                                                                       Eigen::OuterStride<>(s.ld));
    auto gamma = w.gamma.topRows(T);
    acc.start += gamma.row(0).transpose();
    if (T > 1) acc.trans += w.xi;
    acc.post += gamma.colwise().sum().transpose();
    const bool diag = m.type_ == CovarianceType::kDiag;
    constexpr int kMaxSimdStates = 8;
    if (!diag && D <= avx2::kMaxFeatures && K <= kMaxSimdStates && ActiveKernel() == Kernel::kAvx2Fma) {
      double* s2[kMaxSimdStates];
      for (int k = 0; k < K; ++k) s2[k] = acc.s2[k].data();
      avx2::CentredMoments(s.data, s.ld, T, D, K, gamma.data(), w.gamma.rows(), m.means_.data(), acc.s1.data(), s2);
      return;
    }
    for (int k = 0; k < K; ++k) {
      auto z = w.z.topRows(T);
      auto g = w.w.topRows(T);
      z = X.rowwise() - m.means_.row(k);
      g = z.array().colwise() * gamma.col(k).array();
      acc.s1.row(k) += g.colwise().sum();
      if (diag) {
        acc.s2[k].diagonal() += (g.array() * z.array()).colwise().sum().transpose().matrix();
      } else {
        acc.s2[k].noalias() += g.transpose() * z;
      }
    }
  }
};

void ScoreWorkspace::Reserve(int max_length, int n_components, int n_features) {
  if (max_length <= capacity_ && log_b_.size() >= static_cast<Index>(max_length) * n_components &&
      y_.size() >= static_cast<Index>(kBlock) * n_features && alpha_.size() >= 2 * n_components)
    return;
  capacity_ = std::max(capacity_, max_length);
  log_b_.resize(static_cast<Index>(capacity_) * n_components);
  e_.resize(static_cast<Index>(capacity_) * n_components);
  y_.resize(kBlock * n_features);
  max_.resize(capacity_);
  alpha_.resize(2 * n_components);
}

GaussianHmm::GaussianHmm(int n_components, int n_features, CovarianceType type)
    : n_components_(n_components), n_features_(n_features), type_(type) {
  if (n_components < 1 || n_features < 1)
    Invalid(fmt::format("GaussianHmm: need n_components >= 1 and n_features >= 1, got {} and {}",
                        n_components, n_features));
  startprob_ = Eigen::VectorXd::Constant(n_components, 1.0 / n_components);
  transmat_ = Eigen::MatrixXd::Constant(n_components, n_components, 1.0 / n_components);
  means_ = Eigen::MatrixXd::Zero(n_components, n_features);
  covars_.assign(n_components, Eigen::MatrixXd::Identity(n_features, n_features));
  RefreshCache();
}

Eigen::MatrixXd GaussianHmm::DiagonalCovars() const {
  Eigen::MatrixXd v(n_components_, n_features_);
  for (int k = 0; k < n_components_; ++k) v.row(k) = covars_[k].diagonal().transpose();
  return v;
}

namespace {

void CheckProbabilities(const Eigen::Ref<const Eigen::VectorXd>& p, const std::string& field) {
  for (Index i = 0; i < p.size(); ++i)
    if (!(p[i] >= 0.0 && p[i] <= 1.0))
      Invalid(fmt::format("{}[{}] = {} is not a probability", field, i, p[i]));
  const double sum = p.sum();
  if (std::abs(sum - 1.0) > 1e-8)
    Invalid(fmt::format("{} sums to {:.17g}, not 1 (tolerance 1e-8)", field, sum));
}

// Cholesky of a symmetric matrix; false unless numerically positive definite.
bool Factor(const Eigen::MatrixXd& cov, Eigen::MatrixXd& L) {
  Eigen::LLT<Eigen::MatrixXd> llt(cov);
  if (llt.info() != Eigen::Success) return false;
  L = llt.matrixL();
  for (Index i = 0; i < cov.rows(); ++i) {
    const double p = L(i, i);
    if (!(p > 0.0) || !std::isfinite(p) || p * p < kMinPivotRatio * cov(i, i)) return false;
  }
  return true;
}

void CheckCovariance(const Eigen::MatrixXd& c, int D, const std::string& field) {
  if (c.rows() != D || c.cols() != D)
    Invalid(fmt::format("{}: expected {}x{}, got {}x{}", field, D, D, c.rows(), c.cols()));
  if (!c.allFinite()) Invalid(fmt::format("{}: non-finite entries", field));
  for (Index i = 0; i < D; ++i)
    for (Index j = 0; j < i; ++j)
      if (std::abs(c(i, j) - c(j, i)) > 1e-8 + 1e-5 * std::abs(c(j, i)))
        Invalid(fmt::format("{}: not symmetric ([{}][{}] = {} but [{}][{}] = {})", field, i, j,
                            c(i, j), j, i, c(j, i)));
  Eigen::LLT<Eigen::MatrixXd> llt(c);
  if (llt.info() != Eigen::Success) Invalid(fmt::format("{}: not positive definite", field));
}

}  // namespace

void GaussianHmm::SetStartprob(const Eigen::VectorXd& startprob) {
  if (startprob.size() != n_components_)
    Invalid(fmt::format("startprob: expected {} entries, got {}", n_components_, startprob.size()));
  CheckProbabilities(startprob, "startprob");
  startprob_ = startprob;
  RefreshCache();
}

void GaussianHmm::SetTransmat(const Eigen::MatrixXd& transmat) {
  if (transmat.rows() != n_components_ || transmat.cols() != n_components_)
    Invalid(fmt::format("transmat: expected {}x{}, got {}x{}", n_components_, n_components_,
                        transmat.rows(), transmat.cols()));
  for (Index i = 0; i < transmat.rows(); ++i)
    CheckProbabilities(transmat.row(i).transpose(), fmt::format("transmat[{}]", i));
  transmat_ = transmat;
  RefreshCache();
}

void GaussianHmm::SetMeans(const Eigen::MatrixXd& means) {
  if (means.rows() != n_components_ || means.cols() != n_features_)
    Invalid(fmt::format("means: expected {}x{}, got {}x{}", n_components_, n_features_,
                        means.rows(), means.cols()));
  if (!means.allFinite()) Invalid("means: non-finite entries");
  means_ = means;
  RefreshCache();
}

void GaussianHmm::SetCovars(const std::vector<Eigen::MatrixXd>& covars) {
  if (static_cast<int>(covars.size()) != n_components_)
    Invalid(fmt::format("covars: expected {} matrices, got {}", n_components_, covars.size()));
  for (int k = 0; k < n_components_; ++k) {
    CheckCovariance(covars[k], n_features_, fmt::format("covars[{}]", k));
    if (type_ == CovarianceType::kDiag && !covars[k].isDiagonal(0.0))
      Invalid(fmt::format("covars[{}]: a diag model needs diagonal covariances", k));
  }
  covars_ = covars;
  RefreshCache();
}

void GaussianHmm::SetDiagCovars(const Eigen::MatrixXd& variances) {
  if (variances.rows() != n_components_ || variances.cols() != n_features_)
    Invalid(fmt::format("covars: expected {}x{} variances, got {}x{}", n_components_,
                        n_features_, variances.rows(), variances.cols()));
  for (Index k = 0; k < variances.rows(); ++k)
    for (Index i = 0; i < variances.cols(); ++i)
      if (!(variances(k, i) > 0.0) || !std::isfinite(variances(k, i)))
        Invalid(fmt::format("covars[{}][{}] = {} is not a positive variance", k, i,
                            variances(k, i)));
  for (int k = 0; k < n_components_; ++k)
    covars_[k] = variances.row(k).transpose().asDiagonal();
  RefreshCache();
}

void GaussianHmm::RefreshCache() {
  const int K = n_components_, D = n_features_;
  log_startprob_ = startprob_.array().log().matrix();
  log_transmat_ = transmat_.array().log().matrix();
  transmat_t_ = transmat_.transpose();
  chol_.resize(D, static_cast<Index>(K) * D);
  inv_diag_.resize(D, K);
  unit_chol_.resize(D, static_cast<Index>(K) * D);
  log_norm_.resize(K);
  for (int k = 0; k < K; ++k) {
    Eigen::LLT<Eigen::MatrixXd> llt(covars_[k]);
    // hmmlearn retries with +1e-7·I; setters and Fit keep covariances SPD, so
    // this only guards against a factorisation that fails on rounding.
    if (llt.info() != Eigen::Success)
      llt.compute(covars_[k] + 1e-7 * Eigen::MatrixXd::Identity(D, D));
    const Eigen::MatrixXd L = llt.matrixL();
    chol_.middleCols(static_cast<Index>(k) * D, D) = L;
    inv_diag_.col(k) = L.diagonal().cwiseInverse();
    unit_chol_.middleCols(static_cast<Index>(k) * D, D) = inv_diag_.col(k).asDiagonal() * L;
    const double log_det = 2.0 * L.diagonal().array().log().sum();
    log_norm_[k] = -0.5 * (D * kLog2Pi + log_det);
  }
  window_lanes_.resize(0);
  if (K <= 4 && D <= avx2::kMaxFeatures) {
    std::vector<double> lanes;  // the layout documented in avx2_kernels.h
    auto put = [&](auto lane, double pad) {
      for (int k = 0; k < 4; ++k) lanes.push_back(k < K ? lane(k) : pad);
    };
    put([&](int k) { return startprob_[k]; }, 0.0);
    for (int i = 0; i < 4; ++i) put([&](int j) { return i < K ? transmat_(i, j) : 0.0; }, 0.0);
    put([&](int k) { return log_norm_[k]; }, -kInf);
    for (int i = 0; i < D; ++i) {
      put([&](int k) { return means_(k, i); }, 0.0);
      put([&](int k) { return inv_diag_(i, k); }, 1.0);
      for (int j = 0; j < i; ++j)
        put([&](int k) { return unit_chol_(i, static_cast<Index>(k) * D + j); }, 0.0);
    }
    window_lanes_ =
        Eigen::Map<const Eigen::VectorXd>(lanes.data(), static_cast<Index>(lanes.size()));
  }
}

Eigen::MatrixXd GaussianHmm::LogEmissions(const SequenceRef& X) const {
  CheckData(X, n_features_, "LogEmissions");
  Eigen::MatrixXd out(X.rows(), n_components_);
  Eigen::MatrixXd y(kBlock, n_features_);
  HmmInternals::Emissions(*this, View(X), y.data(), out.data(), X.rows());
  return out;
}

double GaussianHmm::Score(const SequenceRef& X) const {
  CheckData(X, n_features_, "Score");
  if (X.rows() == 0) return 0.0;
  Scratch w;
  return HmmInternals::ScoreOne(*this, View(X), w, Implementation::kScaling);
}

namespace {

Eigen::VectorXd ScoreAll(const GaussianHmm& m, const std::vector<SeqView>& seqs, unsigned threads) {
  Eigen::VectorXd out(static_cast<Index>(seqs.size()));
  const unsigned workers = threads == 0 ? DefaultThreadCount() : threads;
  std::vector<Scratch> scratch(workers);
  ParallelFor(seqs.size(), workers, [&](std::size_t i, unsigned worker) {
    out[static_cast<Index>(i)] =
        HmmInternals::ScoreOne(m, seqs[i], scratch[worker], Implementation::kScaling);
  });
  return out;
}

}  // namespace

double GaussianHmm::Score(const SequenceRef& X, std::span<const Index> lengths) const {
  return ScorePerSequence(X, lengths).sum();
}

double GaussianHmm::Score(std::span<const Eigen::MatrixXd> sequences) const {
  return ScorePerSequence(sequences).sum();
}

Eigen::VectorXd GaussianHmm::ScorePerSequence(const SequenceRef& X, std::span<const Index> lengths,
                                              unsigned threads) const {
  return ScoreAll(*this, Split(X, lengths, n_features_, "Score"), threads);
}

Eigen::VectorXd GaussianHmm::ScorePerSequence(std::span<const Eigen::MatrixXd> sequences,
                                              unsigned threads) const {
  return ScoreAll(*this, Split(sequences, n_features_, "Score"), threads);
}

double GaussianHmm::ScoreWindow(const SequenceRef& window, ScoreWorkspace& ws) const {
  const int K = n_components_;
  const Index T = window.rows();
  if (window.cols() != n_features_)
    Invalid(fmt::format("ScoreWindow: expected {} feature columns, got {}", n_features_,
                        window.cols()));
  if (T == 0) return 0.0;
  // The AVX2 kernel returns NaN on non-finite data, so it runs before the check.
  if (window_lanes_.size() > 0 && ActiveKernel() == Kernel::kAvx2Fma) {
    const double ll = avx2::ScoreWindow4(window_lanes_.data(), n_features_, window.data(),
                                         window.outerStride(), T, kMinScale);
    if (!std::isnan(ll)) return ll;
  }
  // x·0 is 0 for finite x and NaN otherwise; the sum is a vectorised
  // reduction, unlike allFinite()'s early-exit loop.
  if (std::isnan((window.array() * 0.0).sum())) Invalid("ScoreWindow: data has non-finite entries");
  ws.Reserve(static_cast<int>(T), K, n_features_);
  const Index ld = ws.capacity_;
  double* log_b = ws.log_b_.data();
  HmmInternals::Emissions(*this, View(window), ws.y_.data(), log_b, ld);
  if (HmmInternals::ScaleEmissions(K, T, log_b, ld, ws.e_.data(), ws.max_.data())) {
    const double ll = HmmInternals::ForwardScaled(*this, T, ws.e_.data(), ld, ws.max_.data(),
                                                  nullptr, nullptr, ws.alpha_.data());
    if (!std::isnan(ll)) return ll;
  }
  // Rare (the scaling underflowed): hmmlearn's log-space recursion, which
  // allocates its lattice.
  Eigen::MatrixXd fwd(T, K);
  return HmmInternals::ForwardLog(*this, T, log_b, ld, fwd.data(), T);
}

void GaussianHmm::ScaledEmissions(const double* x, double* log_b, double* b, double& shift) const {
  if (window_lanes_.size() > 0 && ActiveKernel() == Kernel::kAvx2Fma) {
    avx2::ScaledEmission4(window_lanes_.data(), n_features_, x, log_b, b, &shift);
    return;
  }
  const int K = n_components_, D = n_features_;
  constexpr int kMaxD = 64;
  if (D > kMaxD) Invalid(fmt::format("ScaledEmissions: at most {} features, the model has {}", kMaxD, D));
  shift = -kInf;
  for (int k = 0; k < K; ++k) {
    const double* L = chol_.data() + static_cast<Index>(k) * D * D;  // column-major D × D
    double yk[kMaxD];
    double norm = 0.0;
    for (int i = 0; i < D; ++i) {
      double v = x[i] - means_(k, i);
      for (int j = 0; j < i; ++j) v -= L[i + static_cast<Index>(j) * D] * yk[j];
      yk[i] = v * inv_diag_(i, k);
      norm += yk[i] * yk[i];
    }
    log_b[k] = log_norm_[k] - 0.5 * norm;
    shift = std::max(shift, log_b[k]);
  }
  // std::exp, not a vectorised exp that clamps −inf to ≈ 5e−309: a
  // structural zero stays exactly zero.
  for (int k = 0; k < K; ++k) b[k] = shift == -kInf ? 0.0 : std::exp(log_b[k] - shift);
}

double GaussianHmm::FirstFeatureShiftBound(double x0) const {
  double bound = -kInf;
  for (int k = 0; k < n_components_; ++k) {
    const double y = (x0 - means_(k, 0)) * inv_diag_(0, k);
    bound = std::max(bound, log_norm_[k] - 0.5 * y * y);
  }
  return bound;
}

Posteriors GaussianHmm::ScoreSamples(const SequenceRef& X, Implementation implementation) const {
  const Index lengths[] = {X.rows()};
  return ScoreSamples(X, lengths, implementation);
}

Posteriors GaussianHmm::ScoreSamples(const SequenceRef& X, std::span<const Index> lengths,
                                     Implementation implementation) const {
  Posteriors out;
  out.posteriors.resize(X.rows(), n_components_);
  if (X.rows() == 0) {
    CheckData(X, n_features_, "ScoreSamples");
    return out;
  }
  const std::vector<SeqView> seqs = Split(X, lengths, n_features_, "ScoreSamples");
  Scratch w;
  Index offset = 0;
  for (const SeqView& s : seqs) {
    out.log_likelihood += HmmInternals::Posteriors(*this, s, w, implementation,
                                                   out.posteriors.data() + offset, X.rows(), false);
    offset += s.rows;
  }
  return out;
}

ViterbiPath GaussianHmm::Decode(const SequenceRef& X) const {
  const Index lengths[] = {X.rows()};
  if (X.rows() == 0) {
    CheckData(X, n_features_, "Decode");
    return {};
  }
  return Decode(X, lengths);
}

ViterbiPath GaussianHmm::Decode(const SequenceRef& X, std::span<const Index> lengths) const {
  const int K = n_components_;
  ViterbiPath out;
  out.states.reserve(static_cast<std::size_t>(X.rows()));
  Scratch w;
  for (const SeqView& s : Split(X, lengths, n_features_, "Decode")) {
    const Index T = s.rows;
    w.Reserve(T, K, n_features_);
    HmmInternals::Emissions(*this, s, w.y.data(), w.log_b.data(), w.cap);
    auto lat = w.fwd.topRows(T);  // lattice(t, k)
    for (int k = 0; k < K; ++k) lat(0, k) = log_startprob_[k] + w.log_b(0, k);
    for (Index t = 1; t < T; ++t)
      for (int i = 0; i < K; ++i) {
        double best = -kInf;
        for (int j = 0; j < K; ++j) best = std::max(best, lat(t - 1, j) + log_transmat_(j, i));
        lat(t, i) = best + w.log_b(t, i);
      }
    // hmmlearn's tie rules: the final state is the first maximum; each
    // backtracking step takes the last maximum (std::max on (value, index)).
    std::vector<int> path(static_cast<std::size_t>(T));
    int prev = 0;
    for (int k = 1; k < K; ++k)
      if (lat(T - 1, k) > lat(T - 1, prev)) prev = k;
    path[T - 1] = prev;
    out.log_prob += lat(T - 1, prev);
    for (Index t = T - 2; t >= 0; --t) {
      std::pair<double, int> best(-kInf, 0);
      for (int i = 0; i < K; ++i) best = std::max(best, std::make_pair(lat(t, i) + log_transmat_(i, prev), i));
      path[t] = prev = best.second;
    }
    out.states.insert(out.states.end(), path.begin(), path.end());
  }
  return out;
}

SampleResult GaussianHmm::Sample(int T, std::uint64_t seed) const {
  if (T < 0) Invalid(fmt::format("Sample: T must be >= 0, got {}", T));
  std::mt19937_64 rng(seed);
  auto uniform = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  auto draw = [&](const auto& p) {
    const double u = uniform();
    double cum = 0.0;
    int last = 0;
    for (int k = 0; k < n_components_; ++k) {
      if (p[k] > 0.0) last = k;
      cum += p[k];
      if (u < cum && p[k] > 0.0) return k;
    }
    return last;  // rounding left u above the total
  };
  bool have_spare = false;
  double spare = 0.0;
  auto normal = [&] {
    if (have_spare) {
      have_spare = false;
      return spare;
    }
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare = r * std::sin(2.0 * std::numbers::pi * u2);
    have_spare = true;
    return r * std::cos(2.0 * std::numbers::pi * u2);
  };
  SampleResult out;
  out.X.resize(T, n_features_);
  out.states.resize(static_cast<std::size_t>(T));
  Eigen::VectorXd z(n_features_);
  int state = 0;
  for (int t = 0; t < T; ++t) {
    state = t == 0 ? draw(startprob_) : draw(transmat_.row(state));
    out.states[t] = state;
    for (int i = 0; i < n_features_; ++i) z[i] = normal();
    const auto L = chol_.middleCols(static_cast<Index>(state) * n_features_, n_features_);
    out.X.row(t) = (means_.row(state).transpose() + L.triangularView<Eigen::Lower>() * z).transpose();
  }
  return out;
}

namespace {

bool Has(const std::string& letters, char c) { return letters.find(c) != std::string::npos; }

void CheckLetters(const std::string& letters, const char* field) {
  for (char c : letters)
    if (!Has("stmc", c))
      Invalid(fmt::format("FitOptions.{}: unknown letter '{}' (expected any of s, t, m, c)", field, c));
}

Accum EStep(const GaussianHmm& m, const std::vector<SeqView>& seqs, Implementation impl,
            std::vector<Scratch>& scratch) {
  const int K = m.n_components(), D = m.n_features();
  const std::size_t n = seqs.size();
  const std::size_t chunks = std::min(n, kChunks);
  std::vector<Accum> parts(chunks, Accum(K, D));
  ParallelFor(chunks, static_cast<unsigned>(scratch.size()), [&](std::size_t c, unsigned worker) {
    const std::size_t begin = c * n / chunks, end = (c + 1) * n / chunks;
    for (std::size_t i = begin; i < end; ++i)
      HmmInternals::Accumulate(m, seqs[i], scratch[worker], impl, parts[c]);
  });
  Accum total(K, D);
  for (const Accum& p : parts) total.Add(p);
  for (int k = 0; k < K; ++k)  // the lower triangle was accumulated; mirror it
    total.s2[k] = total.s2[k].selfadjointView<Eigen::Lower>();
  return total;
}

std::vector<Scratch> MakeScratch(const std::vector<SeqView>& seqs, unsigned threads, int K, int D) {
  const unsigned workers = threads == 0 ? DefaultThreadCount() : threads;
  std::vector<Scratch> scratch(std::max(1u, workers));
  Index longest = 1;
  for (const SeqView& s : seqs) longest = std::max(longest, s.rows);
  for (Scratch& s : scratch) s.Reserve(longest, K, D);
  return scratch;
}

}  // namespace

SufficientStatistics GaussianHmm::ComputeStatistics(std::span<const Eigen::MatrixXd> sequences,
                                                    Implementation implementation,
                                                    unsigned threads) const {
  const std::vector<SeqView> seqs = Split(sequences, n_features_, "ComputeStatistics");
  std::vector<Scratch> scratch = MakeScratch(seqs, threads, n_components_, n_features_);
  const Accum a = EStep(*this, seqs, implementation, scratch);
  SufficientStatistics s;
  s.log_likelihood = a.log_likelihood;
  s.n_sequences = a.n_sequences;
  s.start = a.start;
  s.post = a.post;
  s.trans = a.trans;
  s.obs = a.s1 + (means_.array().colwise() * a.post.array()).matrix();
  for (int k = 0; k < n_components_; ++k) {
    const Eigen::VectorXd c = means_.row(k).transpose();
    const Eigen::VectorXd s1 = a.s1.row(k).transpose();
    Eigen::MatrixXd raw = a.s2[k] + c * s1.transpose() + s1 * c.transpose() + a.post[k] * c * c.transpose();
    if (type_ == CovarianceType::kDiag) raw = Eigen::MatrixXd(raw.diagonal().asDiagonal());
    s.obs_obs_t.push_back(std::move(raw));
  }
  return s;
}

namespace {

Eigen::MatrixXd Stack(const std::vector<SeqView>& seqs, int D) {
  Index n = 0;
  for (const SeqView& s : seqs) n += s.rows;
  Eigen::MatrixXd X(n, D);
  Index row = 0;
  for (const SeqView& s : seqs) {
    X.middleRows(row, s.rows) = Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>(
        s.data, s.rows, D, Eigen::OuterStride<>(s.ld));
    row += s.rows;
  }
  return X;
}

}  // namespace

struct FitDriver {
  // hmmlearn's _init: uniform startprob/transmat, k-means means, pooled covariance.
  static void Initialise(GaussianHmm& m, const std::vector<SeqView>& seqs, const FitOptions& o) {
    const int K = m.n_components_, D = m.n_features_;
    if (Has(o.init_params, 's')) m.startprob_.setConstant(1.0 / K);
    if (Has(o.init_params, 't')) m.transmat_.setConstant(1.0 / K);
    if (Has(o.init_params, 'm') || Has(o.init_params, 'c')) {
      const Eigen::MatrixXd X = Stack(seqs, D);
      if (Has(o.init_params, 'm')) {
        if (X.rows() < K)
          Invalid(fmt::format("Fit: {} samples cannot initialise {} states by k-means", X.rows(), K));
        m.means_ = KMeans(X, K, o.seed, o.kmeans_n_init, 300, 1e-4, o.threads).centers;
      }
      if (Has(o.init_params, 'c')) {
        // np.cov(X.T) (N − 1 in the denominator; a single sample gives 0) + min_covar·I.
        const Eigen::MatrixXd centred = X.rowwise() - X.colwise().mean();
        Eigen::MatrixXd cv = X.rows() > 1
            ? Eigen::MatrixXd(centred.transpose() * centred / static_cast<double>(X.rows() - 1))
            : Eigen::MatrixXd::Zero(D, D);
        cv += o.min_covar * Eigen::MatrixXd::Identity(D, D);
        if (m.type_ == CovarianceType::kDiag) cv = Eigen::MatrixXd(cv.diagonal().asDiagonal());
        m.covars_.assign(K, cv);
      }
    }
    m.RefreshCache();
  }

  // hmmlearn's _do_mstep with default priors (SPEC §7), made robust.
  // Per-dimension variance of all samples (two-pass; the floors of MStep).
  static Eigen::VectorXd DataVariance(const std::vector<SeqView>& seqs, int D) {
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(D), sq = Eigen::VectorXd::Zero(D);
    double n = 0;
    for (const SeqView& q : seqs)
      for (Index t = 0; t < q.rows; ++t)
        for (int d = 0; d < D; ++d) sum[d] += q.data[t + d * q.ld];
    for (const SeqView& q : seqs) n += static_cast<double>(q.rows);
    const Eigen::VectorXd mean = sum / std::max(n, 1.0);
    for (const SeqView& q : seqs)
      for (Index t = 0; t < q.rows; ++t)
        for (int d = 0; d < D; ++d) sq[d] += std::pow(q.data[t + d * q.ld] - mean[d], 2);
    return sq / std::max(n, 1.0);
  }

  static void MStep(GaussianHmm& m, const Accum& a, const FitOptions& o, const Eigen::VectorXd& floor,
                    FitResult& r) {
    const int K = m.n_components_, D = m.n_features_;
    if (Has(o.params, 's') && a.n_sequences > 0) {
      // Structural zeros stay zero.
      Eigen::VectorXd p = (m.startprob_.array() == 0.0).select(0.0, a.start.cwiseMax(0.0));
      const double sum = p.sum();
      if (sum > 0.0) m.startprob_ = p / sum;
    }
    std::vector<bool> starved(K);
    for (int k = 0; k < K; ++k) {
      starved[k] = !(a.post[k] >= kStarvedPosterior);
      if (starved[k]) ++r.starved_states;
    }
    if (Has(o.params, 't')) {
      for (int i = 0; i < K; ++i) {
        Eigen::RowVectorXd row =
            (m.transmat_.row(i).array() == 0.0).select(0.0, a.trans.row(i).array().cwiseMax(0.0));
        const double sum = row.sum();
        // hmmlearn leaves an all-zero row (a state never left); we keep the old row.
        if (!starved[i] && sum > 0.0) m.transmat_.row(i) = row / sum;
      }
    }
    for (int k = 0; k < K; ++k) {
      if (starved[k]) continue;
      const double post = a.post[k];
      // Centred moments: s1 = Σγ(x − c), s2 = Σγ(x − c)(x − c)ᵀ with c the old mean.
      const Eigen::VectorXd d = Has(o.params, 'm') ? Eigen::VectorXd(a.s1.row(k).transpose() / post)
                                                   : Eigen::VectorXd::Zero(D);
      if (Has(o.params, 'c')) {
        if (m.type_ == CovarianceType::kDiag) {
          const Eigen::ArrayXd cn =
              (a.s2[k].diagonal().array() - post * d.array().square()).cwiseMax(0.0);
          m.covars_[k] = ((0.01 + cn) / std::max(post, 1e-5)).cwiseMax(floor.array()).matrix().asDiagonal();
        } else {
          Eigen::MatrixXd s = a.s2[k] - post * d * d.transpose();
          s = 0.5 * (s + s.transpose());
          Eigen::MatrixXd cov = (s.array() + 0.01).matrix() / post;
          if (o.variance_floor > 0.0) {
            // A ridge first: features that sum to 1 (AOI, TPA) make the moments
            // singular along their sum, and a diagonal floor on some entries
            // alone leaves a Cholesky pivot of ~1e−18 there.
            cov.diagonal().array() += o.min_covar;
            for (int i = 0; i < D; ++i) cov(i, i) = std::max(cov(i, i), floor[i]);
          }
          Eigen::MatrixXd L;
          if (!Factor(cov, L)) {
            ++r.regularized_covariances;
            cov += o.min_covar * Eigen::MatrixXd::Identity(D, D);
            if (!Factor(cov, L)) cov = m.covars_[k];
          }
          m.covars_[k] = cov;
        }
      }
      if (Has(o.params, 'm')) m.means_.row(k) += d.transpose();
    }
    m.RefreshCache();
  }

  static FitResult Run(GaussianHmm& m, const std::vector<SeqView>& seqs, const FitOptions& o) {
    CheckLetters(o.params, "params");
    CheckLetters(o.init_params, "init_params");
    if (o.n_iter < 0) Invalid(fmt::format("FitOptions.n_iter must be >= 0, got {}", o.n_iter));
    if (std::isnan(o.tol)) Invalid("FitOptions.tol is NaN");
    if (!(o.variance_floor >= 0.0 && std::isfinite(o.variance_floor)))
      Invalid(fmt::format("FitOptions.variance_floor must be finite and >= 0, got {}", o.variance_floor));
    if (seqs.empty()) Invalid("Fit: no sequences");
    const auto check_cancel = [&o] {
      if (o.cancel && o.cancel->load(std::memory_order_relaxed)) throw FitCancelled();
    };
    check_cancel();
    Initialise(m, seqs, o);
    std::vector<Scratch> scratch = MakeScratch(seqs, o.threads, m.n_components_, m.n_features_);
    // With a floor, min_covar bounds every variance too (hmmlearn documents
    // min_covar as a diagonal floor): a dimension constant in the data (GS
    // within a phase) then has the same variance in every state, instead of
    // 0.01/post_k, which would make the state's size, not the data, decide.
    const Eigen::VectorXd floor =
        o.variance_floor > 0.0
            ? Eigen::VectorXd((o.variance_floor * DataVariance(seqs, m.n_features_)).cwiseMax(o.min_covar))
            : Eigen::VectorXd::Zero(m.n_features_);
    FitResult r;
    r.log_likelihood = -kInf;
    for (int it = 0; it < o.n_iter; ++it) {
      check_cancel();
      const Accum a = EStep(m, seqs, o.implementation, scratch);
      r.skipped_sequences += a.skipped;
      MStep(m, a, o, floor, r);
      r.history.push_back(a.log_likelihood);
      r.iterations = it + 1;
      r.log_likelihood = a.log_likelihood;
      const std::size_t h = r.history.size();
      if (h >= 2 && r.history[h - 1] - r.history[h - 2] < o.tol) {
        r.converged = true;
        break;
      }
    }
    return r;
  }
};

FitResult GaussianHmm::Fit(const SequenceRef& X, std::span<const Index> lengths,
                           const FitOptions& options) {
  return FitDriver::Run(*this, Split(X, lengths, n_features_, "Fit"), options);
}

FitResult GaussianHmm::Fit(std::span<const Eigen::MatrixXd> sequences, const FitOptions& options) {
  return FitDriver::Run(*this, Split(sequences, n_features_, "Fit"), options);
}

}  // namespace intentscope::hmm
