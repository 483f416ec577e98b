// GaussianHmm against closed forms (brute-force path enumeration), invariants
// and the robustness rules of docs/HMM.md.

#include "engine/hmm/gaussian_hmm.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <numeric>
#include <random>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/engine/hmm/random_model.h"

namespace intentscope::hmm {
namespace {

using ::testing::HasSubstr;
using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kInf = std::numeric_limits<double>::infinity();

double LogNormal(const VectorXd& x, const VectorXd& mu, const MatrixXd& cov) {
  const Eigen::LLT<MatrixXd> llt(cov);
  const VectorXd d = x - mu;
  const double maha = d.dot(llt.solve(d));
  const double log_det = 2.0 * MatrixXd(llt.matrixL()).diagonal().array().log().sum();
  return -0.5 * (maha + static_cast<double>(x.size()) * std::log(2.0 * std::numbers::pi) + log_det);
}

// Enumerates all K^T paths: log p(X), the best path's log-probability, and γ.
struct BruteForce {
  double log_lik, best;
  std::vector<int> best_path;
  MatrixXd gamma;
};

BruteForce Enumerate(const GaussianHmm& m, const MatrixXd& X) {
  const int K = m.n_components();
  const Index T = X.rows();
  MatrixXd lb(T, K);
  for (Index t = 0; t < T; ++t)
    for (int k = 0; k < K; ++k) lb(t, k) = LogNormal(X.row(t).transpose(), m.means().row(k).transpose(), m.covars()[k]);
  std::vector<int> path(T, 0);
  std::vector<double> logs;
  std::vector<std::vector<int>> paths;
  BruteForce r{-kInf, -kInf, {}, MatrixXd::Zero(T, K)};
  while (true) {
    double lp = std::log(m.startprob()[path[0]]) + lb(0, path[0]);
    for (Index t = 1; t < T; ++t) lp += std::log(m.transmat()(path[t - 1], path[t])) + lb(t, path[t]);
    logs.push_back(lp);
    paths.push_back(path);
    if (lp > r.best) {
      r.best = lp;
      r.best_path = path;
    }
    Index t = 0;
    while (t < T && ++path[t] == K) path[t++] = 0;
    if (t == T) break;
  }
  const double mx = *std::max_element(logs.begin(), logs.end());
  double s = 0.0;
  for (double l : logs) s += std::exp(l - mx);
  r.log_lik = mx + std::log(s);
  for (std::size_t p = 0; p < logs.size(); ++p)
    for (Index t = 0; t < T; ++t) r.gamma(t, paths[p][t]) += std::exp(logs[p] - r.log_lik);
  return r;
}

TEST(GaussianHmmTest, ScorePosteriorsAndViterbiMatchPathEnumeration) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const GaussianHmm m = RandomModel(3, 2, seed);
    const MatrixXd X = m.Sample(5, seed + 10).X;
    const BruteForce bf = Enumerate(m, X);
    EXPECT_NEAR(m.Score(X), bf.log_lik, 1e-10 * std::abs(bf.log_lik));
    for (Implementation impl : {Implementation::kScaling, Implementation::kLog}) {
      const Posteriors p = m.ScoreSamples(X, impl);
      EXPECT_NEAR(p.log_likelihood, bf.log_lik, 1e-10 * std::abs(bf.log_lik));
      EXPECT_LE((p.posteriors - bf.gamma).cwiseAbs().maxCoeff(), 1e-12);
    }
    const ViterbiPath v = m.Decode(X);
    EXPECT_NEAR(v.log_prob, bf.best, 1e-10 * std::abs(bf.best));
    EXPECT_EQ(v.states, bf.best_path);
  }
}

TEST(GaussianHmmTest, LengthOneSequenceIsTheStartMixture) {
  const GaussianHmm m = RandomModel(4, 3, 7);
  const MatrixXd x = m.Sample(1, 3).X;
  double expected = -kInf;
  for (int k = 0; k < 4; ++k) {
    const double v =
        std::log(m.startprob()[k]) + LogNormal(x.row(0).transpose(), m.means().row(k).transpose(), m.covars()[k]);
    expected = std::max(expected, v) + std::log1p(std::exp(-std::abs(expected - v)));
  }
  EXPECT_NEAR(m.Score(x), expected, 1e-12 * std::abs(expected));
}

TEST(GaussianHmmTest, ViterbiTiesFollowHmmlearn) {
  // Two identical states: every lattice entry ties. hmmlearn ends in the
  // lowest index and takes the highest index at every backtracking step.
  GaussianHmm m(2, 1);
  const MatrixXd X = (MatrixXd(4, 1) << 0.1, -0.3, 0.2, 0.0).finished();
  const ViterbiPath v = m.Decode(X);
  EXPECT_EQ(v.states, (std::vector<int>{1, 1, 1, 0}));
}

