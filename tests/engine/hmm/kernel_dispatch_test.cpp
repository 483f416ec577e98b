// The AVX2 + FMA kernels (avx2_kernels.cpp) against the baseline SSE2 ones on
// random models. They compute the same formulas with different rounding, so
// they agree to ~1e-15 relative; the tolerances below leave a margin of 1000.
// Skipped where the CPU lacks AVX2 or FMA. Every other hmm test also runs a
// second time with INTENTSCOPE_HMM_KERNEL=generic (CMakeLists.txt).

#include "engine/hmm/kernel_dispatch.h"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <stdexcept>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "engine/hmm/avx2_kernels.h"
#include "engine/hmm/gaussian_hmm.h"
#include "tests/engine/hmm/kernel_scope.h"
#include "tests/engine/hmm/random_model.h"

namespace intentscope::hmm {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRel = 1e-12;

#define REQUIRE_AVX2() \
  if (!KernelSupported(Kernel::kAvx2Fma)) GTEST_SKIP() << "CPU without AVX2 + FMA"

void ExpectClose(double avx, double generic, const char* what) {
  EXPECT_NEAR(avx, generic, kRel * (1.0 + std::abs(generic))) << what;
}

// Everything a kernel feeds, for one model and data set.
struct Outputs {
  double score = 0.0;
  std::vector<double> prefixes;  // Score of prefixes of several lengths
  MatrixXd log_emissions, posteriors;
  std::vector<int> path;
};

Outputs RunAll(const GaussianHmm& m, const MatrixXd& X, Kernel k) {
  const KernelScope scope(k);
  Outputs o;
  o.score = m.Score(X);
  for (Index T : {1, 2, 3, 4, 5, 7, 8, 9, 54, 100}) o.prefixes.push_back(m.Score(MatrixXd(X.middleRows(3, T))));
  o.log_emissions = m.LogEmissions(X);
  o.posteriors = m.ScoreSamples(X).posteriors;
  o.path = m.Decode(X).states;
  return o;
}

TEST(KernelDispatchTest, TheEnvironmentOrTheCpuChoosesTheKernel) {
  const char* env = std::getenv("INTENTSCOPE_HMM_KERNEL");
  if (env != nullptr && std::string_view(env) == "generic") {
    EXPECT_EQ(ActiveKernel(), Kernel::kGeneric);
  } else {
    EXPECT_EQ(ActiveKernel() == Kernel::kAvx2Fma, KernelSupported(Kernel::kAvx2Fma));
  }
  EXPECT_TRUE(KernelSupported(Kernel::kGeneric));
}

TEST(KernelDispatchTest, KernelsAgreeOnScoresEmissionsPosteriorsAndPaths) {
  REQUIRE_AVX2();
  std::uint64_t seed = 100;
  for (CovarianceType type : {CovarianceType::kFull, CovarianceType::kDiag})
    for (int K : {1, 2, 3, 4, 5})
      for (int D : {1, 2, 4, 5, 7, 8, 9}) {
        const GaussianHmm m = RandomModel(K, D, ++seed, type);
        const MatrixXd X = m.Sample(120, seed).X;
        const Outputs g = RunAll(m, X, Kernel::kGeneric);
        const Outputs a = RunAll(m, X, Kernel::kAvx2Fma);
        SCOPED_TRACE(testing::Message() << "K=" << K << " D=" << D << " diag=" << (type == CovarianceType::kDiag));
        ExpectClose(a.score, g.score, "score");
        for (std::size_t i = 0; i < g.prefixes.size(); ++i) ExpectClose(a.prefixes[i], g.prefixes[i], "prefix");
        for (Index i = 0; i < g.log_emissions.size(); ++i)
          ExpectClose(a.log_emissions(i), g.log_emissions(i), "log emission");
        EXPECT_LE((a.posteriors - g.posteriors).cwiseAbs().maxCoeff(), kRel);
        EXPECT_EQ(a.path, g.path);
      }
}

TEST(KernelDispatchTest, FitAgreesAcrossKernels) {
  REQUIRE_AVX2();
  const GaussianHmm truth = RandomModel(4, 8, 7);
  std::vector<MatrixXd> seqs;
  for (int s = 0; s < 30; ++s) seqs.push_back(truth.Sample(60 + 7 * s, 50 + s).X);
  FitOptions o;
  o.n_iter = 8;
  o.tol = -kInf;
  o.threads = 1;
  GaussianHmm g(4, 8), a(4, 8);
  FitResult rg, ra;
  {
    const KernelScope scope(Kernel::kGeneric);
    rg = g.Fit(seqs, o);
  }
  {
    const KernelScope scope(Kernel::kAvx2Fma);
    ra = a.Fit(seqs, o);
  }
  ASSERT_EQ(ra.history.size(), rg.history.size());
  for (std::size_t i = 0; i < rg.history.size(); ++i) ExpectClose(ra.history[i], rg.history[i], "history");
  EXPECT_LE((a.means() - g.means()).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LE((a.transmat() - g.transmat()).cwiseAbs().maxCoeff(), 1e-9);
  for (int k = 0; k < 4; ++k) EXPECT_LE((a.covars()[k] - g.covars()[k]).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(KernelDispatchTest, VectorExpMatchesStdExpAndRespectsTheLength) {
  REQUIRE_AVX2();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> wide(-708.0, 0.0), narrow(-2.0, 0.0);
  std::vector<double> a, b(20003, 0.0), out(20003);
  for (int i = 0; i < 10000; ++i) a.push_back(wide(rng));
  for (int i = 0; i < 10003; ++i) a.push_back(narrow(rng));
  a[0] = 0.0;
  a[1] = -0.5 * std::log(2.0);  // the reduction's boundary
  a[2] = -707.9;
  avx2::ExpOfDifference(a.data(), b.data(), out.data(), static_cast<std::ptrdiff_t>(a.size()));
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max(worst, std::abs(out[i] - std::exp(a[i])) / std::exp(a[i]));
  // Estrin's scheme rounds a few more times than the generic Horner loop
  // (≤ 3e-16): ≤ 4.2e-16 seen over 12 million arguments against expl.
  EXPECT_LE(worst, 5e-16);
  EXPECT_EQ(out[0], 1.0);
  // The flushes of vector_exp.h, and nothing written past n (the masked tail).
  const std::vector<double> x = {-709.0, -1e300, -kInf, std::nan(""), 1.0, 0.0, -1.0};
  const std::vector<double> y = {0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0};
  for (std::ptrdiff_t n = 0; n <= 7; ++n) {
    std::vector<double> e(8, -1.0);
    avx2::ExpOfDifference(x.data(), y.data(), e.data(), n);
    const std::vector<double> expected = {0.0, 0.0, 0.0, 0.0, 1.0, 1.0, std::exp(-1.0)};
    for (std::ptrdiff_t i = 0; i < 8; ++i) {
      if (i < n) {
        EXPECT_NEAR(e[i], expected[i], 1e-16) << i;
      } else {
        EXPECT_EQ(e[i], -1.0) << "written past n = " << n;
      }
    }
  }
}

// The fused emission + forward kernel (K = 4) hands these to the generic
// path (docs/HMM.md's robustness rules): both kernels must give the same answers.
TEST(KernelDispatchTest, FusedKernelHandsOverUnderflowImpossibleAndNonFiniteData) {
  GaussianHmm m(4, 8);
  m.SetStartprob(VectorXd::Unit(4, 0));
  MatrixXd tm = MatrixXd::Constant(4, 4, 0.25);
  tm.row(0) = VectorXd::Unit(4, 0).transpose();  // state 0 never leaves
  m.SetTransmat(tm);
  MatrixXd mu = MatrixXd::Zero(4, 8);
  mu.row(1).setConstant(100.0);
  m.SetMeans(mu);
  MatrixXd X = MatrixXd::Zero(6, 8);
  X.row(4).setConstant(60.0);  // e^-8000 less likely under state 0 than 1: the scaling underflows
  const double expected = m.ScoreSamples(X, Implementation::kLog).log_likelihood;
  ASSERT_TRUE(std::isfinite(expected));
  for (Kernel k : {Kernel::kGeneric, Kernel::kAvx2Fma}) {
    if (!KernelSupported(k)) continue;
    const KernelScope scope(k);
    EXPECT_NEAR(m.Score(X), expected, kRel * std::abs(expected));
    MatrixXd far = X;
    far(2, 5) = 1e200;  // the Mahalanobis distance overflows: every emission −inf
    EXPECT_EQ(m.Score(far), -kInf);
    for (double bad : {std::nan(""), kInf, -kInf}) {
      MatrixXd Y = X;
      Y(5, 7) = bad;
      EXPECT_THROW(m.Score(Y), std::invalid_argument);
    }
  }
}

}  // namespace
}  // namespace intentscope::hmm
