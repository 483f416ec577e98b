#pragma once

// One trained model tested on labeled segments (SPEC §9): every frame of
// every selected segment is a sample, decided by the engine's one decision
// path (intent/trial_decision.h) and counted per scoring rule. Each fold of
// eval::Evaluate is one such test; the desktop tool and a test can run one
// on a model of their own.

#include <array>
#include <atomic>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/eval/dataset.h"
#include "engine/eval/folds.h"
#include "engine/eval/metrics.h"
#include "engine/intent/intention_model.h"

namespace intentscope::eval {

struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("evaluation cancelled") {}
};

/// Index of a scoring rule in the per-rule arrays: [0] likelihood, [1] likelihood-ratio.
inline int RuleIndex(intent::Scoring scoring) { return scoring == intent::Scoring::kLikelihood ? 0 : 1; }

inline constexpr int kEarlinessSteps = 10;  ///< −900 ms … 0 ms in 100 ms steps

/// Samples at the segment end − k·100 ms (index 9 − k), by phase.
struct EarlinessCounts {
  std::array<double, kEarlinessSteps> samples{}, predicted{}, correct{};
  void Merge(const EarlinessCounts& o);
};

/// What one rule decided over the tested samples.
struct RuleOutcome {
  explicit RuleOutcome(int classes) : confusion(classes) {}
  ConfusionMatrix confusion;      ///< truth × prediction
  int pick_place_confusions = 0;  ///< predicted with the wrong phase
  EarlinessCounts earliness[2];   ///< [0] pick, [1] place (ModelTestOptions::earliness)
  double threshold = 0;           ///< the rule's decision threshold
  /// Every sample with its winner and score (ModelTestOptions::outcomes), in
  /// segment order, for moving the threshold afterwards.
  std::vector<ScoredOutcome> outcomes;
  void Merge(const RuleOutcome& o);
};

struct ModelTestOptions {
  int window_frames = 0;  ///< 0 = the model's window
  int stride = 1;         ///< every n-th frame of each segment
  bool earliness = false;
  bool outcomes = false;
  unsigned threads = 0;                       ///< 0 = all cores
  const std::atomic<bool>* cancel = nullptr;  ///< set to stop (TestModel throws Cancelled)
};

/// Both rules' outcomes, [RuleIndex(scoring)]: a likelihood-ratio model is
/// decided by both from one scoring pass; a likelihood model only by the
/// likelihood rule ([1] empty).
using RuleOutcomes = std::array<std::optional<RuleOutcome>, 2>;

/// One tested sample — a frame of a labeled segment — with what the rule
/// decided there (Report::samples: the main run's, all features, users CV).
struct SampleOutcome {
  int trial = 0;  ///< index into Report::trial_ids
  Hand hand = Hand::kRight;
  int frame = 0;
  double time = 0;     ///< s, trial time of `frame`
  int truth = 0;       ///< class (Report::class_labels)
  int predicted = -1;  ///< class, or -1: no prediction
  double score = 0;    ///< the winner's score (0 without a prediction)
};

/// The class names of `data`'s candidates (intent::CandidateLayout, right
/// hand — both hands' layouts name the same classes): the target ids, and
/// "other hand" for the hand-over place target.
std::vector<std::string> ClassLabels(const EvaluationData& data, bool other_hand_as_place_target);

/// Each class's colour in the study's scene ("#rrggbb"), "" for a class
/// without one ("other hand", an object the scene does not colour).
std::vector<std::string> ClassColors(const study::Study& study, const std::vector<std::string>& class_labels);

/// A test's outcomes (ModelTestOptions::outcomes) as located samples — trial,
/// hand, frame, time — sorted by trial, hand and frame.
std::vector<SampleOutcome> SamplesOf(const EvaluationData& data, const std::vector<ScoredOutcome>& outcomes);

/// Tests `model` on the segments of `data` that `fold` tests (a default Fold
/// tests all) and whose target is a candidate of the model's layout.
/// Classes are the candidates of intent::CandidateLayout (data.columns,
/// model.other_hand_as_place_target). Throws Cancelled.
RuleOutcomes TestModel(const EvaluationData& data, const intent::IntentionModel& model, const Fold& fold = {},
                       const ModelTestOptions& options = {});

}  // namespace intentscope::eval
