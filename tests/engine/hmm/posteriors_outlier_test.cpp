// Posteriors and log-likelihoods on data with far outliers (issue 17) against
// an independent reference: the log-space forward–backward of SPEC §7
// (hmmlearn's algorithm: logsumexp in every step) in long double, with
// emissions from a long-double Cholesky. Tolerances are the hmmlearn
// reference's (../shared/reference/hmmlearn/README.md): every posterior 1e-9
// absolute, the log-likelihood 1e-10 relative. ScoreSamples with the default
// implementation under every kernel the dispatch offers; Score gives the
// same log-likelihood.
//
// The reference renormalises log α and log β at every step (subtracting the
// step's logsumexp, which changes no posterior). Unnormalised, log α_t grows
// to the sequence's log-likelihood, here down to −4e8, and exp(log α + log β
// − log p) keeps only ulp(4e8) ≈ 3e-11 of a posterior even in long double
// (in double, hmmlearn's own recursion, 3e-8 off on these data: docs/HMM.md).
// ReferenceMatchesPathEnumeration checks the reference itself.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <gtest/gtest.h>

#include "engine/hmm/gaussian_hmm.h"
#include "engine/hmm/kernel_dispatch.h"
#include "tests/engine/hmm/kernel_scope.h"
#include "tests/engine/hmm/random_model.h"

namespace intentscope::hmm {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using LD = long double;
using MatrixL = Eigen::Matrix<LD, Eigen::Dynamic, Eigen::Dynamic>;
using VectorL = Eigen::Matrix<LD, Eigen::Dynamic, 1>;

constexpr double kPosteriorAbs = 1e-9;
constexpr double kScoreRel = 1e-10;
constexpr int K = 4, D = 8;

LD LogSumExpL(const LD* v, int n) {
  const LD max = *std::max_element(v, v + n);
  if (std::isinf(max)) return max;
  LD acc = 0.0L;
  for (int i = 0; i < n; ++i) acc += std::exp(v[i] - max);
  return std::log(acc) + max;
}

// log N(x | μ_k, Σ_k) in long double from the model's parameters (a
// long-double Cholesky of each covariance).
class ReferenceEmissions {
 public:
  explicit ReferenceEmissions(const GaussianHmm& m) : means_(m.means().cast<LD>()) {
    const int n = m.n_features();
    const LD log_2pi = std::log(2.0L * 3.141592653589793238462643383279502884L);
    for (int k = 0; k < m.n_components(); ++k) {
      const Eigen::LLT<MatrixL> llt(m.covars()[k].cast<LD>());
      chol_.push_back(llt.matrixL());
      LD log_det = 0.0L;
      for (int i = 0; i < n; ++i) log_det += 2.0L * std::log(chol_.back()(i, i));
      log_norm_.push_back(-0.5L * (n * log_2pi + log_det));
    }
  }
  VectorL At(const VectorXd& x) const {
    VectorL out(static_cast<Index>(chol_.size()));
    for (std::size_t k = 0; k < chol_.size(); ++k) {
      VectorL y = x.cast<LD>() - means_.row(static_cast<Index>(k)).transpose();
      chol_[k].triangularView<Eigen::Lower>().solveInPlace(y);
      out[static_cast<Index>(k)] = log_norm_[k] - 0.5L * y.squaredNorm();
    }
    return out;
  }
  MatrixL All(const MatrixXd& X) const {  // T × K
    MatrixL out(X.rows(), static_cast<Index>(chol_.size()));
    for (Index t = 0; t < X.rows(); ++t) out.row(t) = At(X.row(t).transpose()).transpose();
    return out;
  }