TEST(GaussianHmmTest, DiagModelEqualsFullModelWithDiagonalCovariances) {
  const GaussianHmm d = RandomModel(3, 4, 9, CovarianceType::kDiag);
  GaussianHmm f(3, 4, CovarianceType::kFull);
  f.SetStartprob(d.startprob());
  f.SetTransmat(d.transmat());
  f.SetMeans(d.means());
  f.SetCovars(d.covars());
  const MatrixXd X = d.Sample(40, 2).X;
  EXPECT_NEAR(d.Score(X), f.Score(X), 1e-10 * std::abs(f.Score(X)));
  EXPECT_EQ(d.Decode(X).states, f.Decode(X).states);
}

TEST(GaussianHmmTest, ScaledRecursionUnderflowFallsBackToLogSpace) {
  // State 1 is unreachable; x = 60 is e^-1000 less likely under state 0 than
  // under state 1, so the scaled forward pass underflows to 0 at t = 1.
  GaussianHmm m(2, 1);
  m.SetStartprob(VectorXd::Unit(2, 0));
  m.SetTransmat((MatrixXd(2, 2) << 1.0, 0.0, 0.5, 0.5).finished());
  m.SetMeans((MatrixXd(2, 1) << 0.0, 100.0).finished());
  const MatrixXd X = (MatrixXd(2, 1) << 0.0, 60.0).finished();
  const double expected = 2.0 * (-0.5 * std::log(2.0 * std::numbers::pi)) - 0.5 * 3600.0;
  EXPECT_NEAR(m.Score(X), expected, 1e-12 * std::abs(expected));
  const Posteriors p = m.ScoreSamples(X);
  EXPECT_NEAR(p.log_likelihood, expected, 1e-12 * std::abs(expected));
  EXPECT_DOUBLE_EQ(p.posteriors(1, 0), 1.0);
  EXPECT_EQ(p.posteriors(1, 1), 0.0);
}

TEST(GaussianHmmTest, ImpossibleSequenceScoresMinusInfinityWithoutNaN) {
  // |x| = 1e200 overflows the Mahalanobis distance: every emission is −inf.
  GaussianHmm m(3, 2);
  MatrixXd X = MatrixXd::Zero(4, 2);
  X(2, 0) = 1e200;
  EXPECT_EQ(m.Score(X), -kInf);
  const Posteriors p = m.ScoreSamples(X);
  EXPECT_EQ(p.log_likelihood, -kInf);
  EXPECT_TRUE(p.posteriors.allFinite());
  EXPECT_NEAR(p.posteriors(2, 1), 1.0 / 3.0, 1e-15);
  const ViterbiPath v = m.Decode(X);
  EXPECT_EQ(v.log_prob, -kInf);
  EXPECT_EQ(v.states.size(), 4u);

  // In Fit such a sequence is skipped and reported; the rest is fitted.
  const GaussianHmm truth = RandomModel(3, 2, 4);
  std::vector<MatrixXd> seqs = {truth.Sample(200, 1).X, X, truth.Sample(100, 2).X};
  m = truth;
  FitOptions o;
  o.init_params = "";
  o.n_iter = 5;
  o.tol = -kInf;
  const FitResult r = m.Fit(seqs, o);
  EXPECT_EQ(r.skipped_sequences, 5);
  EXPECT_TRUE(std::isfinite(m.Score(seqs[0])));
  EXPECT_TRUE(m.means().allFinite());
}

TEST(GaussianHmmTest, StarvedStateKeepsItsParametersAndIsReported) {
  const GaussianHmm truth = RandomModel(2, 3, 21);
  const MatrixXd X = truth.Sample(300, 3).X;
  GaussianHmm m(3, 3);
  MatrixXd mu = truth.means().topRows(2);
  mu.conservativeResize(3, 3);
  mu.row(2).setConstant(1e3);  // a state no sample comes near
  m.SetMeans(mu);
  FitOptions o;
  o.init_params = "";
  o.n_iter = 5;
  o.tol = -kInf;
  const FitResult r = m.Fit(X, std::vector<Index>{300}, o);
  EXPECT_GE(r.starved_states, 1);
  EXPECT_EQ(m.means().row(2), mu.row(2));
  EXPECT_EQ(m.covars()[2], MatrixXd::Identity(3, 3));
  EXPECT_TRUE(m.transmat().allFinite());
  EXPECT_NEAR(m.transmat().row(2).sum(), 1.0, 1e-12);
  for (double h : r.history) EXPECT_TRUE(std::isfinite(h));
}

