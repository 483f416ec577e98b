#include "engine/intent/streaming_predictor.h"

#include <algorithm>

#include "engine/intent/window_classifier.h"

namespace intentscope::intent {

StreamingPredictor::StreamingPredictor(const IntentionModel& model, const scene::Scene& scene, double frame_rate,
                                       const features::FeatureOptions& options)
    : features_(scene, options),
      feature_set_(model.feature_set),
      threshold_(model.threshold),
      pick_(model.pick, model.pick_window_start),
      place_(model.place, model.place_window_start),
      window_frames_(WindowFrames(model.window_s, frame_rate)) {
  for (Hand h : kBothHands) {
    layouts_[Index(h)] =
        CandidateLayout::Create(scene, h, features_.columns().names(), model.other_hand_as_place_target);
    const std::size_t n = layouts_[Index(h)].candidates().size();
    emissions_[Index(h)].resize(n * static_cast<std::size_t>(window_frames_));
    for (ScaledEmission& e : emissions_[Index(h)]) e.b.resize(pick_.n_states());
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
    for (int c = 0; c < static_cast<int>(scores.size()); ++c) {
      const StateEmissions& model = c < layout.pick_count() ? pick_ : place_;
      ScaledEmission* base = ring.data() + static_cast<std::ptrdiff_t>(c) * window;
      model.Emit(ReducedSample(layout, c, feature_set_, row, sums), base[slot]);
      scores[static_cast<std::size_t>(c)] = ForwardWindow(
          model.StartFor(static_cast<int>(frame_ - n + 1)), model.transmat(), n,
          [&](int u) -> const ScaledEmission& { return base[(oldest + u) % window]; });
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
