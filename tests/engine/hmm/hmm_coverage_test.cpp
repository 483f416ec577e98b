// Gaps the other hmm tests leave: the multi-sequence scoring entry points
// against their single-sequence forms, diagonal-covariance Baum–Welch against
// a plain reference implementation of SPEC §7, and two M-step edge rules
// (max(post, 1e-5) for diag, "the previous covariance is kept" for full).

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "engine/hmm/gaussian_hmm.h"
#include "tests/engine/hmm/random_model.h"

namespace intentscope::hmm {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Sequences of the given lengths sampled from m, and the same data stacked.
struct Data {
  std::vector<MatrixXd> seqs;
  std::vector<Index> lengths;
  MatrixXd stacked;
};

Data Sampled(const GaussianHmm& m, const std::vector<int>& lengths, std::uint64_t seed) {
  Data d;
  Index n = 0;
  for (int T : lengths) {
    d.seqs.push_back(m.Sample(T, seed++).X);
    d.lengths.push_back(T);
    n += T;
  }
  d.stacked.resize(n, m.n_features());
  for (Index row = 0; const MatrixXd& s : d.seqs) {
    d.stacked.middleRows(row, s.rows()) = s;
    row += s.rows();
  }
  return d;
}

TEST(HmmCoverageTest, ScorePerSequenceGivesTheTermsOfScore) {
  const GaussianHmm m = RandomModel(3, 2, 71);
  const Data d = Sampled(m, {9, 1, 14, 5}, 3);  // a length-1 sequence among them
  for (unsigned threads : {1u, 3u}) {
    const VectorXd stacked = m.ScorePerSequence(d.stacked, d.lengths, threads);
    const VectorXd listed = m.ScorePerSequence(d.seqs, threads);
    ASSERT_EQ(stacked.size(), 4);
    ASSERT_EQ(listed.size(), 4);
    for (std::size_t i = 0; i < d.seqs.size(); ++i) {
      const double expected = m.Score(d.seqs[i]);
      EXPECT_NEAR(stacked[i], expected, 1e-12 * std::abs(expected)) << i;
      EXPECT_NEAR(listed[i], expected, 1e-12 * std::abs(expected)) << i;
    }
    // Score(X, lengths) is the plain sum of the terms (SPEC §7).
    const double total = m.Score(d.stacked, d.lengths);
    EXPECT_NEAR(stacked.sum(), total, 1e-12 * std::abs(total));
    EXPECT_NEAR(listed.sum(), m.Score(d.seqs), 1e-12 * std::abs(total));
  }
}

TEST(HmmCoverageTest, StackedScoreSamplesStacksThePerSequencePosteriors) {
  const GaussianHmm m = RandomModel(3, 2, 72);
  const Data d = Sampled(m, {6, 1, 11, 3}, 7);
  for (Implementation impl : {Implementation::kScaling, Implementation::kLog}) {
    const Posteriors all = m.ScoreSamples(d.stacked, d.lengths, impl);
    ASSERT_EQ(all.posteriors.rows(), d.stacked.rows());
    ASSERT_EQ(all.posteriors.cols(), 3);
    double sum = 0.0;
    Index row = 0;
    for (const MatrixXd& s : d.seqs) {
      // Each sequence restarts from startprob: its rows are its own posteriors.
      const Posteriors one = m.ScoreSamples(s, impl);
      EXPECT_LE((all.posteriors.middleRows(row, s.rows()) - one.posteriors).cwiseAbs().maxCoeff(), 1e-12);
      sum += one.log_likelihood;
      row += s.rows();
    }
    EXPECT_NEAR(all.log_likelihood, sum, 1e-12 * std::abs(sum));
  }
}

// --- Reference diag Baum–Welch, written out from SPEC §7 -----------------

struct DiagParams {
  VectorXd startprob;
  MatrixXd transmat, means, vars;  // vars: K × D
};

double LogSumExp(const Eigen::ArrayXd& v) {
  const double mx = v.maxCoeff();
  return std::isinf(mx) ? mx : mx + std::log((v - mx).exp().sum());
}

// One EM iteration in log space; returns the log-likelihood before the M-step.
double ReferenceIteration(DiagParams& p, const std::vector<MatrixXd>& seqs) {
  const Index K = p.startprob.size(), D = p.means.cols();
  const Eigen::ArrayXd log_pi = p.startprob.array().log();
  const Eigen::ArrayXXd log_a = p.transmat.array().log();  // structural zeros: −inf
  VectorXd start = VectorXd::Zero(K), post = VectorXd::Zero(K);
  MatrixXd trans = MatrixXd::Zero(K, K), obs = MatrixXd::Zero(K, D);
  std::vector<MatrixXd> gammas;
  double total = 0.0;
  for (const MatrixXd& X : seqs) {
    const Index T = X.rows();
    Eigen::ArrayXXd lb(T, K), la(T, K), lbeta = Eigen::ArrayXXd::Zero(T, K);
    for (Index t = 0; t < T; ++t)
      for (Index k = 0; k < K; ++k) {
        double s = 0.0;
        for (Index d = 0; d < D; ++d)
          s += std::pow(X(t, d) - p.means(k, d), 2) / p.vars(k, d) + std::log(2 * std::numbers::pi * p.vars(k, d));
        lb(t, k) = -0.5 * s;
      }
    la.row(0) = log_pi.transpose() + lb.row(0);
    for (Index t = 1; t < T; ++t)
      for (Index j = 0; j < K; ++j) la(t, j) = LogSumExp(la.row(t - 1).transpose() + log_a.col(j)) + lb(t, j);
    for (Index t = T - 2; t >= 0; --t)
      for (Index i = 0; i < K; ++i)
        lbeta(t, i) = LogSumExp(log_a.row(i).transpose() + lb.row(t + 1).transpose() + lbeta.row(t + 1).transpose());
    const double ll = LogSumExp(la.row(T - 1).transpose());
    total += ll;
    const MatrixXd g = (la + lbeta - ll).exp().matrix();
    for (Index t = 0; t + 1 < T; ++t)
      for (Index i = 0; i < K; ++i)
        for (Index j = 0; j < K; ++j)
          trans(i, j) += std::exp(la(t, i) + log_a(i, j) + lb(t + 1, j) + lbeta(t + 1, j) - ll);
    start += g.row(0).transpose();
    post += g.colwise().sum().transpose();
    obs += g.transpose() * X;
    gammas.push_back(g);
  }
  // M-step, hmmlearn's default priors; old zeros stay zero.
  for (Index k = 0; k < K; ++k) p.startprob[k] = p.startprob[k] == 0.0 ? 0.0 : start[k];
  p.startprob /= p.startprob.sum();
  for (Index i = 0; i < K; ++i) {
    for (Index j = 0; j < K; ++j) p.transmat(i, j) = p.transmat(i, j) == 0.0 ? 0.0 : trans(i, j);
    p.transmat.row(i) /= p.transmat.row(i).sum();
  }
  for (Index k = 0; k < K; ++k) p.means.row(k) = obs.row(k) / post[k];
  for (Index k = 0; k < K; ++k)
    for (Index d = 0; d < D; ++d) {
      double ss = 0.0;  // Σ γ (x − μ)² around the new mean
      for (std::size_t s = 0; s < seqs.size(); ++s)
        for (Index t = 0; t < seqs[s].rows(); ++t) ss += gammas[s](t, k) * std::pow(seqs[s](t, d) - p.means(k, d), 2);
      p.vars(k, d) = (0.01 + ss) / std::max(post[k], 1e-5);
    }
  return total;
}

void ExpectRel(const MatrixXd& got, const MatrixXd& want, const char* what) {
  ASSERT_EQ(got.rows(), want.rows()) << what;
  ASSERT_EQ(got.cols(), want.cols()) << what;
  for (Index i = 0; i < want.size(); ++i)  // a zero must stay exactly zero
    EXPECT_LE(std::abs(got(i) - want(i)), 1e-10 * std::abs(want(i))) << what << " entry " << i;
}

TEST(HmmCoverageTest, DiagEmMatchesAPlainLogSpaceReference) {
  const GaussianHmm truth = RandomModel(3, 2, 81, CovarianceType::kDiag);
  const Data d = Sampled(truth, {30, 1, 12, 25, 7}, 11);
  DiagParams init{(VectorXd(3) << 0.5, 0.3, 0.2).finished(),
                  (MatrixXd(3, 3) << 0.7, 0.2, 0.1,  //
                   0.3, 0.7, 0.0,                    // the structural zero 1 → 2
                   0.25, 0.25, 0.5)
                      .finished(),
                  (truth.means().array() + 0.5).matrix(), MatrixXd::Ones(3, 2)};
  DiagParams ref = init;
  std::vector<double> history;
  for (int it = 0; it < 3; ++it) history.push_back(ReferenceIteration(ref, d.seqs));

  for (Implementation impl : {Implementation::kScaling, Implementation::kLog}) {
    GaussianHmm m(3, 2, CovarianceType::kDiag);
    m.SetStartprob(init.startprob);
    m.SetTransmat(init.transmat);
    m.SetMeans(init.means);
    m.SetDiagCovars(init.vars);
    FitOptions o;  // params "stmc", variance_floor 0: hmmlearn's M-step
    o.init_params = "";
    o.n_iter = 3;
    o.tol = -kInf;
    o.implementation = impl;
    const FitResult r = m.Fit(d.seqs, o);
    ASSERT_EQ(r.history.size(), 3u);
    ExpectRel(Eigen::Map<const VectorXd>(r.history.data(), 3), Eigen::Map<const VectorXd>(history.data(), 3),
              "history");
    ExpectRel(m.startprob(), ref.startprob, "startprob");
    ExpectRel(m.transmat(), ref.transmat, "transmat");
    ExpectRel(m.means(), ref.means, "means");
    ExpectRel(m.DiagonalCovars(), ref.vars, "variances");
    EXPECT_EQ(r.starved_states + r.regularized_covariances + r.skipped_sequences, 0);
  }
}

TEST(HmmCoverageTest, DiagVarianceDividesByAtLeast1e5) {
  // All samples at 0, state 1 six σ away: its responsibility (≈ 1.5e-7) is
  // above kStarvedPosterior but below 1e-5, so σ²₁ = 0.01 / 1e-5, not 0.01 / post.
  const std::vector<MatrixXd> seqs(10, MatrixXd::Zero(1, 1));
  GaussianHmm m(2, 1, CovarianceType::kDiag);
  m.SetMeans((MatrixXd(2, 1) << 0.0, 6.0).finished());
  const double post1 = m.ComputeStatistics(seqs).post[1];
  ASSERT_GT(post1, kStarvedPosterior);
  ASSERT_LT(post1, 1e-5);
  FitOptions o;
  o.init_params = "";
  o.n_iter = 1;
  m.Fit(seqs, o);
  EXPECT_NEAR(m.DiagonalCovars()(1, 0), 1000.0, 1e-9);
  EXPECT_NEAR(m.means()(1, 0), 0.0, 1e-12);
}

TEST(HmmCoverageTest, CovarianceSingularEvenWithMinCovarKeepsThePreviousOne) {
  // Two constant features at the state's mean: S = 0 exactly and the
  // re-estimate 0.01·J / post is singular. min_covar = 1e-3 repairs it; 1e-18
  // leaves a pivot far below 1e-12·Σ_ii, so the previous covariance is kept.
  MatrixXd X(20, 2);
  X.col(0).setConstant(0.25);
  X.col(1).setConstant(7.0);
  const MatrixXd mu = (MatrixXd(1, 2) << 0.25, 7.0).finished();
  const MatrixXd c0 = (MatrixXd(2, 2) << 2.0, 0.3, 0.3, 1.0).finished();
  for (double min_covar : {1e-3, 1e-18}) {
    GaussianHmm m(1, 2);
    m.SetMeans(mu);
    m.SetCovars({c0});
    FitOptions o;
    o.init_params = "";
    o.n_iter = 2;
    o.tol = -kInf;
    o.min_covar = min_covar;
    const FitResult r = m.Fit(X, std::vector<Index>{12, 8}, o);
    EXPECT_EQ(r.regularized_covariances, 2) << min_covar;
    EXPECT_EQ(m.means(), mu);
    if (min_covar == 1e-3) {
      const MatrixXd repaired = MatrixXd::Constant(2, 2, 0.01 / 20) + 1e-3 * MatrixXd::Identity(2, 2);
      EXPECT_LE((m.covars()[0] - repaired).cwiseAbs().maxCoeff(), 1e-15);
    } else {
      EXPECT_EQ(m.covars()[0], c0);
    }
    for (double h : r.history) EXPECT_TRUE(std::isfinite(h));
  }
}

}  // namespace
}  // namespace intentscope::hmm
