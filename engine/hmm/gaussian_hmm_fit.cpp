// GaussianHmm::Fit and ComputeStatistics: hmmlearn's initialisation
// (k-means means, pooled covariance) and Baum–Welch with the E-step
// parallelised over chunks of sequences in a fixed order.

#include "engine/hmm/hmm_internals.h"

#include <numbers>
#include <utility>

#include "engine/common/parallel_for.h"
#include "engine/hmm/kmeans.h"

namespace intentscope::hmm {

using namespace internal;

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
    for (std::size_t i = begin; i < end; ++i) HmmInternals::Accumulate(m, seqs[i], scratch[worker], impl, parts[c]);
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
                                                    Implementation implementation, unsigned threads) const {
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
    X.middleRows(row, s.rows) =
        Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>(s.data, s.rows, D, Eigen::OuterStride<>(s.ld));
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
        if (X.rows() < K) Invalid(fmt::format("Fit: {} samples cannot initialise {} states by k-means", X.rows(), K));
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

  static void MStep(GaussianHmm& m, const Accum& a, const FitOptions& o, const Eigen::VectorXd& floor, FitResult& r) {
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
        Eigen::RowVectorXd row = (m.transmat_.row(i).array() == 0.0).select(0.0, a.trans.row(i).array().cwiseMax(0.0));
        const double sum = row.sum();
        // hmmlearn leaves an all-zero row (a state never left); we keep the old row.
        if (!starved[i] && sum > 0.0) m.transmat_.row(i) = row / sum;
      }
    }
    for (int k = 0; k < K; ++k) {
      if (starved[k]) continue;
      const double post = a.post[k];
      // Centred moments: s1 = Σγ(x − c), s2 = Σγ(x − c)(x − c)ᵀ with c the old mean.
      const Eigen::VectorXd d =
          Has(o.params, 'm') ? Eigen::VectorXd(a.s1.row(k).transpose() / post) : Eigen::VectorXd::Zero(D);
      if (Has(o.params, 'c')) {
        if (m.type_ == CovarianceType::kDiag) {
          const Eigen::ArrayXd cn = (a.s2[k].diagonal().array() - post * d.array().square()).cwiseMax(0.0);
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

FitResult GaussianHmm::Fit(const SequenceRef& X, std::span<const Index> lengths, const FitOptions& options) {
  return FitDriver::Run(*this, Split(X, lengths, n_features_, "Fit"), options);
}

FitResult GaussianHmm::Fit(std::span<const Eigen::MatrixXd> sequences, const FitOptions& options) {
  return FitDriver::Run(*this, Split(sequences, n_features_, "Fit"), options);
}

}  // namespace intentscope::hmm
