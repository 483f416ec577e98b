#pragma once

// Two evaluations of one study side by side (issue 20 "Compare"): two models
// tested on the study's labels, or two cross-validated runs (two label
// versions, or two settings). Classes are matched by name, samples by trial,
// hand and frame; the changed samples are those both sides decided
// differently, so a researcher can replay what a retrain fixed or broke.

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/eval/chart.h"
#include "engine/eval/evaluation.h"

namespace intentscope::eval {

/// What one evaluation decided, sample by sample.
struct ComparisonSide {
  std::string name;      ///< what the side is, e.g. "model trained 14:02" or "labels v2, users CV"
  std::string subtitle;  ///< how it was evaluated, for the figures
  std::vector<std::string> class_labels;
  std::vector<std::string> class_colors;  ///< the scene's, "" where none
  Eigen::MatrixXd confusion_counts;       ///< truth × predicted, predicted samples only
  std::vector<std::optional<double>> class_f1, class_predictability;
  std::optional<double> f1, predictability;  ///< macro, over true classes
  std::vector<std::string> trial_ids;
  std::vector<SampleOutcome> samples;  ///< sorted by trial, hand, frame
};

/// The main run of a report made with EvaluationOptions::keep_samples (all
/// features, users CV, the report's rule). Throws std::invalid_argument
/// without samples.
ComparisonSide SideFromReport(const Report& report, std::string name);

/// The options of the cross-validated run behind a side (EvaluateStudy, then
/// SideFromReport): `base` (seed, folds, training, threads, progress,
/// cancel) with only what a side compares — all features, users folds, no
/// window sweep, every sample kept — at the side's window and rule.
EvaluationOptions SideRunOptions(EvaluationOptions base, double window_s, intent::Scoring scoring);

/// `model` tested on every labeled segment of `data` (no cross-validation:
/// the model as trained, e.g. before and after a relabel), decided by its own
/// scoring rule. Throws Cancelled.
ComparisonSide SideFromModel(const EvaluationData& data, const intent::IntentionModel& model, std::string name,
                             const std::atomic<bool>* cancel = nullptr);

struct ClassComparison {
  std::string label;
  std::string color;
  std::optional<double> f1_a, f1_b, predictability_a, predictability_b;
  std::optional<double> f1_delta() const;              ///< b − a
  std::optional<double> predictability_delta() const;  ///< b − a
};

/// A sample both sides decided, differently. Classes index Comparison::classes
/// (−1: no prediction).
struct ChangedSample {
  int trial = 0;  ///< index into Comparison::trial_ids
  Hand hand = Hand::kRight;
  int frame = 0;
  double time = 0;
  int truth = 0;  ///< side b's
  int predicted_a = -1, predicted_b = -1;
  double score_a = 0, score_b = 0;
  bool fixed() const { return predicted_b == truth && predicted_a != truth; }
  bool broken() const { return predicted_a == truth && predicted_b != truth; }
};

struct Comparison {
  ComparisonSide a, b;
  std::vector<ClassComparison> classes;  ///< a's classes, then b's others
  std::vector<std::string> trial_ids;    ///< a's trials, then b's others
  std::vector<ChangedSample> changed;    ///< sorted by trial, hand, frame
  int common_samples = 0;                ///< samples both sides decided (same trial, hand, frame)
  int fixed = 0, broken = 0;             ///< changed samples right only in b / only in a
};

Comparison Compare(ComparisonSide a, ComparisonSide b);

/// The comparison's figures, from the report's figure code: "compare_f1" and
/// "compare_predictability" (per class, a and b as bars), "compare_confusion_a"
/// and "compare_confusion_b" (row-normalized, the classes both have as rows).
std::vector<NamedChart> ComparisonCharts(const Comparison& comparison);

}  // namespace intentscope::eval
