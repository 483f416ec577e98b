#include "engine/intent/window_forward.h"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

namespace intentscope::intent {
namespace {

// Brute force: sum over all state paths of π(z0) b(z0) Π A b.
double BruteForce(const Eigen::VectorXd& pi, const Eigen::MatrixXd& A, const Eigen::MatrixXd& log_b) {
  const int K = static_cast<int>(pi.size());
  const int T = static_cast<int>(log_b.rows());
  double total = 0;
  std::vector<int> z(T, 0);
  while (true) {
    double p = pi[z[0]] * std::exp(log_b(0, z[0]));
    for (int t = 1; t < T; ++t) p *= A(z[t - 1], z[t]) * std::exp(log_b(t, z[t]));
    total += p;
    int t = 0;
    while (t < T && ++z[t] == K) z[t++] = 0;
    if (t == T) break;
  }
  return std::log(total);
}

TEST(WindowForwardTest, EqualsTheSumOverAllPaths) {
  Eigen::VectorXd pi(3);
  pi << 0.5, 0.3, 0.2;
  Eigen::MatrixXd A(3, 3);
  A << 0.8, 0.1, 0.1, 0.2, 0.7, 0.1, 0.0, 0.3, 0.7;
  Eigen::MatrixXd log_b(5, 3);
  log_b << -1, -2, -3, 0.5, -4, -1, 2, 1, 0, -30, -1, -2, 3, 3, -50;
  std::vector<ScaledEmission> e(5);
  for (int t = 0; t < 5; ++t) ScaleEmission(log_b.row(t).transpose(), e[t]);
  const double fw = ForwardWindow(pi, A, 5, [&](int u) -> const ScaledEmission& { return e[u]; });
  EXPECT_NEAR(fw, BruteForce(pi, A, log_b), 1e-12);
  // A window of one frame is log Σ π b.
  const double one = ForwardWindow(pi, A, 1, [&](int u) -> const ScaledEmission& { return e[u]; });
  EXPECT_NEAR(one, std::log((pi.array() * log_b.row(0).transpose().array().exp()).sum()), 1e-12);
}

TEST(WindowForwardTest, LargeLogEmissionsDoNotOverflow) {
  Eigen::VectorXd pi = Eigen::VectorXd::Constant(2, 0.5);
  Eigen::MatrixXd A = Eigen::MatrixXd::Constant(2, 2, 0.5);
  std::vector<ScaledEmission> e(200);
  Eigen::VectorXd lb(2);
  lb << 900.0, 850.0;  // exp(900) overflows a double
  for (auto& x : e) ScaleEmission(lb, x);
  const double fw = ForwardWindow(pi, A, 200, [&](int u) -> const ScaledEmission& { return e[u]; });
  EXPECT_TRUE(std::isfinite(fw));
  EXPECT_NEAR(fw, 200 * (900.0 + std::log(0.5 * (1 + std::exp(-50.0)))), 1e-6);
}

TEST(WindowForwardTest, ImpossibleWindowsScoreMinusInfinityNotNaN) {
  Eigen::VectorXd pi(2);
  pi << 1.0, 0.0;
  Eigen::MatrixXd A(2, 2);
  A << 1.0, 0.0, 0.0, 1.0;  // state 0 forever
  std::vector<ScaledEmission> e(3);
  Eigen::VectorXd only_state_1(2);
  only_state_1 << -std::numeric_limits<double>::infinity(), 0.0;
  ScaleEmission(Eigen::Vector2d(0.0, 0.0), e[0]);
  ScaleEmission(only_state_1, e[1]);
  ScaleEmission(Eigen::Vector2d(-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()),
                e[2]);
  auto at = [&](int offset) { return [&, offset](int u) -> const ScaledEmission& { return e[offset + u]; }; };
  EXPECT_EQ(ForwardWindow(pi, A, 2, at(0)), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(ForwardWindow(pi, A, 1, at(2)), -std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace intentscope::intent

#include "engine/intent/window_classifier.h"

namespace intentscope::intent {
namespace {

TEST(PredictTest, BestAboveThresholdWinsTiesAndNegativesGiveNothing) {
  Eigen::VectorXd s(4);
  s << 3.0, 7.5, -2.0, 7.0;
  EXPECT_EQ(Predict(s, 0.0), 1);
  EXPECT_EQ(Predict(s, 8.0), kNoCandidate) << "below the threshold";
  s << 7.5, 7.5, -2.0, 1.0;
  EXPECT_EQ(Predict(s, 0.0), kNoCandidate) << "two candidates cannot be told apart";
  s << -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), 1.0, 0.5;
  EXPECT_EQ(Predict(s, 0.0), 2);
  s.setConstant(-std::numeric_limits<double>::infinity());
  EXPECT_EQ(Predict(s, -1e300), kNoCandidate);
}

TEST(WindowForwardTest, UnderflowFallsBackToLogSpaceAndStaysFinite) {
  // Only state 0 may start, and the first frame is e^−2000 less likely in it
  // than in state 1: the scaled recursion's first step is exactly 0.
  Eigen::VectorXd pi(2);
  pi << 1.0, 0.0;
  Eigen::MatrixXd A(2, 2);
  A << 0.5, 0.5, 0.0, 1.0;
  Eigen::MatrixXd log_b(3, 2);
  log_b << -2000, 0, -1, -3, -2, -1;
  std::vector<ScaledEmission> e(3);
  for (int t = 0; t < 3; ++t) ScaleEmission(log_b.row(t).transpose(), e[t]);
  const double fw = ForwardWindow(pi, A, 3, [&](int u) -> const ScaledEmission& { return e[u]; });
  ASSERT_TRUE(std::isfinite(fw));
  // The paths 0→0→0, 0→0→1, 0→1→1 by hand (state 1 is absorbing).
  const double by_hand =
      -2000 + std::log(0.5 * std::exp(-1) * 0.5 * std::exp(-2) + 0.5 * std::exp(-1) * 0.5 * std::exp(-1) +
                       0.5 * std::exp(-3) * 1.0 * std::exp(-1));
  EXPECT_NEAR(fw, by_hand, 1e-9);
  EXPECT_NEAR(fw, ForwardWindowLogSpace(pi, A, 3, [&](int u) -> const ScaledEmission& { return e[u]; }), 1e-9);
  // A window the structure cannot produce is still −inf: state 0 must move
  // to state 1, but the second frame is impossible in state 1.
  Eigen::MatrixXd to_one(2, 2);
  to_one << 0.0, 1.0, 0.0, 1.0;
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::MatrixXd log_c(2, 2);
  log_c << 0, -inf, 0, -inf;
  std::vector<ScaledEmission> f(2);
  for (int t = 0; t < 2; ++t) ScaleEmission(log_c.row(t).transpose(), f[t]);
  EXPECT_EQ(ForwardWindow(pi, to_one, 2, [&](int u) -> const ScaledEmission& { return f[u]; }), -inf);
}

}  // namespace
}  // namespace intentscope::intent
