#pragma once

// Classification metrics of the paper's evaluation (SPEC §9).
//
// A sample is one frame of a labeled segment, with its true class and the
// classifier's output: a class, or "no prediction" (every score ≤ threshold).
//   precision_c = TP_c / (predicted as c),  recall_c = TP_c / (true c AND predicted),
//   F1_c = 2·P·R / (P + R), computed over PREDICTED samples only;
//   macro F1 = mean of F1_c over the classes of the ground truth (a class
//   that is only ever predicted, never true — e.g. "the other hand" — has no
//   F1 of its own; predicting it still costs the true class its recall);
//   predictability_c = (samples of class c with any prediction) / (samples of c).
// A class with no predicted samples of its own and none predicted as it has
// no F1 and is left out of the macro mean (reported as absent, never NaN).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace intentscope::eval {

inline constexpr int kNoPrediction = -1;

/// Accumulates (true, predicted) pairs over classes 0..n−1.
class ConfusionMatrix {
 public:
  explicit ConfusionMatrix(int classes);

  /// `predicted` is a class index or kNoPrediction.
  void Add(int truth, int predicted);
  void Merge(const ConfusionMatrix& other);

  int classes() const { return static_cast<int>(counts_.rows()); }
  /// counts(t, p): samples of true class t predicted as p (predicted only).
  const Eigen::MatrixXd& counts() const { return counts_; }
  /// Samples of each true class, predicted or not.
  const Eigen::VectorXd& totals() const { return totals_; }

  std::optional<double> F1(int c) const;
  /// Mean F1 over true classes that have one; nullopt if none has.
  std::optional<double> MacroF1() const;
  /// nullopt for a class without samples.
  std::optional<double> Predictability(int c) const;
  /// Mean predictability over classes with samples.
  std::optional<double> MacroPredictability() const;
  /// Fraction of all samples with a prediction.
  double OverallPredictability() const;
  /// Fraction of predicted samples predicted right.
  std::optional<double> Accuracy() const;
  /// counts() with each row divided by its sum (rows without predictions stay 0).
  Eigen::MatrixXd RowNormalized() const;

 private:
  Eigen::MatrixXd counts_;
  Eigen::VectorXd totals_;
};

/// One sample's outcome with the score that decided it, so that the
/// decision threshold can be moved afterwards: `predicted` is the winner at
/// the classifier's own threshold (or kNoPrediction), `score` its score.
struct ScoredOutcome {
  int truth = 0;
  int predicted = kNoPrediction;
  double score = 0;
  int segment = -1;  ///< index into the tested EvaluationData::segments (-1: unknown)
  int frame = -1;    ///< frame of the segment's trial
};

/// A point of a classifier's F1–predictability curve.
struct CurvePoint {
  double threshold = 0;       ///< a sample is predicted iff its winning score exceeds this
  double f1 = 0;              ///< macro F1 (as ConfusionMatrix::MacroF1, 0 if none)
  double predictability = 0;  ///< macro predictability
  /// Whether the curve reaches the target predictability by raising the
  /// threshold (false: already at or below it at the classifier's own
  /// threshold, which is then the point reported).
  bool reached = false;
};

/// The classifier's threshold raised, from `threshold`, just until its macro
/// predictability is at most `target` (the first step at which it is; a
/// tie in scores moves all tied samples together). Raising a threshold never
/// changes the winner of a sample, only whether it is output, so the curve
/// follows from each sample's winner and score alone. `outcomes` must hold
/// every sample (predicted or not) of `classes` classes.
CurvePoint RaiseThresholdToPredictability(const std::vector<ScoredOutcome>& outcomes, int classes, double threshold,
                                          double target);

}  // namespace intentscope::eval