 private:
  MatrixL means_;
  std::vector<MatrixL> chol_;
  std::vector<LD> log_norm_;
};

MatrixL ReferenceLogEmissions(const GaussianHmm& m, const MatrixXd& X) { return ReferenceEmissions(m).All(X); }

struct Reference {
  LD log_likelihood = 0.0L;
  MatrixL posteriors;  // T × K
  MatrixL trans;       // K × K: Σ_t ξ_t(i, j), each ξ_t normalised to sum 1
};

Reference ReferencePosteriors(const GaussianHmm& m, const MatrixL& lb) {
  const int n = m.n_components();
  const Index T = lb.rows();
  MatrixL log_a(n, n);
  VectorL log_pi(n);
  for (int i = 0; i < n; ++i) {
    log_pi[i] = std::log(static_cast<LD>(m.startprob()[i]));
    for (int j = 0; j < n; ++j) log_a(i, j) = std::log(static_cast<LD>(m.transmat()(i, j)));
  }
  MatrixL fwd(T, n), bwd(T, n);
  std::vector<LD> buf(static_cast<std::size_t>(n));
  Reference r;
  const auto normalise = [&](MatrixL& lattice, Index t) {
    for (int k = 0; k < n; ++k) buf[k] = lattice(t, k);
    const LD lse = LogSumExpL(buf.data(), n);
    for (int k = 0; k < n; ++k) lattice(t, k) -= lse;
    return lse;
  };
  for (int k = 0; k < n; ++k) fwd(0, k) = log_pi[k] + lb(0, k);
  r.log_likelihood = normalise(fwd, 0);
  for (Index t = 1; t < T; ++t) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) buf[i] = fwd(t - 1, i) + log_a(i, j);
      fwd(t, j) = LogSumExpL(buf.data(), n) + lb(t, j);
    }
    r.log_likelihood += normalise(fwd, t);
  }
  for (int k = 0; k < n; ++k) bwd(T - 1, k) = 0.0L;
  for (Index t = T - 2; t >= 0; --t) {
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) buf[j] = log_a(i, j) + lb(t + 1, j) + bwd(t + 1, j);
      bwd(t, i) = LogSumExpL(buf.data(), n);
    }
    normalise(bwd, t);
  }
  r.posteriors.resize(T, n);
  for (Index t = 0; t < T; ++t) {
    for (int k = 0; k < n; ++k) buf[k] = fwd(t, k) + bwd(t, k);
    const LD lse = LogSumExpL(buf.data(), n);
    for (int k = 0; k < n; ++k) r.posteriors(t, k) = std::exp(buf[k] - lse);
  }
  r.trans = MatrixL::Zero(n, n);
  std::vector<LD> pair(static_cast<std::size_t>(n * n));
  for (Index t = 0; t + 1 < T; ++t) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) pair[i + n * j] = fwd(t, i) + log_a(i, j) + lb(t + 1, j) + bwd(t + 1, j);
    const LD lse = LogSumExpL(pair.data(), n * n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) r.trans(i, j) += std::exp(pair[i + n * j] - lse);
  }
  return r;
}

Reference ReferencePosteriors(const GaussianHmm& m, const MatrixXd& X) {
  return ReferencePosteriors(m, ReferenceLogEmissions(m, X));
}

// ---- Models: 4 states × 8 features ----

// Left to right with self-transitions 0.9: transmat has structural zeros.
GaussianHmm LeftRight(GaussianHmm m) {
  MatrixXd tm = MatrixXd::Zero(K, K);
  for (int k = 0; k + 1 < K; ++k) {
    tm(k, k) = 0.9;
    tm(k, k + 1) = 0.1;
  }
  tm(K - 1, K - 1) = 1.0;
  m.SetTransmat(tm);
  return m;
}

// ---- Data ----

double NearestMahalanobis(const GaussianHmm& m, const VectorXd& x) {
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < m.n_components(); ++k) {
    const Eigen::LLT<MatrixXd> llt(m.covars()[k]);
    best = std::min(best, llt.matrixL().solve(x - m.means().row(k).transpose()).norm());
  }
  return best;
}

VectorXd RandomDirection(std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  VectorXd u(D);
  for (int i = 0; i < D; ++i) u[i] = normal(rng);
  return u.normalized();
}

