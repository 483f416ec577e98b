#include "engine/hmm/vector_exp.h"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace intentscope::hmm {
namespace {

TEST(VectorExpTest, MatchesStdExpToAFewUlps) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> wide(-708.0, 0.0), narrow(-2.0, 0.0);
  std::vector<double> a, b(20000, 0.0), out(20000);
  for (int i = 0; i < 10000; ++i) a.push_back(wide(rng));
  for (int i = 0; i < 10000; ++i) a.push_back(narrow(rng));
  a[0] = 0.0;
  a[1] = -0.5 * std::log(2.0);  // the reduction's boundary
  a[2] = -707.9;
  ExpOfDifference(a.data(), b.data(), out.data(), static_cast<std::ptrdiff_t>(a.size()));
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double e = std::exp(a[i]);
    worst = std::max(worst, std::abs(out[i] - e) / e);
  }
  EXPECT_LE(worst, 3e-16);
  EXPECT_EQ(out[0], 1.0);
}

TEST(VectorExpTest, FlushesTinyInfiniteAndNaNToZero) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> a = {-709.0, -1e300, -inf, std::nan(""), 1.0};
  const std::vector<double> b = {0.0, 0.0, 0.0, 0.0, 1.0};
  std::vector<double> out(a.size(), -1.0);
  ExpOfDifference(a.data(), b.data(), out.data(), static_cast<std::ptrdiff_t>(a.size()));
  EXPECT_EQ(out[0], 0.0);
  EXPECT_EQ(out[1], 0.0);
  EXPECT_EQ(out[2], 0.0);
  EXPECT_EQ(out[3], 0.0);
  EXPECT_EQ(out[4], 1.0);  // a − b = 0
}

}  // namespace
}  // namespace intentscope::hmm
