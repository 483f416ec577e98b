#include "engine/hmm/kmeans.h"

#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "engine/hmm/kernel_dispatch.h"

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

// The AVX2 restarts in lockstep (byte labels, distances formed only when a
// cluster empties) against the generic Lloyd loop: the same labels, centres
// to rounding (the kernels agree to rounding, kernel_dispatch.h).
KMeansResult WithKernel(Kernel kernel, const Eigen::MatrixXd& X, int k, std::uint64_t seed) {
  const Kernel previous = ActiveKernel();
  SelectKernel(kernel);
  KMeansResult r = KMeans(X, k, seed, 10, 300, 1e-4, 2);
  SelectKernel(previous);
  return r;
}

TEST(KMeansTest, LockstepKernelGivesTheGenericResult) {
  if (!KernelSupported(Kernel::kAvx2Fma)) GTEST_SKIP() << "this CPU has no AVX2 + FMA";
  const Eigen::MatrixXd X = Blobs(Eigen::MatrixXd::Random(4, 8) * 2, 700, 1.0, 3);  // 2800 points: chunks and a tail
  const KMeansResult generic = WithKernel(Kernel::kGeneric, X, 4, 11);
  const KMeansResult simd = WithKernel(Kernel::kAvx2Fma, X, 4, 11);
  EXPECT_EQ(simd.labels, generic.labels);
  EXPECT_LT((simd.centers - generic.centers).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(simd.inertia, generic.inertia, 1e-9 * generic.inertia);
}

TEST(KMeansTest, LockstepKernelMovesAnEmptiedCluster) {
  if (!KernelSupported(Kernel::kAvx2Fma)) GTEST_SKIP() << "this CPU has no AVX2 + FMA";
  // Three locations, 4 clusters: seeding runs out of distance and takes a
  // duplicate centre, which loses every tie and empties.
  Eigen::MatrixXd X(90, 3);
  for (Eigen::Index i = 0; i < X.rows(); ++i)
    X.row(i) = Eigen::RowVector3d(i % 3 == 0 ? 5.0 : 0.0, i % 3 == 1 ? 5.0 : 0.0, 1.0);
  const KMeansResult generic = WithKernel(Kernel::kGeneric, X, 4, 4);
  const KMeansResult simd = WithKernel(Kernel::kAvx2Fma, X, 4, 4);
  EXPECT_EQ(simd.labels, generic.labels);
  EXPECT_EQ(simd.centers, generic.centers);
  EXPECT_EQ(simd.inertia, 0.0);
  EXPECT_TRUE(simd.centers.allFinite());
}

}  // namespace
}  // namespace intentscope::hmm
