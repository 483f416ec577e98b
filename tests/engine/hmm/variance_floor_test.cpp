// FitOptions::variance_floor: HTK-style floors relative to the data's
// variance, with min_covar as a ridge (docs/HMM.md, "Variance floor").

#include <random>

#include <gtest/gtest.h>

#include "engine/hmm/gaussian_hmm.h"

namespace intentscope::hmm {
namespace {

using Eigen::MatrixXd;

// Two clusters: dim 0 separates them, dim 1 is almost constant in one
// cluster and spread in the other, dim 2 is constant everywhere (a GS-like
// feature), dims 3 and 4 sum to 1 (an AOI-like simplex).
std::vector<MatrixXd> Sequences(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<MatrixXd> seqs;
  for (int s = 0; s < 20; ++s) {
    MatrixXd x(60, 5);
    for (int t = 0; t < 60; ++t) {
      const bool second = t >= 30;
      const double share = u(rng);
      x.row(t) << (second ? 5.0 : 0.0) + 0.3 * n(rng), second ? 1.0 + 0.5 * n(rng) : 1e-6 * n(rng), 0.0, share,
          1.0 - share;
    }
    seqs.push_back(x);
  }
  return seqs;
}

FitOptions Options(double floor) {
  FitOptions o;
  o.n_iter = 15;
  o.tol = -std::numeric_limits<double>::infinity();
  o.seed = 3;
  o.min_covar = 1e-5;
  o.variance_floor = floor;
  return o;
}

double Variance(const std::vector<MatrixXd>& seqs, int d) {
  double sum = 0, sq = 0, n = 0;
  for (const MatrixXd& x : seqs) {
    sum += x.col(d).sum();
    sq += x.col(d).squaredNorm();
    n += static_cast<double>(x.rows());
  }
  return sq / n - (sum / n) * (sum / n);
}

TEST(VarianceFloor, NoStateVarianceFallsBelowTheFloorAndConstantDimsAreEqualAcrossStates) {
  const auto seqs = Sequences(1);
  GaussianHmm model(2, 5, CovarianceType::kFull);
  const FitResult r = model.Fit(seqs, Options(0.01));
  ASSERT_EQ(r.iterations, 15);
  for (int k = 0; k < 2; ++k) {
    for (int d = 0; d < 5; ++d)
      EXPECT_GE(model.covars()[k](d, d), std::max(0.01 * Variance(seqs, d), 1e-5) * (1 - 1e-12))
          << "state " << k << " dim " << d;
    // The constant dimension: hmmlearn's prior 0.01 / post_k (each state
    // holds 600 frames) plus the ridge.
    EXPECT_NEAR(model.covars()[k](2, 2), 0.01 / 600 + 1e-5, 1e-9) << "state " << k;
  }
  // Without the floor, the nearly constant cluster keeps a tiny variance.
  GaussianHmm plain(2, 5, CovarianceType::kFull);
  plain.Fit(seqs, Options(0.0));
  const double smallest = std::min(plain.covars()[0](1, 1), plain.covars()[1](1, 1));
  EXPECT_LT(smallest, 1e-3 * Variance(seqs, 1));
  // The floor leaves what the data separates: means agree with the plain fit.
  const double m0 = std::min(model.means()(0, 0), model.means()(1, 0));
  const double m1 = std::max(model.means()(0, 0), model.means()(1, 0));
  EXPECT_NEAR(m0, 0.0, 0.1);
  EXPECT_NEAR(m1, 5.0, 0.1);
}

TEST(VarianceFloor, DiagonalCovariancesAreFlooredToo) {
  const auto seqs = Sequences(2);
  GaussianHmm model(2, 5, CovarianceType::kDiag);
  model.Fit(seqs, Options(0.05));
  for (int k = 0; k < 2; ++k)
    for (int d = 0; d < 5; ++d)
      EXPECT_GE(model.covars()[k](d, d), std::max(0.05 * Variance(seqs, d), 1e-5) * (1 - 1e-12));
}

TEST(VarianceFloor, RejectsANegativeOrNonFiniteFraction) {
  const auto seqs = Sequences(3);
  GaussianHmm model(2, 5, CovarianceType::kFull);
  EXPECT_THROW(model.Fit(seqs, Options(-0.1)), std::invalid_argument);
  EXPECT_THROW(model.Fit(seqs, Options(std::numeric_limits<double>::quiet_NaN())), std::invalid_argument);
}

}  // namespace
}  // namespace intentscope::hmm