// A sample of the model with far outliers: single frames and runs of up to
// eight, each 30–60 Mahalanobis units from every state's mean (log emissions
// −450 to −1800 and more, thousands of nats apart between the states).
MatrixXd WithFarOutliers(const GaussianHmm& m, Index T, std::uint64_t seed) {
  MatrixXd X = m.Sample(static_cast<int>(T), seed).X;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> radius(30.0, 60.0);
  std::uniform_int_distribution<Index> where(0, T - 1), run(1, 8);
  for (int n = 0; n < T / 12; ++n) {
    const Index t0 = where(rng), len = run(rng);
    for (Index t = t0; t < std::min(T, t0 + len); ++t) {
      const VectorXd u = RandomDirection(rng), centre = X.row(t).transpose();
      const double target = radius(rng);
      double s = target;
      while (NearestMahalanobis(m, centre + s * u) < target) s *= 1.25;
      X.row(t) = (centre + s * u).transpose();
    }
  }
  return X;
}

// Log emission of `better` minus `versus`'s (versus < 0: the best of the others).
double Lead(const ReferenceEmissions& ref, const VectorXd& x, int better, int versus) {
  const VectorL lb = ref.At(x);
  LD other = -std::numeric_limits<LD>::infinity();
  for (Index k = 0; k < lb.size(); ++k)
    if (k != better && (versus < 0 || k == versus)) other = std::max(other, lb[k]);
  return static_cast<double>(lb[better] - other);
}

// A point on the ray from μ_j along u where state j's log emission leads
// state i's (i < 0: every other state's) by `gap` nats (negative: trails);
// false if the ray never gets there. Bisection on the reference emissions.
bool PointWithLead(const GaussianHmm& m, int j, int i, double gap, const VectorXd& u, VectorXd& x) {
  const ReferenceEmissions ref(m);
  const VectorXd mu = m.means().row(j).transpose();
  const auto above = [&](double s) { return Lead(ref, mu + s * u, j, i) > gap; };
  const bool start = above(0.0);
  double lo = 0.0, hi = 1.0;
  while (above(hi) == start && hi < 1e6) hi *= 2.0;
  if (above(hi) == start) return false;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (above(mid) == start ? lo : hi) = mid;
  }
  x = mu + hi * u;
  return true;
}

// Every third frame of a sample replaced by one where a state's emission is
// e^-gap below another's (gap in [lo, hi]): not zero, but at or beyond the
// range of a double's exp (e^-708 is the smallest normal number).
MatrixXd WithMixedFrames(const GaussianHmm& m, Index T, std::uint64_t seed, double lo, double hi) {
  MatrixXd X = m.Sample(static_cast<int>(T), seed).X;
  std::mt19937_64 rng(seed + 1);
  std::uniform_real_distribution<double> gaps(lo, hi);
  std::uniform_int_distribution<int> state(0, K - 1);
  for (Index t = 0; t < T; t += 3) {
    const int j = state(rng);
    const int i = (j + 1 + state(rng) % (K - 1)) % K;
    VectorXd x;
    if (PointWithLead(m, j, i, gaps(rng), RandomDirection(rng), x)) X.row(t) = x.transpose();
  }
  return X;
}

// Traps for the scaled recursion: a left-to-right model (startprob on state
// 0) whose means lie 40 apart on the axes, μ_0 = 0 and μ_k = 40·e_k, with
// covariances close to I (eigenvalues 0.98–1.02; full or diagonal), so that
// the emissions' gaps can be placed by hand. Each trap is a run in state 0,
// one frame where state 0's emission is e^-720 or less of the frame's best
// (below the smallest double, so the scaled emission is 0 and state 0 is
// lost), then frames that state 0 explains by far the best. Leaving state 0
// is forever, so staying wins, with posterior 1 − e^-80 or closer.
GaussianHmm TrapModel(CovarianceType type, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  GaussianHmm m = LeftRight(GaussianHmm(K, D, type));
  m.SetStartprob(VectorXd::Unit(K, 0));
  MatrixXd mu = MatrixXd::Zero(K, D);
  for (int k = 1; k < K; ++k) mu(k, k) = 40.0;
  m.SetMeans(mu);
  if (type == CovarianceType::kFull) {
    std::vector<MatrixXd> c;
    for (int k = 0; k < K; ++k) c.push_back(RandomSpd(D, rng, 0.98, 1.02));
    m.SetCovars(c);
  } else {
    std::uniform_real_distribution<double> v(0.98, 1.02);
    MatrixXd var(K, D);
    for (Index i = 0; i < var.size(); ++i) var(i) = v(rng);
    m.SetDiagCovars(var);
  }
  return m;
}

