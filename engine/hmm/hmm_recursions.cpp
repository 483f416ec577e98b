// HmmInternals: per-sample emissions (generic and AVX2), their scaling, the
// scaled forward-backward passes with the log-space fallback (hmmlearn's
// algorithm), and one sequence's E-step contribution. Declared, with what
// each computes, in hmm_internals.h.

#include "engine/hmm/hmm_internals.h"

#include "engine/hmm/kernel_dispatch.h"
#include "engine/hmm/vector_exp.h"

namespace intentscope::hmm {

using namespace internal;

bool HmmInternals::UseAvx2(const GaussianHmm& m) {
  return m.n_features_ <= avx2::kMaxFeatures && ActiveKernel() == Kernel::kAvx2Fma;
}

avx2::EmissionParams HmmInternals::Avx2Params(const GaussianHmm& m) {
  return {m.n_components_, m.n_features_, m.unit_chol_.data(), m.inv_diag_.data(), m.means_.data(), m.log_norm_.data()};
}

void HmmInternals::EmissionsBlock(const GaussianHmm& m, const double* x, Index ld, Index B, double* y, double* out,
                                  Index ldo) {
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

template <int D>
void HmmInternals::EmissionsFixed(const GaussianHmm& m, const double* x, Index ld, Index B, double* out, Index ldo) {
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

void HmmInternals::Emissions(const GaussianHmm& m, const SeqView& s, double* y, double* out, Index ldo) {
  const bool full = m.type_ == CovarianceType::kFull;
  // Not for diag: its zero L_ij times a y_j that overflowed to ±inf would
  // give NaN where the diag kernel gives −inf.
  if (full && UseAvx2(m)) return avx2::Emissions(Avx2Params(m), s.data, s.ld, s.rows, out, ldo);
  for (Index t0 = 0; t0 < s.rows; t0 += kBlock) {
    const Index B = std::min(kBlock, s.rows - t0);
    const double* x = s.data + t0;
    switch (full ? m.n_features_ : 0) {
      case 4:
        EmissionsFixed<4>(m, x, s.ld, B, out + t0, ldo);
        break;
      case 5:
        EmissionsFixed<5>(m, x, s.ld, B, out + t0, ldo);
        break;
      case 7:
        EmissionsFixed<7>(m, x, s.ld, B, out + t0, ldo);
        break;
      case 8:
        EmissionsFixed<8>(m, x, s.ld, B, out + t0, ldo);
        break;
      default:
        EmissionsBlock(m, x, s.ld, B, y, out + t0, ldo);
    }
  }
}

bool HmmInternals::ScaleEmissions(int K, Index T, const double* log_b, Index ld, double* e, double* max) {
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

template <int KF>
double HmmInternals::ForwardScaledK(const GaussianHmm& m, Index T, const double* e, Index ld, const double* max,
                                    double* alpha_out, double* scale, double* tmp) {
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

double HmmInternals::ForwardScaled(const GaussianHmm& m, Index T, const double* e, Index ld, const double* max,
                                   double* alpha_out, double* scale, double* tmp) {
  if (m.n_components_ == 4 && ActiveKernel() == Kernel::kAvx2Fma)
    return avx2::Forward4(m.startprob_.data(), m.transmat_t_.data(), e, ld, max, T, kMinScale, alpha_out, scale);
  switch (m.n_components_) {
    case 2:
      return ForwardScaledK<2>(m, T, e, ld, max, alpha_out, scale, tmp);
    case 3:
      return ForwardScaledK<3>(m, T, e, ld, max, alpha_out, scale, tmp);
    case 4:
      return ForwardScaledK<4>(m, T, e, ld, max, alpha_out, scale, tmp);
    case 5:
      return ForwardScaledK<5>(m, T, e, ld, max, alpha_out, scale, tmp);
    case 6:
      return ForwardScaledK<6>(m, T, e, ld, max, alpha_out, scale, tmp);
    default:
      return ForwardScaledK<0>(m, T, e, ld, max, alpha_out, scale, tmp);
  }
}

double HmmInternals::ForwardLog(const GaussianHmm& m, Index T, const double* log_b, Index ld, double* fwd, Index ldf) {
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

void HmmInternals::BackwardLog(const GaussianHmm& m, Index T, const double* log_b, Index ld, double* bwd, Index ldb) {
  const int K = m.n_components_;
  std::vector<double> b(K);
  for (int k = 0; k < K; ++k) bwd[k * ldb + T - 1] = 0.0;
  for (Index t = T - 2; t >= 0; --t) {
    for (int i = 0; i < K; ++i) {
      for (int j = 0; j < K; ++j) b[j] = m.log_transmat_(i, j) + log_b[j * ld + t + 1] + bwd[j * ldb + t + 1];
      bwd[i * ldb + t] = LogSumExp(b.data(), K);
    }
  }
}

bool HmmInternals::ScaledTrusted(const GaussianHmm& m, double ll, Index T, const double* max) {
  if (std::isnan(ll)) return false;
  if (m.dense_transitions_) return true;
  double max_sum = 0.0;  // as the forward pass summed it
  for (Index t = 0; t < T; ++t) max_sum += max[t];
  return max_sum - ll <= kMaxScaleDeficit;
}

namespace {

// K doubles of scratch without an allocation for the usual K (the log-space
// fallback is rare, but it is per sequence, often a short one).
class SmallBuffer {
 public:
  explicit SmallBuffer(int n) {
    if (n > kStack) {
      heap_.resize(static_cast<std::size_t>(n));
      data_ = heap_.data();
    }
  }
  double* data() { return data_; }

 private:
  static constexpr int kStack = 16;
  double stack_[kStack] = {};
  std::vector<double> heap_;
  double* data_ = stack_;
};

// Subtracts logsumexp(row) from the K entries v[k·stride] and returns it.
double NormaliseLog(double* v, Index stride, int K, double* buf) {
  for (int k = 0; k < K; ++k) buf[k] = v[k * stride];
  const double lse = LogSumExp(buf, K);
  if (lse == -kInf) return lse;
  for (int k = 0; k < K; ++k) v[k * stride] -= lse;
  return lse;
}

}  // namespace

double HmmInternals::ForwardLogNormalised(const GaussianHmm& m, Index T, const double* log_b, Index ld, double* fwd,
                                          Index ldf) {
  const int K = m.n_components_;
  SmallBuffer buf(K);
  double* b = buf.data();
  for (int k = 0; k < K; ++k) fwd[k * ldf] = m.log_startprob_[k] + log_b[k * ld];
  double ll = NormaliseLog(fwd, ldf, K, b);
  for (Index t = 1; t < T && ll > -kInf; ++t) {
    for (int j = 0; j < K; ++j) {
      for (int i = 0; i < K; ++i) b[i] = fwd[i * ldf + t - 1] + m.log_transmat_(i, j);
      fwd[j * ldf + t] = LogSumExp(b, K) + log_b[j * ld + t];
    }
    ll += NormaliseLog(fwd + t, ldf, K, b);
  }
  return ll;
}

double HmmInternals::ScoreOne(const GaussianHmm& m, const SeqView& s, Scratch& w, Implementation impl) {
  const int K = m.n_components_;
  w.Reserve(s.rows, K, m.n_features_);
  Emissions(m, s, w.y.data(), w.log_b.data(), w.cap);
  if (impl == Implementation::kLog) return ForwardLog(m, s.rows, w.log_b.data(), w.cap, w.fwd.data(), w.cap);
  if (ScaleEmissions(K, s.rows, w.log_b.data(), w.cap, w.e.data(), w.max.data())) {
    // The pass keeps two state vectors, 2K doubles: not w.xi, whose K × K is
    // one short for a one-state model (ASan: heap-buffer-overflow).
    double tmp[128];
    std::vector<double> heap;
    double* buf = tmp;
    if (2 * K > 128) {
      heap.resize(2 * static_cast<std::size_t>(K));
      buf = heap.data();
    }
    const double ll = ForwardScaled(m, s.rows, w.e.data(), w.cap, w.max.data(), nullptr, nullptr, buf);
    if (ScaledTrusted(m, ll, s.rows, w.max.data())) return ll;
  }
  return ForwardLogNormalised(m, s.rows, w.log_b.data(), w.cap, w.fwd.data(), w.cap);
}

double HmmInternals::Posteriors(const GaussianHmm& m, const SeqView& s, Scratch& w, Implementation impl, double* gamma,
                                Index ldg, bool want_xi) {
  const int K = m.n_components_;
  const Index T = s.rows;
  w.Reserve(T, K, m.n_features_);
  if (want_xi) w.xi.setZero();
  if (impl == Implementation::kLog) {
    Emissions(m, s, w.y.data(), w.log_b.data(), w.cap);
    return PosteriorsHmmlearnLog(m, T, w, gamma, ldg, want_xi);
  }
  // K = 4 on AVX2: emissions, scaling and the forward pass in one sweep
  // (the same values as the steps below); anything unusual redoes them.
  if (K == 4 && m.type_ == CovarianceType::kFull && m.window_lanes_.size() > 0 && ActiveKernel() == Kernel::kAvx2Fma) {
    const double ll = avx2::EmitForward4(m.window_lanes_.data(), m.n_features_, s.data, s.ld, T, kMinScale, w.e.data(),
                                         w.cap, w.max.data(), w.alpha.data(), w.scale.data());
    if (ScaledTrusted(m, ll, T, w.max.data()) && BackwardScaled(m, T, w, gamma, ldg, want_xi, nullptr)) return ll;
    if (want_xi) w.xi.setZero();
  }
  Emissions(m, s, w.y.data(), w.log_b.data(), w.cap);
  if (ScaleEmissions(K, T, w.log_b.data(), w.cap, w.e.data(), w.max.data())) {
    double tmp[128];
    std::vector<double> heap;
    double* buf = tmp;
    if (4 * K > 128) {
      heap.resize(4 * static_cast<std::size_t>(K));
      buf = heap.data();
    }
    const double ll = ForwardScaled(m, T, w.e.data(), w.cap, w.max.data(), w.alpha.data(), w.scale.data(), buf);
    if (ScaledTrusted(m, ll, T, w.max.data()) && BackwardScaled(m, T, w, gamma, ldg, want_xi, buf)) return ll;
    if (want_xi) w.xi.setZero();
  }
  return PosteriorsLogNormalised(m, T, w, gamma, ldg, want_xi);
}

double HmmInternals::PosteriorsHmmlearnLog(const GaussianHmm& m, Index T, Scratch& w, double* gamma, Index ldg,
                                           bool want_xi) {
  // Exactly hmmlearn's _hmmc.
  const int K = m.n_components_;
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
    for (int k = 0; k < K; ++k) gamma[k * ldg + t] = lse == -kInf ? 1.0 / K : std::exp(row[k] - lse);
  }
  if (want_xi && T > 1) {
    Eigen::MatrixXd log_xi = Eigen::MatrixXd::Constant(K, K, -kInf);
    for (Index t = 0; t + 1 < T; ++t)
      for (int i = 0; i < K; ++i)
        for (int j = 0; j < K; ++j)
          log_xi(i, j) =
              LogAddExp(log_xi(i, j), w.fwd(t, i) + m.log_transmat_(i, j) + w.log_b(t + 1, j) + w.bwd(t + 1, j) - ll);
    w.xi = log_xi.array().exp().matrix();
  }
  return ll;
}

double HmmInternals::PosteriorsLogNormalised(const GaussianHmm& m, Index T, Scratch& w, double* gamma, Index ldg,
                                             bool want_xi) {
  const int K = m.n_components_;
  const double ll = ForwardLogNormalised(m, T, w.log_b.data(), w.cap, w.fwd.data(), w.cap);
  if (ll == -kInf) {
    for (int k = 0; k < K; ++k)
      for (Index t = 0; t < T; ++t) gamma[k * ldg + t] = 1.0 / K;
    return ll;
  }
  // Backward, log β_t shifted so that its largest entry is 0 (the shift,
  // w.shift[t], only enters ξ); some state that α reaches has β > 0, since
  // p(X) > 0, so the shift is finite.
  std::vector<double> b(K);
  for (int k = 0; k < K; ++k) w.bwd(T - 1, k) = 0.0;
  w.shift[T - 1] = 0.0;
  for (Index t = T - 2; t >= 0; --t) {
    double top = -kInf;
    for (int i = 0; i < K; ++i) {
      for (int j = 0; j < K; ++j) b[j] = m.log_transmat_(i, j) + w.log_b(t + 1, j) + w.bwd(t + 1, j);
      w.bwd(t, i) = LogSumExp(b.data(), K);
      top = std::max(top, w.bwd(t, i));
    }
    for (int i = 0; i < K; ++i) w.bwd(t, i) -= top;
    w.shift[t] = top;
  }
  for (Index t = 0; t < T; ++t) {
    for (int k = 0; k < K; ++k) b[k] = w.fwd(t, k) + w.bwd(t, k);
    const double lse = LogSumExp(b.data(), K);
    w.norm[t] = lse;
    for (int k = 0; k < K; ++k) gamma[k * ldg + t] = std::exp(b[k] - lse);
  }
  // ξ_t(i, j) ∝ α̂_t(i) A_ij b_j(t+1) β_{t+1}(j); summed over j the terms give
  // α̂_t(i) β_t(i) with β_t's shift, so the normaliser is γ_t's plus the shift
  // and ξ_t sums to 1 as γ_t does.
  if (want_xi) {
    for (Index t = 0; t + 1 < T; ++t) {
      const double z = w.norm[t] + w.shift[t];
      for (int j = 0; j < K; ++j) {
        const double right = w.log_b(t + 1, j) + w.bwd(t + 1, j) - z;
        for (int i = 0; i < K; ++i) w.xi(i, j) += std::exp(w.fwd(t, i) + m.log_transmat_(i, j) + right);
      }
    }
  }
  return ll;
}

template <int KK>
bool HmmInternals::BackwardScaledK(const GaussianHmm& m, Index T, Scratch& w, double* gamma, Index ldg, bool want_xi,
                                   double* buf) {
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

bool HmmInternals::BackwardScaled(const GaussianHmm& m, Index T, Scratch& w, double* gamma, Index ldg, bool want_xi,
                                  double* buf) {
  if (m.n_components_ == 4 && ActiveKernel() == Kernel::kAvx2Fma) {
    if (!avx2::Backward4(m.transmat_.data(), w.alpha.data(), w.e.data(), w.cap, w.scale.data(), T, 1.0 / kMinScale,
                         gamma, ldg, want_xi ? w.xi.data() : nullptr))
      return false;
    if (want_xi) w.xi = (w.xi.array() * m.transmat_.array()).matrix();
    return true;
  }
  switch (m.n_components_) {
    case 2:
      return BackwardScaledK<2>(m, T, w, gamma, ldg, want_xi, buf);
    case 3:
      return BackwardScaledK<3>(m, T, w, gamma, ldg, want_xi, buf);
    case 4:
      return BackwardScaledK<4>(m, T, w, gamma, ldg, want_xi, buf);
    default:
      return BackwardScaledK<0>(m, T, w, gamma, ldg, want_xi, buf);
  }
}

void HmmInternals::Accumulate(const GaussianHmm& m, const SeqView& s, Scratch& w, Implementation impl, Accum& acc) {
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
  const Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>> X(s.data, T, D, Eigen::OuterStride<>(s.ld));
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

}  // namespace intentscope::hmm
