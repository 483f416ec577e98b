#pragma once

// A trained intention model (SPEC §8): the pick and the place Gaussian HMM of
// one feature set, the window and threshold they are used with, and where
// they came from. Saved as one versioned JSON file (docs/INTENT.md, "Model
// file"); loading checks every field and names the wrong one.

#include <filesystem>
#include <optional>
#include <string_view>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "engine/gaze/aoi_renderer.h"
#include "engine/hmm/gaussian_hmm.h"
#include "engine/intent/feature_set.h"
#include "engine/study/label_versions.h"

namespace intentscope::intent {

/// 2 added `window_start`, 3 `scoring` and `background`, 4 `aoi_shapes`;
/// older files still load (window_start empty, scoring kLikelihood, boxes).
inline constexpr int kModelSchemaVersion = 4;

/// Limits of a model file (docs/INTENT.md, "Model file"), beyond those of
/// its HMMs (hmm_json.h): a longer window or a threshold further from 0 is
/// no model anyone trained, and would only make every score useless.
inline constexpr double kMaxWindowSeconds = 60.0;
inline constexpr double kMaxAbsThreshold = 1e6;  ///< nats

/// How a candidate's window is scored (docs/INTENT.md, "Scoring").
enum class Scoring {
  /// The paper's rule: log p(window | the phase's model); predicted if it
  /// exceeds the threshold.
  kLikelihood,
  /// log p(window | candidate is the target) − log p(window | candidate is
  /// not the target), both models of the candidate's phase; predicted if it
  /// exceeds 0 and the paper's rule holds too (the log-likelihood exceeds the
  /// threshold).
  kLikelihoodRatio,
};

std::string_view ToString(Scoring scoring);
std::optional<Scoring> ParseScoring(std::string_view text);

struct FitSummary {
  int sequences = 0;
  int iterations = 0;
  bool converged = false;
  double log_likelihood = 0.0;
};

/// Training provenance: enough to trace a model to its data and code.
struct Provenance {
  std::string study;                      ///< study name
  std::vector<std::string> participants;  ///< trained on
  std::string hands = "both";             ///< "both", "left" or "right"
  std::string created;                    ///< ISO 8601 UTC
  std::string engine_version;
  FitSummary pick;
  FitSummary place;
  FitSummary background_pick;   ///< kLikelihoodRatio only
  FitSummary background_place;  ///< kLikelihoodRatio only
  /// The labels it learned from (version, file, SHA-256); all "" = unknown
  /// (not written; files from before label versions have none).
  study::LabelsProvenance labels;
};

/// The "not the target" models of kLikelihoodRatio: each phase's HMM trained
/// on that phase's segments rearranged for a candidate that is not their
/// target (a different one per segment, cycling through all of them).
struct BackgroundModels {
  hmm::GaussianHmm pick{4, 8};
  hmm::GaussianHmm place{4, 8};
  Eigen::VectorXd pick_window_start, place_window_start;  ///< as IntentionModel's
};

/// Δt of the scoring window (s) unless a caller chooses one: the training
/// options', the evaluation's, a model's and a report's default.
inline constexpr double kDefaultWindowS = 0.45;

struct IntentionModel {
  FeatureSet feature_set = FeatureSet::kAll;
  double window_s = kDefaultWindowS;  ///< Δt of the scoring window
  double threshold = 0.0;             ///< a candidate is predicted only if its score exceeds this
  /// Whether the other hand's gripper is a place candidate (SPEC §10).
  bool other_hand_as_place_target = true;
  hmm::GaussianHmm pick{4, 8};
  hmm::GaussianHmm place{4, 8};
  /// The state distribution a window starts from when it begins inside a
  /// segment rather than at the trial's first frame: each model's state
  /// occupancy over its training frames (mean posterior), since a window
  /// starts at an arbitrary frame of the action, not at its beginning
  /// (docs/INTENT.md, "Where a window starts"). Empty = startprob (the paper's
  /// hmmlearn `score` of the window, and what version-1 files get).
  Eigen::VectorXd pick_window_start, place_window_start;
  Scoring scoring = Scoring::kLikelihood;
  std::optional<BackgroundModels> background;  ///< present iff scoring is kLikelihoodRatio
  /// The AOI geometry of the features it was trained on; whoever scores with
  /// the model computes the AOI features the same way.
  gaze::AoiShapes aoi_shapes = gaze::AoiShapes::kBoundingBoxes;
  Provenance provenance;
};

/// What a window's score (as WindowClassifier and StreamingPredictor report
/// it) must exceed to be predicted: the model's threshold, or 0 for a ratio.
double DecisionThreshold(const IntentionModel& model);

/// `model` deciding by the paper's plain likelihood: the same target models
/// and threshold, the background models dropped (scoring kLikelihood).
IntentionModel WithoutBackground(IntentionModel model);

/// Writes the model with WriteFileAtomically. Throws std::runtime_error on I/O failure.
void SaveIntentionModel(const IntentionModel& model, const std::filesystem::path& file);

/// Reads and validates a model file. Throws intentscope::InputError naming the
/// file and the offending field (e.g. "pick.transmat[2]", "window_s").
IntentionModel LoadIntentionModel(const std::filesystem::path& file);
/// LoadIntentionModel's checks on a model already parsed (ParseJson), with
/// `source` naming it in errors; for input that is not a file (the fuzzer's).
IntentionModel IntentionModelFromJson(const nlohmann::json& json, const std::string& source);

}  // namespace intentscope::intent