// The s in [lo, hi] where f(s) crosses `target` (f(lo) < target ≤ f(hi)).
template <typename F>
double Bisect(F f, double lo, double hi, double target) {
  EXPECT_LT(f(lo), target);
  EXPECT_GE(f(hi), target);
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < target ? lo : hi) = mid;
  }
  return hi;
}

// A point on the ray from μ_0 = 0 along e_1 where state 0 leads every other
// state by `lead` nats.
VectorXd StayPoint(const GaussianHmm& m, double lead) {
  const ReferenceEmissions ref(m);
  const auto at = [](double s) { return VectorXd(s * VectorXd::Unit(D, 1)); };
  return at(Bisect([&](double s) { return -Lead(ref, at(s), 0, -1); }, 0.0, 40.0, -lead));
}

MatrixXd TrapSequence(const VectorXd& trap, const std::vector<VectorXd>& stay, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  // The sequence ends with the trap: a frame after it that state 0 alone
  // explains would make the scaled pass underflow and fall back.
  MatrixXd X(21 + static_cast<Index>(stay.size()), D);
  for (Index i = 0; i < X.size(); ++i) X(i) = normal(rng);  // state 0's neighbourhood
  X.row(20) = trap.transpose();
  for (std::size_t s = 0; s < stay.size(); ++s) X.row(21 + static_cast<Index>(s)) = stay[s].transpose();
  return X;
}

// The forward trap: at the trap frame state 1 (reachable) is the best and
// state 0 is e^-720 below it; then three frames where state 0 leads by e^400.
// Staying costs 720 nats, leaving 1200. Scaled, every step's scale factor is
// at least e^-400 (no underflow seen), and the score misses the 480 nats.
MatrixXd ForwardTrap(const GaussianHmm& m, std::uint64_t seed) {
  const ReferenceEmissions ref(m);
  const auto at = [](double s) { return VectorXd(s * VectorXd::Unit(D, 1)); };
  const VectorXd trap = at(Bisect([&](double s) { return Lead(ref, at(s), 1, 0); }, 20.0, 40.0, 720.0));
  EXPECT_GT(Lead(ref, trap, 1, -1), 0.0);
  return TrapSequence(trap, {StayPoint(m, 400.0), StayPoint(m, 400.0), StayPoint(m, 400.0)}, seed);
}

// The posterior trap: at the trap frame the best state is 2 (unreachable
// from state 0 in one step), state 1 is ~e^-500 below it and state 0 ~e^-730;
// then two frames where state 0 leads every other by L, L chosen so that
// staying wins by 80 nats. Scaled, state 0 is lost at the trap, the scale
// factor there is 0.1·e^-500, and β grows by only e^(2L) ≈ e^300: neither
// passes the underflow guards (1e-250, 1e250).
MatrixXd PosteriorTrap(const GaussianHmm& m, std::uint64_t seed) {
  const auto at = [](double b) {
    VectorXd x = VectorXd::Zero(D);
    x[1] = 25.5;
    x[2] = b;
    return x;
  };
  const ReferenceEmissions ref(m);
  const auto gap = [&](double b, int k) {
    const VectorL lb = ref.At(at(b));
    return static_cast<double>(std::max(lb[2], lb[3]) - lb[k]);
  };
  const double b = Bisect([&](double v) { return gap(v, 0); }, 20.0, 60.0, 730.0);
  const double g1 = gap(b, 1);
  EXPECT_GT(g1, 400.0);
  EXPECT_LT(g1, 560.0);
  const double lead = (gap(b, 0) - g1) / 2.0 + 40.0;
  return TrapSequence(at(b), {StayPoint(m, lead), StayPoint(m, lead)}, seed);
}

