#pragma once

// The decision score of one candidate's window (docs/INTENT.md, "Scoring"),
// shared by WindowClassifier and StreamingPredictor so that both report the
// same numbers.

#include <algorithm>

namespace intentscope::intent {

/// Larger log-likelihood ratios are reported as this (a window impossible
/// under the background model must not become +inf).
inline constexpr double kMaxLogRatio = 1e6;

/// Scoring::kLikelihoodRatio: the log-likelihood ratio `target` − `background`
/// if the paper's rule holds (`target` > `threshold`), else `target` −
/// `threshold` (≤ 0, so never predicted; −inf stays −inf). Positive exactly
/// when both the paper's rule and the ratio say "this candidate".
inline double RatioScore(double target, double background, double threshold) {
  if (!(target > threshold)) return target - threshold;
  return std::min(target - background, kMaxLogRatio);
}

}  // namespace intentscope::intent