TEST(GaussianHmmTest, ConstantFeaturesGiveFiniteSpdCovariances) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  MatrixXd X(400, 4);
  for (Index t = 0; t < X.rows(); ++t) X.row(t) << n(rng) + (t % 2 ? 3.0 : 0.0), n(rng), 0.25, 7.0;
  for (CovarianceType type : {CovarianceType::kFull, CovarianceType::kDiag}) {
    GaussianHmm m(2, 4, type);
    FitOptions o;
    o.n_iter = 15;
    o.seed = 3;
    const FitResult r = m.Fit(X, std::vector<Index>{200, 200}, o);
    for (const MatrixXd& c : m.covars()) {
      EXPECT_TRUE(c.allFinite());
      EXPECT_EQ(Eigen::LLT<MatrixXd>(c).info(), Eigen::Success);
    }
    EXPECT_TRUE(m.means().allFinite());
    // Two constant columns make S + 0.01·J singular for full covariances.
    if (type == CovarianceType::kFull) {
      EXPECT_GE(r.regularized_covariances, 1);
    }
    EXPECT_TRUE(std::isfinite(m.Score(X)));
  }
}

TEST(GaussianHmmTest, OnlyLengthOneSequencesLeaveTransmatAlone) {
  const GaussianHmm truth = RandomModel(2, 2, 8);
  std::vector<MatrixXd> seqs;
  for (std::uint64_t s = 0; s < 50; ++s) seqs.push_back(truth.Sample(1, s).X);
  GaussianHmm m(2, 2);
  FitOptions o;
  o.n_iter = 4;
  const FitResult r = m.Fit(seqs, o);
  EXPECT_EQ(m.transmat(), MatrixXd::Constant(2, 2, 0.5));
  EXPECT_TRUE(m.startprob().allFinite());
  EXPECT_NEAR(m.startprob().sum(), 1.0, 1e-12);
  for (double h : r.history) EXPECT_TRUE(std::isfinite(h));
}

TEST(GaussianHmmTest, EmIsMonotoneAndRecoversTheGeneratingModel) {
  const GaussianHmm truth = RandomModel(3, 2, 31);
  std::vector<MatrixXd> seqs;
  for (std::uint64_t s = 0; s < 40; ++s) seqs.push_back(truth.Sample(150, 100 + s).X);
  GaussianHmm m(3, 2);
  FitOptions o;
  o.n_iter = 100;
  o.tol = 1e-6;
  o.seed = 1;
  const FitResult r = m.Fit(seqs, o);
  EXPECT_TRUE(r.converged);
  for (std::size_t i = 1; i < r.history.size(); ++i)
    EXPECT_GE(r.history[i], r.history[i - 1] - 1e-9 * std::abs(r.history[i]));
  EXPECT_NEAR(r.log_likelihood, r.history.back(), 0.0);
  // Match states by nearest mean; 6000 samples pin the means to ~0.1.
  for (int k = 0; k < 3; ++k) {
    Index j;
    (m.means().rowwise() - truth.means().row(k)).rowwise().norm().minCoeff(&j);
    EXPECT_LT((m.means().row(j) - truth.means().row(k)).norm(), 0.15);
    EXPECT_LT((m.covars()[j] - truth.covars()[k]).norm(), 0.25);
  }
  EXPECT_GE(m.Score(seqs), truth.Score(seqs));
}

TEST(GaussianHmmTest, FitDoesNotDependOnThreadsOrInputForm) {
  const GaussianHmm truth = RandomModel(4, 3, 41);
  std::vector<MatrixXd> seqs;
  std::vector<Index> lengths;
  for (std::uint64_t s = 0; s < 100; ++s) {
    seqs.push_back(truth.Sample(10 + static_cast<int>(s % 37), s).X);
    lengths.push_back(seqs.back().rows());
  }
  MatrixXd stacked(std::accumulate(lengths.begin(), lengths.end(), Index{0}), 3);
  for (Index row = 0; const MatrixXd& s : seqs) {
    stacked.middleRows(row, s.rows()) = s;
    row += s.rows();
  }
  FitOptions o;
  o.n_iter = 6;
  o.threads = 1;
  GaussianHmm a(4, 3), b(4, 3), c(4, 3);
  const FitResult ra = a.Fit(seqs, o);
  o.threads = 2;
  const FitResult rb = b.Fit(seqs, o);
  const FitResult rc = c.Fit(stacked, lengths, o);
  EXPECT_EQ(ra.history, rb.history);
  EXPECT_EQ(ra.history, rc.history);
  EXPECT_EQ(a.means(), b.means());
  EXPECT_EQ(a.means(), c.means());
  EXPECT_EQ(a.covars(), c.covars());
  EXPECT_EQ(a.transmat(), b.transmat());
}

