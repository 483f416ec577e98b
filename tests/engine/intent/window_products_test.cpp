#include "engine/intent/window_products.h"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace intentscope::intent {
namespace {

// Block products over a whole trial, built the way WindowClassifier and
// StreamingPredictor build them, then every window compared with the forward
// recursion it replaces.
void ExpectEqualsTheForwardRecursion(int frames, int w, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::VectorXd pi(4), start(4);
  Eigen::Matrix4d a;
  for (int i = 0; i < 4; ++i) {
    pi[i] = u(rng) + 0.1;
    start[i] = u(rng) + 0.1;
    for (int j = 0; j < 4; ++j) a(i, j) = (i == 3 && j == 0) ? 0.0 : u(rng) + 0.05;  // a structural zero
    a.row(i) /= a.row(i).sum();
  }
  pi /= pi.sum();
  start /= start.sum();
  std::vector<ScaledEmission> e(static_cast<std::size_t>(frames));
  Eigen::VectorXd log_b(4);
  for (int t = 0; t < frames; ++t) {
    for (int k = 0; k < 4; ++k) log_b[k] = 40.0 * u(rng) - 30.0 + (t % 17 == 0 ? 600.0 : 0.0);
    if (t == frames / 2) log_b.setConstant(-std::numeric_limits<double>::infinity());  // an impossible frame
    ScaleEmission(log_b, e[static_cast<std::size_t>(t)]);
  }
  std::vector<BlockProduct> prefix(static_cast<std::size_t>(frames)), suffix(static_cast<std::size_t>(frames));
  const auto emission = [&](int v) -> const ScaledEmission& { return e[static_cast<std::size_t>(v)]; };
  for (int t = 1; t < frames; ++t) {
    if (t > 1) prefix[t] = prefix[t - 1];
    AdvancePrefix(prefix[t], t, w, a, e[t]);
  }
  for (int end = BlockEnd(1, w); end < frames; end += w)
    BuildSuffixes(
        end, BlockStart(end, w), a, [&](int v) -> BlockProduct& { return suffix[v]; }, emission);
  int impossible = 0;
  for (int t = 0; t < frames; ++t) {
    const int s = t - std::min(w, t + 1) + 1;
    // The suffix of a block that has not ended is never asked for.
    const WindowSplit split = SplitWindow(s, t, w);
    ASSERT_TRUE(split.valid) << "window [" << s << ", " << t << "]";
    if (split.suffix) {
      ASSERT_LE(BlockEnd(s + 1, w), t);
    }
    const Eigen::VectorXd& p = s == 0 ? pi : start;
    const double products = WindowLogLikelihood(p, a, s, t, split.suffix ? &suffix[s + 1] : nullptr,
                                                split.prefix ? &prefix[t] : nullptr, emission);
    const double forward =
        ForwardWindow(p, a, t - s + 1, [&](int v) -> const ScaledEmission& { return emission(s + v); });
    if (std::isinf(forward)) {
      EXPECT_EQ(products, forward) << "window [" << s << ", " << t << "]";
      ++impossible;
    } else {
      EXPECT_NEAR(products, forward, 1e-11 * std::abs(forward)) << "window [" << s << ", " << t << "]";
    }
  }
  EXPECT_EQ(impossible, std::min(w, frames - frames / 2)) << "every window over the impossible frame";
}

TEST(WindowProductsTest, EveryWindowEqualsTheForwardRecursion) {
  ExpectEqualsTheForwardRecursion(400, 54, 1);  // the classifier's 0.45 s at 120 Hz
  ExpectEqualsTheForwardRecursion(100, 7, 2);   // many block boundaries
  ExpectEqualsTheForwardRecursion(30, 1, 3);    // one-frame windows: no products at all
  ExpectEqualsTheForwardRecursion(20, 144, 4);  // a trial shorter than one window
}

TEST(WindowProductsTest, SplitsNameTheProductsAWindowNeeds) {
  // Blocks of 5: [1, 4], [5, 9], [10, 14], …
  EXPECT_EQ(BlockStart(3, 5), 1);
  EXPECT_EQ(BlockStart(7, 5), 5);
  EXPECT_EQ(BlockEnd(3, 5), 4);
  const WindowSplit prefix_only = SplitWindow(4, 8, 5);  // frames 5..8: a prefix of [5, 9]
  EXPECT_TRUE(prefix_only.prefix && !prefix_only.suffix);
  const WindowSplit suffix_only = SplitWindow(5, 9, 5);  // frames 6..9: a suffix of [5, 9]
  EXPECT_TRUE(suffix_only.suffix && !suffix_only.prefix);
  const WindowSplit both = SplitWindow(6, 10, 5);  // frames 7..10: suffix of [5, 9] · prefix of [10, 14]
  EXPECT_TRUE(both.suffix && both.prefix);
  EXPECT_FALSE(SplitWindow(0, 12, 5).valid);  // longer than a block allows
}

}  // namespace
}  // namespace intentscope::intent
