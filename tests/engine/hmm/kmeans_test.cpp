#include "engine/hmm/kmeans.h"

#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

namespace intentscope::hmm {
namespace {

Eigen::MatrixXd Blobs(const Eigen::MatrixXd& centers, int per, double sd, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, sd);
  Eigen::MatrixXd X(centers.rows() * per, centers.cols());
  for (Eigen::Index i = 0; i < X.rows(); ++i)
    for (Eigen::Index d = 0; d < X.cols(); ++d) X(i, d) = centers(i / per, d) + n(rng);
  return X;
}

TEST(KMeansTest, FindsWellSeparatedClusters) {
  const Eigen::MatrixXd c = (Eigen::MatrixXd(3, 2) << 0, 0, 10, 0, 0, 10).finished();
  const Eigen::MatrixXd X = Blobs(c, 100, 0.5, 1);
  const KMeansResult r = KMeans(X, 3, 42);
  for (Eigen::Index k = 0; k < 3; ++k) {
    Eigen::Index j;
    const double d = (r.centers.rowwise() - c.row(k)).rowwise().norm().minCoeff(&j);
    EXPECT_LT(d, 0.2);
  }
  // Every blob is one cluster.
  for (int b = 0; b < 3; ++b)
    for (int i = 1; i < 100; ++i) EXPECT_EQ(r.labels[b * 100 + i], r.labels[b * 100]);
  EXPECT_GT(r.inertia, 0.0);
  EXPECT_LT(r.inertia, 300 * 2 * 0.25 * 1.3);  // ≈ N·D·σ²
}

TEST(KMeansTest, IsDeterministicForASeed) {
  const Eigen::MatrixXd X = Blobs(Eigen::MatrixXd::Random(4, 3) * 3, 30, 1.0, 2);
  const KMeansResult a = KMeans(X, 4, 7), b = KMeans(X, 4, 7);
  EXPECT_EQ(a.centers, b.centers);
  EXPECT_EQ(a.labels, b.labels);
}

TEST(KMeansTest, ParallelRestartsGiveTheSequentialResult) {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::MatrixXd X(600, 3);
  for (Eigen::Index i = 0; i < X.size(); ++i) X(i) = n(rng) + (i % 600 < 300 ? 0.0 : 2.0);
  const KMeansResult one = KMeans(X, 4, 5, 10, 300, 1e-4, 1), two = KMeans(X, 4, 5, 10, 300, 1e-4, 2);
  EXPECT_EQ(one.centers, two.centers);
  EXPECT_EQ(one.labels, two.labels);
  EXPECT_EQ(one.inertia, two.inertia);
}

TEST(KMeansTest, DuplicatePointsAndBadArguments) {
  const Eigen::MatrixXd same = Eigen::MatrixXd::Constant(5, 2, 1.5);
  const KMeansResult r = KMeans(same, 3, 1);
  EXPECT_TRUE(r.centers.allFinite());
  EXPECT_EQ(r.inertia, 0.0);
  EXPECT_THROW(KMeans(same, 6, 1), std::invalid_argument);
  EXPECT_THROW(KMeans(same, 0, 1), std::invalid_argument);
}

}  // namespace
}  // namespace intentscope::hmm