TEST(GaussianHmmTest, ParamsSelectWhatTheMStepUpdatesAndZerosStayZero) {
  GaussianHmm truth = RandomModel(3, 2, 51);
  MatrixXd tm = truth.transmat();
  tm(0, 2) = 0.0;  // a structural zero
  tm.row(0) /= tm.row(0).sum();
  truth.SetTransmat(tm);
  const MatrixXd X = truth.Sample(500, 1).X;
  GaussianHmm m = truth;
  FitOptions o;
  o.init_params = "";
  o.params = "m";
  o.n_iter = 3;
  m.Fit(X, std::vector<Index>{500}, o);
  EXPECT_EQ(m.transmat(), truth.transmat());
  EXPECT_EQ(m.covars(), truth.covars());
  EXPECT_EQ(m.startprob(), truth.startprob());
  EXPECT_NE(m.means(), truth.means());
  o.params = "stmc";
  m.Fit(X, std::vector<Index>{500}, o);
  EXPECT_EQ(m.transmat()(0, 2), 0.0);
  o.params = "x";
  EXPECT_THROW(m.Fit(X, std::vector<Index>{500}, o), std::invalid_argument);
}

TEST(GaussianHmmTest, SampleIsSeededAndFollowsTheModel) {
  GaussianHmm m(2, 2);
  m.SetMeans((MatrixXd(2, 2) << -5, 0, 5, 1).finished());
  m.SetTransmat((MatrixXd(2, 2) << 0.9, 0.1, 0.2, 0.8).finished());
  const SampleResult a = m.Sample(20000, 7), b = m.Sample(20000, 7);
  EXPECT_EQ(a.X, b.X);
  EXPECT_EQ(a.states, b.states);
  EXPECT_NE(m.Sample(10, 8).X, m.Sample(10, 7).X);
  // Stationary distribution of the chain: (2/3, 1/3).
  const double ones = static_cast<double>(std::count(a.states.begin(), a.states.end(), 1));
  EXPECT_NEAR(ones / 20000.0, 1.0 / 3.0, 0.03);
  Eigen::RowVector2d sum = Eigen::RowVector2d::Zero();
  for (int t = 0; t < 20000; ++t)
    if (a.states[t] == 1) sum += a.X.row(t);
  EXPECT_NEAR(sum[0] / ones, 5.0, 0.05);
  EXPECT_NEAR(sum[1] / ones, 1.0, 0.05);
}

TEST(GaussianHmmTest, SettersValidateAndNameTheField) {
  GaussianHmm m(3, 2);
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_THAT(message([&] { m.SetStartprob(VectorXd::Constant(3, 0.3)); }), HasSubstr("startprob sums to"));
  MatrixXd tm = MatrixXd::Constant(3, 3, 1.0 / 3.0);
  tm(1, 1) = -0.1;
  EXPECT_THAT(message([&] { m.SetTransmat(tm); }), HasSubstr("transmat[1][1]"));
  std::vector<MatrixXd> c(3, MatrixXd::Identity(2, 2));
  c[2] = (MatrixXd(2, 2) << 1, 2, 2, 1).finished();
  EXPECT_THAT(message([&] { m.SetCovars(c); }), HasSubstr("covars[2]: not positive definite"));
  c[2] = (MatrixXd(2, 2) << 1, 0.5, 0.1, 1).finished();
  EXPECT_THAT(message([&] { m.SetCovars(c); }), HasSubstr("not symmetric"));
  EXPECT_THAT(message([&] { m.SetMeans(MatrixXd::Zero(2, 2)); }), HasSubstr("means: expected 3x2"));
  EXPECT_EQ(m.covars()[2], MatrixXd::Identity(2, 2));  // unchanged after failures
  EXPECT_THROW(GaussianHmm(0, 2), std::invalid_argument);
  EXPECT_THROW(m.Score(MatrixXd::Zero(4, 2), std::vector<Index>{3}), std::invalid_argument);
}

}  // namespace
}  // namespace intentscope::hmm

namespace intentscope::hmm {
namespace {

TEST(GaussianHmmCancelTest, ACancelledFitThrowsAndAnUnsetFlagChangesNothing) {
  const GaussianHmm truth = RandomModel(3, 2, 21);
  const std::vector<Eigen::MatrixXd> sequences = {truth.Sample(200, 1).X, truth.Sample(150, 2).X};
  std::atomic<bool> cancel{true};
  FitOptions options;
  options.n_iter = 5;
  options.seed = 4;
  options.cancel = &cancel;
  GaussianHmm cancelled(3, 2);
  const Eigen::MatrixXd means_before = cancelled.means();
  EXPECT_THROW(cancelled.Fit(sequences, options), FitCancelled);
  EXPECT_EQ(cancelled.means(), means_before) << "cancelled before the initialisation";

  cancel = false;
  GaussianHmm a(3, 2), b(3, 2);
  const FitResult with_flag = a.Fit(sequences, options);
  options.cancel = nullptr;
  const FitResult without = b.Fit(sequences, options);
  EXPECT_EQ(with_flag.history, without.history);
  EXPECT_EQ(a.means(), b.means());
}

}  // namespace
}  // namespace intentscope::hmm