struct Case {
  std::string name;
  GaussianHmm model;
  MatrixXd X;
};

std::vector<Case> Cases() {
  std::vector<Case> cases;
  for (CovarianceType type : {CovarianceType::kFull, CovarianceType::kDiag}) {
    const std::string t = type == CovarianceType::kFull ? "full" : "diag";
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const std::string s = " seed " + std::to_string(seed);
      const GaussianHmm dense = RandomModel(K, D, 700 + seed, type);
      GaussianHmm sparse = LeftRight(dense);
      cases.push_back({t + " far outliers" + s, dense, WithFarOutliers(dense, 400, seed)});
      cases.push_back({t + " far outliers T=3000" + s, dense, WithFarOutliers(dense, 3000, seed)});
      cases.push_back({t + " mixed e^-650..e^-740" + s, dense, WithMixedFrames(dense, 300, seed, 650.0, 740.0)});
      cases.push_back(
          {t + " mixed e^-650..e^-740 T=3000" + s, dense, WithMixedFrames(dense, 3000, seed, 650.0, 740.0)});
      cases.push_back({t + " mixed e^-30..e^-300" + s, dense, WithMixedFrames(dense, 300, seed, 30.0, 300.0)});
      cases.push_back({t + " left-right far outliers T=3000" + s, sparse, WithFarOutliers(sparse, 3000, seed)});
      cases.push_back(
          {t + " left-right mixed e^-650..e^-740" + s, sparse, WithMixedFrames(sparse, 600, seed, 650.0, 740.0)});
      cases.push_back({t + " left-right mixed e^-650..e^-740 T=3000" + s, sparse,
                       WithMixedFrames(sparse, 3000, seed, 650.0, 740.0)});
      const GaussianHmm trap = TrapModel(type, seed);
      cases.push_back({t + " forward trap" + s, trap, ForwardTrap(trap, seed)});
      cases.push_back({t + " posterior trap" + s, trap, PosteriorTrap(trap, seed)});
    }
  }
  return cases;
}

const char* Name(Kernel k) { return k == Kernel::kGeneric ? "generic" : "avx2+fma"; }

TEST(HmmOutlierPosteriorsTest, ReferenceMatchesPathEnumeration) {
  // γ and log p by summing over all 4^6 paths in long double, on a short
  // outlier sequence in both models.
  const GaussianHmm dense = RandomModel(K, D, 701);
  for (const GaussianHmm& m : {dense, LeftRight(dense)}) {
    const MatrixXd X = WithFarOutliers(m, 6, 5).topRows(6);
    const MatrixL lb = ReferenceLogEmissions(m, X);
    const Index T = X.rows();
    std::vector<int> path(static_cast<std::size_t>(T), 0);
    std::vector<LD> logs;
    std::vector<std::vector<int>> paths;
    while (true) {
      LD lp = std::log(static_cast<LD>(m.startprob()[path[0]])) + lb(0, path[0]);
      for (Index t = 1; t < T; ++t)
        lp += std::log(static_cast<LD>(m.transmat()(path[t - 1], path[t]))) + lb(t, path[t]);
      logs.push_back(lp);
      paths.push_back(path);
      Index t = 0;
      while (t < T && ++path[t] == K) path[t++] = 0;
      if (t == T) break;
    }
    const LD ll = LogSumExpL(logs.data(), static_cast<int>(logs.size()));
    MatrixL gamma = MatrixL::Zero(T, K);
    for (std::size_t p = 0; p < logs.size(); ++p)
      for (Index t = 0; t < T; ++t) gamma(t, paths[p][t]) += std::exp(logs[p] - ll);
    const Reference r = ReferencePosteriors(m, lb);
    EXPECT_LE(static_cast<double>(std::abs(r.log_likelihood - ll) / std::abs(ll)), 1e-17);
    EXPECT_LE(static_cast<double>((r.posteriors - gamma).cwiseAbs().maxCoeff()), 1e-16);
  }
}

