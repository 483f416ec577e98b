#pragma once

// The online predictor (SPEC §8, §10): push one frame of raw input, get both
// hands' scores for every candidate, their predictions and the bimanual
// intention. Features come from features::FrameFeatures — the same code as
// the batch tables — and scores from the same emission and window-forward
// functions as WindowClassifier, so its output equals the batch classifier
// frame by frame. No allocation per frame: ring buffers are sized at
// construction, Reset allocates only the per-trial column map.

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/features/frame_features.h"
#include "engine/intent/bimanual.h"
#include "engine/intent/candidates.h"
#include "engine/intent/intention_model.h"
#include "engine/intent/state_emissions.h"
#include "engine/intent/window_products.h"

namespace intentscope::intent {

struct HandPrediction {
  std::span<const double> scores;  ///< per candidate (layout(hand) order), the window's score (WindowClassifier's)
  int candidate = -1;              ///< predicted candidate, or −1 (no prediction)
  HandIntention intention;         ///< the same as phase + target id
};

struct StreamingOutput {
  std::array<HandPrediction, 2> hands;  ///< indexed by Index(Hand)
  BimanualIntention bimanual;
};

class StreamingPredictor {
 public:
  /// Throws std::invalid_argument / InputError for a model that does not fit
  /// the scene's feature layout or invalid feature options.
  StreamingPredictor(const IntentionModel& model, const scene::Scene& scene, double frame_rate,
                     const features::FeatureOptions& options = {});

  const CandidateLayout& layout(Hand hand) const { return layouts_[Index(hand)]; }
  int window_frames() const { return window_frames_; }
  const features::FrameFeatures& features() const { return features_; }

  /// Starts a trial; `object_ids` are the movable-object columns of the frames.
  void Reset(std::span<const std::string> object_ids);

  /// Processes one frame; the output is valid until the next call.
  const StreamingOutput& Push(const features::FrameInput& frame);

 private:
  // Log-likelihood of candidate c's newest window under `model` (0 target, 1 background).
  double ScoreWindow(Hand hand, int model_index, const StateEmissions& model, int c, const ScaledEmission* ring);

  features::FrameFeatures features_;
  std::array<CandidateLayout, 2> layouts_;
  FeatureSet feature_set_;
  double model_threshold_;  ///< the paper's log-likelihood threshold
  double threshold_;        ///< DecisionThreshold
  StateEmissions pick_;
  StateEmissions place_;
  std::optional<StateEmissions> pick_background_;
  std::optional<StateEmissions> place_background_;
  int window_frames_;
  std::array<std::string, 2> gripper_id_;
  std::vector<std::string> object_ids_;
  long frame_ = 0;
  /// Ring buffers: emissions_[hand][candidate * window + slot].
  std::array<std::vector<ScaledEmission>, 2> emissions_;
  std::array<std::vector<ScaledEmission>, 2> background_emissions_;  ///< same layout; empty without background
  /// Block products (window_products.h), [model][hand]: model 0 = target,
  /// 1 = background. prefix: one per candidate (the current block's);
  /// suffix: the last two blocks', [(block parity · candidates + c) · window + frame mod window].
  std::array<std::array<std::vector<BlockProduct>, 2>, 2> prefix_;
  std::array<std::array<std::vector<BlockProduct>, 2>, 2> suffix_;
  std::array<std::vector<double>, 2> scores_;
  std::array<std::string, 2> held_ids_;
  StreamingOutput output_;
};

}  // namespace intentscope::intent
