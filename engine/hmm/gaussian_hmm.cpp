// GaussianHmm's parameters, scoring, posteriors, decoding and sampling; the
// recursions are in hmm_recursions.cpp, fitting in gaussian_hmm_fit.cpp.

#include "engine/hmm/gaussian_hmm.h"

#include <numbers>
#include <random>
#include <utility>

#include "engine/common/parallel_for.h"
#include "engine/hmm/hmm_internals.h"
#include "engine/hmm/kernel_dispatch.h"

namespace intentscope::hmm {

using namespace internal;

GaussianHmm::GaussianHmm(int n_components, int n_features, CovarianceType type)
    : n_components_(n_components), n_features_(n_features), type_(type) {
  if (n_components < 1 || n_features < 1)
    Invalid(fmt::format("GaussianHmm: need n_components >= 1 and n_features >= 1, got {} and {}", n_components,
                        n_features));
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

namespace internal {

void CheckProbabilities(const Eigen::Ref<const Eigen::VectorXd>& p, const std::string& field) {
  for (Index i = 0; i < p.size(); ++i)
    if (!(p[i] >= 0.0 && p[i] <= 1.0)) Invalid(fmt::format("{}[{}] = {} is not a probability", field, i, p[i]));
  const double sum = p.sum();
  if (std::abs(sum - 1.0) > 1e-8) Invalid(fmt::format("{} sums to {:.17g}, not 1 (tolerance 1e-8)", field, sum));
}

void CheckCovariance(const Eigen::MatrixXd& c, int D, const std::string& field) {
  if (c.rows() != D || c.cols() != D)
    Invalid(fmt::format("{}: expected {}x{}, got {}x{}", field, D, D, c.rows(), c.cols()));
  if (!c.allFinite()) Invalid(fmt::format("{}: non-finite entries", field));
  for (Index i = 0; i < D; ++i)
    for (Index j = 0; j < i; ++j)
      if (std::abs(c(i, j) - c(j, i)) > 1e-8 + 1e-5 * std::abs(c(j, i)))
        Invalid(
            fmt::format("{}: not symmetric ([{}][{}] = {} but [{}][{}] = {})", field, i, j, c(i, j), j, i, c(j, i)));
  Eigen::LLT<Eigen::MatrixXd> llt(c);
  if (llt.info() != Eigen::Success) Invalid(fmt::format("{}: not positive definite", field));
}

}  // namespace internal

void GaussianHmm::SetStartprob(const Eigen::VectorXd& startprob) {
  if (startprob.size() != n_components_)
    Invalid(fmt::format("startprob: expected {} entries, got {}", n_components_, startprob.size()));
  CheckProbabilities(startprob, "startprob");
  startprob_ = startprob;
  RefreshCache();
}

void GaussianHmm::SetTransmat(const Eigen::MatrixXd& transmat) {
  if (transmat.rows() != n_components_ || transmat.cols() != n_components_)
    Invalid(fmt::format("transmat: expected {}x{}, got {}x{}", n_components_, n_components_, transmat.rows(),
                        transmat.cols()));
  for (Index i = 0; i < transmat.rows(); ++i)
    CheckProbabilities(transmat.row(i).transpose(), fmt::format("transmat[{}]", i));
  transmat_ = transmat;
  RefreshCache();
}

void GaussianHmm::SetMeans(const Eigen::MatrixXd& means) {
  if (means.rows() != n_components_ || means.cols() != n_features_)
    Invalid(fmt::format("means: expected {}x{}, got {}x{}", n_components_, n_features_, means.rows(), means.cols()));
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
    Invalid(fmt::format("covars: expected {}x{} variances, got {}x{}", n_components_, n_features_, variances.rows(),
                        variances.cols()));
  for (Index k = 0; k < variances.rows(); ++k)
    for (Index i = 0; i < variances.cols(); ++i)
      if (!(variances(k, i) > 0.0) || !std::isfinite(variances(k, i)))
        Invalid(fmt::format("covars[{}][{}] = {} is not a positive variance", k, i, variances(k, i)));
  for (int k = 0; k < n_components_; ++k) covars_[k] = variances.row(k).transpose().asDiagonal();
  RefreshCache();
}

void GaussianHmm::RefreshCache() {
  const int K = n_components_, D = n_features_;
  log_startprob_ = startprob_.array().log().matrix();
  log_transmat_ = transmat_.array().log().matrix();
  transmat_t_ = transmat_.transpose();
  dense_transitions_ = (transmat_.array() >= kMinDenseTransition).all();
  chol_.resize(D, static_cast<Index>(K) * D);
  inv_diag_.resize(D, K);
  unit_chol_.resize(D, static_cast<Index>(K) * D);
  log_norm_.resize(K);
  for (int k = 0; k < K; ++k) {
    Eigen::LLT<Eigen::MatrixXd> llt(covars_[k]);
    // hmmlearn retries with +1e-7·I; setters and Fit keep covariances SPD, so
    // this only guards against a factorisation that fails on rounding.
    if (llt.info() != Eigen::Success) llt.compute(covars_[k] + 1e-7 * Eigen::MatrixXd::Identity(D, D));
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
      for (int j = 0; j < i; ++j) put([&](int k) { return unit_chol_(i, static_cast<Index>(k) * D + j); }, 0.0);
    }
    window_lanes_ = Eigen::Map<const Eigen::VectorXd>(lanes.data(), static_cast<Index>(lanes.size()));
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
    out[static_cast<Index>(i)] = HmmInternals::ScoreOne(m, seqs[i], scratch[worker], Implementation::kScaling);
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

Eigen::VectorXd GaussianHmm::ScorePerSequence(std::span<const Eigen::MatrixXd> sequences, unsigned threads) const {
  return ScoreAll(*this, Split(sequences, n_features_, "Score"), threads);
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
    out.log_likelihood +=
        HmmInternals::Posteriors(*this, s, w, implementation, out.posteriors.data() + offset, X.rows(), false);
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

}  // namespace intentscope::hmm
