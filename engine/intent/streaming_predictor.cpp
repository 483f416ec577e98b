#include "engine/intent/streaming_predictor.h"

#include <algorithm>
#include <stdexcept>

#include "engine/intent/window_classifier.h"
#include "engine/intent/window_score.h"

namespace intentscope::intent {

StreamingPredictor::StreamingPredictor(const IntentionModel& model, const scene::Scene& scene, double frame_rate,
                                       const features::FeatureOptions& options)
    : features_(scene, options),
      feature_set_(model.feature_set),
      model_threshold_(model.threshold),
      threshold_(DecisionThreshold(model)),
      pick_(model.pick, model.pick_window_start),
      place_(model.place, model.place_window_start),
      window_frames_(WindowFrames(model.window_s, frame_rate)) {
  if (model.scoring == Scoring::kLikelihoodRatio) {
    if (!model.background) throw std::invalid_argument("a likelihood-ratio model without background models");
    pick_background_.emplace(model.background->pick, model.background->pick_window_start);
    place_background_.emplace(model.background->place, model.background->place_window_start);
  }
  for (Hand h : kBothHands) {
    layouts_[Index(h)] =
        CandidateLayout::Create(scene, h, features_.columns().names(), model.other_hand_as_place_target);
    const std::size_t n = layouts_[Index(h)].candidates().size();
    emissions_[Index(h)].resize(n * static_cast<std::size_t>(window_frames_));
    for (ScaledEmission& e : emissions_[Index(h)]) e.b.resize(pick_.n_states());
    if (pick_background_) background_emissions_[Index(h)] = emissions_[Index(h)];
    scores_[Index(h)].assign(n, 0.0);
    held_ids_[Index(h)].reserve(64);
    output_.hands[Index(h)].intention.target.reserve(64);
    if (auto g = scene.HandIndex(h)) gripper_id_[Index(h)] = scene.object(*g).id;
  }
  output_.bimanual.target.reserve(64);
}

void StreamingPredictor::Reset(std::span<const std::string> object_ids) {
  features_.Reset(object_ids, {true, true});
  object_ids_.assign(object_ids.begin(), object_ids.end());
  frame_ = 0;
}

const StreamingOutput& StreamingPredictor::Push(const features::FrameInput& frame) {
  features_.Update(frame);
  const int window = window_frames_;
  const int slot = static_cast<int>(frame_ % window);
  const int n = static_cast<int>(std::min<long>(frame_ + 1, window));
  // The window's oldest frame sits n − 1 slots before the newest, cyclically.
  const int oldest = (slot - n + 1 + window) % window;
  std::array<HandIntention, 2> intentions;
  for (Hand h : kBothHands) {
    const CandidateLayout& layout = layouts_[Index(h)];
    const Eigen::RowVectorXd& row = features_.row(h);
    const FrameSums sums = ComputeFrameSums(layout, row);
    std::vector<ScaledEmission>& ring = emissions_[Index(h)];
    std::vector<double>& scores = scores_[Index(h)];
    const int first_frame = static_cast<int>(frame_ - n + 1);
    for (int c = 0; c < static_cast<int>(scores.size()); ++c) {
      const bool pick = c < layout.pick_count();
      const StateEmissions& model = pick ? pick_ : place_;
      const StateEmissions::Sample x = ReducedSample(layout, c, feature_set_, row, sums);
      ScaledEmission* base = ring.data() + static_cast<std::ptrdiff_t>(c) * window;
      model.Emit(x, base[slot]);
      double score = ForwardWindow(model.StartFor(first_frame), model.transmat(), n,
                                   [&](int u) -> const ScaledEmission& { return base[(oldest + u) % window]; });
      if (pick_background_) {
        // Every frame is emitted (a later window may need it); the forward
        // pass only runs where the paper's rule holds, as in WindowClassifier.
        const StateEmissions& background = pick ? *pick_background_ : *place_background_;
        ScaledEmission* bg = background_emissions_[Index(h)].data() + static_cast<std::ptrdiff_t>(c) * window;
        background.Emit(x, bg[slot]);
        const double b =
            score > model_threshold_
                ? ForwardWindow(background.StartFor(first_frame), background.transmat(), n,
                                [&](int u) -> const ScaledEmission& { return bg[(oldest + u) % window]; })
                : 0.0;
        score = RatioScore(score, b, model_threshold_);
      }
      scores[static_cast<std::size_t>(c)] = score;
    }
    HandPrediction& out = output_.hands[Index(h)];
    out.scores = scores;
    out.candidate = Predict(Eigen::Map<const Eigen::VectorXd>(scores.data(), static_cast<Eigen::Index>(scores.size())),
                            threshold_);
    out.intention.target.clear();
    if (out.candidate != kNoCandidate) {
      out.intention.phase = layout.candidates()[static_cast<std::size_t>(out.candidate)].phase;
      out.intention.target.assign(layout.candidates()[static_cast<std::size_t>(out.candidate)].id);
    }
    intentions[Index(h)] = out.intention;
    const int held = features_.held(h);
    held_ids_[Index(h)].clear();
    if (held >= 0) held_ids_[Index(h)].assign(object_ids_[static_cast<std::size_t>(held)]);
  }
  output_.bimanual = CombineHands(intentions, held_ids_, gripper_id_);
  ++frame_;
  return output_;
}

}  // namespace intentscope::intent
