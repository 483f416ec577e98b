#pragma once

// The paper's evaluation (SPEC §9, paper §VII), end to end: cross-validation
// across users (5 folds of disjoint participants) and across hands (train on
// one hand's segments, test on the other's), the ablation over the four
// feature sets, the window-size sweep, earliness, the fixation baseline and
// hand-over detection. docs/REPORT.md documents every number.
//
// Classes are the candidates of intent::CandidateLayout, in its order: the
// pickables, the placeables, then "the other hand" (a place target, SPEC §10;
// it is never a true class of a labeled segment here, but can be predicted).

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/eval/dataset.h"
#include "engine/eval/metrics.h"
#include "engine/eval/model_test.h"
#include "engine/intent/training.h"

namespace intentscope::eval {

/// Where a run is, for a progress display: the stage and its values, so that
/// each front end words it (the CLI with Describe, the desktop tool in its
/// language).
struct EvaluationStage {
  enum class Kind {
    kFeatures,  ///< `done` of `total` trials' features computed
    kTraining,  ///< `features` × `users`: training `total` folds
    kTesting,   ///< `features` × `users`: the folds trained, testing starts
    kFold,      ///< `features` × `users`: fold `fold`, the `done`-th of `total` (1-based), tested
    kWindow,    ///< the sweep's `window_s` tested
    kBaseline,  ///< the fixation baseline compared
    kHandover,  ///< hand-over detection done
  };
  Kind kind = Kind::kFeatures;
  std::size_t done = 0;
  std::size_t total = 0;
  intent::FeatureSet features = intent::FeatureSet::kAll;
  bool users = true;  ///< the validation: across users (true) or hands
  std::string fold;
  double window_s = 0.0;
};
/// "features 12/288", "all / users: training 5 folds", "all / users:
/// testing", "all / users: fold 3 of 5 (users-3)", "window 0.45 s",
/// "fixation baseline", "hand-over detection".
std::string Describe(const EvaluationStage& stage);

struct EvaluationOptions {
  std::uint64_t seed = 2022;  ///< fold assignment
  int user_folds = 5;
  /// Window sizes of the sweep (s); the model's window is options.training.window_s.
  std::vector<double> window_sweep_s = {0.15, 0.3, 0.45, 0.6, 0.75, 0.9, 1.05, 1.2};
  /// The sweep scores every n-th frame of each segment (an unbiased subsample;
  /// 1 = every frame).
  int sweep_stride = 3;
  /// training.scoring is the rule the report leads with; the models are
  /// always trained with background models, so both rules are computed.
  intent::TrainingOptions training;
  /// The ablation's feature sets and validations. All features × users always
  /// runs: the confusion matrix, per-class scores, the sweep, earliness, the
  /// baseline comparison and hand-over detection are its.
  std::vector<intent::FeatureSet> feature_sets{intent::kAllFeatureSets.begin(), intent::kAllFeatureSets.end()};
  bool users_validation = true;
  bool hands_validation = true;
  /// Keep every sample of the main run (Report::samples), for finding the
  /// moment behind a confusion (the desktop tool).
  bool keep_samples = false;
  unsigned threads = 0;  ///< 0 = all cores
  /// Called with the overall fraction done in [0, 1] and the current stage.
  std::function<void(double, const EvaluationStage&)> progress;
  const std::atomic<bool>* cancel = nullptr;  ///< set to stop early (Evaluate throws Cancelled)
};

struct AblationRow {
  intent::FeatureSet features = intent::FeatureSet::kAll;
  std::string validation;         ///< "users" or "hands"
  double f1 = 0;                  ///< macro F1 over predicted samples, folds pooled
  double predictability = 0;      ///< mean over classes of the share of samples with a prediction
  int pick_place_confusions = 0;  ///< samples whose true phase differs from the predicted one
  /// Per class (Report::class_labels order), folds pooled: F1 and
  /// predictability, nothing for a class without true samples (f1 and
  /// predictability above are the means of the others).
  std::vector<std::optional<double>> class_f1, class_predictability;
  Eigen::MatrixXd confusion_counts;  ///< truth × prediction, predicted samples only, folds pooled
};

struct ClassScores {
  std::string label;
  std::vector<double> f1_per_fold;              ///< folds where the class has an F1
  std::vector<double> predictability_per_fold;  ///< folds where the class has samples
};

struct WindowPoint {
  double window_s = 0;
  double f1 = 0;
  double predictability = 0;
};

struct EarlinessPoint {
  double offset_s = 0;  ///< relative to the segment end (≤ 0)
  int samples = 0;      ///< segments long enough to have a frame at this offset
  double accuracy = 0;  ///< among those with a prediction
  double predictability = 0;
};

struct HandoverDetection {
  int trials = 0;
  int detected = 0;  ///< a correct Hand Over (giver → receiver) before the transfer
  double rate = 0;
  std::vector<double> lead_s;  ///< transfer time − first correct output, per detected trial
  double median_lead_s = 0;
};

/// The fixation baseline beside the GHMM (all features, users CV). F1 counts
/// predicted samples only, so a rule that abstains more can win on F1 alone:
/// `matched` is the GHMM with its decision threshold raised until its
/// predictability is the baseline's (SPEC §9).
struct BaselineComparison {
  double f1 = 0;              ///< the fixation baseline's macro F1
  double predictability = 0;  ///< and its macro predictability
  CurvePoint matched;         ///< the GHMM at (at most) the baseline's predictability
};

/// What one scoring rule decides from the same trained models (SPEC §8: both
/// rules in every report; the target HMMs are shared, only the decision differs).
struct RuleResults {
  intent::Scoring scoring = intent::Scoring::kLikelihoodRatio;
  std::vector<AblationRow> ablation;  ///< 4 feature sets × users, hands
  BaselineComparison baseline;
};

struct Report {
  std::string study;
  int participants = 0;
  int trials = 0;
  int segments = 0;
  std::uint64_t seed = 0;
  double window_s = intent::kDefaultWindowS;
  double threshold = 0;
  /// The rule the run was asked for: `ablation`, `baseline`, `per_class`,
  /// the confusion matrix, the sweep, earliness and hand-over are its.
  intent::Scoring scoring = intent::Scoring::kLikelihoodRatio;
  gaze::AoiShapes aoi_shapes = gaze::AoiShapes::kBoundingBoxes;  ///< of the features evaluated
  std::vector<std::string> class_labels;
  std::vector<std::string> class_colors;  ///< the scene's colour of each class, "" where none
  std::vector<ClassScores> per_class;     ///< users CV, all features
  Eigen::MatrixXd confusion_counts;       ///< users CV, all features (truth × predicted)
  Eigen::MatrixXd confusion;              ///< row-normalized
  std::vector<WindowPoint> window_sweep;
  std::vector<EarlinessPoint> earliness_pick;
  std::vector<EarlinessPoint> earliness_place;
  /// Both rules' ablation and baseline comparison, [RuleIndex(kLikelihood)]
  /// and [RuleIndex(kLikelihoodRatio)].
  std::array<RuleResults, 2> rules;
  /// The leading rule's (`scoring`) ablation and baseline comparison.
  const std::vector<AblationRow>& ablation() const { return rules[RuleIndex(scoring)].ablation; }
  const BaselineComparison& baseline() const { return rules[RuleIndex(scoring)].baseline; }
  HandoverDetection handover;
  double seconds = 0;  ///< wall time of Evaluate
  /// With EvaluationOptions::keep_samples: the main run's samples sorted by
  /// trial, hand and frame, and the trial ids they index (study order).
  std::vector<std::string> trial_ids;
  std::vector<SampleOutcome> samples;
  /// With keep_samples: the main run's fold models and the participants each
  /// tested, so a sample can be replayed with the scores that decided it.
  std::vector<intent::IntentionModel> fold_models;
  std::vector<std::vector<std::string>> fold_test_participants;
};

/// The classes that are the truth of some sample of the main run (the rows of
/// the confusion matrix figure: "other hand" never is), in class order.
std::vector<int> ConfusionRows(const Report& report);

/// Runs everything. Throws Cancelled when options.cancel is set, and
/// std::invalid_argument when the data cannot be cross-validated (fewer
/// participants than folds, a fold without training segments).
Report Evaluate(const EvaluationData& data, const EvaluationOptions& options);

/// The whole run `intentscope-cli evaluate` and the desktop tool make on a
/// study: the features of every labeled hand (BuildEvaluationData with
/// `features`; the first fifth of options.progress, stage kFeatures),
/// then Evaluate (the rest). options.cancel stops either (throws Cancelled).
///
/// With a `featureCacheDir` the features come from (or go to) the feature
/// cache (features::LoadOrComputeStudyFeatures): both hands of every trial.
Report EvaluateStudy(const study::Study& study, study::Labels labels, const EvaluationOptions& options,
                     const features::StudyFeaturesOptions& features = {},
                     const std::filesystem::path& featureCacheDir = {});

/// EvaluateStudy through feature tables the caller keeps (a desktop session
/// keeps them for its next training or evaluation): `tables`, when set, are
/// used as they are — LoadOrComputeStudyFeatures' of `study` under
/// `features` —, else they are read from `featureCacheDir` or computed (and
/// cached) and left in `tables`. The run is the same either way.
Report EvaluateStudy(const study::Study& study, study::Labels labels, const EvaluationOptions& options,
                     const features::StudyFeaturesOptions& features, const std::filesystem::path& featureCacheDir,
                     std::shared_ptr<const features::StudyFeatureTables>& tables);

}  // namespace intentscope::eval