TEST(HmmOutlierPosteriorsTest, PosteriorsAndScoresMatchLongDoubleLogSpace) {
  const std::vector<Case> cases = Cases();
  std::vector<Reference> refs;
  for (const Case& c : cases) refs.push_back(ReferencePosteriors(c.model, c.X));
  for (Kernel kernel : {Kernel::kGeneric, Kernel::kAvx2Fma}) {
    if (!KernelSupported(kernel)) continue;
    const KernelScope scope(kernel);
    double worst_posterior = 0.0, worst_score = 0.0;
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const Case& c = cases[i];
      SCOPED_TRACE(::testing::Message() << c.name << ", " << Name(kernel));
      const Posteriors p = c.model.ScoreSamples(c.X);
      const double posterior =
          static_cast<double>((p.posteriors.cast<LD>() - refs[i].posteriors).cwiseAbs().maxCoeff());
      const LD ll = refs[i].log_likelihood;
      const auto rel = [&](double v) { return static_cast<double>(std::abs(static_cast<LD>(v) - ll) / std::abs(ll)); };
      EXPECT_LE(posterior, kPosteriorAbs);
      EXPECT_LE(rel(p.log_likelihood), kScoreRel);
      EXPECT_LE(rel(c.model.Score(c.X)), kScoreRel);
      worst_posterior = std::max(worst_posterior, posterior);
      worst_score = std::max(worst_score, rel(p.log_likelihood));
    }
    std::printf("%s: largest posterior error %.3g, log-likelihood %.3g (relative)\n", Name(kernel), worst_posterior,
                worst_score);
  }
}

// Fit's E-step runs the same recursion: its statistics (one sequence at a
// time, so start = γ_0, post = Σ_t γ_t, trans = Σ_t ξ_t) equal the
// reference's, where the scaled pass is kept, on a trap and where the
// log-space fallback runs.
TEST(HmmOutlierPosteriorsTest, EStepStatisticsMatchTheReference) {
  std::vector<Case> cases;
  for (CovarianceType type : {CovarianceType::kFull, CovarianceType::kDiag}) {
    const GaussianHmm trap = TrapModel(type, 2);
    cases.push_back({"posterior trap", trap, PosteriorTrap(trap, 2)});
    const GaussianHmm dense = RandomModel(K, D, 702, type), sparse = LeftRight(dense);
    cases.push_back({"far outliers", dense, WithFarOutliers(dense, 400, 2)});
    cases.push_back({"left-right far outliers", sparse, WithFarOutliers(sparse, 400, 2)});
    cases.push_back({"left-right mixed", sparse, WithMixedFrames(sparse, 600, 2, 650.0, 740.0)});
  }
  for (Kernel kernel : {Kernel::kGeneric, Kernel::kAvx2Fma}) {
    if (!KernelSupported(kernel)) continue;
    const KernelScope scope(kernel);
    for (const Case& c : cases) {
      SCOPED_TRACE(::testing::Message() << c.name << ", " << Name(kernel));
      const Reference r = ReferencePosteriors(c.model, c.X);
      const SufficientStatistics s = c.model.ComputeStatistics(std::vector<MatrixXd>{c.X});
      const Index T = c.X.rows();
      for (int i = 0; i < K; ++i) {
        EXPECT_NEAR(s.start[i], static_cast<double>(r.posteriors(0, i)), kPosteriorAbs);
        // Sums of T terms: the posteriors' tolerance T times.
        EXPECT_NEAR(s.post[i], static_cast<double>(r.posteriors.col(i).sum()), static_cast<double>(T) * kPosteriorAbs);
        for (int j = 0; j < K; ++j)
          EXPECT_NEAR(s.trans(i, j), static_cast<double>(r.trans(i, j)), static_cast<double>(T) * kPosteriorAbs)
              << i << "," << j;
      }
      EXPECT_NEAR(s.log_likelihood, static_cast<double>(r.log_likelihood),
                  kScoreRel * static_cast<double>(std::abs(r.log_likelihood)));
    }
  }
}

}  // namespace
}  // namespace intentscope::hmm
